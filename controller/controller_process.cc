#include "controller/controller_process.h"

#include <cinttypes>
#include <cstdio>
#include <memory>
#include <stdexcept>

#include "controller/drivers/arm_driver.h"
#include "transport/lcm_bus.h"
#include "transport/stop_signal.h"
#include "transport/timing_stats.h"

namespace augtask {
namespace {

// The process: LCM, the loop's waiting, the exit code.
class ControllerProcess {
 public:
  ControllerProcess(const Scenario& s, const ControllerOptions& o)
      : s_(s),
        o_(o),
        bus_(o.lcm_url),
        driver_(MakeArmDriver(s, o, bus_)),
        node_(s, o, driver_.get()) {
    driver_->Attach(&node_);  // the arm's states to the node (controller/drivers/)
    if (node_.streams_reference()) {
      bus_.Subscribe(o.channel_prefix + "reference", &ControllerProcess::OnReferenceThunk, this);
    }
  }

  int Run(const RtReport& rt) {
    node_.set_rt_report(rt);
    if (!o_.quiet) {
      std::printf("augtask-controller: real-time set-up: %s; %s\n", rt.Summary().c_str(),
                  bus_.receive_summary().c_str());
    }
    if (!o_.quiet) {
      std::printf(
          "augtask-controller: %s, %d joints, %d task rows, LCM %s, channels %s*, %s, "
          "controller id %" PRId64 ", %s; waiting for %s\n",
          s_.name.c_str(), node_.num_joints(), node_.num_rows(), o_.lcm_url.c_str(),
          o_.channel_prefix.c_str(), driver_->Describe().c_str(), node_.controller_id(),
          node_.auth().enabled() ? "states and commands authenticated (key file)"
                                 : "no authentication key",
          s_.driver == DriverKind::kAugtask ? "the plant" : driver_->PeerName());
      std::fflush(stdout);
    }
    // A finite run gives up after plant_timeout s without a plant (none came, or it died).
    const auto timeout_ns = static_cast<int64_t>(o_.plant_timeout * 1e9);
    int64_t plantless_since = MonotonicNs();
    bool gave_up = false;
    while (!StopRequested()) {
      const bool got = bus_.WaitAndDrain(50);
      node_.CheckPlantSilence();
      if (got) {
        const ControllerStep step = node_.ActOnNewest();
        if (step == ControllerStep::kFinished || step == ControllerStep::kRefused) break;
      }
      const int64_t now = MonotonicNs();
      if (node_.bound()) {
        plantless_since = now;
      } else if (o_.duration > 0 && now - plantless_since > timeout_ns) {
        gave_up = true;
        break;
      }
    }
    node_.FlushLog();
    if (gave_up) {
      std::fprintf(stderr,
                   "augtask-controller: error: no plant for %.1f s (--plant-timeout) on %s "
                   "before the end of the run (%.1f s); giving up\n",
                   o_.plant_timeout, o_.lcm_url.c_str(), o_.duration);
    }
    if (node_.other_controller_id() != 0) {
      std::fprintf(stderr,
                   "augtask-controller: the plant is controlled by another controller (id %" PRId64
                   "); exiting\n",
                   node_.other_controller_id());
    }
    const bool written = node_.WriteSummary();
    if (node_.other_controller_id() != 0) return 3;
    if (gave_up) return 4;
    if (!written) return 1;  // an output that could not be written (named on stderr)
    // A tick failed (non-finite input or solve): a hold was commanded; say so in the exit code.
    if (node_.counters().failed_ticks > 0 && !StopRequested()) return 4;
    // Interrupted before the end of a finite run: 130 (SIGINT) or 143 (SIGTERM), as a shell;
    // with --forever a signal is the normal end.
    if (StopRequested() && !node_.finished() && o_.duration > 0) return 128 + StopSignal();
    // A finished run's exit follows the scenario's bounds (4: one exceeded), as augtask-report.
    return node_.finished() ? node_.BoundsExitCode() : 0;
  }

 private:
  // A live reference (reference_t): checked and kept by the node. noexcept, no allocation.
  static void OnReferenceThunk(const lcm_recv_buf_t* rbuf, const char*, void* user) {
    static_cast<ControllerProcess*>(user)->node_.HandleReference(rbuf->data, rbuf->data_size);
  }

  const Scenario& s_;
  ControllerOptions o_;
  LcmBus bus_;
  std::unique_ptr<ArmDriver> driver_;  ///< the arm's protocol: the node's ControllerIo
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
  // LCM map up to 256 MB at a time: docs/security.md).
  if (rt.mlock.ok) StopLockingNewMemory();
  return process->Run(rt);
}

}  // namespace augtask
