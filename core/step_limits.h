#pragma once

#include <vector>

#include "kinematic_chain.h"
#include "notation.h"
#include "solver_params.h"  // StepLimitParams

namespace augtask {

/// How the last step met the limits (TickResult).
struct LimitOutcome {
  /// 0: the step as solved; 1: the constraint rows gave way (β); 2: joints were saturated at
  /// their bounds and the others re-solved the released task (SNS); α says how much of the
  /// end-effector motion was kept.
  int stage = 0;
  int joint = -1;      ///< the joint whose bound decided β, or the first saturated (0-based)
  double beta = 0.0;   ///< 0: full weight on the constraint rows … 1: the rows released
  double alpha = 1.0;  ///< the end-effector motion kept along its direction, in [0, 1]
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

  /// The step: dq0 the solve with the constraint rows at their weight, dq1 with them released,
  /// G (n×n, overwritten) the inverse of dq0's normal matrix (WdlsSolver::Inverse); J, the
  /// constraint mask and δx of that solve (for α).
  /// dq0 if it is inside the box; else the first point of dq0 → dq1 inside it (smallest β);
  /// else saturation in the null space (after Flacco, De Luca and Khatib 2012) in n rounds,
  /// from dq0: the joint furthest outside its box is fixed at its bound and the free joints
  /// re-solve dq0's least-squares problem with it fixed (one pivot on G), until every joint is
  /// inside; α is the share of the end-effector motion the result keeps. The rounds run every
  /// call, whatever binds. Writes the step into dq and remembers it as the commanded one.
  LimitOutcome Apply(const Eigen::Ref<const VectorQ>& q, const VectorQ& dq0, const VectorQ& dq1,
                     MatrixQ* G, const MatrixJ& J, const VectorX& is_constraint,
                     const VectorX& dx, VectorQ* dq) noexcept;

  /// A hold was commanded at q (a failed tick): q_cmd⁻ = q, s⁻ = 0.
  void Hold(const Eigen::Ref<const VectorQ>& q) noexcept { Reset(q); }

  const VectorQ& lower() const { return lower_; }      ///< lower + margin
  const VectorQ& upper() const { return upper_; }      ///< upper − margin
  const VectorQ& velocity() const { return vel_; }     ///< v_max used (rad/s)
  const VectorQ& acceleration() const { return acc_; }  ///< a_max used (rad/s²)

 private:
  void CalcBox(const Eigen::Ref<const VectorQ>& q) noexcept;
  // The n rounds of saturation from dq0 into sns_; returns the first joint fixed (-1: none).
  int Saturate(const VectorQ& dq0, MatrixQ* G) noexcept;
  template <int kN>  // 7, or 0: any n
  int SaturateN(const VectorQ& dq0, MatrixQ* G) noexcept;
  // The share of the end-effector motion δx_E that dq keeps along it, (J_E dq)·δx_E / ‖δx_E‖².
  static double Share(const MatrixJ& J, const VectorX& is_constraint, const VectorX& dx,
                      const VectorQ& dq) noexcept;

  double period_;
  VectorQ lower_, upper_, vel_, acc_;
  VectorQ step_max_, delta_;  // v_max δt, a_max δt² (held 1 ppm inside)
  VectorQ target_, step_;     // q_cmd⁻ and s⁻
  VectorQ lo_, hi_;           // the box of δq
  VectorQ sns_, g_, saturated_;  // the saturated step, a column of G, 1 per joint fixed
};

}  // namespace augtask
