#include "plant/joint_servo.h"

#include <algorithm>
#include <cmath>

namespace augtask {

JointServo::JointServo(mjModel* m, mjData* d, ServoMode mode, std::vector<int> qpos_adr,
                       std::vector<int> dof_adr, std::vector<double> kp, std::vector<double> kd,
                       std::vector<double> lower, std::vector<double> upper,
                       std::vector<double> vmax, double period)
    : m_(m),
      d_(d),
      mode_(mode),
      qpos_adr_(std::move(qpos_adr)),
      dof_adr_(std::move(dof_adr)),
      kp_(std::move(kp)),
      kd_(std::move(kd)),
      lower_(std::move(lower)),
      upper_(std::move(upper)),
      vmax_(std::move(vmax)),
      period_(period),
      target_q_(qpos_adr_.size(), 0.0),
      target_v_(qpos_adr_.size(), 0.0) {
  m_->opt.timestep = period;
}

void JointServo::SetPositions(const double* q) noexcept {
  for (int i = 0; i < num_joints(); ++i) {
    d_->qpos[qpos_adr_[i]] = q[i];
    d_->qvel[dof_adr_[i]] = 0.0;
    target_q_[i] = q[i];
    target_v_[i] = 0.0;
  }
  mj_forward(m_, d_);
}

void JointServo::SetTarget(const double* q_target, const double* v_ff) noexcept {
  if (braked_) {
    braked_ = false;
    if (soft_release_) ramp_tick_ = 0;
  }
  const bool ramping = ramp_tick_ < kSoftStartTicks;
  const double ramp_speed = kSoftStartAccel * (ramp_tick_ + 1) * period_;
  if (ramping) ++ramp_tick_;
  for (int i = 0; i < num_joints(); ++i) {
    // Position limits, then at most vmax·δt (ramped after a soft release) from the previous
    // target: no jumps.
    const double q = std::clamp(q_target[i], lower_[i], upper_[i]);
    const double speed = ramping ? std::min(vmax_[i], ramp_speed) : vmax_[i];
    const double step = speed * period_;
    target_q_[i] = std::clamp(q, target_q_[i] - step, target_q_[i] + step);
    target_v_[i] = std::clamp(v_ff[i], -speed, speed);
  }
}

void JointServo::SoftStart() noexcept {
  double speed = 0.0;
  for (int i = 0; i < num_joints(); ++i) speed = std::max(speed, std::abs(d_->qvel[dof_adr_[i]]));
  // The first ramped tick allows kSoftStartAccel · (ramp_tick_ + 1) · period: at least `speed`.
  const double ticks = std::ceil(speed / (kSoftStartAccel * period_)) - 1.0;
  ramp_tick_ = static_cast<int>(std::clamp(ticks, 0.0, static_cast<double>(kSoftStartTicks)));
}

void JointServo::Hold(bool soft_release) noexcept {
  soft_release_ = soft_release;
  for (int i = 0; i < num_joints(); ++i) {
    target_q_[i] = d_->qpos[qpos_adr_[i]];
    target_v_[i] = 0.0;
  }
  braked_ = true;
}

void JointServo::Step() noexcept {
  if (braked_ || mode_ == ServoMode::kIdeal) {
    // Kinematic: the joints are where the target says; MuJoCo's clock advances.
    for (int i = 0; i < num_joints(); ++i) {
      d_->qpos[qpos_adr_[i]] = target_q_[i];
      d_->qvel[dof_adr_[i]] = target_v_[i];
    }
    d_->time += period_;
    if (braked_ && mode_ == ServoMode::kPd) mj_forward(m_, d_);  // bias forces for the release
    return;
  }
  // Joint PD plus bias compensation (qfrc_bias of the current state, from the last step).
  for (int i = 0; i < num_joints(); ++i) {
    const int a = dof_adr_[i];
    d_->qfrc_applied[a] = kp_[i] * (target_q_[i] - d_->qpos[qpos_adr_[i]]) +
                          kd_[i] * (target_v_[i] - d_->qvel[a]) + d_->qfrc_bias[a];
  }
  mj_step(m_, d_);
}

void JointServo::GetState(double* q, double* v) const noexcept {
  for (int i = 0; i < num_joints(); ++i) {
    q[i] = d_->qpos[qpos_adr_[i]];
    v[i] = d_->qvel[dof_adr_[i]];
  }
}

}  // namespace augtask
