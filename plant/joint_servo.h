#pragma once

#include <vector>

#include <mujoco/mujoco.h>

#include "common/scenario.h"

namespace augtask {

/// Drives the arm's joints in MuJoCo towards a target (DESIGN.md "plant"):
///   - kIdeal: the joints take the (clamped) target exactly, q ← q_target, q̇ ← q̇_ff (the
///     paper's kinematic simulation; MuJoCo only advances time);
///   - kPd: τ = Kp (q_target − q) + Kd (q̇_ff − q̇) + c(q, q̇), the last term MuJoCo's bias
///     forces (gravity, Coriolis), through qfrc_applied; then mj_step at the period.
/// Targets are clamped to the URDF's position limits and rate-limited to its velocity limits.
/// Step() is noexcept and allocation-free.
class JointServo {
 public:
  /// @param qpos_adr, dof_adr  MuJoCo addresses of the chain's joints, in chain order.
  /// @param lower, upper, vmax limits per joint (rad, rad/s).
  JointServo(mjModel* m, mjData* d, ServoMode mode, std::vector<int> qpos_adr,
             std::vector<int> dof_adr, std::vector<double> kp, std::vector<double> kd,
             std::vector<double> lower, std::vector<double> upper, std::vector<double> vmax,
             double period);

  int num_joints() const { return static_cast<int>(qpos_adr_.size()); }

  /// Sets joint positions (and zero velocities) directly, e.g. the scenario's initial q; the
  /// target becomes that position.
  void SetPositions(const double* q) noexcept;

  /// New target from a validated command (size n): clamped to limits, rate-limited.
  void SetTarget(const double* q_target, const double* v_ff) noexcept;

  /// Hold with the brakes: the joints lock at their current position (velocity zero, whatever
  /// the servo) until the next SetTarget, which releases them from that position. With
  /// `soft_release`, for kSoftStartTicks ticks after that release the target's speed is limited
  /// to kSoftStartAccel · (time since release), so that a controller that resumes with a large
  /// first step (a constraint error, a fast reference) cannot jerk the arm. The very first
  /// engagement after start is not ramped (the paper's runs must be reproduced exactly).
  void Hold(bool soft_release = true) noexcept;

  /// Starts the soft start now, without braking: for the plant to call before the first target
  /// after a stretch of periods without one (missed deadlines), so that the controller's
  /// catching up with the reference that ran on meanwhile is ramped as after a hold. The ramp
  /// starts at the joints' present speed (the fastest joint's |q̇|), so a moving arm's
  /// feed-forward velocity is not cut to zero.
  void SoftStart() noexcept;

  /// Soft start after a release: ticks it lasts, and the speed ramp (rad/s², or m/s²).
  static constexpr int kSoftStartTicks = 500;
  static constexpr double kSoftStartAccel = 20.0;

  /// Advances the simulation by one period.
  void Step() noexcept;

  /// Current joint positions and velocities (size n) and sim time (s).
  void GetState(double* q, double* v) const noexcept;
  double time() const { return d_->time; }
  const double* target() const { return target_q_.data(); }

 private:
  mjModel* m_;
  mjData* d_;
  ServoMode mode_;
  std::vector<int> qpos_adr_, dof_adr_;
  std::vector<double> kp_, kd_, lower_, upper_, vmax_;
  double period_;
  std::vector<double> target_q_, target_v_;
  bool braked_ = false;
  bool soft_release_ = false;
  int ramp_tick_ = kSoftStartTicks;  // ticks since the last soft release (>= length: no ramp)
};

}  // namespace augtask
