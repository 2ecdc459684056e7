#pragma once

#include <mujoco/mujoco.h>

#include <cstdint>
#include <vector>

#include "config/scenario.h"
#include "plant/command_limiter.h"

namespace augtask {

/// How a JointServo is set up (see JointServo).
struct ServoConfig {
  ServoMode mode = ServoMode::kIdeal;
  std::vector<int> qpos_adr, dof_adr;  ///< MuJoCo addresses of the chain's joints, chain order
  /// kPd: N·m/rad and N·m·s/rad. kComputedTorque: 1/s² and 1/s (Kp = ω², Kd = 2ω, ω = 2π·f
  /// for a bandwidth f in Hz: critically damped error dynamics ë + Kd ė + Kp e = 0).
  std::vector<double> kp, kd;
  std::vector<JointCommandLimits> limits;  ///< per joint, applied to every target
  std::vector<double> effort;              ///< N·m (or N) per joint; +infinity: none
  double period = 0.001;                   ///< s per Step()
  int substeps = 1;                        ///< MuJoCo steps per Step() (physics servos)
};

/// Drives the arm's joints in MuJoCo towards a target (DESIGN.md "plant"):
///   - kIdeal: the joints take the (limited) target exactly, q ← q_target, q̇ ← q̇_ff (the
///     paper's kinematic simulation; MuJoCo only advances time);
///   - kPd: τ = Kp (q_d − q) + Kd (q̇_d − q̇) + c(q, q̇), the last term MuJoCo's bias forces
///     (gravity, Coriolis);
///   - kComputedTorque: τ = M(q) (q̈_d + Kd (q̇_d − q̇) + Kp (q_d − q)) + c(q, q̇) − passive, the
///     arm's inverse dynamics from the MuJoCo model (equal to mj_inverse's qfrc_inverse for that
///     acceleration away from joint-limit constraints).
/// Physics servos apply τ through qfrc_applied, clipped to the joint's effort (counted), and
/// take `substeps` MuJoCo steps of period/substeps per Step(); M, c and the passive forces are
/// those of each substep's state (mj_step1, then the torque, then mj_step2). The desired motion
/// over one period: q̇_d = the target's feed-forward velocity v, q_d(s) = q_target − v (δt − s) at
/// time s into the period (the line that ends at the target), q̈_d = the change of v from the
/// previous target over δt.
/// Every target goes through a CommandLimiter (position, velocity, acceleration, jerk).
/// After every MuJoCo step the servo reads d->warning[]: any new warning (instability,
/// mjWARN_BADQACC, after which MuJoCo resets the arm to qpos0; a full contact buffer, ...) puts
/// the arm back to its state at the start of the period and latches the brakes (faulted()):
/// the simulation can no longer be trusted and never moves again in this run.
/// All member functions but the constructor are noexcept and allocation-free.
class JointServo {
 public:
  /// @throws std::invalid_argument when the sizes do not match or substeps < 1.
  JointServo(mjModel* m, mjData* d, ServoConfig config);

  /// The ideal or PD servo with position and velocity limits only, no effort limit.
  JointServo(mjModel* m, mjData* d, ServoMode mode, std::vector<int> qpos_adr,
             std::vector<int> dof_adr, std::vector<double> kp, std::vector<double> kd,
             std::vector<double> lower, std::vector<double> upper, std::vector<double> vmax,
             double period);

  int num_joints() const { return static_cast<int>(c_.qpos_adr.size()); }

  /// Sets joint positions (and zero velocities) directly, e.g. the scenario's initial q; the
  /// target becomes that position.
  void SetPositions(const double* q) noexcept;

  /// New target from a validated command (size n): limited (CommandLimiter), then applied.
  /// Ignored once faulted().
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
  const double* target_velocity() const { return target_v_.data(); }
  const double* target_acceleration() const { return target_a_.data(); }
  /// Joint torques (N·m or N) applied in the last substep (physics servos; 0 for kIdeal).
  const double* torque() const { return torque_.data(); }

  const CommandLimiter& limiter() const { return limiter_; }
  /// Steps (periods) in which joint i's torque was clipped to its effort in some substep.
  int64_t saturated_steps(int i) const { return saturated_steps_[i]; }
  /// Steps in which any joint's torque was clipped.
  int64_t saturated_steps_any() const { return saturated_steps_any_; }

  /// The simulation reported a warning; the arm is braked for good (see the class comment).
  bool faulted() const { return faulted_; }
  /// The first warning's mjtWarning and its info (MuJoCo's lastinfo, e.g. the DOF), sim time.
  int fault_warning() const { return fault_warning_; }
  int fault_info() const { return fault_info_; }
  double fault_time() const { return fault_time_; }
  /// MuJoCo warnings seen while stepping (all kinds).
  int64_t warnings() const { return warnings_; }

 private:
  void ComputeTorque(double s) noexcept;
  bool CheckWarnings() noexcept;

  mjModel* m_;
  mjData* d_;
  ServoConfig c_;
  CommandLimiter limiter_;
  double substep_;
  std::vector<double> target_q_, target_v_, target_a_, torque_, previous_v_;
  std::vector<double> acc_, force_;              // size nv: desired acceleration, M·acc
  std::vector<double> saved_qpos_, saved_qvel_;  // the state at the start of the period
  std::vector<int64_t> saturated_steps_;
  std::vector<char> saturated_now_;
  int64_t saturated_steps_any_ = 0;
  int seen_warnings_[mjNWARNING] = {};
  int64_t warnings_ = 0;
  bool faulted_ = false;
  int fault_warning_ = -1, fault_info_ = 0;
  double fault_time_ = 0.0;
  bool braked_ = false;
  bool soft_release_ = false;
  int ramp_tick_ = kSoftStartTicks;  // ticks since the last soft release (>= length: no ramp)
};

}  // namespace augtask
