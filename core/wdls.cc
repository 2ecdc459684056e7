#include "core/wdls.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "core/demand.h"

namespace augtask {

WdlsSolver::WdlsSolver(int rows, int cols)
    : cols_(cols), fixed7_(rows == 7 && cols == 7) {
  AUGTASK_DEMAND(rows >= 1 && rows <= kMaxTaskRows && cols >= 1 && cols <= kMaxJoints,
                 "WdlsSolver: bad sizes rows=" + std::to_string(rows) +
                     " cols=" + std::to_string(cols));
  dyn_.Jw.setZero(rows, cols);
  dyn_.dxw.setZero(rows);
  dyn_.A.setZero(cols, cols);
  dyn_.b.setZero(cols);
  fixed7_buf_.Jw.setZero();
  fixed7_buf_.dxw.setZero();
  fixed7_buf_.A.setZero();
  fixed7_buf_.b.setZero();
  // Factorise once here, so that the factorisations' state is defined from the start: Eigen's
  // LLT leaves its info flag unset until the first compute(), and copying or moving a solver
  // before its first Solve() would read it (undefined behaviour; UBSan reports it).
  dyn_.llt.compute(dyn_.A + MatrixQ::Identity(cols, cols));
  fixed7_buf_.llt.compute(fixed7_buf_.A + Eigen::Matrix<double, 7, 7>::Identity());
}

template <class Buf, class OutQ>
bool WdlsSolver::SolveOn(const Eigen::Ref<const MatrixJ>& J,
                         const Eigen::Ref<const VectorX>& is_constraint,
                         const Eigen::Ref<const VectorX>& dx, double lambda, double w,
                         const VectorQ* z, Buf* buf, OutQ& dq) noexcept {
  // Weighted rows: J̃ = W J and W δx, W = diag(1 or w), eqs. (8)–(10).
  for (int r = 0; r < buf->Jw.rows(); ++r) {
    const double weight = 1.0 + is_constraint[r] * (w - 1.0);
    buf->Jw.row(r) = weight * J.row(r);
    buf->dxw[r] = weight * dx[r];
  }
  // Normal equations of eq. (11): A = J̃ᵀJ̃ + λ²I, b = J̃ᵀ W δx.
  buf->A.noalias() = buf->Jw.transpose().lazyProduct(buf->Jw);  // small sizes: no GEMM packing
  buf->A.diagonal().array() += lambda * lambda;
  buf->b.noalias() = buf->Jw.transpose() * buf->dxw;
  if (z != nullptr) buf->b += (lambda * lambda) * *z;  // the damping term's target (JointCentring)
  // Cholesky solve, eq. (12).
  buf->llt.compute(buf->A);
  if (buf->llt.info() != Eigen::Success) return false;
  dq = buf->b;
  buf->llt.solveInPlace(dq);
  return dq.allFinite();
}

bool WdlsSolver::Solve(const Eigen::Ref<const MatrixJ>& J,
                       const Eigen::Ref<const VectorX>& is_constraint,
                       const Eigen::Ref<const VectorX>& dx, double lambda, double w,
                       VectorQ* dq) noexcept {
  return SolveWith(J, is_constraint, dx, lambda, w, nullptr, dq);
}

bool WdlsSolver::Solve(const Eigen::Ref<const MatrixJ>& J,
                       const Eigen::Ref<const VectorX>& is_constraint,
                       const Eigen::Ref<const VectorX>& dx, double lambda, double w,
                       const VectorQ& z, VectorQ* dq) noexcept {
  return SolveWith(J, is_constraint, dx, lambda, w, &z, dq);
}

bool WdlsSolver::SolveWith(const Eigen::Ref<const MatrixJ>& J,
                           const Eigen::Ref<const VectorX>& is_constraint,
                           const Eigen::Ref<const VectorX>& dx, double lambda, double w,
                           const VectorQ* z, VectorQ* dq) noexcept {
  dq->resize(cols_);  // bounded storage: never allocates
  bool ok;
  if (fixed7_) {
    Eigen::Map<Eigen::Matrix<double, 7, 1>> dq7(dq->data());
    ok = SolveOn(J, is_constraint, dx, lambda, w, z, &fixed7_buf_, dq7);
  } else {
    ok = SolveOn(J, is_constraint, dx, lambda, w, z, &dyn_, *dq);
  }
  if (!ok) dq->setZero(cols_);
  return ok;
}

}  // namespace augtask
