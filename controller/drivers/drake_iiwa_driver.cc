#include "controller/drivers/drake_iiwa_driver.h"

#include <algorithm>
#include <cinttypes>
#include <cmath>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "transport/timing_stats.h"

namespace augtask {
namespace {

int64_t Monotonic() noexcept { return MonotonicNs(); }

}  // namespace

DrakeIiwaDriver::DrakeIiwaDriver(LcmBus& bus, const std::string& channel_prefix,
                                 const double* lower, const double* upper, double period,
                                 double stale, Clock clock)
    : bus_(bus),
      channels_(channel_prefix),
      publisher_(bus),
      clock_(clock != nullptr ? clock : &Monotonic),
      period_(period),
      stale_ns_(static_cast<int64_t>(stale * 1e9)),
      guard_ns_(static_cast<int64_t>(kGuard * 1e9)) {
  for (int i = 0; i < kJoints; ++i) {
    const double limit = (kDriverLimitsDeg[i] - kMarginDeg) * M_PI / 180.0;
    lo_[i] = std::max(lower[i], -limit);
    hi_[i] = std::min(upper[i], limit);
    if (!(lo_[i] < hi_[i])) {
      throw std::runtime_error("driver drake_iiwa: joint " + std::to_string(i + 1) +
                               ": the URDF's limits leave nothing inside the driver's");
    }
  }
  // Reserved once: decoding a 7-joint status (checked before) and encoding never allocate.
  for (auto* v : {&status_.joint_position_measured, &status_.joint_velocity_estimated,
                  &status_.joint_position_commanded, &status_.joint_position_ipo,
                  &status_.joint_torque_measured, &status_.joint_torque_commanded,
                  &status_.joint_torque_external}) {
    v->reserve(kJoints);
  }
  command_.num_joints = kJoints;
  command_.joint_position.assign(kJoints, 0.0);
  command_.num_torques = 0;
  state_.num_joints = kJoints;
}

void DrakeIiwaDriver::Attach(ControllerNode* node) {
  if (node->num_joints() != kJoints) {
    throw std::runtime_error("driver drake_iiwa: the iiwa has 7 joints, the scenario's chain " +
                             std::to_string(node->num_joints()));
  }
  if (node->auth().enabled()) {
    throw std::runtime_error(
        "driver drake_iiwa: lcmt_iiwa_status and lcmt_iiwa_command carry no tag: no --auth-key "
        "or lcm.auth_key_file with this driver");
  }
  node_ = node;
  // The newest status is all the node uses (the socket buffer keeps a few between drains).
  bus_.Subscribe(kStatusChannel, &DrakeIiwaDriver::OnStatus, this);
}

std::string DrakeIiwaDriver::Describe() const {
  return std::string("driver drake_iiwa (") + kStatusChannel + " in, " + kCommandChannel +
         " out, every " + std::to_string(std::lround(period_ * 1e3)) + " ms)";
}

void DrakeIiwaDriver::OnStatus(const lcm_recv_buf_t* rbuf, const char*, void* user) {
  static_cast<DrakeIiwaDriver*>(user)->HandleStatus(rbuf->data, rbuf->data_size);
}

void DrakeIiwaDriver::HandleStatus(const void* data, uint32_t size) noexcept {
  const int64_t now = clock_();
  ++statuses_;
  if (!DecodeIiwa(data, size, kJoints, &status_)) {
    ++rejected_;
    return;
  }
  // A new episode: the first status, or the first after a stale gap (the driver restarted).
  if (episode_start_ns_ < 0 || now - last_status_ns_ > stale_ns_) {
    if (episode_start_ns_ >= 0) {
      log_.Printf("augtask-controller: %s again after %.2f s: waiting %.2f s (the driver's "
                  "start guard), then re-initialising from the status",
                  kStatusChannel, (now - last_status_ns_) * 1e-9, kGuard);
    }
    episode_start_ns_ = now;
    passing_ = false;
    ++episodes_;
  }
  last_status_ns_ = now;
  if (!passing_) {
    if (now - episode_start_ns_ < guard_ns_ || status_.utime < 0) {
      ++in_guard_;
      return;
    }
    passing_ = true;
    utime0_ = status_.utime;
  }
  state_.utime_sim = status_.utime;
  state_.utime_wall = now / 1000;
  state_.seq = std::llround(static_cast<double>(status_.utime - utime0_) * 1e-6 / period_);
  state_.session_id = episodes_;
  state_.holding = 0;
  state_.controller_id = 0;
  for (int i = 0; i < kJoints; ++i) {
    state_.position[i] = status_.joint_position_measured[i];
    state_.velocity[i] = status_.joint_velocity_estimated[i];
  }
  node_->HandleDecodedState(state_);
}

void DrakeIiwaDriver::PublishCommand(const augtask_msgs::joint_command_t& msg) noexcept {
  command_.utime = msg.utime_sim_answered;  // echoes the status answered
  bool limited = false;
  for (int i = 0; i < kJoints; ++i) {
    const double q = std::clamp(msg.position[i], lo_[i], hi_[i]);
    limited = limited || q != msg.position[i];
    command_.joint_position[i] = q;
  }
  if (limited) ++limited_;
  if (bus_.Publish(command_channel_, command_, buffer_, kMaxMessageBytes)) ++commands_;
}

void DrakeIiwaDriver::PublishStatus(const augtask_msgs::controller_status_t& msg) noexcept {
  publisher_.Unsigned(channels_.controller_status, msg);
}

void DrakeIiwaDriver::AddToSummary(nlohmann::ordered_json* summary) const {
  nlohmann::ordered_json& j = *summary;
  j["driver"] = "drake_iiwa";
  j["iiwa_statuses"] = statuses_;
  j["iiwa_statuses_rejected"] = rejected_;
  j["iiwa_statuses_in_guard"] = in_guard_;
  j["iiwa_commands"] = commands_;
  j["iiwa_commands_limited"] = limited_;
  j["iiwa_episodes"] = episodes_;
}

}  // namespace augtask
