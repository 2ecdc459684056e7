#include "controller/controller_node.h"

#include <signal.h>

#include <algorithm>
#include <atomic>
#include <cinttypes>
#include <cstdio>
#include <fstream>
#include <memory>
#include <random>

#include "common/lcm_bus.h"
#include "common/loop_log.h"
#include "common/message_auth.h"
#include "common/messages.h"
#include "common/run_record.h"
#include "common/timing_stats.h"
#include "controller/progress_window.h"
#include "controller/reference_stream.h"
#include "controller/seq_follower.h"

namespace augtask {
namespace {

std::atomic<bool> g_stop{false};
std::atomic<int> g_signal{0};  // the signal that stopped the run (exit 128 + it)
void OnSignal(int signal_number) {
  g_signal = signal_number;
  g_stop = true;
}

// A random controller id, drawn once at start: positive, non-zero (0 means "none" on the wire).
int64_t DrawControllerId() {
  std::random_device rd;
  int64_t id = 0;
  while (id <= 0) {
    id = static_cast<int64_t>((static_cast<uint64_t>(rd()) << 32 | rd()) >> 1);
  }
  return id;
}

class ControllerNode {
 public:
  ControllerNode(const Scenario& s, const ControllerOptions& o)
      : s_(s),
        o_(o),
        channels_(o.channel_prefix),
        bus_(o.lcm_url),
        solver_(MakeSolver(s)),
        reference_(s.TrajectorySpecs()),
        n_(solver_.num_joints()),
        rows_(solver_.num_rows()),
        result_(solver_.MakeResult()),
        auth_(o.auth_key_file.empty() ? MessageAuth() : MessageAuth::FromKeyFile(o.auth_key_file)),
        controller_id_(DrawControllerId()),
        stream_(s.reference_stream, auth_) {
    silence_ns_ = static_cast<int64_t>(o.plant_silence * 1e9);
    for (int i = 0; i < n_; ++i) {
      lower_[i] = solver_.chain().limits(i).lower;
      upper_[i] = solver_.chain().limits(i).upper;
    }
    q_.setZero(n_);
    x0_.setZero(rows_);
    sample_.value.setZero(rows_);
    sample_.rate.setZero(rows_);
    record_.error.setZero(rows_);
    bus_.Subscribe(channels_.state, &ControllerNode::OnStateThunk, this);
    if (stream_.enabled()) {
      bus_.Subscribe(o.channel_prefix + "reference", &ControllerNode::OnReferenceThunk, this);
    }
    if (!o.csv.empty() && o.duration > 0) records_.reserve(static_cast<std::size_t>(s.num_ticks()) + 1);
  }

  int Run(const RtReport& rt) {
    rt_ = rt;
    if (!o_.quiet) std::printf("augtask-controller: real-time set-up: %s; %s\n", rt.Summary().c_str(),
                               bus_.receive_thread_summary().c_str());
    if (!o_.quiet) {
      std::printf(
          "augtask-controller: %s, %d joints, %d task rows, LCM %s, channels %s*, "
          "controller id %" PRId64 ", %s; waiting for the plant\n",
          s_.name.c_str(), n_, rows_, o_.lcm_url.c_str(), o_.channel_prefix.c_str(), controller_id_,
          auth_.enabled() ? "states and commands authenticated (key file)"
                          : "no authentication key");
      std::fflush(stdout);
    }
    const long ticks_to_run = o_.duration > 0 ? std::lround(o_.duration / s_.solver.period) : -1;
    while (!g_stop) {
      const bool got = bus_.WaitAndDrain(50);
      if (bound_ && MonotonicNs() - last_bound_state_ns_ > silence_ns_) {
        // Plant gone: stop commanding; re-initialise on the next plant's first state.
        bound_ = false;
        ++plant_losses_;
        if (!o_.quiet) {
          log_.Printf("augtask-controller: plant silent for %.1f s; waiting for a plant",
                      o_.plant_silence);
        }
      }
      if (!got || !have_new_) continue;
      have_new_ = false;
      const augtask_msgs::joint_state_t& st = newest_;

      // One controller at a time: the plant names the controller it obeys in every state.
      // Another id in kOtherControllerStates states in a row: that one holds the plant; do not
      // fight it (send nothing), say so and exit.
      if (st.controller_id != 0 && st.controller_id != controller_id_) {
        if (++other_controller_states_ >= kOtherControllerStates) {
          other_controller_id_ = st.controller_id;
          break;
        }
        continue;
      }
      other_controller_states_ = 0;

      // (Re)initialise on a new plant run or when its seq goes backwards.
      if (!bound_ || st.session_id != session_id_) {
        Initialise(st);
      } else if (st.seq == last_seq_) {
        // Same state again (lockstep re-send): answer with the same command.
        PublishAuthenticated(bus_, channels_.command, command_, buffer_, kMaxMessageBytes, auth_);
        continue;
      } else if (st.seq > last_seq_ + 1) {
        seq_gaps_ += st.seq - last_seq_ - 1;
      }
      last_seq_ = st.seq;
      const long k = static_cast<long>(st.seq - seq0_);
      if (ticks_to_run >= 0 && k >= ticks_to_run) {
        SendHold(st);
        done_ = true;
        break;
      }
      // Once per simulated second (even if that second's first tick was missed): how the
      // last second went, before this tick starts the next one.
      const long second = k / std::lround(1.0 / s_.solver.period);
      if (second > last_progress_s_) {
        if (!o_.quiet) PrintProgress(second);
        last_progress_s_ = second;
        progress_.Reset();
      }
      TickAndPublish(st, k);
    }
    log_.Flush();
    if (other_controller_id_ != 0) {
      std::fprintf(stderr,
                   "augtask-controller: the plant is controlled by another controller (id %" PRId64
                   "); exiting\n",
                   other_controller_id_);
    }
    PrintSummary();
    if (other_controller_id_ != 0) return 3;
    // Interrupted before the end of a finite run: 130 (SIGINT) or 143 (SIGTERM), as a shell;
    // with --forever a signal is the normal end.
    return g_stop && !done_ && o_.duration > 0 ? 128 + g_signal : 0;
  }

 private:
  static void OnStateThunk(const lcm_recv_buf_t* rbuf, const char*, void* user) {
    static_cast<ControllerNode*>(user)->OnState(rbuf);
  }

  // A live reference (reference_t): checked and kept by the stream. noexcept, no allocation.
  static void OnReferenceThunk(const lcm_recv_buf_t* rbuf, const char*, void* user) {
    ControllerNode* self = static_cast<ControllerNode*>(user);
    self->stream_.Offer(rbuf->data, rbuf->data_size, MonotonicNs());
  }

  // The progress line (a LoopLog line: no I/O here) over the ticks of second - 1 .. second.
  void PrintProgress(long second) noexcept {
    log_.Printf("augtask-controller: t = %ld s, last second (%" PRId64
                " ticks): min sigma-hat %.4g, damped %.1f%%, max |e_pos| %.3g m, max |e_rot| "
                "%.3g rad, max |e_c| %.3g",
                second, progress_.ticks, progress_.ticks > 0 ? progress_.min_sigma_hat : 0.0,
                100.0 * progress_.damped_fraction(), progress_.max_e_pos, progress_.max_e_rot,
                progress_.max_e_c);
  }

  // Decodes and checks a state; keeps the newest valid one. noexcept, no allocation.
  void OnState(const lcm_recv_buf_t* rbuf) noexcept {
    Reject r = Decode(rbuf->data, rbuf->data_size, &incoming_);
    if (r == Reject::kNone &&
        !auth_.Verify(rbuf->data, rbuf->data_size, verify_buffer_, kMaxMessageBytes)) {
      r = Reject::kBadTag;
      ++states_bad_tag_;
    }
    if (r == Reject::kNone) r = CheckState(incoming_, n_);
    if (r != Reject::kNone) {
      ++states_rejected_;
      return;
    }
    // Bound to one plant run: another session's states are ignored while ours is alive (a
    // restarted plant is taken on once the old one has been silent for plant_silence).
    const int64_t now = MonotonicNs();
    if (bound_ && incoming_.session_id != session_id_) {
      if (now - last_bound_state_ns_ <= silence_ns_) {
        ++states_rejected_;
        ++states_wrong_session_;
        return;
      }
    } else if (bound_) {
      // Same run: follow the plant's sequence (controller/seq_follower.h). Older states are
      // duplicates or replays; a jump ahead is held, not acted on, until the plant's own next
      // states confirm it. Both are counted as rejected (bad seq).
      const SeqVerdict v = seq_.Next(incoming_.seq, now);
      if (v == SeqVerdict::kOld || v == SeqVerdict::kHeld) {
        ++states_rejected_;
        ++states_bad_seq_;
        if (v == SeqVerdict::kHeld) ++states_seq_held_;
        return;
      }
      if (v == SeqVerdict::kAdopted) ++seq_jumps_adopted_;
      last_bound_state_ns_ = now;
    }
    // Positions beyond the joint limits (more than the plant's clamping margin) are garbage.
    for (int i = 0; i < n_; ++i) {
      if (incoming_.position[i] < lower_[i] - 0.1 || incoming_.position[i] > upper_[i] + 0.1) {
        ++states_rejected_;
        ++states_out_of_limits_;
        return;
      }
    }
    if (have_new_) ++states_skipped_;  // superseded before we acted on it
    newest_ = incoming_;
    have_new_ = true;
  }

  void Initialise(const augtask_msgs::joint_state_t& st) noexcept {
    if (bound_ || initialisations_ > 0) {
      if (!o_.quiet) {
        log_.Printf("augtask-controller: new plant run (session %" PRId64 ", seq %" PRId64
                    "): re-initialising at its state",
                    st.session_id, st.seq);
      }
    }
    ++initialisations_;
    bound_ = true;
    last_bound_state_ns_ = MonotonicNs();
    session_id_ = st.session_id;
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

  void FillCommandHeader(const augtask_msgs::joint_state_t& st) noexcept {
    command_.seq_answered = st.seq;
    command_.utime_sim_answered = st.utime_sim;
    command_.session_id = st.session_id;
    command_.controller_id = controller_id_;
    command_.num_joints = n_;
  }

  void SendHold(const augtask_msgs::joint_state_t& st) noexcept {
    FillCommandHeader(st);
    command_.hold = 1;
    for (int i = 0; i < n_; ++i) {
      command_.position[i] = st.position[i];
      command_.velocity[i] = 0.0;
    }
    command_.utime_wall = MonotonicUs();
    PublishAuthenticated(bus_, channels_.command, command_, buffer_, kMaxMessageBytes, auth_);
  }

  // The 1 kHz path: tick, command, status. No allocation, no locks, no I/O but LCM.
  void TickAndPublish(const augtask_msgs::joint_state_t& st, long k) noexcept {
    for (int i = 0; i < n_; ++i) q_[i] = st.position[i];
    reference_.Sample(static_cast<double>(k) * s_.solver.period, &sample_);
    stream_.Apply(MonotonicNs(), s_.solver.period, &sample_);
    const int64_t t0 = MonotonicNs();
    const TickStatus status = solver_.Tick(q_, sample_, &result_);
    const int64_t compute_ns = MonotonicNs() - t0;
    compute_.Add(compute_ns);

    // Command first.
    FillCommandHeader(st);
    if (status == TickStatus::kFailed) {
      ++failed_ticks_;
      command_.hold = 1;
      for (int i = 0; i < n_; ++i) {
        command_.position[i] = st.position[i];
        command_.velocity[i] = 0.0;
      }
    } else {
      command_.hold = 0;
      for (int i = 0; i < n_; ++i) {
        command_.position[i] = q_[i] + result_.dq[i];
        command_.velocity[i] = result_.dq[i] / s_.solver.period;
      }
    }
    command_.utime_wall = MonotonicUs();
    PublishAuthenticated(bus_, channels_.command, command_, buffer_, kMaxMessageBytes, auth_);

    // Then the status.
    status_.utime_wall = MonotonicUs();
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
    status_.states_rejected = states_rejected_;
    status_.states_skipped = states_skipped_;
    bus_.Publish(channels_.controller_status, status_, buffer_, kMaxMessageBytes);

    // Keep the record if there is reserved room (never reallocates on this path).
    if (records_.size() < records_.capacity()) {
      RunRecord r;
      r.t = static_cast<double>(k) * s_.solver.period;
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
    ++ticks_;
    record_.error = result_.error;
    const ErrorNorms e = CalcErrorNorms(s_, record_);
    max_e_pos_ = std::max(max_e_pos_, e.position);
    max_e_rot_ = std::max(max_e_rot_, e.orientation);
    max_e_c_ = std::max(max_e_c_, e.constraint);
    progress_.Add(result_.sigma_hat, result_.lambda, e.position, e.orientation, e.constraint);
  }

  void WriteCsv() {
    if (o_.csv.empty()) return;
    // Exact sigma_n per record (diagnostics), off the real-time path.
    Jacobian6 J_WE(6, n_);
    MatrixJ J(rows_, n_);
    Eigen::Isometry3d X_WE;
    for (RunRecord& r : records_) {
      solver_.chain().CalcPoseAndJacobian(r.q, &X_WE, &J_WE);
      solver_.task().CalcJacobian(J_WE, &J);
      r.sigma_exact = CalcExactSigmaMin(J);
    }
    try {
      WriteRunCsv(s_, records_, o_.csv);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "augtask-controller: %s\n", e.what());
    }
  }

  // The stream's counters for the summary JSON (", \"reference_...\": N, ..."), empty without one.
  std::string ReferenceSummaryJson() const {
    if (!stream_.enabled()) return "";
    std::string text = ", \"reference_accepted\": " + std::to_string(stream_.accepted()) +
                       ", \"reference_rejected\": " + std::to_string(stream_.rejected());
    for (int r = 1; r < kNumReferenceRejects; ++r) {
      const auto reason = static_cast<ReferenceReject>(r);
      text += std::string(", \"reference_rejected_") + ToString(reason) +
              "\": " + std::to_string(stream_.rejected(reason));
    }
    text += ", \"reference_stale_episodes\": " + std::to_string(stream_.stale_episodes()) +
            ", \"reference_limited_ticks\": " + std::to_string(stream_.limited_ticks());
    return text;
  }

  void PrintSummary() {
    WriteCsv();
    if (!o_.histograms_csv.empty() &&
        !WriteHistogramsCsv(o_.histograms_csv, {{"compute", &compute_}})) {
      std::fprintf(stderr, "augtask-controller: cannot write %s\n", o_.histograms_csv.c_str());
    }
    char text[3072];
    std::snprintf(
        text, sizeof text,
        "{\"scenario\": \"%s\", \"finished\": %s, \"ticks\": %" PRId64
        ", \"max_e_pos_m\": %.6g, \"max_e_rot_rad\": %.6g, \"max_e_c\": %.6g"
        ", \"failed_ticks\": %" PRId64 ", \"states_rejected\": %" PRId64
        ", \"states_wrong_session\": %" PRId64 ", \"states_bad_seq\": %" PRId64
        ", \"states_out_of_limits\": %" PRId64 ", \"states_seq_held\": %" PRId64
        ", \"seq_jumps_adopted\": %" PRId64 ", \"states_bad_tag\": %" PRId64
        ", \"auth\": %s, \"controller_id\": %" PRId64 ", \"other_controller_id\": %" PRId64
        ", \"states_skipped\": %" PRId64 ", \"seq_gaps\": %" PRId64
        ", \"initialisations\": %" PRId64 ", \"plant_losses\": %" PRId64
        ", \"compute_p50_ns\": %" PRId64 ", \"compute_p99_ns\": %" PRId64
        ", \"compute_p999_ns\": %" PRId64 ", \"compute_max_ns\": %" PRId64
        ", \"mlock_ok\": %d, \"fifo_ok\": %d, \"affinity_ok\": %d, \"rt_setup\": \"%s\""
        ", \"loop_log_dropped\": %" PRId64 "%s}",
        s_.name.c_str(), done_ ? "true" : "false", ticks_, max_e_pos_, max_e_rot_, max_e_c_,
        failed_ticks_, states_rejected_, states_wrong_session_, states_bad_seq_,
        states_out_of_limits_, states_seq_held_, seq_jumps_adopted_, states_bad_tag_,
        auth_.enabled() ? "true" : "false", controller_id_, other_controller_id_, states_skipped_,
        seq_gaps_, initialisations_, plant_losses_, compute_.PercentileNs(0.5),
        compute_.PercentileNs(0.99), compute_.PercentileNs(0.999), compute_.max_ns(),
        rt_.mlock.ok ? 1 : 0, rt_.fifo.ok ? 1 : 0, rt_.affinity.ok ? 1 : 0, rt_.Summary().c_str(),
        log_.dropped(), ReferenceSummaryJson().c_str());
    if (!o_.quiet) {
      std::printf(
          "augtask-controller: %s %s\n"
          "  ticks %" PRId64 ", failed %" PRId64 ", states rejected %" PRId64 ", superseded %" PRId64
          ", seq gaps (misses seen) %" PRId64 "\n"
          "  max |e_pos| %.3g m, max |e_rot| %.3g rad, max |e_c| %.3g\n"
          "  tick compute p50 %.2f us, p99.9 %.2f us, max %.2f us\n",
          s_.name.c_str(), done_ ? "finished: holding" : "stopped", ticks_, failed_ticks_,
          states_rejected_, states_skipped_, seq_gaps_, max_e_pos_, max_e_rot_, max_e_c_,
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
      std::ofstream out(o_.summary_json);
      out << text << "\n";
      if (!out) std::fprintf(stderr, "augtask-controller: cannot write %s\n", o_.summary_json.c_str());
    }
  }

  const Scenario& s_;
  ControllerOptions o_;
  LoopLog log_;  ///< the loop's messages (progress, plant lost or new), printed off the loop
  Channels channels_;
  LcmBus bus_;
  AugmentedTaskSolver solver_;
  Reference reference_;
  int n_;
  int rows_;
  TickResult result_;
  VectorQ q_;
  VectorX x0_;
  ReferenceSample sample_;
  RunRecord record_;
  MessageAuth auth_;             ///< the shared key, or none
  const int64_t controller_id_;  ///< drawn at start, carried in every command
  ReferenceStream stream_;       ///< the live reference_t rows (scenario reference_stream)
  SeqFollower seq_;              ///< the bound plant's sequence as it produces it
  ProgressWindow progress_;      ///< the ticks of the current second (progress line)
  uint8_t verify_buffer_[kMaxMessageBytes] = {};  ///< a state copied to check its tag
  int other_controller_states_ = 0;               ///< states in a row naming another controller
  int64_t other_controller_id_ = 0;  ///< the controller in control when this one gave up
  static constexpr int kOtherControllerStates = 3;
  int64_t states_seq_held_ = 0;    ///< jumps ahead held and not acted on (in states_bad_seq)
  int64_t seq_jumps_adopted_ = 0;  ///< jumps the plant's next states confirmed
  int64_t states_bad_tag_ = 0;     ///< states with a missing or wrong tag (key set)

  augtask_msgs::joint_state_t incoming_{};
  augtask_msgs::joint_state_t newest_{};
  augtask_msgs::joint_command_t command_{};
  augtask_msgs::controller_status_t status_{};
  uint8_t buffer_[kMaxMessageBytes] = {};
  long last_progress_s_ = 0;
  bool have_new_ = false;
  bool bound_ = false;
  bool done_ = false;
  int64_t session_id_ = 0;
  int64_t seq0_ = 0;
  int64_t last_seq_ = -1;
  int64_t last_bound_state_ns_ = 0;
  int64_t silence_ns_ = 500000000;
  int64_t states_wrong_session_ = 0;
  int64_t states_bad_seq_ = 0;
  int64_t states_out_of_limits_ = 0;
  double lower_[kWireCapacity] = {};
  double upper_[kWireCapacity] = {};

  int64_t ticks_ = 0, failed_ticks_ = 0, states_rejected_ = 0, states_skipped_ = 0;
  int64_t seq_gaps_ = 0, initialisations_ = 0, plant_losses_ = 0;
  double max_e_pos_ = 0.0, max_e_rot_ = 0.0, max_e_c_ = 0.0;
  LatencyHistogram compute_;
  std::vector<RunRecord> records_;
  RtReport rt_;
};

}  // namespace

int RunController(const Scenario& scenario, const ControllerOptions& options) {
  signal(SIGINT, OnSignal);
  signal(SIGTERM, OnSignal);
  // Real-time set-up first: LCM's receive thread, started below, inherits the scheduling
  // policy and CPU affinity.
  const RtReport rt = ApplyRtSettings(options.rt);
  std::unique_ptr<ControllerNode> node;
  try {
    node = std::make_unique<ControllerNode>(scenario, options);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "augtask-controller: error: %s\n", e.what());
    return 1;
  }
  // Set-up done: what is mapped stays locked, nothing mapped later is (hostile datagrams make
  // LCM map up to 256 MB at a time: docs/hostile-input-transport.md).
  if (rt.mlock.ok) StopLockingNewMemory();
  return node->Run(rt);
}

}  // namespace augtask
