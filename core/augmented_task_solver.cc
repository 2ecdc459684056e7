#include "core/augmented_task_solver.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/demand.h"
#include "core/testing/solver_fault.h"  // AUGTASK_SOLVER_FAULT: false outside the mutation tests

namespace augtask {
namespace {

// The constraint rows' weight in the released step δq1 (w → 0: the rows give way, the
// end-effector rows keep theirs; not exactly 0, so that J̃ᵀJ̃ stays positive definite where J is
// of full rank and λ = 0).
constexpr double kReleasedWeight = 1e-3;

}  // namespace

AugmentedTaskSolver::AugmentedTaskSolver(KinematicChain chain, AugmentedTask task,
                                         SolverParams params, double period)
    : chain_(std::move(chain)),
      task_(std::move(task)),
      params_(params),
      period_(period),
      estimator_(task_.num_rows(), chain_.num_joints(), params.estimator_sweeps),
      wdls_(task_.num_rows(), chain_.num_joints()),
      limits_(chain_, params_.limits, period_),
      centring_(chain_, params_.joint_centring, period_) {
  AUGTASK_DEMAND(task_.num_joints() == chain_.num_joints(),
                 "the task is for " + std::to_string(task_.num_joints()) +
                     " joints but the chain has " + std::to_string(chain_.num_joints()));
  task_.BindLinks(chain_);
  CheckSolverParams(params_, period_, task_);
  gain_.setZero(task_.num_rows());
  for (int i = 0; i < task_.num_rows(); ++i) gain_[i] = params_.gain[static_cast<std::size_t>(i)];
  J_WE_.setZero(6, chain_.num_joints());
  J_.setZero(task_.num_rows(), chain_.num_joints());
  J_weighted_.setZero(task_.num_rows(), chain_.num_joints());
  dx_.setZero(task_.num_rows());
  if (params_.variant == SolverVariant::kTaskPriority) {
    task_priority_.emplace(task_.constraint_mask(), chain_.num_joints());
  }
  dq_released_.setZero(chain_.num_joints());
  z_.setZero(chain_.num_joints());
  G_.setIdentity(chain_.num_joints(), chain_.num_joints());
}

TickResult AugmentedTaskSolver::MakeResult() const {
  TickResult r;
  r.dq.setZero(num_joints());
  r.x_desired.setZero(num_rows());
  r.x_actual.setZero(num_rows());
  r.error.setZero(num_rows());
  return r;
}

void AugmentedTaskSolver::Reset(const Eigen::Ref<const VectorQ>& q, bool set_orientation_origin,
                                VectorX* x0) noexcept {
  Eigen::Isometry3d X_WE;
  chain_.CalcPoseAndJacobian(q, &X_WE, &J_WE_, &frames_);
  const Eigen::Quaterniond q_WE(X_WE.linear());
  if (set_orientation_origin) q_W0_ = q_WE;
  task_.CalcJacobian(J_WE_, &J_);
  x0->resize(num_rows());
  task_.CalcValues(X_WE, q_WE, q_W0_, q, x0);
  task_.CalcLinkRows(chain_, frames_, &J_, x0);
  estimator_.Reset(J_);
  w_previous_ = 1.0;
  limits_.Reset(q);
}

TickStatus AugmentedTaskSolver::Tick(const Eigen::Ref<const VectorQ>& q, const ReferenceSample& ref,
                                     TickResult* out) noexcept {
  // Reject non-finite input: nothing moves.
  if (!q.allFinite() || !ref.value.allFinite() || !ref.rate.allFinite()) {
    out->dq.setZero();
    out->limit = LimitOutcome();
    out->status = TickStatus::kFailed;
    return out->status;
  }

  // Forward kinematics, geometric Jacobian and augmented Jacobian J = [J_E; J_C].
  Eigen::Isometry3d X_WE;
  chain_.CalcPoseAndJacobian(q, &X_WE, &J_WE_, &frames_);
  task_.CalcJacobian(J_WE_, &J_);

  // Task values and errors; orientation error e_R = log(R_WD R_WEᵀ), R_WD = exp(r_d) R_W0,
  // computed with unit quaternions (one matrix → quaternion conversion per tick). Rows on other
  // links (a point on the elbow, say) from the same pass's frames.
  const Eigen::Quaterniond q_WE(X_WE.linear());
  task_.CalcValues(X_WE, q_WE, q_W0_, q, &out->x_actual);
  task_.CalcLinkRows(chain_, frames_, &J_, &out->x_actual);
  out->x_desired = ref.value;
  task_.CalcErrors(q_WE, q_W0_, ref.value, out->x_actual, &out->error);

  // Closed-loop task increment δx = ẋ_d δt + K e δt.
  dx_ = period_ * (ref.rate + gain_.cwiseProduct(out->error));
  if (AUGTASK_SOLVER_FAULT(kNoFeedback)) dx_ = period_ * ref.rate;

  // σ̂ (warm-started, fixed work) of J, or of J̃ = W J with the last tick's w.
  if (AUGTASK_SOLVER_FAULT(kFrozenSigma)) {
    out->sigma_hat = estimator_.sigma_min();
  } else if (params_.sigma_of == SigmaOf::kWeightedJ) {
    const VectorX& mask = task_.constraint_mask();
    for (int r = 0; r < J_.rows(); ++r) {
      J_weighted_.row(r) = (1.0 + mask[r] * (w_previous_ - 1.0)) * J_.row(r);
    }
    out->sigma_hat = estimator_.Update(J_weighted_);
  } else {
    out->sigma_hat = estimator_.Update(J_);
  }

  // The schedules, eqs. (19)–(20), as the variant (or a test's fault) uses them.
  Schedule schedule = CalcSchedule(out->sigma_hat, params_.schedule);
  const SolverVariant variant = params_.variant;
  if (variant != SolverVariant::kWdls || AUGTASK_SOLVER_FAULT(kNoWeighting)) {
    schedule.w = 1.0;
  }
  if (variant == SolverVariant::kPinv || AUGTASK_SOLVER_FAULT(kNoDamping) ||
      AUGTASK_SOLVER_FAULT(kNoDampingNoLimits)) {
    schedule.lambda = 0.0;
  }
  if (AUGTASK_SOLVER_FAULT(kEq20WrongSign)) schedule.w = 2.0 - schedule.w;
  out->lambda = schedule.lambda;
  out->w = schedule.w;
  w_previous_ = schedule.w;

  // The step: eq. (12) (WDLS, DLS, and the pseudo-inverse at λ = 0, w = 1) or eq. (6); and,
  // every tick (fixed work), the same with the constraint rows released, for the limits.
  // With joint centring on, the step takes its z as the damping term's target (and so does the
  // released step, which SolveReleased derives from it).
  const VectorX& mask = task_.constraint_mask();
  const bool centre = centring_.on() && variant != SolverVariant::kTaskPriority;
  if (centre) centring_.Calc(q, &z_);
  const bool solved =
      variant == SolverVariant::kTaskPriority
          ? task_priority_->Solve(J_, dx_, schedule.lambda, &out->dq)
      : centre ? wdls_.Solve(J_, mask, dx_, schedule.lambda, schedule.w, z_, &out->dq)
               : wdls_.Solve(J_, mask, dx_, schedule.lambda, schedule.w, &out->dq);
  if (!solved) {
    out->dq.setZero();
    out->limit = LimitOutcome();
    limits_.Hold(q);
    out->status = TickStatus::kFailed;
    return out->status;
  }
  out->limit = LimitOutcome();
  if (params_.limits.enabled) {  // false only in tick_bench's limits-off pair
    // The released step from the same factorisation (WdlsSolver::SolveReleased); the
    // task-priority step has none of its own, so there it is a second solve.
    const bool released =
        variant == SolverVariant::kTaskPriority
            ? wdls_.Solve(J_, mask, dx_, schedule.lambda, kReleasedWeight, &dq_released_)
            : wdls_.SolveReleased(J_, mask, dx_, schedule.w, kReleasedWeight, out->dq,
                                  &dq_released_);
    if (!released) dq_released_.setZero();  // no released step: saturate from rest instead
    // The inverse of the solve's normal matrix, for the saturation (fixed work; in the
    // task-priority variant, of the released solve, the last one on wdls_).
    wdls_.Inverse(&G_);
    // The limits: δq0 unchanged if it keeps them; else the rows give way, then joints saturate.
    out->limit = limits_.Apply(q, out->dq, dq_released_, &G_, J_, mask, dx_, &out->dq);
  }
  if (AUGTASK_SOLVER_FAULT(kNoDampingNoLimits)) {  // the step as solved (the limits' work is done)
    out->limit = LimitOutcome();
    wdls_.Solve(J_, task_.constraint_mask(), dx_, 0.0, schedule.w, &out->dq);
  }
  out->status = out->limit.stage > 0     ? TickStatus::kLimited
                : schedule.lambda > 0.0 ? TickStatus::kDegraded
                                        : TickStatus::kOk;
  return out->status;
}

void AugmentedTaskSolver::CalcTaskJacobian(const Eigen::Ref<const VectorQ>& q, MatrixJ* J) const {
  Eigen::Isometry3d X_WE;
  Jacobian6 J_WE(6, num_joints());
  ChainFrames frames;
  chain_.CalcPoseAndJacobian(q, &X_WE, &J_WE, &frames);
  J->resize(num_rows(), num_joints());
  task_.CalcJacobian(J_WE, J);
  VectorX x(num_rows());
  task_.CalcLinkRows(chain_, frames, J, &x);
}

AugmentedTaskSolver MakeSolver(const SolverSetup& setup) {
  KinematicChain chain =
      setup.chain ? *setup.chain
                  : KinematicChain::FromUrdfFile(setup.urdf_path, setup.base_link, setup.tip_link);
  chain.SetTool(setup.tool);
  const int n = chain.num_joints();
  try {
    AugmentedTask task(setup.rows, n);
    return AugmentedTaskSolver(std::move(chain), std::move(task), setup.params, setup.period);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(setup.source + ": " + e.what());
  }
}

}  // namespace augtask
