#include "core/sigma_estimator.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <Eigen/SVD>

#include "core/demand.h"

namespace augtask {

namespace {

// One cyclic sweep (row order: (0,1), (0,2), …, (n−2,n−1)) of one-sided Jacobi rotations over
// all column pairs of B (rows×n), applied to V (n×n) alike. Templated on the storage so that
// the 7×7 instance unrolls. The cyclic order matters: each rotation sees the columns the
// previous ones turned, and one warm-started sweep tracks σ_n to ~1e-12; a round-robin order
// (disjoint pairs side by side, faster) measured 1e-5 on the same random walk.
//
// The rotations run in wavefront order, which computes exactly the row order's result: (i, j)
// needs columns i and j as the row order's earlier rotations left them, and those are (i, j′),
// (i′, i) and (i′, j) with j′ < j, i′ < i, all of smaller i + j. So the pairs are taken by
// anti-diagonal w = i + j = 1, 2, …, 2n−3; the pairs of one anti-diagonal share no column, so
// their angles are independent (the square roots and divisions overlap) and their rotations
// commute. Every rotation does the same arithmetic on the same operands as in the row order
// (the unit tests check bit equality); the chain of dependent angles shrinks from n(n−1)/2 to
// 2n−3 (21 → 11 for n = 7).
// The angles come from the columns of B; the rotations turn the columns of every matrix in
// `turned` (B and V, or one matrix that stacks B over V, so that a rotation is one loop).
template <class MatB, class... Mats>
void Sweep(const MatB& B, Mats&... turned) noexcept {
  const int cols = static_cast<int>(B.cols());
  for (int w = 1; w <= 2 * cols - 3; ++w) {
    const int first = w > cols - 1 ? w - (cols - 1) : 0;  // pairs (i, w − i), first ≤ i < w − i
    const int last = (w - 1) / 2;
    double c[kMaxJoints / 2];
    double s[kMaxJoints / 2];
    for (int i = first; i <= last; ++i) {
      const int j = w - i;
      CalcJacobiRotation(B.col(i).squaredNorm(), B.col(j).squaredNorm(), B.col(i).dot(B.col(j)),
                         &c[i - first], &s[i - first]);
    }
    for (int i = first; i <= last; ++i) {
      (RotateColumns(turned, i, w - i, c[i - first], s[i - first]), ...);
    }
  }
}

// The warm-started update on B = J V: `sweeps` sweeps (each rotation turning the columns of
// every matrix in `turned`), then σ̂ = min_i ‖B_i‖/‖V_i‖ over all columns, then V's columns
// back to unit length.
template <class MatJ, class MatB, class MatV, class... Mats>
double UpdateOn(const MatJ& J, int sweeps, MatB&& B, MatV&& V, Mats&... turned) noexcept {
  // Warm start: columns of B are J applied to last tick's right singular vectors.
  B.noalias() = J.lazyProduct(V);  // coefficient-based: small sizes, no GEMM packing
  for (int s = 0; s < sweeps; ++s) Sweep(B, turned...);
  double sigma = std::numeric_limits<double>::infinity();
  for (int i = 0; i < V.cols(); ++i) {
    // Keep V's columns at unit length (rounding drift); rotations keep them orthogonal.
    const double v_norm = V.col(i).norm();
    const double ratio = B.col(i).norm() / v_norm;
    sigma = ratio < sigma ? ratio : sigma;
    const double inv = 1.0 / v_norm;
    V.col(i) *= inv;
    B.col(i) *= inv;
  }
  return sigma;
}

}  // namespace

SigmaEstimator::SigmaEstimator(int rows, int cols, int sweeps)
    : rows_(rows), cols_(cols), sweeps_(sweeps), fixed7_(rows == 7 && cols == 7) {
  AUGTASK_DEMAND(rows >= 1 && rows <= kMaxTaskRows && cols >= 1 && cols <= kMaxJoints &&
                     sweeps >= 1,
                 "SigmaEstimator: bad sizes rows=" + std::to_string(rows) +
                     " cols=" + std::to_string(cols) + " sweeps=" + std::to_string(sweeps));
  V_.setIdentity(cols, cols);
  B_.setZero(rows, cols);
  BV7_.topRows<7>().setZero();
  BV7_.bottomRows<7>().setIdentity();
}

double SigmaEstimator::Reset(const Eigen::Ref<const MatrixJ>& J) noexcept {
  // Exact decomposition; JacobiSVD on bounded-size storage does not allocate.
  Eigen::JacobiSVD<MatrixJ> svd(J, Eigen::ComputeFullV);
  V_ = svd.matrixV();
  B_.noalias() = J * V_;
  if (fixed7_) {
    BV7_.topRows<7>() = B_;
    BV7_.bottomRows<7>() = V_;
  }
  sigma_min_ = rows_ < cols_ ? 0.0 : svd.singularValues()(cols_ - 1);
  return sigma_min_;
}

double SigmaEstimator::Update(const Eigen::Ref<const MatrixJ>& J) noexcept {
  if (fixed7_) {
    // J viewed as a compile-time 7×7 (no copy), so the products and sweeps unroll.
    const Eigen::Map<const Matrix7, 0, Eigen::OuterStride<>> J7(J.data(),
                                                                 Eigen::OuterStride<>(J.outerStride()));
    sigma_min_ = UpdateOn(J7, sweeps_, BV7_.topRows<7>(), BV7_.bottomRows<7>(), BV7_);
  } else {
    sigma_min_ = UpdateOn(J, sweeps_, B_, V_, B_, V_);
  }
  return sigma_min_;
}

double CalcExactSigmaMin(const Eigen::Ref<const MatrixJ>& J) {
  if (J.rows() < J.cols()) return 0.0;
  Eigen::JacobiSVD<MatrixJ> svd(J);
  return svd.singularValues()(J.cols() - 1);
}

}  // namespace augtask
