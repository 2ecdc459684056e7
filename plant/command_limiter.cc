#include "plant/command_limiter.h"

#include <algorithm>
#include <cmath>

namespace augtask {

const char* ToString(LimitReason reason) {
  switch (reason) {
    case LimitReason::kPosition:
      return "position";
    case LimitReason::kVelocity:
      return "velocity";
    case LimitReason::kAcceleration:
      return "acceleration";
    case LimitReason::kJerk:
      return "jerk";
    case LimitReason::kCount:
      break;
  }
  return "?";
}

CommandLimiter::CommandLimiter(std::vector<JointCommandLimits> limits, double period)
    : limits_(std::move(limits)),
      period_(period),
      q_(limits_.size(), 0.0),
      v_(limits_.size(), 0.0),
      a_(limits_.size(), 0.0) {}

void CommandLimiter::Reset(const double* q) noexcept {
  for (int i = 0; i < num_joints(); ++i) {
    q_[i] = q[i];
    v_[i] = 0.0;
    a_[i] = 0.0;
  }
}

unsigned CommandLimiter::Apply(const double* q_in, const double* v_in, double speed_cap,
                               double* q_out, double* v_out) noexcept {
  unsigned reasons = 0;
  const double dt = period_;
  for (int i = 0; i < num_joints(); ++i) {
    const JointCommandLimits& lim = limits_[i];
    // 1, 2: position, then at most speed·δt from the previous target (no jumps).
    const double q_clamped = std::clamp(q_in[i], lim.lower, lim.upper);
    if (q_clamped != q_in[i]) reasons |= 1u << static_cast<int>(LimitReason::kPosition);
    const double speed = std::min(lim.velocity, speed_cap);
    const double step = speed * dt;
    double q = std::clamp(q_clamped, q_[i] - step, q_[i] + step);
    if (q != q_clamped && lim.velocity <= speed_cap) {
      reasons |= 1u << static_cast<int>(LimitReason::kVelocity);
    }
    double v_ff = std::clamp(v_in[i], -speed, speed);
    // 3: acceleration and jerk of the applied trajectory.
    double v = (q - q_[i]) / dt;
    double a = (v - v_[i]) / dt;
    const double j = (a - a_[i]) / dt;
    // The acceleration allowed towards the velocity limit shrinks as the speed nears it, so that
    // the jerk limit can still be held there (libfranka's limitRate): ±min(A, (J/A)(vmax ∓ v⁻)).
    const double ratio = lim.jerk / lim.acceleration;
    const double a_hi = std::min(lim.acceleration, ratio * (speed - v_[i]));
    const double a_lo = std::max(-lim.acceleration, ratio * (-speed - v_[i]));
    const bool jerk_bad = std::abs(j) > lim.jerk;
    const bool acc_bad = a > a_hi || a < a_lo;
    if (jerk_bad || acc_bad) {
      if (jerk_bad) reasons |= 1u << static_cast<int>(LimitReason::kJerk);
      if (acc_bad) reasons |= 1u << static_cast<int>(LimitReason::kAcceleration);
      a = std::clamp(a_[i] + std::clamp(j, -lim.jerk, lim.jerk) * dt, std::min(a_lo, 0.0),
                     std::max(a_hi, 0.0));
      v = std::clamp(v_[i] + a * dt, -speed, speed);
      q = std::clamp(q_[i] + v * dt, lim.lower, lim.upper);
      v = (q - q_[i]) / dt;  // as applied (a position limit may have cut it)
      a = (v - v_[i]) / dt;
      v_ff = v;
    }
    q_[i] = q;
    v_[i] = v;
    a_[i] = a;
    q_out[i] = q;
    v_out[i] = v_ff;
  }
  for (int r = 0; r < static_cast<int>(LimitReason::kCount); ++r) {
    if (reasons & (1u << r)) ++counts_[r];
  }
  return reasons;
}

}  // namespace augtask
