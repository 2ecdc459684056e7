// receive_bench: what one received datagram costs the process that reads it (issue 24), over
// real udpm on loopback (port 8228): the project's own receive path (LcmBus over UdpmReceiver:
// recv in the caller's thread, dispatch by exact channel) against LCM's (lcm_subscribe, its
// receive thread, lcm_handle), for a joint_state_t-sized message on a subscribed channel and a
// junk datagram on an unknown channel. Each iteration publishes one
// datagram and drains it; the publish is in both columns alike. CPU time is the whole
// process's (LCM's receive thread included).
//   build/bench/receive_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only
#include <benchmark/benchmark.h>
#include <lcm/lcm.h>

#include <cstdint>
#include <string>
#include <vector>

#include "transport/lcm_bus.h"

namespace {

constexpr char kUrl[] = "udpm://239.255.76.67:8228?ttl=0";
constexpr int kStateBytes = 349;  // joint_state_t's encoding

void Count(const lcm_recv_buf_t*, const char*, void* user) { ++*static_cast<int64_t*>(user); }

// The project's path: publish on `channel` (LCM), drain with LcmBus (own socket).
void Own(benchmark::State& state, const char* channel) {
  augtask::LcmBus bus(kUrl);
  int64_t handled = 0;
  bus.Subscribe("bench/state", &Count, &handled);
  std::vector<uint8_t> payload(kStateBytes, 7);
  for (auto _ : state) {
    lcm_publish(bus.get(), channel, payload.data(), static_cast<unsigned>(payload.size()));
    while (!bus.WaitAndDrain(100)) {
    }
  }
  state.counters["dispatched"] = static_cast<double>(handled) / static_cast<double>(state.iterations());
}

// LCM's own path: lcm_subscribe starts its receive thread; lcm_handle takes one message.
void Lcm(benchmark::State& state, const char* channel) {
  lcm_t* lcm = lcm_create(kUrl);
  int64_t handled = 0;
  lcm_subscribe(lcm, "bench/state", &Count, &handled);
  std::vector<uint8_t> payload(kStateBytes, 7);
  const bool subscribed = std::string(channel) == "bench/state";
  for (auto _ : state) {
    lcm_publish(lcm, channel, payload.data(), static_cast<unsigned>(payload.size()));
    if (subscribed) lcm_handle_timeout(lcm, 100);  // an unknown channel is dropped in LCM's thread
  }
  state.counters["dispatched"] = static_cast<double>(handled) / static_cast<double>(state.iterations());
  lcm_destroy(lcm);
}

void BM_OwnReceive_State(benchmark::State& s) { Own(s, "bench/state"); }
void BM_OwnReceive_UnknownChannel(benchmark::State& s) { Own(s, "bench/junk"); }
void BM_LcmReceive_State(benchmark::State& s) { Lcm(s, "bench/state"); }
void BM_LcmReceive_UnknownChannel(benchmark::State& s) { Lcm(s, "bench/junk"); }
BENCHMARK(BM_OwnReceive_State)->MeasureProcessCPUTime()->UseRealTime();
BENCHMARK(BM_OwnReceive_UnknownChannel)->MeasureProcessCPUTime()->UseRealTime();
BENCHMARK(BM_LcmReceive_State)->MeasureProcessCPUTime()->UseRealTime();
BENCHMARK(BM_LcmReceive_UnknownChannel)->MeasureProcessCPUTime()->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
