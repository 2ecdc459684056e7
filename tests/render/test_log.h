#pragma once

#include <string>

#include "config/scenario.h"

namespace augtask {

/// Parameters of a synthetic run log (what a plant + controller would have logged).
struct TestLogSpec {
  std::string channel_prefix = "augtask/";
  double duration = 1.0;    ///< s of sim time; states at t = 0, 1 ms, ..., < duration
  double amplitude = 0.6;   ///< rad, of each joint's sinusoid about the initial q
  double frequency = 0.5;   ///< Hz
  bool with_status = true;  ///< also write one controller_status_t after each state
};

/// Joint positions of the synthetic run at sim time t (s): q0_j + A sin(2π f t + 0.9 j).
std::vector<double> TestLogQ(const Scenario& scenario, const TestLogSpec& spec, double t);

/// Writes an LCM log (lcm::LogFile, mode "w") with joint_state_t events on `<prefix>state` at
/// 1 kHz of sim time, and (with_status) controller_status_t events on
/// `<prefix>controller_status` whose x_desired rows are the actual task values of the
/// position rows offset by 5 cm in y. Event timestamps are the sim times.
/// @throws std::runtime_error naming the path if it cannot be written.
void WriteTestLog(const Scenario& scenario, const TestLogSpec& spec, const std::string& path);

}  // namespace augtask
