// Cost of authenticating the 1 kHz messages (transport/message_auth.h), per message: what the sender
// adds (encode + sign) and what the receiver adds (verify + decode), against the same message
// without a key (encode alone, decode alone). One joint_state_t (the plant sends one, the
// controller receives one per tick) and one joint_command_t (the other way round) with 7 joints.

#include <benchmark/benchmark.h>

#include <cstdint>

#include "bench/tick_bench.h"
#include "transport/lcm_bus.h"
#include "transport/message_auth.h"
#include "transport/messages.h"

namespace augtask {
namespace bench {
namespace {

const MessageAuth& BenchKey() {
  static const uint8_t key[kAuthKeyBytes] = {7, 1, 4, 2, 8, 5, 7, 1, 4, 2, 8, 5, 7, 1, 4, 2,
                                             8, 5, 7, 1, 4, 2, 8, 5, 7, 1, 4, 2, 8, 5, 7, 1};
  static const MessageAuth auth = MessageAuth::FromKey(key);
  return auth;
}

template <typename Msg>
Msg SampleMessage() {
  Msg m{};
  m.session_id = 6836823080991212449;
  m.controller_id = 7784411366796946207;
  m.num_joints = 7;
  for (int i = 0; i < 7; ++i) {
    m.position[i] = 0.1 * i - 0.3;
    m.velocity[i] = 0.01 * i;
  }
  return m;
}

// Sender: encode (and sign with a key) into the publish buffer.
template <typename Msg>
void BM_EncodeSign(benchmark::State& state, bool with_key) {
  Msg m = SampleMessage<Msg>();
  const MessageAuth none;
  const MessageAuth& auth = with_key ? BenchKey() : none;
  uint8_t buffer[kMaxMessageBytes];
  int64_t seq = 0;
  for (auto _ : state) {
    m.utime_wall = ++seq;  // a new message each time
    const int size = m.getEncodedSize();
    m.encode(buffer, 0, kMaxMessageBytes);
    auth.Sign(buffer, size);
    benchmark::DoNotOptimize(buffer);
    benchmark::ClobberMemory();
  }
  state.counters["bytes"] = m.getEncodedSize();
}

// Receiver: decode and (with a key) verify, as OnState / OnCommand do.
template <typename Msg>
void BM_VerifyDecode(benchmark::State& state, bool with_key) {
  Msg m = SampleMessage<Msg>();
  const MessageAuth none;
  const MessageAuth& auth = with_key ? BenchKey() : none;
  uint8_t wire[kMaxMessageBytes];
  uint8_t scratch[kMaxMessageBytes];
  const int size = m.getEncodedSize();
  m.encode(wire, 0, kMaxMessageBytes);
  auth.Sign(wire, size);
  Msg out{};
  int64_t bad = 0;
  for (auto _ : state) {
    Reject r = Decode(wire, static_cast<uint32_t>(size), &out);
    if (r == Reject::kNone &&
        !auth.Verify(wire, static_cast<uint32_t>(size), scratch, kMaxMessageBytes)) {
      r = Reject::kBadTag;
    }
    bad += r != Reject::kNone;
    benchmark::DoNotOptimize(out);
  }
  if (bad) state.SkipWithError("a signed message did not verify");
}

}  // namespace

void RegisterMessageAuthBenchmarks() {
  using augtask_msgs::joint_command_t;
  using augtask_msgs::joint_state_t;
  benchmark::RegisterBenchmark("auth/state/encode", BM_EncodeSign<joint_state_t>, false);
  benchmark::RegisterBenchmark("auth/state/encode_sign", BM_EncodeSign<joint_state_t>, true);
  benchmark::RegisterBenchmark("auth/state/decode", BM_VerifyDecode<joint_state_t>, false);
  benchmark::RegisterBenchmark("auth/state/decode_verify", BM_VerifyDecode<joint_state_t>, true);
  benchmark::RegisterBenchmark("auth/command/encode", BM_EncodeSign<joint_command_t>, false);
  benchmark::RegisterBenchmark("auth/command/encode_sign", BM_EncodeSign<joint_command_t>, true);
  benchmark::RegisterBenchmark("auth/command/decode", BM_VerifyDecode<joint_command_t>, false);
  benchmark::RegisterBenchmark("auth/command/decode_verify", BM_VerifyDecode<joint_command_t>,
                               true);
}

}  // namespace bench
}  // namespace augtask
