#pragma once

#include <string>

#include "config/scenario.h"
#include "transport/rt_setup.h"

namespace augtask {

/// Options of one controller run (the binary's flags; defaults from the scenario).
struct ControllerOptions {
  std::string lcm_url;
  std::string channel_prefix;
  double duration = 0.0;        ///< s of reference time; then hold and exit. <= 0: forever
  double plant_silence = 0.5;   ///< s without a state before the plant counts as gone
  std::string summary_json;     ///< write the final summary here as JSON (optional)
  /// Write the run CSV of this controller's own ticks here at exit (optional): the same rows
  /// augtask-log2csv makes from a complete log (records are kept in storage reserved at start).
  std::string csv;
  std::string histograms_csv;   ///< write the tick compute-time histogram here (optional)
  /// Shared key file (32 bytes, not readable by other users) authenticating states and
  /// commands (docs/security.md); empty: no authentication.
  std::string auth_key_file;
  RtSettings rt;            ///< mlockall, SCHED_FIFO, CPU affinity (reported, never fatal)
  bool quiet = false;
};

/// Runs the controller: event-driven on joint_state_t. For each new state it runs one
/// fixed-time tick (AugmentedTaskSolver::Tick) and publishes joint_command_t at once (echoing
/// the state's seq and session id), then controller_status_t. It drains LCM's queue and acts on
/// the newest state; a repeated seq gets the cached command again (lockstep re-sends).
/// It binds to the first plant run (session id) it sees and initialises from its state. States
/// of another session are dropped while the bound plant is alive; once it has been silent for
/// `plant_silence` s the controller stops commanding and re-initialises from the next plant's
/// first state, so that nothing jumps. Within a session it follows the plant's seq as the
/// plant produces it (SeqFollower: older states and unconfirmed jumps ahead are dropped and
/// counted), and positions must be within the joint limits (+0.1). Every command carries the
/// controller id drawn at start; when the states name another controller as the one in
/// control, it sends nothing, says so and exits 3. With a key, states without the right tag
/// are dropped and counted, and commands are signed. After `duration` it commands a hold and
/// exits with a one-screen summary. Once per second it prints how the last second went.
/// @return the process exit code: 0 done, 1 set-up error, 3 another controller holds the plant.
int RunController(const Scenario& scenario, const ControllerOptions& options);

}  // namespace augtask
