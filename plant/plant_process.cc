#include "plant/plant_process.h"

#include <cinttypes>
#include <cstdio>
#include <memory>
#include <optional>
#include <stdexcept>

#include "transport/lcm_bus.h"
#include "transport/loop_publisher.h"
#include "transport/message_auth.h"
#include "transport/stop_signal.h"
#include "transport/timing_stats.h"

namespace augtask {
namespace {

// The node's clock and publisher in the process: CLOCK_MONOTONIC and LCM (signed with the key).
class LcmPlantIo final : public PlantIo {
 public:
  LcmPlantIo(LcmBus& bus, const Channels& channels) : publisher_(bus), channels_(channels) {}
  void set_auth(const MessageAuth& auth) { publisher_.set_auth(auth); }

  int64_t NowNs() noexcept override { return MonotonicNs(); }
  void PublishState(const augtask_msgs::joint_state_t& msg) noexcept override {
    publisher_.Signed(channels_.state, msg);
  }
  void PublishStatus(const augtask_msgs::plant_status_t& msg) noexcept override {
    publisher_.Unsigned(channels_.plant_status, msg);
  }

 private:
  LoopPublisher publisher_;
  const Channels& channels_;
};

// The process: LCM, the loop's waiting and pacing, the exit code.
class PlantProcess {
 public:
  PlantProcess(const Scenario& s, const PlantOptions& o)
      : s_(s),
        o_(o),
        channels_(o.channel_prefix),
        bus_(o.lcm_url),
        io_(bus_, channels_),
        node_(s, o, &io_) {
    io_.set_auth(node_.auth());
    bus_.Subscribe(channels_.command, &PlantProcess::OnCommandThunk, this);
  }

  int Run(const RtReport& rt) {
    node_.set_rt_report(rt);
    if (!o_.quiet)
      std::printf("augtask-plant: real-time set-up: %s; %s\n", rt.Summary().c_str(),
                  bus_.receive_summary().c_str());
    if (!o_.quiet) {
      std::printf("augtask-plant: %s, %d joints, servo %s, %s, %.0f Hz, session %" PRId64
                  ", LCM %s, channels %s*, %s\n",
                  s_.name.c_str(), node_.num_joints(), ToString(s_.servo), ToString(o_.timing),
                  1e9 / static_cast<double>(node_.period_ns()), node_.session_id(),
                  o_.lcm_url.c_str(), o_.channel_prefix.c_str(),
                  node_.auth().enabled() ? "states and commands authenticated (key file)"
                                         : "no authentication key");
      std::fflush(stdout);
    }
    const int64_t period_ns = node_.period_ns();
    const int64_t last_seq =
        o_.duration > 0 ? std::llround(o_.duration / s_.timing.period) : INT64_MAX;
    int code = 0;
    int64_t next_ns = MonotonicNs();
    int64_t last_wake_ns = next_ns;
    int64_t last_status_ns = next_ns;
    while (!StopRequested()) {
      // Publish state k, then wait for the command answering it.
      const int64_t seq = node_.seq();
      node_.PublishState();
      if (seq >= last_seq && o_.timing == TimingMode::kRealtime) break;
      if (o_.timing == TimingMode::kLockstep) {
        if (!WaitForAnswer(seq == 0 ? 10 * o_.lockstep_timeout : o_.lockstep_timeout)) {
          if (StopRequested()) break;  // interrupted, not a timeout
          std::fprintf(stderr,
                       "augtask-plant: lockstep timeout: no command answering state %" PRId64
                       " within %.1f s (is augtask-controller running on %s, prefix %s?)\n",
                       seq, o_.lockstep_timeout, o_.lcm_url.c_str(), o_.channel_prefix.c_str());
          code = 2;
          break;
        }
        if (seq >= last_seq) break;
      } else {
        // Realtime: absolute deadline; handle commands as they arrive until then.
        next_ns += period_ns;
        bus_.DrainUntil(next_ns);  // handles each command as it arrives (HandleCommand)
        const int64_t wake = MonotonicNs();
        next_ns += node_.NoteWakeUp(next_ns, wake, last_wake_ns) * period_ns;
        last_wake_ns = wake;
      }
      node_.Step();
      if (o_.timing == TimingMode::kRealtime && MonotonicNs() - last_status_ns >= 1000000000) {
        last_status_ns += 1000000000;
        node_.PublishStatus();
      }
      node_.Advance();
    }
    // Interrupted before the end of a finite run: 130 (SIGINT) or 143 (SIGTERM), as a shell.
    if (StopRequested() && code == 0 && o_.duration > 0 && node_.seq() < last_seq) {
      code = 128 + StopSignal();
    }
    node_.PublishStatus();
    node_.FlushLog();
    // An output that could not be written (full disk): named on stderr, and not exit 0.
    if (!node_.WriteSummary(code) && code == 0) code = 1;
    return code;
  }

 private:
  static void OnCommandThunk(const lcm_recv_buf_t* rbuf, const char*, void* user) {
    static_cast<PlantProcess*>(user)->node_.HandleCommand(rbuf->data, rbuf->data_size);
  }

  bool WaitForAnswer(double timeout_s) noexcept {
    const int64_t start = MonotonicNs();
    const int64_t timeout_ns = static_cast<int64_t>(timeout_s * 1e9);
    int64_t last_send = start;
    while (!node_.answered() && !StopRequested()) {
      const int64_t now = MonotonicNs();
      if (now - start > timeout_ns) return false;
      if (now - last_send > 200000000) {  // re-send the state: it may have been lost at start
        node_.PublishState();
        last_send = now;
      }
      bus_.WaitAndDrain(20);
    }
    return node_.answered();
  }

  const Scenario& s_;
  PlantOptions o_;
  Channels channels_;
  LcmBus bus_;
  LcmPlantIo io_;
  PlantNode node_;
};

}  // namespace

int RunPlant(const Scenario& scenario, const PlantOptions& options) {
  InstallStopHandlers();
  // Real-time set-up first: LCM's receive thread, started below, inherits the scheduling
  // policy and CPU affinity.
  const RtReport rt = ApplyRtSettings(options.rt);
  std::unique_ptr<PlantProcess> process;
  try {
    process = std::make_unique<PlantProcess>(scenario, options);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "augtask-plant: error: %s\n", e.what());
    return 1;
  }
  // Set-up done: what is mapped stays locked, nothing mapped later is (hostile datagrams make
  // LCM map up to 256 MB at a time: docs/security.md).
  if (rt.mlock.ok) StopLockingNewMemory();
  return process->Run(rt);
}

}  // namespace augtask
