#include "plant/joint_servo.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace augtask {
namespace {

ServoConfig IdealOrPdConfig(ServoMode mode, std::vector<int> qpos_adr, std::vector<int> dof_adr,
                            std::vector<double> kp, std::vector<double> kd,
                            const std::vector<double>& lower, const std::vector<double>& upper,
                            const std::vector<double>& vmax, double period) {
  ServoConfig c;
  c.mode = mode;
  c.qpos_adr = std::move(qpos_adr);
  c.dof_adr = std::move(dof_adr);
  c.kp = std::move(kp);
  c.kd = std::move(kd);
  constexpr double kInf = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < c.qpos_adr.size(); ++i) {
    c.limits.push_back({lower.at(i), upper.at(i), vmax.at(i), kInf, kInf});
    c.effort.push_back(kInf);
  }
  c.period = period;
  return c;
}

}  // namespace

JointServo::JointServo(mjModel* m, mjData* d, ServoMode mode, std::vector<int> qpos_adr,
                       std::vector<int> dof_adr, std::vector<double> kp, std::vector<double> kd,
                       std::vector<double> lower, std::vector<double> upper,
                       std::vector<double> vmax, double period)
    : JointServo(m, d,
                 IdealOrPdConfig(mode, std::move(qpos_adr), std::move(dof_adr), std::move(kp),
                                 std::move(kd), lower, upper, vmax, period)) {}

JointServo::JointServo(mjModel* m, mjData* d, ServoConfig config)
    : m_(m),
      d_(d),
      c_(std::move(config)),
      limiter_(c_.limits, c_.period),
      substep_(c_.period / std::max(1, c_.substeps)),
      target_q_(c_.qpos_adr.size(), 0.0),
      target_v_(c_.qpos_adr.size(), 0.0),
      target_a_(c_.qpos_adr.size(), 0.0),
      torque_(c_.qpos_adr.size(), 0.0),
      previous_v_(c_.qpos_adr.size(), 0.0),
      acc_(m->nv, 0.0),
      force_(m->nv, 0.0),
      saved_qpos_(m->nq, 0.0),
      saved_qvel_(m->nv, 0.0),
      saturated_steps_(c_.qpos_adr.size(), 0),
      saturated_now_(c_.qpos_adr.size(), 0) {
  const std::size_t n = c_.qpos_adr.size();
  if (c_.dof_adr.size() != n || c_.kp.size() != n || c_.kd.size() != n || c_.limits.size() != n ||
      c_.effort.size() != n) {
    throw std::invalid_argument("JointServo: one address, gain, limit and effort per joint");
  }
  if (c_.substeps < 1) throw std::invalid_argument("JointServo: substeps must be >= 1");
  // The ideal servo never calls mj_step; the period is MuJoCo's step for it as before.
  m_->opt.timestep = c_.mode == ServoMode::kIdeal ? c_.period : substep_;
}

void JointServo::SetPositions(const double* q) noexcept {
  for (int i = 0; i < num_joints(); ++i) {
    d_->qpos[c_.qpos_adr[i]] = q[i];
    d_->qvel[c_.dof_adr[i]] = 0.0;
    target_q_[i] = q[i];
    target_v_[i] = 0.0;
    target_a_[i] = 0.0;
  }
  limiter_.Reset(target_q_.data());
  mj_forward(m_, d_);
  for (int w = 0; w < mjNWARNING; ++w) seen_warnings_[w] = d_->warning[w].number;
}

void JointServo::SetTarget(const double* q_target, const double* v_ff) noexcept {
  if (faulted_) return;
  if (braked_) {
    braked_ = false;
    if (soft_release_) ramp_tick_ = 0;
  }
  const bool ramping = ramp_tick_ < kSoftStartTicks;
  const double ramp_speed = kSoftStartAccel * (ramp_tick_ + 1) * c_.period;
  if (ramping) ++ramp_tick_;
  // At most vmax·δt (ramped after a soft release) from the previous target: no jumps; then the
  // acceleration and jerk limits (CommandLimiter).
  const double cap = ramping ? ramp_speed : std::numeric_limits<double>::infinity();
  for (int i = 0; i < num_joints(); ++i) previous_v_[i] = target_v_[i];
  limiter_.Apply(q_target, v_ff, cap, target_q_.data(), target_v_.data());
  for (int i = 0; i < num_joints(); ++i) target_a_[i] = (target_v_[i] - previous_v_[i]) / c_.period;
}

void JointServo::SoftStart() noexcept {
  double speed = 0.0;
  for (int i = 0; i < num_joints(); ++i) {
    speed = std::max(speed, std::abs(d_->qvel[c_.dof_adr[i]]));
  }
  // The first ramped tick allows kSoftStartAccel · (ramp_tick_ + 1) · period: at least `speed`.
  const double ticks = std::ceil(speed / (kSoftStartAccel * c_.period)) - 1.0;
  ramp_tick_ = static_cast<int>(std::clamp(ticks, 0.0, static_cast<double>(kSoftStartTicks)));
}

void JointServo::Hold(bool soft_release) noexcept {
  soft_release_ = soft_release;
  for (int i = 0; i < num_joints(); ++i) {
    target_q_[i] = d_->qpos[c_.qpos_adr[i]];
    target_v_[i] = 0.0;
    target_a_[i] = 0.0;
  }
  limiter_.Reset(target_q_.data());
  braked_ = true;
}

void JointServo::ComputeTorque(double s) noexcept {
  const int n = num_joints();
  if (c_.mode == ServoMode::kPd) {
    for (int i = 0; i < n; ++i) {
      const int a = c_.dof_adr[i];
      force_[a] = c_.kp[i] * (target_q_[i] - d_->qpos[c_.qpos_adr[i]]) +
                  c_.kd[i] * (target_v_[i] - d_->qvel[a]) + d_->qfrc_bias[a];
    }
  } else {
    // q̈_cmd = q̈_d + Kd (q̇_d − q̇) + Kp (q_d(s) − q); τ = M q̈_cmd + c − passive.
    for (int i = 0; i < n; ++i) {
      const int a = c_.dof_adr[i];
      const double q_d = target_q_[i] - target_v_[i] * (c_.period - s);
      acc_[a] = target_a_[i] + c_.kd[i] * (target_v_[i] - d_->qvel[a]) +
                c_.kp[i] * (q_d - d_->qpos[c_.qpos_adr[i]]);
    }
    mj_mulM(m_, d_, force_.data(), acc_.data());
    for (int i = 0; i < n; ++i) {
      const int a = c_.dof_adr[i];
      force_[a] += d_->qfrc_bias[a] - d_->qfrc_passive[a];
    }
  }
  // Each joint's torque is clipped to its effort, as each joint's amplifier would (docs/plant.md
  // on why not a common scaling of the acceleration).
  for (int i = 0; i < n; ++i) {
    const int a = c_.dof_adr[i];
    const double tau = std::clamp(force_[a], -c_.effort[i], c_.effort[i]);
    if (tau != force_[a]) saturated_now_[i] = 1;
    torque_[i] = tau;
    d_->qfrc_applied[a] = tau;
  }
}

bool JointServo::CheckWarnings() noexcept {
  bool fresh = false;
  for (int w = 0; w < mjNWARNING; ++w) {
    const int number = d_->warning[w].number;
    if (number != seen_warnings_[w]) {
      warnings_ += std::max(1, number - seen_warnings_[w]);
      if (!fresh && !faulted_) {
        fault_warning_ = w;
        fault_info_ = d_->warning[w].lastinfo;
      }
      fresh = true;
      seen_warnings_[w] = number;
    }
  }
  return fresh;
}

void JointServo::Step() noexcept {
  if (braked_ || c_.mode == ServoMode::kIdeal) {
    // Kinematic: the joints are where the target says; MuJoCo's clock advances.
    for (int i = 0; i < num_joints(); ++i) {
      d_->qpos[c_.qpos_adr[i]] = target_q_[i];
      d_->qvel[c_.dof_adr[i]] = target_v_[i];
    }
    d_->time += c_.period;
    if (braked_ && c_.mode != ServoMode::kIdeal) mj_forward(m_, d_);  // forces for the release
    return;
  }
  // The state at the start of the period, to go back to if MuJoCo reports a warning.
  const double start_time = d_->time;
  for (int i = 0; i < m_->nq; ++i) saved_qpos_[i] = d_->qpos[i];
  for (int i = 0; i < m_->nv; ++i) saved_qvel_[i] = d_->qvel[i];
  for (int i = 0; i < num_joints(); ++i) saturated_now_[i] = 0;
  bool warned = false;
  for (int k = 0; k < c_.substeps && !warned; ++k) {
    mj_step1(m_, d_);  // positions and velocities: M, bias and passive forces of this state
    ComputeTorque(k * substep_);
    mj_step2(m_, d_);
    warned = CheckWarnings();
  }
  bool any = false;
  for (int i = 0; i < num_joints(); ++i) {
    if (saturated_now_[i]) {
      ++saturated_steps_[i];
      any = true;
    }
  }
  if (any) ++saturated_steps_any_;
  if (warned) {
    // The simulation failed (MuJoCo may have reset it to qpos0): back to the last good state,
    // brakes on for good.
    for (int i = 0; i < m_->nq; ++i) d_->qpos[i] = saved_qpos_[i];
    for (int i = 0; i < m_->nv; ++i) d_->qvel[i] = 0.0;
    for (int i = 0; i < m_->nv; ++i) d_->qfrc_applied[i] = 0.0;
    d_->time = start_time + c_.period;
    faulted_ = true;
    fault_time_ = start_time;
    Hold(false);
    mj_forward(m_, d_);
    for (int w = 0; w < mjNWARNING; ++w) seen_warnings_[w] = d_->warning[w].number;
  }
}

void JointServo::GetState(double* q, double* v) const noexcept {
  for (int i = 0; i < num_joints(); ++i) {
    q[i] = d_->qpos[c_.qpos_adr[i]];
    v[i] = d_->qvel[c_.dof_adr[i]];
  }
}

}  // namespace augtask
