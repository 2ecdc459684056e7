#include "controller/augmented_task_solver.h"

#include <cmath>
#include <stdexcept>

namespace augtask {
namespace {

bool IsOrientation(TaskComponent c) {
  return c == TaskComponent::kOrientationX || c == TaskComponent::kOrientationY ||
         c == TaskComponent::kOrientationZ;
}

// Rotation vector (axis × angle) of the unit quaternion q: log(q) = 2 atan2(|v|, w) v/|v|,
// taken with w ≥ 0 (the shorter way round). noexcept, no allocation.
Eigen::Vector3d LogRotation(Eigen::Quaterniond q) noexcept {
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();
  const double n = q.vec().norm();
  if (n < 1e-300) return 2.0 * q.vec();
  return (2.0 * std::atan2(n, q.w()) / n) * q.vec();
}

// Unit quaternion of rotation vector r.
Eigen::Quaterniond ExpRotation(const Eigen::Vector3d& r) noexcept {
  const double angle = r.norm();
  if (angle < 1e-300) return Eigen::Quaterniond::Identity();
  Eigen::Quaterniond q;
  q.w() = std::cos(0.5 * angle);
  q.vec() = (std::sin(0.5 * angle) / angle) * r;
  return q;
}

}  // namespace

AugmentedTaskSolver::AugmentedTaskSolver(KinematicChain chain, AugmentedTask task,
                                         SolverParams params)
    : chain_(std::move(chain)),
      task_(std::move(task)),
      params_(params),
      estimator_(task_.num_rows(), chain_.num_joints(), params.estimator_sweeps),
      wdls_(task_.num_rows(), chain_.num_joints()) {
  const ScheduleParams& s = params_.schedule;
  if (task_.num_joints() != chain_.num_joints()) {
    throw std::invalid_argument("the task is for " + std::to_string(task_.num_joints()) +
                                " joints but the chain has " +
                                std::to_string(chain_.num_joints()));
  }
  if (!(s.epsilon > 0.0)) throw std::invalid_argument("epsilon must be > 0");
  if (!(s.lambda_max >= 0.0)) throw std::invalid_argument("lambda_max must be >= 0");
  if (!(s.w_min > 0.0 && s.w_min <= 1.0)) throw std::invalid_argument("w_min must be in (0, 1]");
  if (!(params_.period > 0.0)) throw std::invalid_argument("period must be > 0");
  if (static_cast<int>(params_.gain.size()) != task_.num_rows()) {
    throw std::invalid_argument("the gain K needs one entry per task row");
  }
  gain_.setZero(task_.num_rows());
  for (int i = 0; i < task_.num_rows(); ++i) {
    const double k = params_.gain[static_cast<std::size_t>(i)];
    if (!(k >= 0.0 && k * params_.period < 1.0)) {
      throw std::invalid_argument("gain K of row '" + task_.row(i).name +
                                  "' must satisfy 0 <= K * period < 1");
    }
    gain_[i] = k;
  }
  J_WE_.setZero(6, chain_.num_joints());
  J_.setZero(task_.num_rows(), chain_.num_joints());
  dx_.setZero(task_.num_rows());
}

TickResult AugmentedTaskSolver::MakeResult() const {
  TickResult r;
  r.dq.setZero(num_joints());
  r.x_desired.setZero(num_rows());
  r.x_actual.setZero(num_rows());
  r.error.setZero(num_rows());
  return r;
}

void AugmentedTaskSolver::CalcTaskValues(const Eigen::Isometry3d& X_WE,
                                         const Eigen::Quaterniond& q_WE,
                                         const Eigen::Ref<const VectorQ>& q,
                                         VectorX* x) const noexcept {
  Eigen::Vector3d r_W0E = Eigen::Vector3d::Zero();
  if (task_.has_orientation_rows()) r_W0E = LogRotation(q_WE * q_W0_.conjugate());
  for (int i = 0; i < num_rows(); ++i) {
    const TaskRow& row = task_.row(i);
    const int c = static_cast<int>(row.component);
    if (row.component == TaskComponent::kJoint) {
      (*x)[i] = q[row.joint];
    } else if (c < 3) {
      (*x)[i] = X_WE.translation()[c];
    } else {
      (*x)[i] = r_W0E[c - 3];
    }
  }
}

void AugmentedTaskSolver::Reset(const Eigen::Ref<const VectorQ>& q, bool set_orientation_origin,
                                VectorX* x0) noexcept {
  Eigen::Isometry3d X_WE;
  chain_.CalcPoseAndJacobian(q, &X_WE, &J_WE_);
  const Eigen::Quaterniond q_WE(X_WE.linear());
  if (set_orientation_origin) q_W0_ = q_WE;
  task_.CalcJacobian(J_WE_, &J_);
  estimator_.Reset(J_);
  x0->resize(num_rows());
  CalcTaskValues(X_WE, q_WE, q, x0);
}

TickStatus AugmentedTaskSolver::Tick(const Eigen::Ref<const VectorQ>& q,
                                     const ReferenceSample& ref, TickResult* out) noexcept {
  // Reject non-finite input: nothing moves.
  if (!q.allFinite() || !ref.value.allFinite() || !ref.rate.allFinite()) {
    out->dq.setZero();
    out->status = TickStatus::kFailed;
    return out->status;
  }

  // Forward kinematics, geometric Jacobian and augmented Jacobian J = [J_E; J_C].
  Eigen::Isometry3d X_WE;
  chain_.CalcPoseAndJacobian(q, &X_WE, &J_WE_);
  task_.CalcJacobian(J_WE_, &J_);

  // Task values and errors; orientation error e_R = log(R_WD R_WEᵀ), R_WD = exp(r_d) R_W0,
  // computed with unit quaternions (one matrix → quaternion conversion per tick).
  const Eigen::Quaterniond q_WE(X_WE.linear());
  CalcTaskValues(X_WE, q_WE, q, &out->x_actual);
  out->x_desired = ref.value;
  out->error = ref.value - out->x_actual;
  if (task_.has_orientation_rows()) {
    Eigen::Vector3d r_d = Eigen::Vector3d::Zero();
    for (int i = 0; i < num_rows(); ++i) {
      if (IsOrientation(task_.row(i).component)) {
        r_d[static_cast<int>(task_.row(i).component) - 3] = ref.value[i];
      }
    }
    const Eigen::Vector3d e_R = LogRotation(ExpRotation(r_d) * q_W0_ * q_WE.conjugate());
    for (int i = 0; i < num_rows(); ++i) {
      if (IsOrientation(task_.row(i).component)) {
        out->error[i] = e_R[static_cast<int>(task_.row(i).component) - 3];
      }
    }
  }

  // Closed-loop task increment δx = ẋ_d δt + K e δt.
  dx_ = params_.period * (ref.rate + gain_.cwiseProduct(out->error));

  // σ̂ (warm-started, fixed work) and the schedules, eqs. (19)–(20).
  out->sigma_hat = estimator_.Update(J_);
  const Schedule schedule = CalcSchedule(out->sigma_hat, params_.schedule);
  out->lambda = schedule.lambda;
  out->w = schedule.w;

  // Weighted damped least-squares step, eq. (12).
  if (!wdls_.Solve(J_, task_.constraint_mask(), dx_, schedule.lambda, schedule.w, &out->dq)) {
    out->status = TickStatus::kFailed;
    return out->status;
  }
  out->status = schedule.lambda > 0.0 ? TickStatus::kDegraded : TickStatus::kOk;
  return out->status;
}

}  // namespace augtask
