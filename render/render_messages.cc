#include "render/render_messages.h"

#include <cmath>

#include <drake/lcmt_iiwa_status.hpp>

#include "transport/iiwa_messages.h"

namespace augtask {
namespace {

// An IIWA_STATUS (driver drake_iiwa, docs/real-arm.md): its utime and measured positions.
bool DecodeIiwaState(const void* data, int size, int num_joints, StateSample* sample) {
  drake::lcmt_iiwa_status msg;
  if (size < 0 || !DecodeIiwa(data, static_cast<uint32_t>(size), num_joints, &msg)) return false;
  if (msg.utime < 0) return false;
  for (int j = 0; j < num_joints; ++j) {
    if (!std::isfinite(msg.joint_position_measured[j])) return false;
  }
  sample->utime_sim = msg.utime;
  sample->q.assign(msg.joint_position_measured.begin(), msg.joint_position_measured.end());
  return true;
}

}  // namespace

bool DecodeState(const void* data, int size, int num_joints, StateSample* sample) {
  augtask_msgs::joint_state_t msg;
  if (msg.decode(data, 0, size) != size) return DecodeIiwaState(data, size, num_joints, sample);
  if (msg.num_joints != num_joints || num_joints < 1 || num_joints > 16) return false;
  if (msg.utime_sim < 0) return false;
  for (int j = 0; j < num_joints; ++j) {
    if (!std::isfinite(msg.position[j])) return false;
  }
  sample->utime_sim = msg.utime_sim;
  sample->q.assign(msg.position, msg.position + num_joints);
  return true;
}

bool DecodeStatus(const void* data, int size, StatusSample* sample) {
  augtask_msgs::controller_status_t msg;
  if (msg.decode(data, 0, size) != size) return false;
  if (msg.num_rows < 1 || msg.num_rows > 16) return false;
  if (!std::isfinite(msg.sigma_hat) || !std::isfinite(msg.damping) || !std::isfinite(msg.w)) {
    return false;
  }
  for (int i = 0; i < msg.num_rows; ++i) {
    if (!std::isfinite(msg.x_desired[i])) return false;
  }
  sample->valid = true;
  sample->utime_sim = msg.utime_sim;
  sample->sigma_hat = msg.sigma_hat;
  sample->lambda = msg.damping;
  sample->w = msg.w;
  sample->status = msg.status;
  sample->x_desired.assign(msg.x_desired, msg.x_desired + msg.num_rows);
  return true;
}

FrameInput MakeFrameInput(const StateSample& state, const StatusSample& status) {
  FrameInput in;
  in.t = 1e-6 * static_cast<double>(state.utime_sim);
  in.q = state.q;
  in.has_status = status.valid;
  if (status.valid) {
    in.sigma_hat = status.sigma_hat;
    in.lambda = status.lambda;
    in.w = status.w;
    in.status = status.status;
    in.x_desired = status.x_desired;
  }
  return in;
}

}  // namespace augtask
