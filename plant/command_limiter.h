#pragma once

#include <cstdint>
#include <vector>

namespace augtask {

/// One joint's limits as a robot driver enforces them on the commanded trajectory.
struct JointCommandLimits {
  double lower = 0.0;         ///< rad or m
  double upper = 0.0;         ///< rad or m
  double velocity = 0.0;      ///< rad/s or m/s, > 0 and finite
  double acceleration = 0.0;  ///< rad/s² or m/s², > 0 (may be +infinity: no limit)
  double jerk = 0.0;          ///< rad/s³ or m/s³, > 0 (may be +infinity: no limit)
};

/// Why a command was changed before it was applied (counted per reason).
enum class LimitReason { kPosition, kVelocity, kAcceleration, kJerk, kCount };
const char* ToString(LimitReason reason);

/// A robot driver's rate limiter (in the manner of libfranka's limitRate): each new position
/// target of joint i is checked against the previous applied target, in this order:
///   1. position: clamped to [lower, upper];
///   2. velocity: the step from the previous target at most `speed`·δt, where `speed` is the
///      velocity limit or the caller's lower cap (the plant's soft start);
///   3. acceleration and jerk of the finite differences v = Δq/δt, a = Δv/δt, j = Δa/δt: when
///      either is exceeded, the jerk is clamped, then the acceleration, then the velocity, and the
///      target rebuilt from the previous one (q = q⁻ + v δt), then clamped to the position limits.
///      The acceleration bound towards the velocity limit is min(A, (J/A)(vmax − |v⁻|)) (as
///      libfranka's), so that the jerk limit holds while the speed comes to its limit. Not held:
///      the jerk and acceleration when a target is clamped at a position limit (no braking ahead
///      of it), or when the speed cap (soft start) drops.
/// A command inside every limit passes through bit for bit (the rebuild happens only when a limit
/// binds). The feed-forward velocity is clamped to ±speed, and replaced by the limited v when the
/// acceleration or jerk limit bound. Each applied command that a reason changed counts once per
/// reason (whatever the number of joints it changed).
/// Apply() is noexcept, allocation-free and fixed-time; buffers are sized at construction.
class CommandLimiter {
 public:
  /// @param limits one entry per joint; @param period δt (s), > 0.
  CommandLimiter(std::vector<JointCommandLimits> limits, double period);

  int num_joints() const { return static_cast<int>(limits_.size()); }
  const JointCommandLimits& limits(int i) const { return limits_[i]; }

  /// Restarts the history at rest at q (size n): v = a = 0 (start, brakes).
  void Reset(const double* q) noexcept;

  /// Limits one command. q_in, v_in: the command (size n); speed_cap: rad/s, the soft start's
  /// cap (+infinity: none); q_out, v_out: the applied target (size n; may alias the inputs).
  /// @return a bit mask of the LimitReasons that changed the command (0: passed unchanged).
  unsigned Apply(const double* q_in, const double* v_in, double speed_cap, double* q_out,
                 double* v_out) noexcept;

  /// Finite-difference velocity and acceleration of the last applied target (size n).
  const double* velocity() const { return v_.data(); }
  const double* acceleration() const { return a_.data(); }

  /// Applied commands changed by `reason` since construction.
  int64_t count(LimitReason reason) const { return counts_[static_cast<int>(reason)]; }

 private:
  std::vector<JointCommandLimits> limits_;
  double period_;
  std::vector<double> q_, v_, a_;  // history: last applied target, its Δq/δt and Δv/δt
  int64_t counts_[static_cast<int>(LimitReason::kCount)] = {};
};

}  // namespace augtask
