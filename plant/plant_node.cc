#include "plant/plant_node.h"

#include <time.h>

#include <algorithm>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <vector>

#include "core/output_file.h"
#include "plant/joint_servo.h"
#include "plant/servo_gains.h"
#include "transport/json_line.h"
#include "transport/lcm_bus.h"

namespace augtask {
namespace {

static_assert(PlantNode::kVerifyBytes == kMaxMessageBytes);

// kSoftStartGap (plant_node.h): this many states (ms) or more from one applied command to the
// next and the next one gets the servo's soft start. Shorter gaps (a lost or late command or
// two, the usual vCPU hiccup) are left to the deadline rule. Measured on puma7_kinematic (ideal
// servo; median joint step 0.59 mrad): after a 7-state gap the catch-up step is 1.4 mrad; after
// a 46-state gap it was 6.2 mrad without the ramp and is 1.6 mrad with it (45 ms bursts of late
// answers, augtask-link).

// A watchdog trip counts as one after late answers (the controller is there but too slow, or
// its link is) when a fresh late answer arrived within this many states before it.
constexpr int64_t kLateRecent = 10;

}  // namespace

PlantNode::PlantNode(const Scenario& s, const PlantOptions& o, PlantIo* io)
    : s_(s),
      o_(o),
      io_(io),
      chain_(s.chain ? *s.chain : KinematicChain::FromUrdfFile(s.urdf_path, s.base_link, s.tip_link)),
      n_(chain_.num_joints()),
      period_ns_(static_cast<int64_t>(std::llround(s.timing.period * 1e9))),
      watchdog_ticks_(std::max<int64_t>(1, std::llround(o.watchdog / s.timing.period))),
      auth_(o.auth_key_file.empty() ? MessageAuth() : MessageAuth::FromKeyFile(o.auth_key_file)),
      last_late_arrival_seq_(std::numeric_limits<int64_t>::min() / 2),
      book_(period_ns_, &c_) {
  // Other branches held fixed; meshes also from the scenario's package_dirs.
  model_ = LoadMujocoModel(s.urdf_path, s.package_dirs, chain_.joint_names());
  data_ = MakeMujocoData(model_.get());
  const std::vector<int> qpos = JointQposAddresses(model_.get(), chain_.joint_names(), s.urdf_path);
  std::vector<int> dof;
  for (int i = 0; i < n_; ++i) {
    const int id = mj_name2id(model_.get(), mjOBJ_JOINT, chain_.joint_names()[i].c_str());
    dof.push_back(model_->jnt_dofadr[id]);
    model_->dof_armature[dof.back()] = s.armature;
    lower_[i] = chain_.limits(i).lower;
    upper_[i] = chain_.limits(i).upper;
  }
  servo_ = std::make_unique<JointServo>(
      model_.get(), data_.get(), MakeServoConfig(s_, chain_, model_.get(), data_.get(), qpos, dof));
  servo_->SetPositions(s.initial_q.data());
  std::random_device rd;
  session_id_ = (static_cast<int64_t>(rd()) << 31) ^ static_cast<int64_t>(rd());
  if (session_id_ == 0) session_id_ = 1;
  timespec wall{};
  clock_gettime(CLOCK_REALTIME, &wall);
  session_start_us_ = static_cast<int64_t>(wall.tv_sec) * 1000000 + wall.tv_nsec / 1000;
}

PlantNode::~PlantNode() = default;

// After each step: a MuJoCo warning braked the servo for good; the plant holds and says so.
void PlantNode::CheckSimulation() noexcept {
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

// Validates one received command; keeps the newest valid one. noexcept, no allocation.
void PlantNode::HandleCommand(const void* data, uint32_t size) noexcept {
  const int64_t now = io_->NowNs();
  Reject r = Decode(data, size, &incoming_);
  if (r == Reject::kNone && !auth_.Verify(data, size, verify_buffer_, kVerifyBytes)) {
    r = Reject::kBadTag;
  }
  if (r == Reject::kNone) {
    r = CheckCommand(incoming_, n_, session_id_, granted_id_, seq_, newest_applied_seq_, lower_,
                     upper_, kLimitMargin);
  }
  if (r != Reject::kNone) {
    ++c_.rejected;
    ++c_.rejected_by[static_cast<int>(r)];
    return;
  }
  if (incoming_.seq_answered < seq_) {
    ++c_.late;  // answers an older state than the last one published: too late to apply
    if (incoming_.seq_answered > newest_applied_seq_) last_late_arrival_seq_ = seq_;
    return;
  }
  if (granted_id_ == 0) Grant(incoming_.controller_id);
  newest_ = incoming_;
  have_newest_ = true;
  if (newest_.seq_answered == seq_) {
    book_.NoteAnswer(now - state_publish_ns_);
    answered_ = true;
  }
}

// One controller at a time: the first valid, timely command's controller gets control.
void PlantNode::Grant(int64_t controller_id) noexcept {
  granted_id_ = controller_id;
  ++c_.grants;
  if (!o_.quiet) {
    log_.Printf("augtask-plant: control granted to controller %" PRId64 " at seq %" PRId64,
                controller_id, seq_);
  }
}

int64_t PlantNode::NoteWakeUp(int64_t deadline_ns, int64_t wake_ns,
                              int64_t previous_wake_ns) noexcept {
  return book_.NoteWakeUp(deadline_ns, wake_ns, previous_wake_ns);
}

void PlantNode::Step() noexcept {
  const int64_t step_start_ns = io_->NowNs();
  const bool on_time = answered_;
  if (have_newest_) {
    const bool was_engaged = engaged_;
    // kSoftStartGap or more states since the last applied command, short of the watchdog
    // (late answers, losses, a stalled controller): the reference ran on meanwhile and the
    // controller's first command catches up with it in one step; ramp it as after a hold.
    if (was_engaged && !holding_ && newest_.seq_answered - last_valid_cmd_seq_ >= kSoftStartGap) {
      servo_->SoftStart();
      ++c_.soft_starts;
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
  // Counted by the book: holding, on time, or a miss (in a stall or the loop's own; episodes).
  book_.NoteTick(!engaged_ || holding_ ? DeadlineBook::Tick::kHolding
                 : on_time             ? DeadlineBook::Tick::kOnTime
                                       : DeadlineBook::Tick::kMiss);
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
      ++c_.watchdog_trips;
      const bool late = seq_ - last_late_arrival_seq_ < kLateRecent;
      if (late) ++c_.watchdog_trips_late;
      if (!o_.quiet) {
        log_.Printf("augtask-plant: watchdog: no valid command in time for %.0f ms (%" PRId64
                    " ticks; %s), holding at seq %" PRId64,
                    o_.watchdog * 1e3, watchdog_ticks_,
                    late ? "the controller answers, too late" : "no answer", seq_);
      }
    }
  }
  answered_ = false;
  // The simulation steps with what was applied; then the next tick.
  servo_->Step();
  CheckSimulation();
  step_.Add(io_->NowNs() - step_start_ns);
}

void PlantNode::PublishState() noexcept {
  state_.utime_sim = seq_ * period_ns_ / 1000;
  state_publish_ns_ = io_->NowNs();
  state_.utime_wall = state_publish_ns_ / 1000;
  state_.seq = seq_;
  state_.session_id = session_id_;
  state_.session_start = session_start_us_;
  state_.num_joints = n_;
  state_.holding = holding_ ? 1 : 0;
  state_.controller_id = granted_id_;
  servo_->GetState(state_.position, state_.velocity);
  io_->PublishState(state_);
}

void PlantNode::FillStatus() noexcept {
  status_.utime_wall = io_->NowNs() / 1000;
  status_.utime_sim = seq_ * period_ns_ / 1000;
  status_.session_id = session_id_;
  status_.ticks = seq_;
  status_.ticks_on_time = c_.on_time;
  status_.deadline_misses = c_.misses;
  status_.skipped_cycles = c_.skipped;
  status_.late_commands = c_.late;
  status_.rejected_commands = c_.rejected;
  status_.watchdog_trips = c_.watchdog_trips;
  status_.holding = holding_ ? 1 : 0;
  status_.realtime = o_.timing == TimingMode::kRealtime ? 1 : 0;
  status_.mlock_ok = rt_.mlock.ok ? 1 : 0;
  status_.fifo_ok = rt_.fifo.ok ? 1 : 0;
  status_.affinity_ok = rt_.affinity.ok ? 1 : 0;
  status_.period_p50_ns = static_cast<int32_t>(book_.period().PercentileNs(0.5));
  status_.period_p99_ns = static_cast<int32_t>(book_.period().PercentileNs(0.99));
  status_.period_max_ns =
      static_cast<int32_t>(std::min<int64_t>(book_.period().max_ns(), INT32_MAX));
  status_.wakeup_p50_ns = static_cast<int32_t>(book_.wakeup().PercentileNs(0.5));
  status_.wakeup_p99_ns = static_cast<int32_t>(book_.wakeup().PercentileNs(0.99));
  status_.wakeup_max_ns =
      static_cast<int32_t>(std::min<int64_t>(book_.wakeup().max_ns(), INT32_MAX));
  status_.rtt_p50_us = static_cast<int32_t>(book_.rtt().PercentileNs(0.5) / 1000);
  status_.rtt_p99_us = static_cast<int32_t>(book_.rtt().PercentileNs(0.99) / 1000);
  status_.rtt_max_us = static_cast<int32_t>(book_.rtt().max_ns() / 1000);
  status_.controller_id = granted_id_;
  status_.rejected_other_controller = c_.rejected_by[static_cast<int>(Reject::kOtherController)];
  status_.rejected_bad_tag = c_.rejected_by[static_cast<int>(Reject::kBadTag)];
}

void PlantNode::PublishStatus() noexcept {
  FillStatus();
  io_->PublishStatus(status_);
}

std::string PlantNode::SummaryJson(int exit_code) const {
  const auto rejected = [this](Reject r) { return c_.rejected_by[static_cast<int>(r)]; };
  const int32_t period_max =
      static_cast<int32_t>(std::min<int64_t>(book_.period().max_ns(), INT32_MAX));
  const int32_t wakeup_max =
      static_cast<int32_t>(std::min<int64_t>(book_.wakeup().max_ns(), INT32_MAX));
  nlohmann::ordered_json j;
  j["scenario"] = s_.name;
  j["timing"] = ToString(o_.timing);
  j["servo"] = ToString(s_.servo);
  j["exit_code"] = exit_code;
  j["session_id"] = session_id_;
  j["ticks"] = seq_;
  j["ticks_on_time"] = c_.on_time;
  j["deadline_misses"] = c_.misses;
  j["skipped_cycles"] = c_.skipped;
  j["late_commands"] = c_.late;
  j["rejected_commands"] = c_.rejected;
  j["rejected_wrong_session"] = rejected(Reject::kWrongSession);
  j["rejected_decode"] = rejected(Reject::kDecode);
  j["rejected_joint_count"] = rejected(Reject::kJointCount);
  j["rejected_non_finite"] = rejected(Reject::kNonFinite);
  j["rejected_future_seq"] = rejected(Reject::kFutureSeq);
  j["rejected_stale"] = rejected(Reject::kStale);
  j["rejected_out_of_limits"] = rejected(Reject::kOutOfLimits);
  j["rejected_other_controller"] = rejected(Reject::kOtherController);
  j["rejected_bad_tag"] = rejected(Reject::kBadTag);
  j["auth"] = auth_.enabled();
  j["controller_id"] = granted_id_;
  j["control_grants"] = c_.grants;
  j["watchdog_trips"] = c_.watchdog_trips;
  j["watchdog_trips_late"] = c_.watchdog_trips_late;
  j["soft_starts_after_misses"] = c_.soft_starts;
  j["holding_at_exit"] = holding_ ? 1 : 0;
  j["mlock_ok"] = rt_.mlock.ok ? 1 : 0;
  j["fifo_ok"] = rt_.fifo.ok ? 1 : 0;
  j["affinity_ok"] = rt_.affinity.ok ? 1 : 0;
  j["deadline_misses_in_stall"] = c_.misses_in_stall;
  j["miss_episodes"] = c_.miss_episodes;
  j["miss_episodes_in_stall"] = c_.miss_episodes_in_stall;
  j["longest_miss_run"] = c_.longest_miss_run;
  j["ticks_holding"] = c_.holding_ticks;
  j["rt_setup"] = rt_.Summary();
  j["period_p50_ns"] = static_cast<int32_t>(book_.period().PercentileNs(0.5));
  j["period_p99_ns"] = static_cast<int32_t>(book_.period().PercentileNs(0.99));
  j["period_max_ns"] = period_max;
  j["wakeup_p50_ns"] = static_cast<int32_t>(book_.wakeup().PercentileNs(0.5));
  j["wakeup_p99_ns"] = static_cast<int32_t>(book_.wakeup().PercentileNs(0.99));
  j["wakeup_max_ns"] = wakeup_max;
  j["rtt_samples"] = book_.rtt().count();
  j["rtt_p50_us"] = static_cast<int32_t>(book_.rtt().PercentileNs(0.5) / 1000);
  j["rtt_p99_us"] = static_cast<int32_t>(book_.rtt().PercentileNs(0.99) / 1000);
  j["rtt_max_us"] = static_cast<int32_t>(book_.rtt().max_ns() / 1000);
  // Step(): applying the command and stepping MuJoCo (the work between the deadline and the
  // next state's publish).
  j["step_p50_ns"] = static_cast<int32_t>(step_.PercentileNs(0.5));
  j["step_p99_ns"] = static_cast<int32_t>(step_.PercentileNs(0.99));
  j["step_p999_ns"] = static_cast<int32_t>(step_.PercentileNs(0.999));
  j["step_max_ns"] = static_cast<int32_t>(std::min<int64_t>(step_.max_ns(), INT32_MAX));
  j["loop_log_dropped"] = log_.dropped();
  // The servo's counters: command limits by reason, torque saturation, MuJoCo warnings.
  j["servo_bandwidth_hz"] = JsonNumber(s_.servo_bandwidth, 6);
  j["servo_substeps"] = s_.servo == ServoMode::kIdeal ? 1 : s_.servo_substeps;
  const CommandLimiter& limiter = servo_->limiter();
  for (int r = 0; r < static_cast<int>(LimitReason::kCount); ++r) {
    j[std::string("limited_") + ToString(static_cast<LimitReason>(r))] =
        limiter.count(static_cast<LimitReason>(r));
  }
  j["torque_saturated_ticks"] = servo_->saturated_steps_any();
  nlohmann::ordered_json per_joint = nlohmann::ordered_json::array();
  for (int i = 0; i < n_; ++i) per_joint.push_back(servo_->saturated_steps(i));
  j["torque_saturated_ticks_per_joint"] = per_joint;
  j["mujoco_warnings"] = servo_->warnings();
  j["simulation_faulted"] = servo_->faulted() ? 1 : 0;
  return DumpJsonLine(j);
}

bool PlantNode::WriteSummary(int exit_code) {
  const std::string text = SummaryJson(exit_code);
  if (!o_.quiet) std::printf("augtask-plant: summary %s\n", text.c_str());
  bool written = true;
  if (!o_.summary_json.empty()) {
    written &= WriteWholeFileOrSay("augtask-plant", o_.summary_json, text + "\n");
  }
  if (!o_.histograms_csv.empty()) {
    written &= WriteWholeFileOrSay(
        "augtask-plant", o_.histograms_csv,
        HistogramsCsv({{"period", &book_.period()}, {"wakeup", &book_.wakeup()},
                       {"rtt", &book_.rtt()}, {"step", &step_}}));
  }
  return written;
}

}  // namespace augtask
