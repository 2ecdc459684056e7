#include "controller/sigma_estimator.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <Eigen/SVD>

namespace augtask {

SigmaEstimator::SigmaEstimator(int rows, int cols, int sweeps)
    : rows_(rows), cols_(cols), sweeps_(sweeps) {
  if (rows < 1 || rows > kMaxTaskRows || cols < 1 || cols > kMaxJoints || sweeps < 1) {
    throw std::invalid_argument("SigmaEstimator: bad sizes rows=" + std::to_string(rows) +
                                " cols=" + std::to_string(cols) +
                                " sweeps=" + std::to_string(sweeps));
  }
  V_.setIdentity(cols, cols);
  B_.setZero(rows, cols);
}

double SigmaEstimator::Reset(const Eigen::Ref<const MatrixJ>& J) noexcept {
  // Exact decomposition; JacobiSVD on bounded-size storage does not allocate.
  Eigen::JacobiSVD<MatrixJ> svd(J, Eigen::ComputeFullV);
  V_ = svd.matrixV();
  B_.noalias() = J * V_;
  sigma_min_ = rows_ < cols_ ? 0.0 : svd.singularValues()(cols_ - 1);
  return sigma_min_;
}

double SigmaEstimator::Update(const Eigen::Ref<const MatrixJ>& J) noexcept {
  // Warm start: columns of B are J applied to last tick's right singular vectors.
  B_.noalias() = J.lazyProduct(V_);  // coefficient-based: small sizes, no GEMM packing
  // A fixed number of sweeps; then the estimate from all columns.
  for (int s = 0; s < sweeps_; ++s) Sweep();
  double sigma = std::numeric_limits<double>::infinity();
  for (int i = 0; i < cols_; ++i) {
    const double ratio = B_.col(i).norm() / V_.col(i).norm();
    sigma = ratio < sigma ? ratio : sigma;
  }
  // Keep V's columns at unit length (rounding drift); rotations keep them orthogonal.
  for (int i = 0; i < cols_; ++i) {
    const double inv = 1.0 / V_.col(i).norm();
    V_.col(i) *= inv;
    B_.col(i) *= inv;
  }
  sigma_min_ = sigma;
  return sigma;
}

void SigmaEstimator::Sweep() noexcept {
  constexpr double kEps2 = std::numeric_limits<double>::epsilon() *
                           std::numeric_limits<double>::epsilon();
  for (int i = 0; i < cols_ - 1; ++i) {
    for (int j = i + 1; j < cols_; ++j) {
      // The 2×2 Gram matrix of columns i and j: [alpha gamma; gamma beta].
      const double alpha = B_.col(i).squaredNorm();
      const double beta = B_.col(j).squaredNorm();
      const double gamma = B_.col(i).dot(B_.col(j));
      // Rotation that diagonalises it (Golub & Van Loan, Alg. 8.4.1). Computed for every pair,
      // whatever the data (fixed work); the identity is selected when the pair is already
      // orthogonal to working precision or a column is zero, so nothing divides by zero.
      const bool rotate = gamma * gamma > kEps2 * alpha * beta && gamma != 0.0;
      const double g = rotate ? gamma : 1.0;
      const double zeta = (beta - alpha) / (2.0 * g);
      // For huge |zeta| the square root overflows to inf and t → 0: still well defined.
      const double t = std::copysign(1.0, zeta) / (std::abs(zeta) + std::sqrt(1.0 + zeta * zeta));
      const double c_rot = 1.0 / std::sqrt(1.0 + t * t);
      const double c = rotate ? c_rot : 1.0;
      const double s = rotate ? c_rot * t : 0.0;
      // Apply to B and V columns i, j.
      for (int r = 0; r < rows_; ++r) {
        const double bi = B_(r, i);
        const double bj = B_(r, j);
        B_(r, i) = c * bi - s * bj;
        B_(r, j) = s * bi + c * bj;
      }
      for (int r = 0; r < cols_; ++r) {
        const double vi = V_(r, i);
        const double vj = V_(r, j);
        V_(r, i) = c * vi - s * vj;
        V_(r, j) = s * vi + c * vj;
      }
    }
  }
}

double CalcExactSigmaMin(const Eigen::Ref<const MatrixJ>& J) {
  if (J.rows() < J.cols()) return 0.0;
  Eigen::JacobiSVD<MatrixJ> svd(J);
  return svd.singularValues()(J.cols() - 1);
}

}  // namespace augtask
