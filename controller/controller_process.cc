#include "controller/controller_process.h"

#include <cinttypes>
#include <cstdio>
#include <memory>
#include <stdexcept>

#include "transport/lcm_bus.h"
#include "transport/loop_publisher.h"
#include "transport/message_auth.h"
#include "transport/stop_signal.h"
#include "transport/timing_stats.h"

namespace augtask {
namespace {

// The node's clock and publisher in the process: CLOCK_MONOTONIC and LCM (commands signed with
// the key).
class LcmControllerIo final : public ControllerIo {
 public:
  LcmControllerIo(LcmBus& bus, const Channels& channels) : publisher_(bus), channels_(channels) {}
  void set_auth(const MessageAuth& auth) { publisher_.set_auth(auth); }

  int64_t NowNs() noexcept override { return MonotonicNs(); }
  void PublishCommand(const augtask_msgs::joint_command_t& msg) noexcept override {
    publisher_.Signed(channels_.command, msg);
  }
  void PublishStatus(const augtask_msgs::controller_status_t& msg) noexcept override {
    publisher_.Unsigned(channels_.controller_status, msg);
  }

 private:
  LoopPublisher publisher_;
  const Channels& channels_;
};

// The process: LCM, the loop's waiting, the exit code.
class ControllerProcess {
 public:
  ControllerProcess(const Scenario& s, const ControllerOptions& o)
      : s_(s),
        o_(o),
        channels_(o.channel_prefix),
        bus_(o.lcm_url),
        io_(bus_, channels_),
        node_(s, o, &io_) {
    io_.set_auth(node_.auth());
    bus_.Subscribe(channels_.state, &ControllerProcess::OnStateThunk, this);
    if (node_.streams_reference()) {
      bus_.Subscribe(o.channel_prefix + "reference", &ControllerProcess::OnReferenceThunk, this);
    }
  }

  int Run(const RtReport& rt) {
    node_.set_rt_report(rt);
    if (!o_.quiet) {
      std::printf("augtask-controller: real-time set-up: %s; %s\n", rt.Summary().c_str(),
                  bus_.receive_thread_summary().c_str());
    }
    if (!o_.quiet) {
      std::printf(
          "augtask-controller: %s, %d joints, %d task rows, LCM %s, channels %s*, "
          "controller id %" PRId64 ", %s; waiting for the plant\n",
          s_.name.c_str(), node_.num_joints(), node_.num_rows(), o_.lcm_url.c_str(),
          o_.channel_prefix.c_str(), node_.controller_id(),
          node_.auth().enabled() ? "states and commands authenticated (key file)"
                                 : "no authentication key");
      std::fflush(stdout);
    }
    while (!StopRequested()) {
      const bool got = bus_.WaitAndDrain(50);
      node_.CheckPlantSilence();
      if (!got) continue;
      const ControllerStep step = node_.ActOnNewest();
      if (step == ControllerStep::kFinished || step == ControllerStep::kRefused) break;
    }
    node_.FlushLog();
    if (node_.other_controller_id() != 0) {
      std::fprintf(stderr,
                   "augtask-controller: the plant is controlled by another controller (id %" PRId64
                   "); exiting\n",
                   node_.other_controller_id());
    }
    node_.WriteSummary();
    if (node_.other_controller_id() != 0) return 3;
    // A tick failed (non-finite input or solve): a hold was commanded; say so in the exit code.
    if (node_.counters().failed_ticks > 0 && !StopRequested()) return 4;
    // Interrupted before the end of a finite run: 130 (SIGINT) or 143 (SIGTERM), as a shell;
    // with --forever a signal is the normal end.
    return StopRequested() && !node_.finished() && o_.duration > 0 ? 128 + StopSignal() : 0;
  }

 private:
  static void OnStateThunk(const lcm_recv_buf_t* rbuf, const char*, void* user) {
    static_cast<ControllerProcess*>(user)->node_.HandleState(rbuf->data, rbuf->data_size);
  }

  // A live reference (reference_t): checked and kept by the node. noexcept, no allocation.
  static void OnReferenceThunk(const lcm_recv_buf_t* rbuf, const char*, void* user) {
    static_cast<ControllerProcess*>(user)->node_.HandleReference(rbuf->data, rbuf->data_size);
  }

  const Scenario& s_;
  ControllerOptions o_;
  Channels channels_;
  LcmBus bus_;
  LcmControllerIo io_;
  ControllerNode node_;
};

}  // namespace

int RunController(const Scenario& scenario, const ControllerOptions& options) {
  InstallStopHandlers();
  // Real-time set-up first: LCM's receive thread, started below, inherits the scheduling
  // policy and CPU affinity.
  const RtReport rt = ApplyRtSettings(options.rt);
  std::unique_ptr<ControllerProcess> process;
  try {
    process = std::make_unique<ControllerProcess>(scenario, options);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "augtask-controller: error: %s\n", e.what());
    return 1;
  }
  // Set-up done: what is mapped stays locked, nothing mapped later is (hostile datagrams make
  // LCM map up to 256 MB at a time: docs/hostile-input-transport.md).
  if (rt.mlock.ok) StopLockingNewMemory();
  return process->Run(rt);
}

}  // namespace augtask
