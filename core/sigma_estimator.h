#pragma once

#include <cmath>
#include <limits>

#include "notation.h"

namespace augtask {

/// The plane rotation [c s; −s c] that orthogonalises two columns with Gram matrix
/// [alpha gamma; gamma beta] (Golub & Van Loan, Alg. 8.4.1: t = sign(ζ)/(|ζ| + √(1+ζ²)),
/// ζ = (β−α)/(2γ), c = 1/√(1+t²), s = c t), written with τ = β − α, g = 2γ, u = |τ| + √(τ²+g²):
/// c = u/h, s = sign(τ) g/h, h = √(u²+g²): two square roots and one division in a chain instead
/// of two and three. Computed for every pair, whatever the data (fixed work); the identity is
/// selected when the pair is already orthogonal to working precision or a column is zero, and
/// then the arithmetic runs on safe stand-ins, so nothing divides by zero. Unlike the ratio ζ,
/// this form depends on scale: it wants column products within about 1e-150..1e150 (τ², g²
/// neither overflow nor go subnormal), which a robot's Jacobian is by far; an exactly zero
/// column still gets the identity.
inline void CalcJacobiRotation(double alpha, double beta, double gamma, double* c,
                               double* s) noexcept {
  constexpr double kEps2 =
      std::numeric_limits<double>::epsilon() * std::numeric_limits<double>::epsilon();
  const bool rotate = gamma * gamma > kEps2 * alpha * beta && gamma != 0.0;
  const double tau = rotate ? beta - alpha : 0.0;
  const double g = rotate ? 2.0 * gamma : 1.0;
  const double u = std::abs(tau) + std::sqrt(tau * tau + g * g);
  const double inv_h = 1.0 / std::sqrt(u * u + g * g);
  *c = rotate ? u * inv_h : 1.0;
  *s = rotate ? std::copysign(1.0, tau) * g * inv_h : 0.0;
}

/// Applies the plane rotation (c, s) to columns i and j of A: a_i ← c a_i − s a_j,
/// a_j ← s a_i + c a_j. The step of a one-sided Jacobi sweep, done to B = J V and to V alike.
template <class Mat>
inline void RotateColumns(Mat& A, int i, int j, double c, double s) noexcept {
  for (int row = 0; row < A.rows(); ++row) {
    const double ai = A(row, i);
    const double aj = A(row, j);
    A(row, i) = c * ai - s * aj;
    A(row, j) = s * ai + c * aj;
  }
}

/// Incremental estimate of the smallest singular value σ_n of a rows×n matrix J that changes
/// slowly from tick to tick (the paper's σ̂_n, after its ref. [14], Maciejewski & Klein).
///
/// Method (one-sided Jacobi, Hestenes): keep an orthonormal n×n matrix V from the previous tick;
/// form B = J V; apply a fixed number of cyclic sweeps of plane rotations to the columns of B
/// (and the same rotations to V) that orthogonalise each pair of columns. When B's columns are
/// mutually orthogonal, their norms are the singular values of J and V holds the right singular
/// vectors. Because J moves little in one tick, V from the last tick is nearly right and one
/// sweep brings the columns back to orthogonality to high accuracy (Jacobi converges
/// quadratically). A sweep's rotations run by anti-diagonal (i + j): exactly the row order's
/// result, with a shorter chain of dependent steps (see Sweep in the .cc).
///
/// The estimate is σ̂ = min_i ‖J v_i‖ / ‖v_i‖ over ALL columns: the columns are not sorted, and
/// after two singular values cross the smallest is no longer in the "last" column. For any
/// nonzero v, ‖J v‖/‖v‖ ≥ σ_n, so σ̂ never undershoots the true value (beyond rounding).
///
/// Fixed work: Update() always does `sweeps` × n(n−1)/2 rotations, whatever J is. A pair whose
/// columns are already orthogonal, or zero (a zero row or column of J, as a planar Jacobian has),
/// gets the identity rotation; nothing divides by zero and nothing iterates to convergence
/// (unlike KDL's svd_eigen_Macie, which loops forever on exactly zero columns).
///
/// No member function allocates after construction.
///
/// A 7×7 J (the seven-joint arm with a 7-row augmented task) runs the same algorithm, in the
/// same order, on compile-time-sized storage chosen at construction (unrolled loops; sums may
/// round differently). Other sizes use bounded dynamic storage (n ≤ kMaxJoints).
class SigmaEstimator {
 public:
  /// @param rows    rows of J (1..kMaxTaskRows)
  /// @param cols    columns n of J (1..kMaxJoints)
  /// @param sweeps  cyclic sweeps per Update (≥ 1); the work per tick is fixed by it.
  /// @throws std::invalid_argument on sizes out of range.
  SigmaEstimator(int rows, int cols, int sweeps = 1);

  /// Exact start: V ← right singular vectors of J (Eigen::JacobiSVD). Use at start and reset.
  /// @return σ_n of J.
  double Reset(const Eigen::Ref<const MatrixJ>& J) noexcept;

  /// One warm-started, fixed-work update from the current J (rows×n).
  /// @return the estimate σ̂_n.
  double Update(const Eigen::Ref<const MatrixJ>& J) noexcept;

  /// Last estimate.
  double sigma_min() const { return sigma_min_; }
  int sweeps() const { return sweeps_; }
  /// True if this size runs on the compile-time 7×7 storage.
  bool fixed_size() const { return fixed7_; }

 private:
  using Matrix7 = Eigen::Matrix<double, 7, 7>;

  int rows_;
  int cols_;
  int sweeps_;
  bool fixed7_;
  MatrixQ V_;
  MatrixJ B_;
  Eigen::Matrix<double, 14, 7> BV7_;  ///< B over V (7×7 each): one loop turns both
  double sigma_min_ = 0.0;
};

/// Exact smallest singular value σ_n of J (Eigen::JacobiSVD); for tests and diagnostics only,
/// never on the real-time path. For rows < n this is 0.
double CalcExactSigmaMin(const Eigen::Ref<const MatrixJ>& J);

}  // namespace augtask
