#include "controller/sigma_estimator.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <Eigen/SVD>

namespace augtask {

namespace {

// The plane rotation [c s; −s c] that orthogonalises two columns with Gram matrix
// [alpha gamma; gamma beta] (Golub & Van Loan, Alg. 8.4.1: t = sign(ζ)/(|ζ| + √(1+ζ²)),
// ζ = (β−α)/(2γ), c = 1/√(1+t²), s = c t), written with τ = β − α, g = 2γ, u = |τ| + √(τ²+g²):
// c = u/h, s = sign(τ) g/h, h = √(u²+g²): two square roots and one division in a chain instead
// of two and three. Computed for every pair, whatever the data (fixed work); the identity is
// selected when the pair is already orthogonal to working precision or a column is zero, and
// then the arithmetic runs on safe stand-ins, so nothing divides by zero. Unlike the ratio ζ,
// this form depends on scale: it wants column products within about 1e-150..1e150 (τ², g²
// neither overflow nor go subnormal), which a robot's Jacobian is by far; an exactly zero
// column still gets the identity.
inline void CalcRotation(double alpha, double beta, double gamma, double* c, double* s) noexcept {
  constexpr double kEps2 = std::numeric_limits<double>::epsilon() *
                           std::numeric_limits<double>::epsilon();
  const bool rotate = gamma * gamma > kEps2 * alpha * beta && gamma != 0.0;
  const double tau = rotate ? beta - alpha : 0.0;
  const double g = rotate ? 2.0 * gamma : 1.0;
  const double u = std::abs(tau) + std::sqrt(tau * tau + g * g);
  const double inv_h = 1.0 / std::sqrt(u * u + g * g);
  *c = rotate ? u * inv_h : 1.0;
  *s = rotate ? std::copysign(1.0, tau) * g * inv_h : 0.0;
}

// One cyclic sweep (row order: (0,1), (0,2), …, (n−2,n−1)) of one-sided Jacobi rotations over
// all column pairs of B (rows×n), applied to V (n×n) alike. Templated on the storage so that
// the 7×7 instance unrolls. The cyclic order matters: each rotation sees the columns the
// previous ones turned, and one warm-started sweep tracks σ_n to ~1e-12; a round-robin order
// (disjoint pairs side by side, faster) measured 1e-5 on the same random walk.
template <class MatB, class MatV>
void Sweep(MatB& B, MatV& V) noexcept {
  const int cols = static_cast<int>(V.cols());
  for (int i = 0; i < cols - 1; ++i) {
    for (int j = i + 1; j < cols; ++j) {
      double c, s;
      CalcRotation(B.col(i).squaredNorm(), B.col(j).squaredNorm(), B.col(i).dot(B.col(j)), &c, &s);
      RotateColumns(B, i, j, c, s);
      RotateColumns(V, i, j, c, s);
    }
  }
}

// The warm-started update on B = J V: `sweeps` sweeps, then σ̂ = min_i ‖B_i‖/‖V_i‖ over all
// columns, then V's columns back to unit length.
template <class MatJ, class MatB, class MatV>
double UpdateOn(const MatJ& J, int sweeps, MatB& B, MatV& V) noexcept {
  // Warm start: columns of B are J applied to last tick's right singular vectors.
  B.noalias() = J.lazyProduct(V);  // coefficient-based: small sizes, no GEMM packing
  for (int s = 0; s < sweeps; ++s) Sweep(B, V);
  double sigma = std::numeric_limits<double>::infinity();
  for (int i = 0; i < V.cols(); ++i) {
    const double ratio = B.col(i).norm() / V.col(i).norm();
    sigma = ratio < sigma ? ratio : sigma;
  }
  // Keep V's columns at unit length (rounding drift); rotations keep them orthogonal.
  for (int i = 0; i < V.cols(); ++i) {
    const double inv = 1.0 / V.col(i).norm();
    V.col(i) *= inv;
    B.col(i) *= inv;
  }
  return sigma;
}

}  // namespace

SigmaEstimator::SigmaEstimator(int rows, int cols, int sweeps)
    : rows_(rows), cols_(cols), sweeps_(sweeps), fixed7_(rows == 7 && cols == 7) {
  if (rows < 1 || rows > kMaxTaskRows || cols < 1 || cols > kMaxJoints || sweeps < 1) {
    throw std::invalid_argument("SigmaEstimator: bad sizes rows=" + std::to_string(rows) +
                                " cols=" + std::to_string(cols) +
                                " sweeps=" + std::to_string(sweeps));
  }
  V_.setIdentity(cols, cols);
  B_.setZero(rows, cols);
  V7_.setIdentity();
  B7_.setZero();
}

double SigmaEstimator::Reset(const Eigen::Ref<const MatrixJ>& J) noexcept {
  // Exact decomposition; JacobiSVD on bounded-size storage does not allocate.
  Eigen::JacobiSVD<MatrixJ> svd(J, Eigen::ComputeFullV);
  V_ = svd.matrixV();
  B_.noalias() = J * V_;
  if (fixed7_) {
    V7_ = V_;
    B7_ = B_;
  }
  sigma_min_ = rows_ < cols_ ? 0.0 : svd.singularValues()(cols_ - 1);
  return sigma_min_;
}

double SigmaEstimator::Update(const Eigen::Ref<const MatrixJ>& J) noexcept {
  if (fixed7_) {
    // J viewed as a compile-time 7×7 (no copy), so the products and sweeps unroll.
    const Eigen::Map<const Matrix7, 0, Eigen::OuterStride<>> J7(J.data(),
                                                                 Eigen::OuterStride<>(J.outerStride()));
    sigma_min_ = UpdateOn(J7, sweeps_, B7_, V7_);
  } else {
    sigma_min_ = UpdateOn(J, sweeps_, B_, V_);
  }
  return sigma_min_;
}

double CalcExactSigmaMin(const Eigen::Ref<const MatrixJ>& J) {
  if (J.rows() < J.cols()) return 0.0;
  Eigen::JacobiSVD<MatrixJ> svd(J);
  return svd.singularValues()(J.cols() - 1);
}

}  // namespace augtask
