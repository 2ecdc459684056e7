#pragma once

#include "config/scenario.h"
#include "controller/controller_node.h"

namespace augtask {

/// Runs the controller process: a ControllerNode on LCM and CLOCK_MONOTONIC, event-driven on
/// joint_state_t (controller_node.h has the rules). It drains LCM's queue and acts on the newest
/// state. When the states name another controller as the one in control, it sends nothing,
/// says so and exits 3. After `duration` it commands a hold and exits with a one-screen
/// summary. Once per second it prints how the last second went. SIGINT/SIGTERM end the run.
/// @return the process exit code: 0 done, 1 set-up error or an output not written, 3 another
/// controller holds the plant, 4 no plant for plant_timeout s in a finite run,
/// 128 + signal when interrupted before the end of a finite run.
int RunController(const Scenario& scenario, const ControllerOptions& options);

}  // namespace augtask
