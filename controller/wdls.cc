#include "controller/wdls.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace augtask {

Schedule CalcSchedule(double sigma_hat, const ScheduleParams& params) noexcept {
  Schedule out;
  if (!(sigma_hat < params.epsilon)) return out;  // outside the singular region (or NaN)
  const double s = sigma_hat / params.epsilon;
  const double shape = 1.0 - s * s;  // in (0, 1]
  out.lambda = std::sqrt(shape) * params.lambda_max;                  // eq. (19)
  // eq. (20), written as w_min + (1 − √shape)(1 − w_min) so that w ≥ w_min also after rounding
  out.w = params.w_min + (1.0 - std::sqrt(shape)) * (1.0 - params.w_min);
  return out;
}

WdlsSolver::WdlsSolver(int rows, int cols)
    : rows_(rows), cols_(cols), llt_(cols) {
  if (rows < 1 || rows > kMaxTaskRows || cols < 1 || cols > kMaxJoints) {
    throw std::invalid_argument("WdlsSolver: bad sizes rows=" + std::to_string(rows) +
                                " cols=" + std::to_string(cols));
  }
  Jw_.setZero(rows, cols);
  dxw_.setZero(rows);
  A_.setZero(cols, cols);
  b_.setZero(cols);
}

bool WdlsSolver::Solve(const Eigen::Ref<const MatrixJ>& J,
                       const Eigen::Ref<const VectorX>& is_constraint,
                       const Eigen::Ref<const VectorX>& dx, double lambda, double w,
                       VectorQ* dq) noexcept {
  // Weighted rows: J̃ = W J and W δx, W = diag(1 or w), eqs. (8)–(10).
  for (int r = 0; r < rows_; ++r) {
    const double weight = 1.0 + is_constraint[r] * (w - 1.0);
    Jw_.row(r) = weight * J.row(r);
    dxw_[r] = weight * dx[r];
  }
  // Normal equations of eq. (11): A = J̃ᵀJ̃ + λ²I, b = J̃ᵀ W δx.
  A_.noalias() = Jw_.transpose().lazyProduct(Jw_);  // small sizes: no GEMM packing
  A_.diagonal().array() += lambda * lambda;
  b_.noalias() = Jw_.transpose() * dxw_;
  // Cholesky solve, eq. (12).
  llt_.compute(A_);
  if (llt_.info() != Eigen::Success) {
    dq->setZero(cols_);
    return false;
  }
  *dq = b_;
  llt_.solveInPlace(*dq);
  if (!dq->allFinite()) {
    dq->setZero(cols_);
    return false;
  }
  return true;
}

}  // namespace augtask
