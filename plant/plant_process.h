#pragma once

#include "config/scenario.h"
#include "plant/plant_node.h"

namespace augtask {

/// Runs the plant process: a PlantNode on LCM and CLOCK_MONOTONIC (plant_node.h has the rules).
/// Every period (absolute CLOCK_MONOTONIC deadlines in realtime; after the answering command in
/// lockstep) the node applies the newest valid command, steps MuJoCo by one period and
/// publishes joint_state_t; plant_status_t at 1 Hz. SIGINT/SIGTERM end the run.
/// @return the process exit code: 0 done, 1 set-up error, 2 lockstep timeout, 128 + signal when
/// interrupted before the end of a finite run.
int RunPlant(const Scenario& scenario, const PlantOptions& options);

}  // namespace augtask
