#pragma once

#include <augtask_msgs/controller_status_t.hpp>
#include <augtask_msgs/joint_state_t.hpp>
#include <vector>

#include "render/scene_renderer.h"

namespace augtask {

/// A checked joint state: sim time and positions.
struct StateSample {
  int64_t utime_sim = 0;  ///< µs
  std::vector<double> q;  ///< rad or m, size n
};

/// The controller's status fields the renderer shows.
struct StatusSample {
  bool valid = false;
  int64_t utime_sim = 0;  ///< µs, of the state the tick ran on
  double sigma_hat = 0.0;
  double lambda = 0.0;
  double w = 0.0;
  int status = 0;
  std::vector<double> x_desired;  ///< per task row
};

/// Decodes and checks a joint_state_t: it must decode, have num_joints == n, a non-negative
/// sim time and finite positions. Returns false (sample untouched) otherwise. An
/// lcmt_iiwa_status (driver drake_iiwa: IIWA_STATUS) is taken too, its utime as the sim time.
bool DecodeState(const void* data, int size, int num_joints, StateSample* sample);

/// Decodes and checks a controller_status_t: it must decode, have 1 ≤ num_rows ≤ 16 and
/// finite σ̂, λ, w and x_desired. Returns false (sample untouched) otherwise.
bool DecodeStatus(const void* data, int size, StatusSample* sample);

/// The frame input of a state with the newest status (status may be invalid: no overlay values).
FrameInput MakeFrameInput(const StateSample& state, const StatusSample& status);

}  // namespace augtask
