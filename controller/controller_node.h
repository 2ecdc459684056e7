#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "analysis/run_record.h"
#include "config/loop_options.h"
#include "config/scenario.h"
#include "core/augmented_task_solver.h"
#include "controller/progress_window.h"
#include "controller/reference_stream.h"
#include "controller/seq_follower.h"
#include "transport/loop_log.h"
#include "transport/message_auth.h"
#include "transport/messages.h"
#include "transport/rt_setup.h"
#include "transport/timing_stats.h"

namespace augtask {

/// Options of one controller run (the binary's flags; defaults from the scenario). The loop
/// options' duration is s of reference time, then hold and exit (<= 0: forever); the timing
/// histogram is the tick's compute time.
struct ControllerOptions : LoopOptions {
  double plant_silence = 0.5;  ///< s without a state before the plant counts as gone
  /// Write the run CSV of this controller's own ticks here at exit (optional): the same rows
  /// augtask-log2csv makes from a complete log (records are kept in storage reserved at start).
  std::string csv;
};

/// What a ControllerNode needs from outside: a clock and a way to send its messages. The
/// process gives it CLOCK_MONOTONIC and LCM (encode, sign with the key, publish:
/// controller_process.cc); a test gives it a clock it moves by hand and a recorder. Called on
/// the real-time path: every implementation must be noexcept and allocation-free.
class ControllerIo {
 public:
  virtual ~ControllerIo() = default;
  /// Now, ns of CLOCK_MONOTONIC (or of the test's clock).
  virtual int64_t NowNs() noexcept = 0;
  /// Sends one joint_command_t (answering the state msg.seq_answered).
  virtual void PublishCommand(const augtask_msgs::joint_command_t& msg) noexcept = 0;
  /// Sends one controller_status_t.
  virtual void PublishStatus(const augtask_msgs::controller_status_t& msg) noexcept = 0;
};

/// The controller's counters, as the summary JSON reports them.
struct ControllerCounters {
  int64_t ticks = 0;                 ///< ticks run (commands computed)
  int64_t failed_ticks = 0;          ///< ticks whose solve failed (a hold was commanded)
  int64_t limited_ticks = 0;         ///< ticks a joint limit bound (the step was limited)
  double min_alpha = 1.0;            ///< smallest end-effector scale α of a limited tick
  int64_t states_rejected = 0;       ///< states dropped, all reasons
  int64_t states_wrong_session = 0;  ///< another plant run's states while bound to ours
  int64_t states_bad_seq = 0;        ///< older states and jumps ahead not (yet) confirmed
  int64_t states_seq_held = 0;       ///< jumps ahead held and not acted on (in states_bad_seq)
  int64_t seq_jumps_adopted = 0;     ///< jumps the plant's next states confirmed
  int64_t states_out_of_limits = 0;  ///< positions beyond the joint limits (+0.1)
  int64_t states_bad_tag = 0;        ///< states with a missing or wrong tag (key set)
  int64_t states_skipped = 0;        ///< valid states superseded before they were acted on
  int64_t seq_gaps = 0;              ///< states never seen between acted-on ones (plant misses)
  int64_t initialisations = 0;       ///< times bound to a plant run and initialised from it
  int64_t plant_losses = 0;          ///< times the bound plant fell silent for plant_silence
};

/// What ActOnNewest() did.
enum class ControllerStep : int8_t {
  kIdle = 0,  ///< no new valid state: nothing sent
  kActed,     ///< answered the newest state (a tick, or the cached command again)
  kIgnored,   ///< the state names another controller in control: nothing sent (yet)
  kFinished,  ///< the run's duration is over: a hold was commanded; stop
  kRefused,   ///< another controller holds the plant (kOtherControllerStates in a row): stop
};

/// The controller, without its transport and its clock, so that its rules can be unit-tested.
/// The process loop (controller_process.cc) hands every received state to HandleState(), then
/// calls CheckPlantSilence() and ActOnNewest(), which runs one fixed-time tick
/// (AugmentedTaskSolver::Tick) on the newest valid state and publishes joint_command_t at once
/// (echoing the state's seq and session id), then controller_status_t; a repeated seq gets the
/// cached command again (lockstep re-sends).
///
/// The rules: it binds to the first plant run (session id) it sees and initialises from its
/// state. States of another session are dropped while the bound plant is alive; once it has
/// been silent for `plant_silence` s the controller stops commanding and re-initialises from
/// the next plant's first state, so that nothing jumps. Within a session it follows the plant's
/// seq as the plant produces it (SeqFollower: older states and unconfirmed jumps ahead are
/// dropped and counted), and positions must be within the joint limits (+0.1). Every command
/// carries the controller id drawn at start; when the states name another controller as the one
/// in control, it sends nothing and, after kOtherControllerStates such states in a row, gives
/// up (kRefused). Rows the scenario streams (reference_stream) follow the newest valid
/// reference_t given to HandleReference(), rate-limited, held when the stream goes stale. With a
/// key, states without the right tag are dropped and counted (commands are signed by the
/// ControllerIo). After `duration` it commands a hold (kFinished).
///
/// Every method but the constructor and the summary ones is noexcept and allocates nothing.
class ControllerNode {
 public:
  /// Capacity of the buffer a received message is copied to for its tag (= kMaxMessageBytes).
  static constexpr int kVerifyBytes = 2048;
  /// States in a row naming another controller before this one gives up.
  static constexpr int kOtherControllerStates = 3;
  /// Positions further than this beyond a joint limit are garbage (the plant's clamp margin).
  static constexpr double kLimitMargin = 0.1;  // rad or m

  /// Builds the solver and the reference, reads the key file, draws the controller id.
  /// `scenario` and `io` must outlive the node.
  /// @throws std::runtime_error naming the file on a bad URDF or key file.
  ControllerNode(const Scenario& scenario, const ControllerOptions& options, ControllerIo* io);
  ControllerNode(const ControllerNode&) = delete;
  ControllerNode& operator=(const ControllerNode&) = delete;

  /// Receive: one joint_state_t as it came off the wire (encoded; signed with a key). Checks it
  /// (decode, tag, CheckState, session, seq, limits) and keeps the newest valid one.
  void HandleState(const void* data, uint32_t size) noexcept;

  /// Receive: one reference_t (the scenario's reference_stream), checked and kept by the
  /// ReferenceStream (tag, source, rows, bounds, seq); the next ticks use the newest valid one.
  void HandleReference(const void* data, uint32_t size) noexcept {
    stream_.Offer(data, size, io_->NowNs());
  }
  /// Whether the scenario streams some rows (the process then subscribes to reference_t).
  bool streams_reference() const noexcept { return stream_.enabled(); }

  /// The bound plant silent for plant_silence: stop commanding, re-initialise on the next
  /// plant's first state. Call after every wait (with or without a message).
  void CheckPlantSilence() noexcept;

  /// Acts on the newest valid state received since the last call (see ControllerStep).
  ControllerStep ActOnNewest() noexcept;

  /// Off the real-time path, at exit: the run CSV and histograms (if asked), the summary
  /// printed (unless quiet) and written to options.summary_json.
  void WriteSummary();
  /// The summary JSON of the run so far, one line (every key the summaries have had).
  std::string SummaryJson() const;
  /// Prints what the loop log holds (off the real-time path).
  void FlushLog() noexcept { log_.Flush(); }

  /// The real-time set-up, reported in the summary.
  void set_rt_report(const RtReport& rt) { rt_ = rt; }

  int64_t controller_id() const noexcept { return controller_id_; }
  /// The controller in control when this one gave up (kRefused), else 0.
  int64_t other_controller_id() const noexcept { return other_controller_id_; }
  bool bound() const noexcept { return bound_; }
  int64_t session_id() const noexcept { return session_id_; }  ///< the bound plant run's
  bool finished() const noexcept { return done_; }
  int num_joints() const noexcept { return n_; }
  int num_rows() const noexcept { return rows_; }
  const ControllerCounters& counters() const noexcept { return c_; }
  const MessageAuth& auth() const noexcept { return auth_; }
  const LatencyHistogram& compute_histogram() const noexcept { return compute_; }

 private:
  void PrintProgress(long second) noexcept;
  void Initialise(const augtask_msgs::joint_state_t& st) noexcept;
  void FillCommandHeader(const augtask_msgs::joint_state_t& st) noexcept;
  void SendHold(const augtask_msgs::joint_state_t& st) noexcept;
  void TickAndPublish(const augtask_msgs::joint_state_t& st, long k) noexcept;
  void WriteCsv();

  const Scenario& s_;
  ControllerOptions o_;
  ControllerIo* io_;
  LoopLog log_;  ///< the loop's messages (progress, plant lost or new), printed off the loop
  AugmentedTaskSolver solver_;
  Reference reference_;
  int n_;
  int rows_;
  TickResult result_;
  VectorQ q_;
  VectorX x0_;
  ReferenceSample sample_;
  RunRecord record_;
  MessageAuth auth_;                          ///< the shared key, or none
  const int64_t controller_id_;               ///< drawn at start, carried in every command
  ReferenceStream stream_;                    ///< the live reference_t rows (reference_stream)
  SeqFollower seq_;                           ///< the bound plant's sequence as it produces it
  ProgressWindow progress_;                   ///< the ticks of the current second (progress line)
  uint8_t verify_buffer_[kVerifyBytes] = {};  ///< a state copied to check its tag
  int other_controller_states_ = 0;           ///< states in a row naming another controller
  int64_t other_controller_id_ = 0;           ///< the controller in control when this one gave up
  long ticks_to_run_ = -1;                    ///< duration / period; -1: forever
  long ticks_per_second_ = 1000;

  augtask_msgs::joint_state_t incoming_{};
  augtask_msgs::joint_state_t newest_{};
  augtask_msgs::joint_command_t command_{};
  augtask_msgs::controller_status_t status_{};
  long last_progress_s_ = 0;
  bool have_new_ = false;
  bool bound_ = false;
  bool done_ = false;
  int64_t session_id_ = 0;
  int64_t seq0_ = 0;
  int64_t last_seq_ = -1;
  int64_t last_bound_state_ns_ = 0;
  int64_t silence_ns_ = 500000000;
  double lower_[kWireCapacity] = {};
  double upper_[kWireCapacity] = {};

  ControllerCounters c_;
  double max_e_pos_ = 0.0, max_e_rot_ = 0.0, max_e_c_ = 0.0;
  LatencyHistogram compute_;
  std::vector<RunRecord> records_;
  RtReport rt_;
};

}  // namespace augtask
