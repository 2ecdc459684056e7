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
  sns_.setZero(n);
  g_.setZero(n);
  saturated_.setZero(n);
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
  }
}

template <int kN>
int StepLimits::SaturateN(const VectorQ& dq0, MatrixQ* G) noexcept {
  const int n = kN > 0 ? kN : static_cast<int>(dq0.size());  // 7: loops of fixed length
  double* x = sns_.data();
  double* g = g_.data();
  double* m = G->data();  // column-major n×n
  sns_ = dq0;
  saturated_.setZero();
  int first = -1;
  for (int round = 0; round < n; ++round) {
    // The free joint furthest outside its box.
    int j = 0;
    double worst = -kInf;  // stays below 0 once every joint is fixed
    for (int i = 0; i < n; ++i) {
      // (a fixed joint, saturated_ = 1, is never chosen again: branch-free)
      const double outside = std::max(lo_[i] - x[i], x[i] - hi_[i]) - 1e300 * saturated_[i];
      if (outside > worst) {
        worst = outside;
        j = i;
      }
    }
    // Fix it at its bound; the free joints re-solve the task: x += g (s − x_j) / g_j, and
    // G −= g gᵀ / g_j, g = G e_j (one pivot of the constrained solve). A round with no joint
    // outside does the same work with a factor 0.
    // G is symmetric and only its lower triangle is kept: g_i = G(max(i, j), min(i, j)).
    const double pivot = m[j * n + j];
    const bool fix = worst > 0.0 && pivot > 0.0;
    if (fix && first < 0) first = j;
    const double bound = std::clamp(x[j], lo_[j], hi_[j]);
    const double k = fix ? 1.0 / pivot : 0.0;
    for (int i = 0; i < j; ++i) g[i] = m[i * n + j];
    for (int i = j; i < n; ++i) g[i] = m[j * n + i];
    const double shift = k * (bound - x[j]);
    for (int i = 0; i < n; ++i) x[i] += shift * g[i];
    const int columns = round == n - 1 ? 0 : n;  // the last round's G is not used
    for (int c = 0; c < columns; ++c) {
      const double kc = k * g[c];
      for (int i = c; i < n; ++i) m[c * n + i] -= kc * g[i];
    }
    if (worst > 0.0) {
      saturated_[j] = 1.0;
      x[j] = bound;
    }
  }
  if (!sns_.allFinite()) sns_.setZero();  // a broken G: the box's point nearest rest instead
  return first;
}

int StepLimits::Saturate(const VectorQ& dq0, MatrixQ* G) noexcept {
  return dq0.size() == 7 ? SaturateN<7>(dq0, G) : SaturateN<0>(dq0, G);
}

double StepLimits::Share(const MatrixJ& J, const VectorX& is_constraint, const VectorX& dx,
                         const VectorQ& dq) noexcept {
  double along = 0.0, squared = 0.0;
  for (int r = 0; r < J.rows(); ++r) {
    const double e = is_constraint[r] == 0.0 ? dx[r] : 0.0;
    along += e * J.row(r).dot(dq);
    squared += e * e;
  }
  return squared > 0.0 ? std::clamp(along / squared, 0.0, 1.0) : 1.0;
}

LimitOutcome StepLimits::Apply(const Eigen::Ref<const VectorQ>& q, const VectorQ& dq0,
                               const VectorQ& dq1, MatrixQ* G, const MatrixJ& J,
                               const VectorX& is_constraint, const VectorX& dx,
                               VectorQ* dq) noexcept {
  CalcBox(q);
  const int n = static_cast<int>(q.size());
  LimitOutcome out;
  bool inside = true;
  // β: dq0 + β (dq1 − dq0) inside [lo, hi], per joint an interval; the smallest common β.
  double beta_lo = 0.0, beta_hi = 1.0;
  int beta_joint = -1;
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
  }
  if (inside) {
    *dq = dq0;
  } else if (beta_lo <= beta_hi) {
    out.stage = 1;
    out.joint = beta_joint;
    out.beta = beta_lo;
    *dq = (dq0 + beta_lo * (dq1 - dq0)).cwiseMax(lo_).cwiseMin(hi_);
  }
  // Saturation in the null space (every tick, used at stage 2): from δq0, n rounds.
  const int first = Saturate(dq0, G);
  sns_ = sns_.cwiseMax(lo_).cwiseMin(hi_);
  const double alpha = Share(J, is_constraint, dx, sns_);  // every tick: the same work
  if (!inside && beta_lo > beta_hi) {
    // Stage 2: the saturated step; α, the share of the end-effector motion it keeps.
    out.stage = 2;
    out.beta = 1.0;
    out.joint = first;
    out.alpha = alpha;
    *dq = sns_;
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
