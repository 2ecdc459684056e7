#include "core/task_priority.h"

#include <stdexcept>
#include <string>

#include "core/demand.h"

namespace augtask {

TaskPrioritySolver::TaskPrioritySolver(const Eigen::Ref<const VectorX>& is_constraint, int cols)
    : cols_(cols), m_(0), c_(0), llt_E_(kMaxTaskRows), llt_C_(kMaxTaskRows) {
  const int rows = static_cast<int>(is_constraint.size());
  AUGTASK_DEMAND(rows >= 1 && rows <= kMaxTaskRows && cols >= 1 && cols <= kMaxJoints,
                 "TaskPrioritySolver: bad sizes rows=" + std::to_string(rows) +
                     " cols=" + std::to_string(cols));
  e_rows_.setZero(rows);
  c_rows_.setZero(rows);
  for (int r = 0; r < rows; ++r) {
    if (is_constraint[r] != 0.0) {
      c_rows_[c_++] = r;
    } else {
      e_rows_[m_++] = r;
    }
  }
  AUGTASK_DEMAND(m_ > 0 && c_ > 0,
                 "the task-priority solver (eq. 6) needs at least one end-effector row and one "
                 "constraint row");
  e_rows_.conservativeResize(m_);
  c_rows_.conservativeResize(c_);
  // Factorise once, so that the LLTs' info flag is defined before the first Solve() (Eigen leaves
  // it unset; copying or moving the solver would read it: undefined behaviour).
  llt_E_.compute(MatrixJ::Identity(1, 1));
  llt_C_.compute(MatrixJ::Identity(1, 1));
  JE_.setZero(m_, cols);
  JC_.setZero(c_, cols);
  G_E_.setZero(m_, m_);
  G_C_.setZero(c_, c_);
  JEp_.setZero(cols, m_);
  GinvJE_.setZero(m_, cols);
  JCP_.setZero(c_, cols);
  P_.setZero(cols, cols);
  dxE_.setZero(m_);
  rC_.setZero(c_);
  dq1_.setZero(cols);
}

bool TaskPrioritySolver::Solve(const Eigen::Ref<const MatrixJ>& J,
                               const Eigen::Ref<const VectorX>& dx, double lambda,
                               VectorQ* dq) noexcept {
  dq->resize(cols_);  // bounded storage: never allocates
  const double l2 = lambda * lambda;
  // Split J and δx into the end-effector and constraint rows.
  for (int i = 0; i < m_; ++i) {
    JE_.row(i) = J.row(e_rows_[i]);
    dxE_[i] = dx[e_rows_[i]];
  }
  for (int i = 0; i < c_; ++i) JC_.row(i) = J.row(c_rows_[i]);

  // J_E^# = J_Eᵀ (J_E J_Eᵀ + λ² I)⁻¹, as the transpose of a Cholesky solve.
  G_E_.noalias() = JE_.lazyProduct(JE_.transpose());
  G_E_.diagonal().array() += l2;
  llt_E_.compute(G_E_);
  bool ok = llt_E_.info() == Eigen::Success;
  GinvJE_ = JE_;
  llt_E_.solveInPlace(GinvJE_);
  JEp_ = GinvJE_.transpose();  // (G_E⁻¹ J_E)ᵀ = J_Eᵀ G_E⁻¹, G_E symmetric
  dq1_.noalias() = JEp_ * dxE_;

  // P = I − J_E^# J_E, the (damped) null-space projector, and J_C P.
  P_.noalias() = -JEp_.lazyProduct(JE_);
  P_.diagonal().array() += 1.0;
  JCP_.noalias() = JC_.lazyProduct(P_);

  // (J_C P)^# (δx_C − J_C J_E^# δx_E).
  G_C_.noalias() = JCP_.lazyProduct(JCP_.transpose());
  G_C_.diagonal().array() += l2;
  llt_C_.compute(G_C_);
  ok = ok && llt_C_.info() == Eigen::Success;
  for (int i = 0; i < c_; ++i) rC_[i] = dx[c_rows_[i]];
  rC_.noalias() -= JC_ * dq1_;
  llt_C_.solveInPlace(rC_);
  *dq = dq1_;
  dq->noalias() += JCP_.transpose() * rC_;
  ok = ok && dq->allFinite();
  if (!ok) dq->setZero(cols_);
  return ok;
}

}  // namespace augtask
