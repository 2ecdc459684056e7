#pragma once

#include <string>

#include "config/scenario.h"
#include "transport/rt_setup.h"

namespace augtask {

/// Options of one plant run (the binary's flags; defaults from the scenario).
struct PlantOptions {
  TimingMode timing = TimingMode::kLockstep;
  std::string lcm_url;
  std::string channel_prefix;
  double duration = 0.0;   ///< s of sim time to run; <= 0: until SIGINT/SIGTERM
  double watchdog = 0.05;  ///< s of plant time (ticks x period) without a valid command before holding
  double lockstep_timeout = 2.0;  ///< s to wait for each command in lockstep (10× for the first)
  std::string summary_json;       ///< write the final counters here as JSON (optional)
  std::string histograms_csv;     ///< write the period, wake-up and round-trip histograms here
  /// Shared key file (32 bytes, not readable by other users) authenticating states and
  /// commands (docs/security.md); empty: no authentication.
  std::string auth_key_file;
  RtSettings rt;            ///< mlockall, SCHED_FIFO, CPU affinity (reported, never fatal)
  bool quiet = false;
};

/// Runs the plant: the clock master (DESIGN.md). Every period (absolute CLOCK_MONOTONIC
/// deadlines in realtime; after the answering command in lockstep) it applies the newest valid
/// command, steps MuJoCo by one period and publishes joint_state_t; plant_status_t at 1 Hz.
/// A command for state k not received before tick k+1 is a deadline miss (the last target is
/// held); once watchdog / period states in a row went without a valid answer in time (plant
/// time, so a stall of the plant itself is not blamed on the controller; a late answer counts as
/// none, but the trip is counted apart as one after late answers) the arm holds its position and
/// the state says so; a fresh command resumes it (targets are rate-limited, so no jump).
/// Commands must echo this run's random session id (a stranger's commands are rejected).
/// One controller at a time: the first valid command's controller id is granted control and
/// published in every state; other ids' commands are rejected and counted. Control is released
/// only when the watchdog trips (the controller went silent, the arm is held).
/// With a key, states are signed and commands without the right tag are dropped and counted.
/// @return the process exit code: 0 done, 1 set-up error, 2 lockstep timeout.
int RunPlant(const Scenario& scenario, const PlantOptions& options);

}  // namespace augtask
