#include "core/step_limits.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace augtask {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kInside = 1.0 - 1e-6;  // velocity and acceleration held 1 ppm inside

// The largest step toward a bound d ahead (d ≥ 0) from which the arm can still stop before it,
// decelerating by Δ = a_max δt² per tick: s²/(2Δ) + 1.5 s ≤ d. Taking it and then s − Δ keeps
// the condition true at the next tick (recursively feasible).
double BrakingStep(double d, double delta) {
  if (!std::isfinite(delta)) return d;
  return delta * (-1.5 + std::sqrt(2.25 + 2.0 * d / delta));
}

}  // namespace

StepLimits::StepLimits(const KinematicChain& chain, const StepLimitParams& p, double period)
    : period_(period) {
  const int n = chain.num_joints();
  lower_.setZero(n);
  upper_.setZero(n);
  vel_.setZero(n);
  acc_.setZero(n);
  step_max_.setZero(n);
  delta_.setZero(n);
  for (int i = 0; i < n; ++i) {
    const JointLimits& lim = chain.limits(i);
    const auto k = static_cast<std::size_t>(i);
    lower_[i] = lim.lower + p.position_margin;
    upper_[i] = lim.upper - p.position_margin;
    if (!(lower_[i] <= upper_[i])) {
      std::ostringstream text;
      text << "joint " << chain.joint_names()[k] << ": its range [" << lim.lower << ", "
           << lim.upper << "] is narrower than twice the limits' position_margin "
           << p.position_margin;
      throw std::invalid_argument(text.str());
    }
    vel_[i] = p.velocity.empty() ? lim.velocity : p.velocity.at(k);
    acc_[i] = p.acceleration.empty() ? kInf : p.acceleration.at(k);
    step_max_[i] = kInside * vel_[i] * period;
    delta_[i] = kInside * acc_[i] * period * period;
  }
  target_.setZero(n);
  step_.setZero(n);
  lo_.setZero(n);
  hi_.setZero(n);
  c_.setZero(n);
}

void StepLimits::Reset(const Eigen::Ref<const VectorQ>& q) noexcept {
  target_ = q;
  step_.setZero();
}

void StepLimits::CalcBox(const Eigen::Ref<const VectorQ>& q) noexcept {
  for (int i = 0; i < q.size(); ++i) {
    // Steps s of the target (q_cmd = q_cmd⁻ + s), then δq = (q_cmd⁻ − q) + s.
    const double room_up = std::max(upper_[i] - target_[i], 0.0);
    const double room_down = std::max(target_[i] - lower_[i], 0.0);
    const double d = delta_[i];
    double lo = std::max({-step_max_[i], -BrakingStep(room_down, d), step_[i] - d});
    double hi = std::min({step_max_[i], BrakingStep(room_up, d), step_[i] + d});
    if (lo > hi) {
      // The position's room cannot be kept within the acceleration: brake as hard as allowed.
      const double s = std::clamp(hi < step_[i] - d ? step_[i] - d : step_[i] + d, -step_max_[i],
                                  step_max_[i]);
      lo = hi = s;
    }
    const double offset = target_[i] - q[i];
    lo_[i] = offset + lo;
    hi_[i] = offset + hi;
    c_[i] = std::clamp(0.0, lo_[i], hi_[i]);
  }
}

LimitOutcome StepLimits::Apply(const Eigen::Ref<const VectorQ>& q, const VectorQ& dq0,
                               const VectorQ& dq1, VectorQ* dq) noexcept {
  CalcBox(q);
  const int n = static_cast<int>(q.size());
  LimitOutcome out;
  bool inside = true;
  // β: dq0 + β (dq1 − dq0) inside [lo, hi], per joint an interval; the smallest common β.
  double beta_lo = 0.0, beta_hi = 1.0;
  int beta_joint = -1;
  // α: c + α (dq1 − c) inside [lo, hi]; the largest common α.
  double alpha = 1.0;
  int alpha_joint = -1;
  for (int i = 0; i < n; ++i) {
    inside = inside && dq0[i] >= lo_[i] && dq0[i] <= hi_[i];
    const double a = dq0[i], b = dq1[i] - dq0[i];
    double from = -kInf, to = kInf;
    if (b > 0.0) {
      from = (lo_[i] - a) / b;
      to = (hi_[i] - a) / b;
    } else if (b < 0.0) {
      from = (hi_[i] - a) / b;
      to = (lo_[i] - a) / b;
    } else if (a < lo_[i] || a > hi_[i]) {
      from = kInf;
    }
    if (from > beta_lo) {
      beta_lo = from;
      beta_joint = i;
    }
    beta_hi = std::min(beta_hi, to);
    const double e = dq1[i] - c_[i];
    const double fit = e > 0.0 ? (hi_[i] - c_[i]) / e : e < 0.0 ? (lo_[i] - c_[i]) / e : kInf;
    if (fit < alpha) {
      alpha = fit;
      alpha_joint = i;
    }
  }
  if (inside) {
    *dq = dq0;
  } else if (beta_lo <= beta_hi) {
    out.stage = 1;
    out.joint = beta_joint;
    out.beta = beta_lo;
    *dq = (dq0 + beta_lo * (dq1 - dq0)).cwiseMax(lo_).cwiseMin(hi_);
  } else {
    out.stage = 2;
    out.joint = alpha_joint;
    out.beta = 1.0;
    out.alpha = std::max(alpha, 0.0);
    *dq = (c_ + out.alpha * (dq1 - c_)).cwiseMax(lo_).cwiseMin(hi_);
  }
  // Remember the commanded target and its step.
  for (int i = 0; i < n; ++i) {
    const double target = q[i] + (*dq)[i];
    step_[i] = target - target_[i];
    target_[i] = target;
  }
  return out;
}

}  // namespace augtask
