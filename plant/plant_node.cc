#include "plant/plant_node.h"

#include <poll.h>
#include <signal.h>
#include <time.h>

#include <atomic>
#include <cinttypes>
#include <cstdio>
#include <fstream>
#include <limits>
#include <memory>
#include <random>
#include <stdexcept>

#include "plant/joint_servo.h"
#include "plant/servo_gains.h"
#include "sim/mujoco_model.h"
#include "transport/lcm_bus.h"
#include "transport/loop_log.h"
#include "transport/message_auth.h"
#include "transport/messages.h"
#include "transport/timing_stats.h"

namespace augtask {
namespace {

std::atomic<bool> g_stop{false};
std::atomic<int> g_signal{0};  // the signal that stopped the run (exit 128 + it)
void OnSignal(int signal_number) {
  g_signal = signal_number;
  g_stop = true;
}

// Commands further than this beyond a joint limit are garbage and rejected; closer ones are
// clamped to the limit.
constexpr double kLimitMargin = 0.1;  // rad or m

// This many states (ms) or more from one applied command to the next (9 or more missed
// deadlines in a row) and the next one gets the servo's soft start. Shorter gaps (a lost or
// late command or two, the usual vCPU hiccup) are left to the deadline rule. Measured on
// puma7_kinematic (ideal servo; median joint step 0.59 mrad): after a 7-state gap the catch-up step
// is 1.4 mrad; after a 46-state gap it was 6.2 mrad without the ramp and is 1.6 mrad with it (45 ms
// bursts of late answers, augtask-link).
constexpr int64_t kSoftStartGap = 10;

// A watchdog trip counts as one after late answers (the controller is there but too slow, or
// its link is) when a fresh late answer arrived within this many states before it.
constexpr int64_t kLateRecent = 10;

// Flood batching (WaitUntil): a controller's tick brings one command (a re-send or a second
// controller two or three); past this many in one period the plant drains every kBatchSleepNs.
constexpr int kBatchAfterMessages = 4;
constexpr int64_t kBatchSleepNs = 100000;  // 0.1 ms: 10% of the period, far below the deadline

class PlantNode {
 public:
  PlantNode(const Scenario& s, const PlantOptions& o)
      : s_(s),
        o_(o),
        channels_(o.channel_prefix),
        bus_(o.lcm_url),
        chain_(KinematicChain::FromUrdfFile(s.urdf_path, s.base_link, s.tip_link)),
        n_(chain_.num_joints()),
        period_ns_(static_cast<int64_t>(std::llround(s.solver.period * 1e9))),
        watchdog_ticks_(std::max<int64_t>(1, std::llround(o.watchdog / s.solver.period))),
        auth_(o.auth_key_file.empty() ? MessageAuth() : MessageAuth::FromKeyFile(o.auth_key_file)) {
    model_ = LoadMujocoModel(s.urdf_path);
    data_ = MakeMujocoData(model_.get());
    const std::vector<int> qpos =
        JointQposAddresses(model_.get(), chain_.joint_names(), s.urdf_path);
    std::vector<int> dof;
    for (int i = 0; i < n_; ++i) {
      const int id = mj_name2id(model_.get(), mjOBJ_JOINT, chain_.joint_names()[i].c_str());
      dof.push_back(model_->jnt_dofadr[id]);
      model_->dof_armature[dof.back()] = s.armature;
      lower_[i] = chain_.limits(i).lower;
      upper_[i] = chain_.limits(i).upper;
    }
    servo_ = std::make_unique<JointServo>(model_.get(), data_.get(), MakeServoConfig(qpos, dof));
    servo_->SetPositions(s.initial_q.data());
    std::random_device rd;
    session_id_ = (static_cast<int64_t>(rd()) << 31) ^ static_cast<int64_t>(rd());
    if (session_id_ == 0) session_id_ = 1;
    bus_.Subscribe(channels_.command, &PlantNode::OnCommandThunk, this);
  }

  ServoConfig MakeServoConfig(const std::vector<int>& qpos, const std::vector<int>& dof) {
    return augtask::MakeServoConfig(s_, chain_, model_.get(), data_.get(), qpos, dof);
  }

  // After each step: a MuJoCo warning braked the servo for good; the plant holds and says so.
  void CheckSimulation() noexcept {
    if (!servo_->faulted()) return;
    holding_ = true;
    if (!fault_reported_) {
      fault_reported_ = true;
      log_.Printf(
          "augtask-plant: MuJoCo warning %d (info %d) at t = %.3f s: the simulation is "
          "unstable or overflowed (see docs/plant.md); holding for good at seq %" PRId64,
          servo_->fault_warning(), servo_->fault_info(), servo_->fault_time(), seq_);
    }
  }

  int Run(const RtReport& rt) {
    rt_ = rt;
    if (!o_.quiet) std::printf("augtask-plant: real-time set-up: %s; %s\n", rt_.Summary().c_str(),
                               bus_.receive_thread_summary().c_str());
    if (!o_.quiet) {
      std::printf("augtask-plant: %s, %d joints, servo %s, %s, %.0f Hz, session %" PRId64
                  ", LCM %s, channels %s*, %s\n",
                  s_.name.c_str(), n_, ToString(s_.servo), ToString(o_.timing),
                  1e9 / static_cast<double>(period_ns_), session_id_, o_.lcm_url.c_str(),
                  o_.channel_prefix.c_str(),
                  auth_.enabled() ? "states and commands authenticated (key file)"
                                  : "no authentication key");
      std::fflush(stdout);
    }
    const int64_t last_seq = o_.duration > 0
                                 ? std::llround(o_.duration / s_.solver.period)
                                 : INT64_MAX;
    int code = 0;
    int64_t next_ns = MonotonicNs();
    int64_t last_wake_ns = next_ns;
    int64_t last_status_ns = next_ns;
    last_valid_cmd_seq_ = 0;  // the watchdog starts at launch
    for (seq_ = 0; !g_stop; ++seq_) {
      // Publish state k (seq_), then wait for the command answering it.
      PublishState();
      if (seq_ >= last_seq && o_.timing == TimingMode::kRealtime) break;
      if (o_.timing == TimingMode::kLockstep) {
        if (!WaitForAnswer(seq_ == 0 ? 10 * o_.lockstep_timeout : o_.lockstep_timeout)) {
          if (g_stop) break;  // interrupted, not a timeout
          std::fprintf(stderr,
                       "augtask-plant: lockstep timeout: no command answering state %" PRId64
                       " within %.1f s (is augtask-controller running on %s, prefix %s?)\n",
                       seq_, o_.lockstep_timeout, o_.lcm_url.c_str(), o_.channel_prefix.c_str());
          code = 2;
          break;
        }
        if (seq_ >= last_seq) break;
      } else {
        // Realtime: absolute deadline; handle commands as they arrive until then.
        next_ns += period_ns_;
        WaitUntil(next_ns);
        const int64_t wake = MonotonicNs();
        wakeup_.Add(wake - next_ns);
        stalled_ = stalled_now_;
        stalled_now_ = wake - next_ns > period_ns_ / 2;
        period_.Add(wake - last_wake_ns);
        last_wake_ns = wake;
        if (wake - next_ns >= period_ns_) {
          // Stalled: skip the missed cycles, never burst to catch up.
          const int64_t missed = (wake - next_ns) / period_ns_;
          skipped_ += missed;
          next_ns += missed * period_ns_;
        }
      }
      ApplyNewestCommand();
      servo_->Step();
      CheckSimulation();
      if (o_.timing == TimingMode::kRealtime && MonotonicNs() - last_status_ns >= 1000000000) {
        last_status_ns += 1000000000;
        PublishStatus();
      }
    }
    // Interrupted before the end of a finite run: 130 (SIGINT) or 143 (SIGTERM), as a shell.
    if (g_stop && code == 0 && o_.duration > 0 && seq_ < last_seq) code = 128 + g_signal;
    PublishStatus();
    log_.Flush();
    PrintSummary(code);
    return code;
  }

 private:
  static void OnCommandThunk(const lcm_recv_buf_t* rbuf, const char*, void* user) {
    static_cast<PlantNode*>(user)->OnCommand(rbuf);
  }

  // Validates one received command; keeps the newest valid one. noexcept, no allocation.
  void OnCommand(const lcm_recv_buf_t* rbuf) noexcept {
    const int64_t now = MonotonicNs();
    Reject r = Decode(rbuf->data, rbuf->data_size, &incoming_);
    if (r == Reject::kNone &&
        !auth_.Verify(rbuf->data, rbuf->data_size, verify_buffer_, kMaxMessageBytes)) {
      r = Reject::kBadTag;
    }
    if (r == Reject::kNone) {
      r = CheckCommand(incoming_, n_, session_id_, granted_id_, seq_, newest_applied_seq_, lower_,
                       upper_, kLimitMargin);
    }
    if (r != Reject::kNone) {
      ++rejected_;
      ++rejected_by_[static_cast<int>(r)];
      return;
    }
    if (incoming_.seq_answered < seq_) {
      ++late_;  // answers an older state than the last one published: too late to apply
      if (incoming_.seq_answered > newest_applied_seq_) last_late_arrival_seq_ = seq_;
      return;
    }
    if (granted_id_ == 0) Grant(incoming_.controller_id);
    newest_ = incoming_;
    have_newest_ = true;
    if (newest_.seq_answered == seq_) {
      rtt_.Add(now - state_publish_ns_);
      answered_ = true;
    }
  }

  // One controller at a time: the first valid, timely command's controller gets control.
  void Grant(int64_t controller_id) noexcept {
    granted_id_ = controller_id;
    ++grants_;
    if (!o_.quiet) {
      log_.Printf("augtask-plant: control granted to controller %" PRId64 " at seq %" PRId64,
                  controller_id, seq_);
    }
  }

  // Handles commands as they arrive until the deadline. Woken past it (the plant itself was
  // late or stalled), it still takes what is already in the socket: a command that arrived
  // while the plant was not running is not the controller's miss.
  //
  // Under a flood (more messages this period than a controller sends), waking for every message
  // costs the CPU more than the messages do: LCM's receive thread (one priority below, same CPU)
  // hands over one datagram per wake-up, ~5 context switches each (measured: 143k switches/s and
  // half a CPU at 20k stranger commands/s, and a watchdog trip). Past kBatchAfterMessages the
  // plant sleeps kBatchSleepNs between drains instead, so the receive thread queues a batch; a
  // timely command then waits at most that long (its round trip counts it).
  void WaitUntil(int64_t deadline_ns) noexcept {
    const int fd = lcm_get_fileno(bus_.get());
    int handled = 0;
    for (bool polled = false;; polled = true) {
      const int64_t now = MonotonicNs();
      const int64_t remaining = deadline_ns - now;
      if (remaining <= 0) {
        if (!polled) bus_.Drain();
        return;
      }
      if (handled >= kBatchAfterMessages) {
        const int64_t wake_ns = now + std::min(remaining, kBatchSleepNs);
        const timespec until{static_cast<time_t>(wake_ns / 1000000000),
                             static_cast<long>(wake_ns % 1000000000)};
        clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &until, nullptr);
        handled += bus_.Drain();
        continue;
      }
      const timespec ts{static_cast<time_t>(remaining / 1000000000),
                        static_cast<long>(remaining % 1000000000)};
      pollfd p{fd, POLLIN, 0};
      if (ppoll(&p, 1, &ts, nullptr) > 0) handled += bus_.Drain();
    }
  }

  bool WaitForAnswer(double timeout_s) noexcept {
    const int64_t start = MonotonicNs();
    const int64_t timeout_ns = static_cast<int64_t>(timeout_s * 1e9);
    int64_t last_send = start;
    while (!answered_ && !g_stop) {
      const int64_t now = MonotonicNs();
      if (now - start > timeout_ns) return false;
      if (now - last_send > 200000000) {  // re-send the state: it may have been lost at start
        PublishState();
        last_send = now;
      }
      bus_.WaitAndDrain(20);
    }
    return answered_;
  }

  void ApplyNewestCommand() noexcept {
    const bool on_time = answered_;
    if (have_newest_) {
      const bool was_engaged = engaged_;
      // kSoftStartGap or more states since the last applied command, short of the watchdog
      // (late answers, losses, a stalled controller): the reference ran on meanwhile and the
      // controller's first command catches up with it in one step; ramp it as after a hold.
      if (was_engaged && !holding_ && newest_.seq_answered - last_valid_cmd_seq_ >= kSoftStartGap) {
        servo_->SoftStart();
        ++soft_starts_;
      }
      servo_->SetTarget(newest_.hold ? servo_->target() : newest_.position, newest_.velocity);
      if (newest_.hold) servo_->Hold();
      newest_applied_seq_ = newest_.seq_answered;
      have_newest_ = false;
      last_valid_cmd_seq_ = newest_.seq_answered;  // == seq_ when it arrived (CheckCommand)
      engaged_ = true;
      if (holding_ && !servo_->faulted()) {
        holding_ = false;
        if (was_engaged && !o_.quiet)
          log_.Printf("augtask-plant: command received, resuming at seq %" PRId64, seq_);
      }
    }
    if (!engaged_ || holding_) {
      ++holding_ticks_;
      miss_run_ = 0;
    } else {
      if (on_time) {
        ++on_time_;
        miss_run_ = 0;
      } else {
        ++misses_;
        // A miss at a tick where the plant itself woke > half a period late (or the tick
        // before) coincides with a machine stall; the rest are the loop's own.
        const bool in_stall = stalled_now_ || stalled_;
        if (in_stall) ++misses_in_stall_;
        // Consecutive misses are one episode (what cyclictest counts once per late wake-up:
        // a controller kept off its CPU for 20 ms misses 20 ticks in one episode).
        if (miss_run_++ == 0) {
          ++miss_episodes_;
          if (in_stall) ++miss_episodes_in_stall_;
        }
        if (miss_run_ > longest_miss_run_) longest_miss_run_ = miss_run_;
      }
    }
    // Watchdog (realtime; lockstep waits for every command instead): no valid command answering
    // any of the last watchdog_ticks_ states -> hold position (brakes). Counted in the plant's
    // own periods, i.e. simulated time: a stall of the plant process itself (the arm does not
    // move while it lasts) is not blamed on the controller. A late command is no command: the
    // arm was not controlled, whether the controller is gone or answers too late (slow
    // controller, congested link); the two are told apart in the count and the message.
    if (o_.timing == TimingMode::kRealtime && !holding_ &&
        seq_ - last_valid_cmd_seq_ >= watchdog_ticks_) {
      servo_->Hold();
      holding_ = true;
      // The controller went silent and the brakes are on: control may pass to another one.
      if (granted_id_ != 0) {
        if (!o_.quiet) {
          log_.Printf("augtask-plant: control of controller %" PRId64 " released (holding)",
                      granted_id_);
        }
        granted_id_ = 0;
      }
      if (engaged_) {
        ++watchdog_trips_;
        const bool late = seq_ - last_late_arrival_seq_ < kLateRecent;
        if (late) ++watchdog_trips_late_;
        if (!o_.quiet) {
          log_.Printf("augtask-plant: watchdog: no valid command in time for %.0f ms (%" PRId64
                      " ticks; %s), holding at seq %" PRId64,
                      o_.watchdog * 1e3, watchdog_ticks_,
                      late ? "the controller answers, too late" : "no answer", seq_);
        }
      }
    }
    answered_ = false;
  }

  void PublishState() noexcept {
    state_.utime_sim = seq_ * period_ns_ / 1000;
    state_publish_ns_ = MonotonicNs();
    state_.utime_wall = state_publish_ns_ / 1000;
    state_.seq = seq_;
    state_.session_id = session_id_;
    state_.num_joints = n_;
    state_.holding = holding_ ? 1 : 0;
    state_.controller_id = granted_id_;
    servo_->GetState(state_.position, state_.velocity);
    PublishAuthenticated(bus_, channels_.state, state_, buffer_, kMaxMessageBytes, auth_);
  }

  void FillStatus() noexcept {
    status_.utime_wall = MonotonicUs();
    status_.utime_sim = seq_ * period_ns_ / 1000;
    status_.session_id = session_id_;
    status_.ticks = seq_;
    status_.ticks_on_time = on_time_;
    status_.deadline_misses = misses_;
    status_.skipped_cycles = skipped_;
    status_.late_commands = late_;
    status_.rejected_commands = rejected_;
    status_.watchdog_trips = watchdog_trips_;
    status_.holding = holding_ ? 1 : 0;
    status_.realtime = o_.timing == TimingMode::kRealtime ? 1 : 0;
    status_.mlock_ok = rt_.mlock.ok ? 1 : 0;
    status_.fifo_ok = rt_.fifo.ok ? 1 : 0;
    status_.affinity_ok = rt_.affinity.ok ? 1 : 0;
    status_.period_p50_ns = static_cast<int32_t>(period_.PercentileNs(0.5));
    status_.period_p99_ns = static_cast<int32_t>(period_.PercentileNs(0.99));
    status_.period_max_ns = static_cast<int32_t>(std::min<int64_t>(period_.max_ns(), INT32_MAX));
    status_.wakeup_p50_ns = static_cast<int32_t>(wakeup_.PercentileNs(0.5));
    status_.wakeup_p99_ns = static_cast<int32_t>(wakeup_.PercentileNs(0.99));
    status_.wakeup_max_ns = static_cast<int32_t>(std::min<int64_t>(wakeup_.max_ns(), INT32_MAX));
    status_.rtt_p50_us = static_cast<int32_t>(rtt_.PercentileNs(0.5) / 1000);
    status_.rtt_p99_us = static_cast<int32_t>(rtt_.PercentileNs(0.99) / 1000);
    status_.rtt_max_us = static_cast<int32_t>(rtt_.max_ns() / 1000);
    status_.controller_id = granted_id_;
    status_.rejected_other_controller = rejected_by_[static_cast<int>(Reject::kOtherController)];
    status_.rejected_bad_tag = rejected_by_[static_cast<int>(Reject::kBadTag)];
  }

  void PublishStatus() noexcept {
    FillStatus();
    bus_.Publish(channels_.plant_status, status_, buffer_, kMaxMessageBytes);
  }

  // The servo's counters for the summary JSON: command limits by reason, torque saturation,
  // MuJoCo warnings.
  std::string ServoSummary() const {
    std::string out;
    char item[160];
    const CommandLimiter& l = servo_->limiter();
    std::snprintf(item, sizeof item, ", \"servo_bandwidth_hz\": %g, \"servo_substeps\": %d",
                  s_.servo_bandwidth, s_.servo == ServoMode::kIdeal ? 1 : s_.servo_substeps);
    out += item;
    for (int r = 0; r < static_cast<int>(LimitReason::kCount); ++r) {
      std::snprintf(item, sizeof item, ", \"limited_%s\": %" PRId64,
                    ToString(static_cast<LimitReason>(r)), l.count(static_cast<LimitReason>(r)));
      out += item;
    }
    std::snprintf(item, sizeof item,
                  ", \"torque_saturated_ticks\": %" PRId64
                  ", \"torque_saturated_ticks_per_joint\": [",
                  servo_->saturated_steps_any());
    out += item;
    for (int i = 0; i < n_; ++i) {
      std::snprintf(item, sizeof item, "%s%" PRId64, i ? ", " : "", servo_->saturated_steps(i));
      out += item;
    }
    std::snprintf(item, sizeof item,
                  "], \"mujoco_warnings\": %" PRId64 ", \"simulation_faulted\": %d",
                  servo_->warnings(), servo_->faulted() ? 1 : 0);
    out += item;
    return out;
  }

  void PrintSummary(int code) {
    FillStatus();
    char text[4096];
    std::snprintf(
        text, sizeof text,
        "{\"scenario\": \"%s\", \"timing\": \"%s\", \"servo\": \"%s\", \"exit_code\": %d, "
        "\"session_id\": %" PRId64 ", \"ticks\": %" PRId64 ", \"ticks_on_time\": %" PRId64
        ", \"deadline_misses\": %" PRId64 ", \"skipped_cycles\": %" PRId64
        ", \"late_commands\": %" PRId64 ", \"rejected_commands\": %" PRId64
        ", \"rejected_wrong_session\": %" PRId64 ", \"rejected_decode\": %" PRId64
        ", \"rejected_joint_count\": %" PRId64 ", \"rejected_non_finite\": %" PRId64
        ", \"rejected_future_seq\": %" PRId64 ", \"rejected_stale\": %" PRId64
        ", \"rejected_out_of_limits\": %" PRId64 ", \"rejected_other_controller\": %" PRId64
        ", \"rejected_bad_tag\": %" PRId64 ", \"auth\": %s, \"controller_id\": %" PRId64
        ", \"control_grants\": %" PRId64 ", \"watchdog_trips\": %" PRId64
        ", \"watchdog_trips_late\": %" PRId64 ", \"soft_starts_after_misses\": %" PRId64
        ", \"holding_at_exit\": %d"
        ", \"mlock_ok\": %d, \"fifo_ok\": %d, \"affinity_ok\": %d"
        ", \"deadline_misses_in_stall\": %" PRId64 ", \"miss_episodes\": %" PRId64
        ", \"miss_episodes_in_stall\": %" PRId64 ", \"longest_miss_run\": %" PRId64
        ", \"ticks_holding\": %" PRId64
        ", \"rt_setup\": \"%s\""
        ", \"period_p50_ns\": %d, \"period_p99_ns\": %d, \"period_max_ns\": %d"
        ", \"wakeup_p50_ns\": %d, \"wakeup_p99_ns\": %d, \"wakeup_max_ns\": %d"
        ", \"rtt_samples\": %" PRId64
        ", \"rtt_p50_us\": %d, \"rtt_p99_us\": %d, \"rtt_max_us\": %d"
        ", \"loop_log_dropped\": %" PRId64 "%s}",
        s_.name.c_str(), ToString(o_.timing), ToString(s_.servo), code, session_id_, status_.ticks,
        status_.ticks_on_time, status_.deadline_misses, status_.skipped_cycles,
        status_.late_commands, status_.rejected_commands,
        rejected_by_[static_cast<int>(Reject::kWrongSession)],
        rejected_by_[static_cast<int>(Reject::kDecode)],
        rejected_by_[static_cast<int>(Reject::kJointCount)],
        rejected_by_[static_cast<int>(Reject::kNonFinite)],
        rejected_by_[static_cast<int>(Reject::kFutureSeq)],
        rejected_by_[static_cast<int>(Reject::kStale)],
        rejected_by_[static_cast<int>(Reject::kOutOfLimits)], status_.rejected_other_controller,
        status_.rejected_bad_tag, auth_.enabled() ? "true" : "false", granted_id_, grants_,
        status_.watchdog_trips, watchdog_trips_late_, soft_starts_, status_.holding,
        status_.mlock_ok, status_.fifo_ok, status_.affinity_ok, misses_in_stall_, miss_episodes_,
        miss_episodes_in_stall_, longest_miss_run_, holding_ticks_,
        rt_.Summary().c_str(), status_.period_p50_ns, status_.period_p99_ns, status_.period_max_ns,
        status_.wakeup_p50_ns, status_.wakeup_p99_ns, status_.wakeup_max_ns, rtt_.count(),
        status_.rtt_p50_us, status_.rtt_p99_us, status_.rtt_max_us, log_.dropped(),
        ServoSummary().c_str());
    if (!o_.quiet) std::printf("augtask-plant: summary %s\n", text);
    if (!o_.summary_json.empty()) {
      std::ofstream out(o_.summary_json);
      out << text << "\n";
      if (!out) std::fprintf(stderr, "augtask-plant: cannot write %s\n", o_.summary_json.c_str());
    }
    if (!o_.histograms_csv.empty() &&
        !WriteHistogramsCsv(o_.histograms_csv,
                            {{"period", &period_}, {"wakeup", &wakeup_}, {"rtt", &rtt_}})) {
      std::fprintf(stderr, "augtask-plant: cannot write %s\n", o_.histograms_csv.c_str());
    }
  }

  const Scenario& s_;
  PlantOptions o_;
  LoopLog log_;  ///< the loop's messages (watchdog, resume), printed off the loop
  Channels channels_;
  LcmBus bus_;
  KinematicChain chain_;
  int n_;
  int64_t period_ns_;
  int64_t watchdog_ticks_;  ///< watchdog / period, at least 1
  MjModelPtr model_;
  MjDataPtr data_;
  std::unique_ptr<JointServo> servo_;
  double lower_[kWireCapacity] = {};
  double upper_[kWireCapacity] = {};
  int64_t session_id_ = 1;
  MessageAuth auth_;        ///< the shared key, or none
  int64_t granted_id_ = 0;  ///< controller in control (the states say so), 0 = none
  int64_t grants_ = 0;      ///< times control was granted
  uint8_t verify_buffer_[kMaxMessageBytes] = {};  ///< a command copied to check its tag
  bool fault_reported_ = false;

  int64_t seq_ = 0;
  int64_t newest_applied_seq_ = -1;
  int64_t state_publish_ns_ = 0;
  int64_t last_valid_cmd_seq_ = 0;  ///< the state the last applied valid command answered
  bool answered_ = false;
  bool have_newest_ = false;
  bool engaged_ = false;
  bool holding_ = true;  // until the first command
  augtask_msgs::joint_command_t incoming_{};
  augtask_msgs::joint_command_t newest_{};
  augtask_msgs::joint_state_t state_{};
  augtask_msgs::plant_status_t status_{};
  uint8_t buffer_[kMaxMessageBytes] = {};

  int64_t on_time_ = 0, misses_ = 0, skipped_ = 0, late_ = 0, rejected_ = 0;
  int64_t rejected_by_[kNumRejectReasons] = {};
  int64_t watchdog_trips_ = 0;
  int64_t soft_starts_ = 0;  ///< soft starts after a gap of >= kSoftStartGap states (see there)
  int64_t watchdog_trips_late_ = 0;  ///< trips while late answers kept coming (alive, too slow)
  int64_t last_late_arrival_seq_ = std::numeric_limits<int64_t>::min() / 2;  ///< seq_ then
  RtReport rt_;
  LatencyHistogram period_, wakeup_, rtt_;
  bool stalled_ = false, stalled_now_ = false;
  int64_t misses_in_stall_ = 0;
  int64_t miss_run_ = 0, miss_episodes_ = 0, miss_episodes_in_stall_ = 0, longest_miss_run_ = 0;
  // Ticks without a bound controller (before the first command, or held).
  int64_t holding_ticks_ = 0;
};

}  // namespace

int RunPlant(const Scenario& scenario, const PlantOptions& options) {
  signal(SIGINT, OnSignal);
  signal(SIGTERM, OnSignal);
  // Real-time set-up first: LCM's receive thread, started below, inherits the scheduling
  // policy and CPU affinity.
  const RtReport rt = ApplyRtSettings(options.rt);
  std::unique_ptr<PlantNode> node;
  try {
    node = std::make_unique<PlantNode>(scenario, options);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "augtask-plant: error: %s\n", e.what());
    return 1;
  }
  // Set-up done: what is mapped stays locked, nothing mapped later is (hostile datagrams make
  // LCM map up to 256 MB at a time: docs/hostile-input-transport.md).
  if (rt.mlock.ok) StopLockingNewMemory();
  return node->Run(rt);
}

}  // namespace augtask
