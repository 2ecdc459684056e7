#pragma once

#include <string>

#include "config/scenario.h"

namespace augtask {

/// The loaded (validated, defaults filled in) scenario as JSON, keyed like the YAML file:
/// name, description, claims, robot {urdf (absolute or relative to the working directory),
/// base_link, tip_link}, initial_q (rad or m), tasks [{component, priority, joint (0-based or
/// -1), gain, reference {type, start (null: the initial value), velocity, amplitude, period,
/// phase, offset, times, values}}], solver {epsilon, lambda_max, w_min, period, estimator_sweeps},
/// duration, timing, plant {servo, kp, kd, armature, watchdog, lockstep_timeout},
/// lcm {url, channel_prefix}, render {camera {lookat, distance, azimuth, elevation} or null}.
/// Scripts read this (augtask-scenario --json), never the YAML. Not for the real-time path.
std::string ScenarioToJson(const Scenario& s);

}  // namespace augtask
