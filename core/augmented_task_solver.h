#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "joint_centring.h"
#include "kinematic_chain.h"
#include "reference.h"
#include "sigma_estimator.h"
#include "solver_params.h"
#include "step_limits.h"
#include "task.h"
#include "task_priority.h"
#include "wdls.h"

namespace augtask {

/// Outcome of one tick (KDL-style: kOk, a warning, or a failure).
enum class TickStatus : int8_t {
  kOk = 0,        ///< far from singularities: λ = 0, w = 1
  kDegraded = 1,  ///< damping active (σ̂ < ε): task errors are expected along weak directions
  kLimited = 2,   ///< a joint limit bound: the constraint rows gave way, or joints were
                  ///< saturated at their bounds (TickResult::limit); damping may be active too
  kFailed = -1,   ///< non-finite input or a failed solve: δq = 0, nothing may move
};

/// Everything the tick computes, sized at construction.
struct TickResult {
  VectorQ dq;              ///< δq, joint increment for this tick (rad or m)
  VectorX x_desired;       ///< x_d per task row
  VectorX x_actual;        ///< x per task row (orientation rows: see AugmentedTask)
  VectorX error;           ///< e per task row (orientation rows: components of log(R_WD R_WEᵀ))
  double sigma_hat = 0.0;  ///< σ̂_n, estimate of the smallest singular value of J (unweighted)
  double lambda = 0.0;     ///< damping factor λ, eq. (19)
  double w = 1.0;          ///< constraint weight w, eq. (20)
  LimitOutcome limit;      ///< how the step met the joint limits (stage, joint, β, α)
  TickStatus status = TickStatus::kFailed;
};

/// One fixed-time tick of the augmented-task controller: forward kinematics, Jacobian, task
/// errors, σ̂ (incremental), λ and w (eqs. 19–20), and the weighted damped least-squares step
/// (eq. 12, in WdlsSolver).
///
/// Which σ̂: the estimate is of the smallest singular value of the UNWEIGHTED augmented
/// Jacobian J = [J_E; J_C] (W = I). The paper's σ_i are those of J̃ = W J, but w is itself
/// computed from σ̂ (eq. 20); estimating σ of J̃ would feed w back into its own input (lower w
/// → lower σ̃ → lower w), making the schedule depend on history rather than on the configuration.
/// With W = I, λ and w are continuous functions of q alone, and σ_n(J) → 0 at exactly the
/// kinematic and artificial singularities of §2 that the schedules are meant to detect. Where
/// the schedules are inactive (σ̂ ≥ ε) w = 1 and J̃ = J, so the two definitions coincide there.
/// SigmaOf::kWeightedJ estimates σ of J̃ = W J with the previous tick's w, as the paper's text
/// literally says (an ablation: docs/claims.md measures what the feedback does).
///
/// Joint limits (every variant, docs/design.md "Joint limits in the tick"): the solved step δq0
/// goes out unchanged when it keeps every joint's position (with a margin), velocity and
/// acceleration limits (StepLimits). Otherwise the constraint rows give way first (towards the
/// step δq1 solved with them released), then the joints that would leave their box are
/// saturated at their bounds and the others re-solve the task (saturation in the null space);
/// the tick reports kLimited. Never a jump, never a refusal: a target out of
/// reach stretches the arm as far as the limits allow, and it follows back when the target
/// returns. kFailed only for non-finite input or a solve that fails (the undamped pinv ablation
/// at an exact singularity); then δq = 0 and the controller holds.
class AugmentedTaskSolver {
 public:
  /// @throws std::invalid_argument if the task does not fit the chain or parameters are out of
  ///   range (ε ≤ 0, λ_max < 0, w_min ∉ (0, 1], a gain not one per row, K < 0, K δt ≥ 1,
  ///   δt ≤ 0, sweeps < 1), or the task-priority variant has no end-effector or no
  ///   constraint row.
  /// @param period δt (s), the loop's tick period (the scenario's timing.period).
  AugmentedTaskSolver(KinematicChain chain, AugmentedTask task, SolverParams params, double period);

  int num_joints() const { return chain_.num_joints(); }
  int num_rows() const { return task_.num_rows(); }
  const KinematicChain& chain() const { return chain_; }
  const AugmentedTask& task() const { return task_; }
  const SolverParams& params() const { return params_; }
  /// δt (s), the tick period it was built for.
  double period() const { return period_; }

  /// The limits every step keeps (position with margin, velocity, acceleration).
  const StepLimits& limits() const { return limits_; }

  /// Starts (or restarts) at configuration q, at rest: exact SVD for the σ̂ estimator and, if
  /// `set_orientation_origin`, R_W0 ← R_WE(q). Writes the task values at q into `x0`
  /// (size rows) so that a Reference can start there. Allocates nothing.
  void Reset(const Eigen::Ref<const VectorQ>& q, bool set_orientation_origin, VectorX* x0) noexcept;

  /// The tick. From joint positions q (size n) and a reference sample, computes δq and the
  /// diagnostics into `out` (sized by MakeResult()). noexcept, allocation-free, same work for
  /// every q. Returns out->status.
  TickStatus Tick(const Eigen::Ref<const VectorQ>& q, const ReferenceSample& ref,
                  TickResult* out) noexcept;

  /// A TickResult sized for this solver (call once, at set-up).
  TickResult MakeResult() const;

  /// The augmented Jacobian of the last Tick or Reset (rows×n).
  const MatrixJ& jacobian() const { return J_; }

  /// The augmented Jacobian J at q (rows×n, resized here), rows on other links included,
  /// without touching the solver's state: for analysis off the tick.
  void CalcTaskJacobian(const Eigen::Ref<const VectorQ>& q, MatrixJ* J) const;

 private:
  KinematicChain chain_;
  AugmentedTask task_;
  SolverParams params_;
  double period_;  // δt (s)
  SigmaEstimator estimator_;
  WdlsSolver wdls_;
  std::optional<TaskPrioritySolver> task_priority_;  // only for SolverVariant::kTaskPriority
  Eigen::Quaterniond q_W0_ = Eigen::Quaterniond::Identity();  // R_W0, the orientation origin
  Jacobian6 J_WE_;
  ChainFrames frames_;  // the forward pass's joint frames (rows on other links)
  MatrixJ J_;
  VectorX gain_;  // K per row
  VectorX dx_;
  MatrixJ J_weighted_;  // W J for SigmaOf::kWeightedJ
  double w_previous_ = 1.0;
  StepLimits limits_;
  VectorQ dq_released_;  // δq1: the step with the constraint rows released
  MatrixQ G_;            // the inverse of δq0's normal matrix (the saturation's work matrix)
  JointCentring centring_;  // the optional objective (params.joint_centring > 0)
  VectorQ z_;               // its target step this tick
};

/// Builds the task and the solver of `setup` on its chain (parsed from its URDF with
/// KinematicChain::FromUrdfFile when setup.chain is null).
/// @throws std::runtime_error from the URDF, or "SOURCE: PROBLEM" when the task or the
///   parameters do not fit the chain (CheckSolverParams).
AugmentedTaskSolver MakeSolver(const SolverSetup& setup);

}  // namespace augtask
