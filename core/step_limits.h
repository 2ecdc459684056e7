#pragma once

#include <vector>

#include "kinematic_chain.h"
#include "notation.h"
#include "solver_params.h"  // StepLimitParams

namespace augtask {

/// How the last step met the limits (TickResult).
struct LimitOutcome {
  /// 0: the step as solved; 1: the constraint rows gave way (β); 2: the end-effector motion
  /// was scaled too (α < 1), its direction kept.
  int stage = 0;
  int joint = -1;      ///< the joint whose bound decided β or α (0-based), -1 if none
  double beta = 0.0;   ///< 0: full weight on the constraint rows … 1: the rows released
  double alpha = 1.0;  ///< scale of the end-effector motion (Drake's α)
};

/// The box of admissible steps at a configuration and the choice inside it (docs/design.md,
/// "Joint limits in the tick"). Per joint i, the commanded target q_cmd = q + δq must keep
///   position:     [lower + margin, upper − margin] (a target already beyond may stay, not go
///                 further), with room to brake at the acceleration limit before it;
///   velocity:     |q_cmd − q_cmd⁻| ≤ v_max δt, from the previous commanded target q_cmd⁻;
///   acceleration: |(q_cmd − q_cmd⁻) − s⁻| ≤ a_max δt², s⁻ the previous step.
/// Velocity and acceleration are held 1 ppm inside the given limits, so that the rounding of
/// q + δq never trips the driver's limiter holding the same numbers. Fixed work: every call
/// does the same operations whatever binds; allocation-free after construction.
class StepLimits {
 public:
  /// @throws std::invalid_argument naming the joint if its range is narrower than 2 margins.
  StepLimits(const KinematicChain& chain, const StepLimitParams& params, double period);

  /// At rest at q: q_cmd⁻ = q, s⁻ = 0.
  void Reset(const Eigen::Ref<const VectorQ>& q) noexcept;

  /// The step: dq0 the solve with the constraint rows at their weight, dq1 with them released.
  /// dq0 if it is inside the box; else the first point of dq0 → dq1 inside it (smallest β);
  /// else c + α (dq1 − c), c the point of the box nearest δq = 0, α ∈ [0, 1] the largest that
  /// fits. Writes the step into dq and remembers it as the commanded one.
  LimitOutcome Apply(const Eigen::Ref<const VectorQ>& q, const VectorQ& dq0, const VectorQ& dq1,
                     VectorQ* dq) noexcept;

  /// A hold was commanded at q (a failed tick): q_cmd⁻ = q, s⁻ = 0.
  void Hold(const Eigen::Ref<const VectorQ>& q) noexcept { Reset(q); }

  const VectorQ& lower() const { return lower_; }      ///< lower + margin
  const VectorQ& upper() const { return upper_; }      ///< upper − margin
  const VectorQ& velocity() const { return vel_; }     ///< v_max used (rad/s)
  const VectorQ& acceleration() const { return acc_; }  ///< a_max used (rad/s²)

 private:
  void CalcBox(const Eigen::Ref<const VectorQ>& q) noexcept;

  double period_;
  VectorQ lower_, upper_, vel_, acc_;
  VectorQ step_max_, delta_;  // v_max δt, a_max δt² (held 1 ppm inside)
  VectorQ target_, step_;     // q_cmd⁻ and s⁻
  VectorQ lo_, hi_, c_;       // the box of δq and its point nearest 0
};

}  // namespace augtask
