#include "controller/controller_node.h"

#include "analysis/scenario_bounds.h"

#include <algorithm>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <random>

#include "core/output_file.h"
#include "transport/json_line.h"
#include "transport/lcm_bus.h"

namespace augtask {
namespace {

static_assert(ControllerNode::kVerifyBytes == kMaxMessageBytes);

// A random controller id, drawn once at start: positive, non-zero (0 means "none" on the wire).
int64_t DrawControllerId() {
  std::random_device rd;
  int64_t id = 0;
  while (id <= 0) {
    id = static_cast<int64_t>((static_cast<uint64_t>(rd()) << 32 | rd()) >> 1);
  }
  return id;
}

}  // namespace

ControllerNode::ControllerNode(const Scenario& s, const ControllerOptions& o, ControllerIo* io)
    : s_(s),
      o_(o),
      io_(io),
      solver_(MakeSolver(s.solver_setup())),
      reference_(s.TrajectorySpecs()),
      n_(solver_.num_joints()),
      rows_(solver_.num_rows()),
      result_(solver_.MakeResult()),
      auth_(o.auth_key_file.empty() ? MessageAuth() : MessageAuth::FromKeyFile(o.auth_key_file)),
      controller_id_(DrawControllerId()),
      stream_(s.reference_stream, auth_) {
  silence_ns_ = static_cast<int64_t>(o.plant_silence * 1e9);
  ticks_to_run_ = o.duration > 0 ? std::lround(o.duration / s.timing.period) : -1;
  ticks_per_second_ = std::lround(1.0 / s.timing.period);
  for (int i = 0; i < n_; ++i) {
    lower_[i] = solver_.chain().limits(i).lower;
    upper_[i] = solver_.chain().limits(i).upper;
  }
  q_.setZero(n_);
  x0_.setZero(rows_);
  sample_.value.setZero(rows_);
  sample_.rate.setZero(rows_);
  record_.error.setZero(rows_);
  if ((!o.csv.empty() || s.bounds.any()) && o.duration > 0) {  // the CSV, the bounds at exit
    records_.reserve(static_cast<std::size_t>(s.num_ticks()) + 1);
  }
}

void ControllerNode::CheckPlantSilence() noexcept {
  if (!bound_ || io_->NowNs() - last_bound_state_ns_ <= silence_ns_) return;
  // Plant gone: stop commanding; re-initialise on the next plant's first state.
  bound_ = false;
  have_new_ = false;  // the newest was a repeat of the silent plant's (else it would be alive)
  lost_run_contested_ = other_run_seen_;
  ++c_.plant_losses;
  if (!o_.quiet) {
    log_.Printf("augtask-controller: %s silent for %.2g s: stopped commanding; waiting for %s",
                io_->PeerName(), o_.plant_silence, io_->PeerName());
  }
}

ControllerStep ControllerNode::ActOnNewest() noexcept {
  if (!have_new_) return ControllerStep::kIdle;
  have_new_ = false;
  const augtask_msgs::joint_state_t& st = newest_;

  // One controller at a time: the plant names the controller it obeys in every state.
  // Another id: do not fight it (send nothing). Once that has persisted (HandleState counts:
  // kOtherControllerStates states over kOtherControllerNs, none naming us), say so and exit.
  if (st.controller_id != 0 && st.controller_id != controller_id_) {
    if (other_controller_states_ >= kOtherControllerStates &&
        io_->NowNs() - other_controller_since_ns_ >= kOtherControllerNs) {
      other_controller_id_ = st.controller_id;
      return ControllerStep::kRefused;
    }
    return ControllerStep::kIgnored;
  }

  // (Re)initialise on a new plant run or when its seq goes backwards.
  if (!bound_ || st.session_id != session_id_) {
    Initialise(st);
  } else if (st.seq == last_seq_) {
    // Same state again (lockstep re-send): answer with the same command.
    io_->PublishCommand(command_);
    return ControllerStep::kActed;
  } else if (st.seq > last_seq_ + 1) {
    c_.seq_gaps += st.seq - last_seq_ - 1;
  }
  last_seq_ = st.seq;
  const long k = static_cast<long>(st.seq - seq0_);
  if (ticks_to_run_ >= 0 && k >= ticks_to_run_) {
    SendHold(st);
    done_ = true;
    return ControllerStep::kFinished;
  }
  // Once per simulated second (even if that second's first tick was missed): how the
  // last second went, before this tick starts the next one.
  const long second = k / ticks_per_second_;
  if (second > last_progress_s_) {
    if (!o_.quiet) PrintProgress(second);
    last_progress_s_ = second;
    progress_.Reset();
  }
  TickAndPublish(st, k);
  return ControllerStep::kActed;
}

// The progress line (a LoopLog line: no I/O here) over the ticks of second - 1 .. second.
void ControllerNode::PrintProgress(long second) noexcept {
  log_.Printf("augtask-controller: t = %ld s, last second (%" PRId64
              " ticks): min sigma-hat %.4g, damped %.1f%%, max |e_pos| %.3g m, max |e_rot| "
              "%.3g rad, max |e_c| %.3g, limited %" PRId64 " (joint %d, min alpha %.3g), failed %" PRId64,
              second, progress_.ticks, progress_.ticks > 0 ? progress_.min_sigma_hat : 0.0,
              100.0 * progress_.damped_fraction(), progress_.max_e_pos, progress_.max_e_rot,
              progress_.max_e_c, progress_.limited_ticks, progress_.limit_joint + 1,
              progress_.min_alpha, progress_.failed_ticks);
}

// Decodes and checks a state; keeps the newest valid one. noexcept, no allocation.
void ControllerNode::HandleState(const void* data, uint32_t size, int64_t arrival_ns) noexcept {
  Reject r = Decode(data, size, &incoming_);
  if (r == Reject::kNone && !auth_.Verify(data, size, verify_buffer_, kVerifyBytes)) {
    r = Reject::kBadTag;
    ++c_.states_bad_tag;
  }
  if (r != Reject::kNone) {
    ++c_.states_rejected;
    return;
  }
  AcceptIncoming(arrival_ns < 0 ? io_->NowNs() : arrival_ns);
}

void ControllerNode::HandleDecodedState(const augtask_msgs::joint_state_t& st) noexcept {
  incoming_ = st;
  AcceptIncoming(io_->NowNs());
}

// The checks after decoding: CheckState, session, seq, limits; keeps the newest valid state.
// Between states, by their arrival times (the session's silence, the seq line's confirmation,
// another controller's persistence): states queued while this process was stalled came at
// their own times, not all at once now. The plant's silence (CheckPlantSilence) is by our clock.
void ControllerNode::AcceptIncoming(int64_t arrival_ns) noexcept {
  if (CheckState(incoming_, n_) != Reject::kNone) {
    ++c_.states_rejected;
    return;
  }
  const int64_t now = io_->NowNs();
  if (auth_.enabled() && !OrderRuns(incoming_)) return;
  // The run we lost to silence may come back with newer states (a paused plant); with its last
  // state again only if no other run spoke meanwhile (a lockstep plant re-sends it while it
  // waits for us, e.g. after we were stalled): else that is a dead run's replay.
  if (!bound_ && lost_run_contested_ && incoming_.session_id == session_id_ &&
      incoming_.seq <= seq_.last()) {
    ++c_.states_rejected;
    ++c_.states_bad_seq;
    return;
  }
  // Bound to one plant run: another session's states are ignored while ours is alive (a
  // restarted plant is taken on once the old one has been silent for plant_silence).
  if (bound_ && incoming_.session_id != session_id_) {
    if (arrival_ns - last_bound_arrival_ns_ <= silence_ns_) {
      ++c_.states_rejected;
      ++c_.states_wrong_session;
      other_run_seen_ = true;
      return;
    }
  } else if (bound_) {
    // Same run: follow the plant's sequence (controller/seq_follower.h). Older states are
    // duplicates or replays; a jump ahead is held, not acted on, until the plant's own next
    // states confirm it. Both are counted as rejected (bad seq).
    const SeqVerdict v = seq_.Next(incoming_.seq, arrival_ns);
    if (v == SeqVerdict::kOld || v == SeqVerdict::kHeld) {
      ++c_.states_rejected;
      ++c_.states_bad_seq;
      if (v == SeqVerdict::kHeld) ++c_.states_seq_held;
      return;
    }
    if (v == SeqVerdict::kAdopted) {
      ++(seq_.adopted_far() ? c_.seq_jumps_adopted : c_.seq_losses_confirmed);
      c_.states_held_confirmed += seq_.adopted_held();
    }
    // A repeat is answered but is no sign of life: a replayed last state (signed or not) must
    // not keep a dead plant bound.
    if (v != SeqVerdict::kRepeat) {
      last_bound_state_ns_ = now;
      last_bound_arrival_ns_ = arrival_ns;
    }
  }
  // Positions beyond the joint limits (more than the plant's clamping margin) are garbage.
  for (int i = 0; i < n_; ++i) {
    if (incoming_.position[i] < lower_[i] - kLimitMargin ||
        incoming_.position[i] > upper_[i] + kLimitMargin) {
      ++c_.states_rejected;
      ++c_.states_out_of_limits;
      return;
    }
  }
  CountController(incoming_.controller_id, arrival_ns);
  if (have_new_) ++c_.states_skipped;  // superseded before we acted on it
  newest_ = incoming_;
  have_new_ = true;
}

// Key set: plant runs ordered by their signed session_start. noexcept.
bool ControllerNode::OrderRuns(const augtask_msgs::joint_state_t& st) noexcept {
  if (st.session_start < newest_run_start_) {  // a run older than one seen: a dead run's replay
    ++c_.states_rejected;
    ++c_.states_old_run;
    return false;
  }
  newest_run_start_ = st.session_start;
  if (bound_ && st.session_id != session_id_ && st.session_start > bound_run_start_) {
    // A newer run of the plant, signed with our key: the bound one has ended (restarted).
    bound_ = false;
    ++c_.newer_runs;
    if (!o_.quiet) log_.Printf("augtask-controller: a newer plant run is speaking; leaving the old one");
  }
  return true;
}

// Who the valid states say is in control: another id counts towards giving up (ActOnNewest),
// our id (we are being granted) starts the count again; 0 (none granted) neither.
void ControllerNode::CountController(int64_t id, int64_t now_ns) noexcept {
  if (id == controller_id_) {
    other_controller_states_ = 0;
  } else if (id != 0) {
    ++c_.states_other_controller;
    if (other_controller_states_++ == 0) other_controller_since_ns_ = now_ns;
  }
}

void ControllerNode::Initialise(const augtask_msgs::joint_state_t& st) noexcept {
  if (bound_ || c_.initialisations > 0) {
    if (!o_.quiet) {
      log_.Printf("augtask-controller: new plant run (session %" PRId64 ", seq %" PRId64
                  "): re-initialising at its state",
                  st.session_id, st.seq);
    }
  }
  ++c_.initialisations;
  bound_ = true;
  last_bound_state_ns_ = last_bound_arrival_ns_ = io_->NowNs();
  session_id_ = st.session_id;
  bound_run_start_ = st.session_start;
  other_run_seen_ = false;
  lost_run_contested_ = false;
  seq0_ = st.seq;
  last_progress_s_ = 0;
  last_seq_ = st.seq - 1;
  seq_.Reset(st.seq);
  progress_.Reset();
  for (int i = 0; i < n_; ++i) q_[i] = st.position[i];
  solver_.Reset(q_, true, &x0_);
  reference_.SetInitialValues(x0_);
  stream_.Reset(x0_, st.session_id);
}

void ControllerNode::FillCommandHeader(const augtask_msgs::joint_state_t& st) noexcept {
  command_.seq_answered = st.seq;
  command_.utime_sim_answered = st.utime_sim;
  command_.session_id = st.session_id;
  command_.controller_id = controller_id_;
  command_.num_joints = n_;
}

void ControllerNode::SendHold(const augtask_msgs::joint_state_t& st) noexcept {
  FillCommandHeader(st);
  command_.hold = 1;
  for (int i = 0; i < n_; ++i) {
    command_.position[i] = st.position[i];
    command_.velocity[i] = 0.0;
  }
  command_.utime_wall = io_->NowNs() / 1000;
  io_->PublishCommand(command_);
}

// The 1 kHz path: tick, command, status. No allocation, no locks, no I/O but the publisher.
void ControllerNode::TickAndPublish(const augtask_msgs::joint_state_t& st, long k) noexcept {
  for (int i = 0; i < n_; ++i) q_[i] = st.position[i];
  reference_.Sample(static_cast<double>(k) * s_.timing.period, &sample_);
  stream_.Apply(io_->NowNs(), s_.timing.period, &sample_);
  const int64_t t0 = io_->NowNs();
  const TickStatus status = solver_.Tick(q_, sample_, &result_);
  const int64_t compute_ns = io_->NowNs() - t0;
  compute_.Add(compute_ns);

  // Command first.
  FillCommandHeader(st);
  if (status == TickStatus::kFailed) {
    ++c_.failed_ticks;
    command_.hold = 1;
    for (int i = 0; i < n_; ++i) {
      command_.position[i] = st.position[i];
      command_.velocity[i] = 0.0;
    }
  } else {
    command_.hold = 0;
    for (int i = 0; i < n_; ++i) {
      command_.position[i] = q_[i] + result_.dq[i];
      command_.velocity[i] = result_.dq[i] / s_.timing.period;
    }
  }
  command_.utime_wall = io_->NowNs() / 1000;
  io_->PublishCommand(command_);

  // Then the status.
  status_.utime_wall = io_->NowNs() / 1000;
  status_.seq_answered = st.seq;
  status_.utime_sim = st.utime_sim;
  status_.sigma_hat = result_.sigma_hat;
  status_.damping = result_.lambda;
  status_.w = result_.w;
  status_.num_rows = rows_;
  for (int i = 0; i < rows_; ++i) {
    status_.x_desired[i] = result_.x_desired[i];
    status_.x_actual[i] = result_.x_actual[i];
    status_.error[i] = result_.error[i];
  }
  status_.tick_compute_ns = compute_ns;
  status_.status = static_cast<int8_t>(status);
  status_.states_rejected = c_.states_rejected;
  status_.states_skipped = c_.states_skipped;
  io_->PublishStatus(status_);

  // Keep the record if there is reserved room (never reallocates on this path).
  if (records_.size() < records_.capacity()) {
    RunRecord r;
    r.t = static_cast<double>(k) * s_.timing.period;
    r.q = q_;
    r.x_desired = result_.x_desired;
    r.x_actual = result_.x_actual;
    r.error = result_.error;
    r.sigma_hat = result_.sigma_hat;
    r.lambda = result_.lambda;
    r.w = result_.w;
    r.status = static_cast<int>(status);
    records_.push_back(r);
  }
  // Running maxima for the summary.
  ++c_.ticks;
  record_.error = result_.error;
  const ErrorNorms e = CalcErrorNorms(s_, record_);
  max_e_pos_ = std::max(max_e_pos_, e.position);
  max_e_rot_ = std::max(max_e_rot_, e.orientation);
  max_e_c_ = std::max(max_e_c_, e.constraint);
  progress_.Add(result_.sigma_hat, result_.lambda, e.position, e.orientation, e.constraint);
  progress_.AddLimit(static_cast<int>(status), result_.limit.joint, result_.limit.alpha);
  if (status == TickStatus::kLimited) {
    ++c_.limited_ticks;
    c_.min_alpha = std::min(c_.min_alpha, result_.limit.alpha);
  }
}

bool ControllerNode::WriteCsv() {
  if (o_.csv.empty()) return true;
  // Exact sigma_n per record (diagnostics), off the real-time path.
  MatrixJ J(rows_, n_);
  for (RunRecord& r : records_) {
    solver_.CalcTaskJacobian(r.q, &J);
    r.sigma_exact = CalcExactSigmaMin(J);
  }
  try {
    WriteRunCsv(s_, records_, o_.csv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "augtask-controller: error: %s\n", e.what());
    return false;
  }
  return true;
}

std::string ControllerNode::SummaryJson() const {
  nlohmann::ordered_json j;
  j["scenario"] = s_.name;
  j["finished"] = done_;
  j["ticks"] = c_.ticks;
  j["max_e_pos_m"] = JsonNumber(max_e_pos_, 6);
  j["max_e_rot_rad"] = JsonNumber(max_e_rot_, 6);
  j["max_e_c"] = JsonNumber(max_e_c_, 6);
  j["failed_ticks"] = c_.failed_ticks;
  j["limited_ticks"] = c_.limited_ticks;
  j["min_alpha"] = JsonNumber(c_.min_alpha, 6);
  j["states_rejected"] = c_.states_rejected;
  j["states_wrong_session"] = c_.states_wrong_session;
  j["states_bad_seq"] = c_.states_bad_seq;
  j["states_out_of_limits"] = c_.states_out_of_limits;
  j["states_seq_held"] = c_.states_seq_held;
  j["seq_jumps_adopted"] = c_.seq_jumps_adopted;
  j["seq_losses_confirmed"] = c_.seq_losses_confirmed;
  j["states_held_confirmed"] = c_.states_held_confirmed;
  j["states_bad_tag"] = c_.states_bad_tag;
  j["auth"] = auth_.enabled();
  j["controller_id"] = controller_id_;
  j["other_controller_id"] = other_controller_id_;
  j["states_skipped"] = c_.states_skipped;
  j["seq_gaps"] = c_.seq_gaps;
  j["initialisations"] = c_.initialisations;
  j["plant_losses"] = c_.plant_losses;
  j["states_old_run"] = c_.states_old_run;
  j["newer_runs"] = c_.newer_runs;
  j["states_other_controller"] = c_.states_other_controller;
  j["compute_p50_ns"] = compute_.PercentileNs(0.5);
  j["compute_p99_ns"] = compute_.PercentileNs(0.99);
  j["compute_p999_ns"] = compute_.PercentileNs(0.999);
  j["compute_max_ns"] = compute_.max_ns();
  j["mlock_ok"] = rt_.mlock.ok ? 1 : 0;
  j["fifo_ok"] = rt_.fifo.ok ? 1 : 0;
  j["affinity_ok"] = rt_.affinity.ok ? 1 : 0;
  j["rt_setup"] = rt_.Summary();
  j["loop_log_dropped"] = log_.dropped();
  io_->AddToSummary(&j);  // the driver's own counters (controller/drivers/)
  if (stream_.enabled()) {  // the live reference_t rows (scenario reference_stream)
    j["reference_accepted"] = stream_.accepted();
    j["reference_rejected"] = stream_.rejected();
    for (int r = 1; r < kNumReferenceRejects; ++r) {
      const auto reason = static_cast<ReferenceReject>(r);
      j[std::string("reference_rejected_") + ToString(reason)] = stream_.rejected(reason);
    }
    j["reference_stale_episodes"] = stream_.stale_episodes();
    j["reference_limited_ticks"] = stream_.limited_ticks();
  }
  return DumpJsonLine(j);
}

int ControllerNode::BoundsExitCode() const {
  return augtask::BoundsExitCode("augtask-controller", s_, records_);
}

bool ControllerNode::WriteSummary() {
  bool written = WriteCsv();
  if (!o_.histograms_csv.empty()) {
    written &= WriteWholeFileOrSay("augtask-controller", o_.histograms_csv,
                                   HistogramsCsv({{"compute", &compute_}}));
  }
  const std::string text = SummaryJson();
  if (!o_.quiet) {
    std::printf(
        "augtask-controller: %s %s\n"
        "  ticks %" PRId64 ", failed %" PRId64 ", limited %" PRId64 " (min alpha %.3g), states rejected %" PRId64 ", superseded %" PRId64
        ", seq gaps (misses seen) %" PRId64
        "\n"
        "  max |e_pos| %.3g m, max |e_rot| %.3g rad, max |e_c| %.3g\n"
        "  tick compute p50 %.2f us, p99.9 %.2f us, max %.2f us\n",
        s_.name.c_str(), done_ ? "finished: holding" : "stopped", c_.ticks, c_.failed_ticks,
        c_.limited_ticks, c_.min_alpha,
        c_.states_rejected, c_.states_skipped, c_.seq_gaps, max_e_pos_, max_e_rot_, max_e_c_,
        compute_.PercentileNs(0.5) / 1e3, compute_.PercentileNs(0.999) / 1e3,
        compute_.max_ns() / 1e3);
  }
  if (!o_.quiet && stream_.enabled()) {
    std::printf("  reference stream: %" PRId64 " accepted, %" PRId64 " rejected, stale %" PRId64
                " times, rate-limited on %" PRId64 " ticks\n",
                stream_.accepted(), stream_.rejected(), stream_.stale_episodes(),
                stream_.limited_ticks());
  }
  if (!o_.summary_json.empty()) {
    written &= WriteWholeFileOrSay("augtask-controller", o_.summary_json, text + "\n");
  }
  return written;
}

}  // namespace augtask
