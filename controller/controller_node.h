#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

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
  /// A finite run (duration > 0) without a plant for this long (none came, or the bound one
  /// fell silent and none took its place) gives up: message, exit 4. Forever: waits on.
  double plant_timeout = 30.0;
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
  /// What the states come from, as the loop's messages name it ("plant", "IIWA_STATUS").
  virtual const char* PeerName() const noexcept { return "plant"; }
  /// Off the real-time path: adds the driver's own counters to the summary JSON.
  virtual void AddToSummary(nlohmann::ordered_json* /*summary*/) const {}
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
  int64_t seq_jumps_adopted = 0;     ///< far jumps (> kWindow) the plant's next states confirmed
  int64_t seq_losses_confirmed = 0;  ///< small jumps (states lost on the link) confirmed so
  int64_t states_held_confirmed = 0;  ///< held states a confirmation showed were the plant's
  int64_t states_out_of_limits = 0;  ///< positions beyond the joint limits (+0.1)
  int64_t states_bad_tag = 0;        ///< states with a missing or wrong tag (key set)
  int64_t states_skipped = 0;        ///< valid states superseded before they were acted on
  int64_t seq_gaps = 0;              ///< states never seen between acted-on ones (plant misses)
  int64_t initialisations = 0;       ///< times bound to a plant run and initialised from it
  int64_t plant_losses = 0;          ///< times the bound plant fell silent for plant_silence
  int64_t states_old_run = 0;        ///< key set: signed states of an older plant run (replays)
  int64_t newer_runs = 0;            ///< key set: a newer plant run's signed state ended the bound one
  int64_t states_other_controller = 0;  ///< valid states naming another controller in control
};

/// What ActOnNewest() did.
enum class ControllerStep : int8_t {
  kIdle = 0,  ///< no new valid state: nothing sent
  kActed,     ///< answered the newest state (a tick, or the cached command again)
  kIgnored,   ///< the state names another controller in control: nothing sent (yet)
  kFinished,  ///< the run's duration is over: a hold was commanded; stop
  kRefused,   ///< another controller holds the plant (see kOtherControllerStates): stop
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
/// in control, it sends nothing and gives up (kRefused) only once that has persisted: at least
/// kOtherControllerStates such states over at least kOtherControllerNs, without a single state
/// naming this controller meanwhile (a state granting us resets it).
/// Repeats (the same seq again) answer but never count as the plant being alive. With a key,
/// the plant runs are ordered by their signed session_start: a state of an older run than one
/// already seen is a replay of a dead run (dropped, states_old_run), and a newer run's state
/// ends the binding to the current one at once (a restarted plant, newer_runs). Rows the scenario streams (reference_stream) follow the newest valid
/// reference_t given to HandleReference(), rate-limited, held when the stream goes stale. With a
/// key, states without the right tag are dropped and counted (commands are signed by the
/// ControllerIo). After `duration` it commands a hold (kFinished).
///
/// Every method but the constructor and the summary ones is noexcept and allocates nothing.
class ControllerNode {
 public:
  /// Capacity of the buffer a received message is copied to for its tag (= kMaxMessageBytes).
  static constexpr int kVerifyBytes = 2048;
  /// States naming another controller, with none naming this one, before this one gives up...
  static constexpr int kOtherControllerStates = 50;
  /// ... over at least this long (ns of the controller's clock; the plant's watchdog is 50 ms).
  static constexpr int64_t kOtherControllerNs = 100000000;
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
  /// `arrival_ns`: when it arrived (the io's clock; the kernel's receive time, so that states
  /// read together after a stall of this process are judged by when each came); -1: now.
  void HandleState(const void* data, uint32_t size, int64_t arrival_ns = -1) noexcept;
  /// Receive: one state a driver adapter made from its arm's own message (controller/drivers/:
  /// no wire encoding, no tag); the same checks from CheckState on.
  void HandleDecodedState(const augtask_msgs::joint_state_t& st) noexcept;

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
  /// @return false if an output could not be written (the message is printed).
  bool WriteSummary();
  /// At exit of a finished run: 4 if it exceeded a bound of the scenario's `bounds` (each
  /// printed, BoundsExitCode in analysis/scenario_bounds.h, as augtask-report judges), else 0.
  int BoundsExitCode() const;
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
  void AcceptIncoming(int64_t arrival_ns) noexcept;
  void PrintProgress(long second) noexcept;
  void Initialise(const augtask_msgs::joint_state_t& st) noexcept;
  bool OrderRuns(const augtask_msgs::joint_state_t& st) noexcept;
  void CountController(int64_t id, int64_t now_ns) noexcept;
  void FillCommandHeader(const augtask_msgs::joint_state_t& st) noexcept;
  void SendHold(const augtask_msgs::joint_state_t& st) noexcept;
  void TickAndPublish(const augtask_msgs::joint_state_t& st, long k) noexcept;
  bool WriteCsv();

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
  int other_controller_states_ = 0;           ///< states naming another, none naming us since
  int64_t other_controller_since_ns_ = 0;     ///< when the first of those arrived
  int64_t newest_run_start_ = 0;              ///< key set: newest signed session_start seen
  int64_t bound_run_start_ = 0;               ///< the bound run's session_start
  bool other_run_seen_ = false;               ///< another run's state came while bound
  bool lost_run_contested_ = false;           ///< ... before the binding was lost to silence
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
  int64_t last_bound_state_ns_ = 0;    ///< when the bound run's newest state was read
  int64_t last_bound_arrival_ns_ = 0;  ///< when it arrived (judging the states read with it)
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
