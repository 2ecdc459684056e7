#include "core/wdls.h"

#include <cmath>
#include <type_traits>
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
  U_.setZero(cols, rows);
  dx_c_.setZero(rows);
  t_.setZero(rows);
  S_.setIdentity(rows, rows);
  llt_s_.compute(S_);
  inv_diag_.setZero(cols);
  fixed7_buf_.llt.compute(fixed7_buf_.A + Eigen::Matrix<double, 7, 7>::Identity());
}

template <class Buf, class OutQ>
bool WdlsSolver::SolveOn(const Eigen::Ref<const MatrixJ>& J,
                         const Eigen::Ref<const VectorX>& is_constraint,
                         const Eigen::Ref<const VectorX>& dx, double lambda, double w,
                         const VectorQ* z, Buf* buf, OutQ& dq) noexcept {
  // Weighted rows: J̃ = W J and W δx, W = diag(1 or w), eqs. (8)–(10). J is viewed with the
  // buffer's compile-time size (7×7: unrolled; each entry is the same one product either way).
  using MatJ = decltype(buf->Jw);
  const Eigen::Map<const MatJ, 0, Eigen::OuterStride<>> J_sized(
      J.data(), J.rows(), J.cols(), Eigen::OuterStride<>(J.outerStride()));
  for (int r = 0; r < buf->Jw.rows(); ++r) buf->dxw[r] = 1.0 + is_constraint[r] * (w - 1.0);
  buf->Jw.noalias() = buf->dxw.asDiagonal() * J_sized;
  buf->dxw.array() *= dx.array();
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
  solved_ = ok;
  return ok;
}

template <class MatL>
bool WdlsSolver::ReleasedOn(const MatL& L, const Eigen::Ref<const MatrixJ>& J,
                            const Eigen::Ref<const VectorX>& is_constraint,
                            const Eigen::Ref<const VectorX>& dx, double gamma,
                            const VectorQ& dq0, VectorQ* dq1) noexcept {
  constexpr int kN = MatL::RowsAtCompileTime;
  const int n = kN == Eigen::Dynamic ? cols_ : kN;  // 7: loops of fixed length
  // J_Cᵀ (columns of U_), δx_C and J_C δq0 (into t_).
  int m = 0;
  for (int r = 0; r < J.rows(); ++r) {
    if (is_constraint[r] == 0.0) continue;
    U_.col(m).head(n) = J.row(r).transpose();
    dx_c_[m] = dx[r];
    t_[m] = J.row(r).dot(dq0);
    ++m;
  }
  *dq1 = dq0;
  if (m == 0) return true;
  // Z = L⁻¹ J_Cᵀ (forward substitution by the reciprocals of L's diagonal); J_C A⁻¹ J_Cᵀ = ZᵀZ.
  for (int i = 0; i < n; ++i) inv_diag_[i] = 1.0 / L(i, i);
  for (int c = 0; c < m; ++c) {
    for (int i = 0; i < n; ++i) {
      double v = U_(i, c);
      for (int k = 0; k < i; ++k) v -= L(i, k) * U_(k, c);
      U_(i, c) = v * inv_diag_[i];
    }
  }
  for (int a = 0; a < m; ++a) {
    for (int c = 0; c <= a; ++c) {
      S_(a, c) = S_(c, a) = (a == c ? 1.0 : 0.0) + gamma * U_.col(a).head(n).dot(U_.col(c).head(n));
    }
  }
  // U = L⁻ᵀ Z = A⁻¹ J_Cᵀ (back substitution).
  for (int c = 0; c < m; ++c) {
    for (int i = n - 1; i >= 0; --i) {
      double v = U_(i, c);
      for (int k = i + 1; k < n; ++k) v -= L(k, i) * U_(k, c);
      U_(i, c) = v * inv_diag_[i];
    }
  }
  // J_C y = J_C δq0 + γ (J_C U) δx_C, with J_C U = (S − I)/γ: t += (S − I) δx_C.
  if (m == 1) {  // one constraint row (the paper's tasks): S and t are numbers
    const double s = S_(0, 0);
    if (!(s > 0.0)) return false;
    const double t0 = (t_[0] + (s - 1.0) * dx_c_[0]) / s;
    const double k = gamma * (dx_c_[0] - t0);
    for (int i = 0; i < n; ++i) (*dq1)[i] += k * U_(i, 0);
    return dq1->allFinite();
  }
  auto S = S_.topLeftCorner(m, m);
  auto t = t_.head(m);
  auto dxc = dx_c_.head(m);
  t += S * dxc - dxc;
  llt_s_.compute(S);
  if (llt_s_.info() != Eigen::Success) return false;
  llt_s_.solveInPlace(t);
  // δq1 = y − γ U S⁻¹ J_C y, y = δq0 + γ U δx_C.
  dq1->head(n) += gamma * (U_.topLeftCorner(n, m) * (dxc - t));
  return dq1->allFinite();
}

bool WdlsSolver::SolveReleased(const Eigen::Ref<const MatrixJ>& J,
                               const Eigen::Ref<const VectorX>& is_constraint,
                               const Eigen::Ref<const VectorX>& dx, double w, double w_released,
                               const VectorQ& dq0, VectorQ* dq1) noexcept {
  dq1->resize(cols_);
  const double gamma = w_released * w_released - w * w;
  const bool ok = fixed7_ ? ReleasedOn(fixed7_buf_.llt.matrixLLT(), J, is_constraint, dx, gamma,
                                       dq0, dq1)
                          : ReleasedOn(dyn_.llt.matrixLLT(), J, is_constraint, dx, gamma, dq0,
                                       dq1);
  if (!ok || !solved_) dq1->setZero(cols_);
  return ok && solved_;
}

template <class MatL>
void WdlsSolver::InverseOn(const MatL& L, MatrixQ* G) noexcept {
  constexpr int kN = MatL::RowsAtCompileTime;
  const int n = kN == Eigen::Dynamic ? cols_ : kN;  // 7: loops of fixed length
  // Fixed-size work for 7 joints (bounded storage otherwise: no allocation either way).
  using Local = std::conditional_t<kN == Eigen::Dynamic, MatrixQ, Eigen::Matrix<double, 7, 7>>;
  Local Li(n, n), Gl(n, n);
  // L⁻¹ (lower triangular, column by column).
  for (int i = 0; i < n; ++i) inv_diag_[i] = 1.0 / L(i, i);
  for (int j = 0; j < n; ++j) {
    Li(j, j) = inv_diag_[j];
    for (int i = j + 1; i < n; ++i) {
      double v = 0.0;
      for (int k = j; k < i; ++k) v -= L(i, k) * Li(k, j);
      Li(i, j) = v * inv_diag_[i];
    }
  }
  // G = A⁻¹ = L⁻ᵀ L⁻¹, symmetric: its lower triangle, G_ij = Σ_{k ≥ i} L⁻¹_ki L⁻¹_kj, i ≥ j.
  for (int j = 0; j < n; ++j) {
    for (int i = j; i < n; ++i) {
      double v = 0.0;
      for (int k = i; k < n; ++k) v += Li(k, i) * Li(k, j);
      Gl(i, j) = v;
    }
  }
  *G = Gl;
}

bool WdlsSolver::Inverse(MatrixQ* G) noexcept {
  const int n = cols_;
  G->resize(n, n);  // bounded storage: never allocates
  if (fixed7_) {
    InverseOn(fixed7_buf_.llt.matrixLLT(), G);
  } else {
    InverseOn(dyn_.llt.matrixLLT(), G);
  }
  if (!solved_) G->setIdentity(n, n);
  return solved_;
}

}  // namespace augtask
