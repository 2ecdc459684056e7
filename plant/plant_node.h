#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "config/loop_options.h"
#include "config/scenario.h"
#include "core/kinematic_chain.h"
#include "sim/mujoco_model.h"
#include "transport/deadline_book.h"
#include "transport/loop_log.h"
#include "transport/message_auth.h"
#include "transport/messages.h"
#include "transport/rt_setup.h"
#include "transport/timing_stats.h"

namespace augtask {

class JointServo;

/// Options of one plant run (the binary's flags; defaults from the scenario). The loop
/// options' duration is s of sim time (<= 0: until SIGINT/SIGTERM); the histograms are the
/// period, wake-up and round-trip times.
struct PlantOptions : LoopOptions {
  TimingMode timing = TimingMode::kLockstep;
  /// s of plant time (ticks x period) without a valid command before holding
  double watchdog = 0.05;
  double lockstep_timeout = 2.0;  ///< s to wait for each command in lockstep (10× for the first)
};

/// What a PlantNode needs from outside: a clock and a way to send its messages. The process
/// gives it CLOCK_MONOTONIC and LCM (encode, sign with the key, publish: plant_process.cc); a
/// test gives it a clock it moves by hand and a recorder. Called on the real-time path: every
/// implementation must be noexcept and allocation-free.
class PlantIo {
 public:
  virtual ~PlantIo() = default;
  /// Now, ns of CLOCK_MONOTONIC (or of the test's clock).
  virtual int64_t NowNs() noexcept = 0;
  /// Sends one joint_state_t (the state of tick msg.seq).
  virtual void PublishState(const augtask_msgs::joint_state_t& msg) noexcept = 0;
  /// Sends one plant_status_t.
  virtual void PublishStatus(const augtask_msgs::plant_status_t& msg) noexcept = 0;
};

/// The plant's counters, as the summary JSON and plant_status_t report them: the deadline
/// counters (transport/deadline_book.h: on time, misses, skipped, in a stall, episodes, holding)
/// and the plant's own.
struct PlantCounters : DeadlineCounters {
  int64_t late = 0;      ///< valid commands answering an older state than the newest published
  int64_t rejected = 0;  ///< invalid commands, all reasons
  int64_t rejected_by[kNumRejectReasons] = {};  ///< invalid commands by Reject reason
  int64_t grants = 0;                           ///< times control was granted
  int64_t watchdog_trips = 0;       ///< holds after watchdog_ticks without a valid command
  int64_t watchdog_trips_late = 0;  ///< trips while late answers kept coming (alive, too slow)
  int64_t soft_starts = 0;          ///< soft starts after a gap of >= kSoftStartGap states
};

/// The plant: the clock master (DESIGN.md), without its transport and its clock, so that its
/// rules can be unit-tested. The process loop (plant_process.cc) calls, per tick k:
/// PublishState(); then it hands every received command to HandleCommand() until the deadline
/// (realtime; NoteWakeUp() when it wakes) or until answered() (lockstep); then Step(), which
/// applies the newest valid command and steps MuJoCo by one period; then Advance() to k + 1.
///
/// The rules: a command for state k not received before tick k+1 is a deadline miss (the last
/// target is held); once watchdog / period states in a row went without a valid answer in time
/// (plant time, so a stall of the plant itself is not blamed on the controller; a late answer
/// counts as none, but the trip is counted apart as one after late answers) the arm holds its
/// position and the state says so; a fresh command resumes it (targets are rate-limited, and a
/// command after kSoftStartGap or more states gets the servo's soft start, so no jump).
/// Commands must echo this run's random session id (a stranger's commands are rejected).
/// One controller at a time: the first valid command's controller id is granted control and
/// published in every state; other ids' commands are rejected and counted. Control is released
/// only when the watchdog trips (the controller went silent, the arm is held). With a key,
/// states are signed (by the PlantIo) and commands without the right tag are dropped and counted.
///
/// Every method but the constructor and the summary ones is noexcept and allocates nothing.
class PlantNode {
 public:
  /// Capacity of the buffer a received message is copied to for its tag (= kMaxMessageBytes).
  static constexpr int kVerifyBytes = 2048;
  /// A gap of this many states or more between applied commands (9 or more missed deadlines in
  /// a row) gives the next command the servo's soft start (see plant_node.cc).
  static constexpr int64_t kSoftStartGap = 10;
  /// Commands further than this beyond a joint limit are rejected; closer ones are clamped.
  static constexpr double kLimitMargin = 0.1;  // rad or m

  /// Loads the chain and the MuJoCo model, reads the key file, draws the session id.
  /// `scenario` and `io` must outlive the node.
  /// @throws std::runtime_error naming the file on a bad URDF, model or key file.
  PlantNode(const Scenario& scenario, const PlantOptions& options, PlantIo* io);
  ~PlantNode();
  PlantNode(const PlantNode&) = delete;
  PlantNode& operator=(const PlantNode&) = delete;

  /// Receive: one joint_command_t as it came off the wire (encoded; signed with a key).
  /// Checks it (decode, tag, CheckCommand) and keeps the newest valid one for Step().
  void HandleCommand(const void* data, uint32_t size) noexcept;

  /// Publishes joint_state_t of the current tick seq() (again, for a lockstep re-send).
  void PublishState() noexcept;

  /// Realtime: the loop woke at `wake_ns` for the deadline `deadline_ns`; `previous_wake_ns` is
  /// its wake-up before. Records the period and wake-up latency and whether this tick is in a
  /// stall (woken more than half a period late). Returns the whole periods overslept (counted
  /// as skipped; the loop moves its deadline on by as many, never bursting to catch up).
  int64_t NoteWakeUp(int64_t deadline_ns, int64_t wake_ns, int64_t previous_wake_ns) noexcept;

  /// Ends the tick: applies the newest valid command (soft start after a gap), counts the tick
  /// (on time, miss, holding), runs the watchdog (realtime) and steps the simulation.
  void Step() noexcept;
  /// Moves on to tick seq() + 1 (after Step(); a status published between the two reports
  /// the tick just stepped, as plant_status_t always has).
  void Advance() noexcept { ++seq_; }

  /// Publishes plant_status_t (the counters so far).
  void PublishStatus() noexcept;

  /// Off the real-time path, at exit: the summary JSON (one line), printed (unless quiet) and
  /// written to options.summary_json; the histograms CSV. `exit_code` is reported in it.
  /// @return false if an output could not be written (the message is printed).
  bool WriteSummary(int exit_code);
  /// The summary JSON of the run so far, one line (every key the summaries have had).
  std::string SummaryJson(int exit_code) const;
  /// Prints what the loop log holds (off the real-time path).
  void FlushLog() noexcept { log_.Flush(); }

  /// The real-time set-up, reported in the summary and the status.
  void set_rt_report(const RtReport& rt) { rt_ = rt; }
  const RtReport& rt_report() const { return rt_; }

  int64_t seq() const noexcept { return seq_; }         ///< the current tick (state) number
  bool answered() const noexcept { return answered_; }  ///< the current state got its command
  bool holding() const noexcept { return holding_; }
  int64_t session_id() const noexcept { return session_id_; }
  int64_t granted_controller_id() const noexcept { return granted_id_; }
  int64_t watchdog_ticks() const noexcept { return watchdog_ticks_; }
  int64_t period_ns() const noexcept { return period_ns_; }
  int num_joints() const noexcept { return n_; }
  const PlantCounters& counters() const noexcept { return c_; }
  const JointServo& servo() const noexcept { return *servo_; }
  const MessageAuth& auth() const noexcept { return auth_; }
  const PlantOptions& options() const noexcept { return o_; }

 private:
  void CheckSimulation() noexcept;
  void Grant(int64_t controller_id) noexcept;
  void FillStatus() noexcept;

  const Scenario& s_;
  PlantOptions o_;
  PlantIo* io_;
  LoopLog log_;  ///< the loop's messages (watchdog, resume), printed off the loop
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
  int64_t session_start_us_ = 0;  ///< CLOCK_REALTIME at start (µs), in every state
  MessageAuth auth_;        ///< the shared key, or none
  int64_t granted_id_ = 0;  ///< controller in control (the states say so), 0 = none
  uint8_t verify_buffer_[kVerifyBytes] = {};  ///< a command copied to check its tag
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

  PlantCounters c_;
  int64_t last_late_arrival_seq_;  ///< seq_ when a fresh late answer last arrived
  RtReport rt_;
  DeadlineBook book_;      ///< wake-ups, periods, round trips and the deadline counters (in c_)
  LatencyHistogram step_;  ///< Step(): applying the command and stepping MuJoCo, per tick
};

}  // namespace augtask
