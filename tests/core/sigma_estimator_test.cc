#include "core/sigma_estimator.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include <Eigen/QR>
#include <Eigen/SVD>
#include <gtest/gtest.h>

namespace augtask {
namespace {

Eigen::MatrixXd RandomOrthogonal(int n, std::mt19937* rng) {
  std::normal_distribution<double> g;
  Eigen::MatrixXd A(n, n);
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c) A(r, c) = g(*rng);
  return Eigen::HouseholderQR<Eigen::MatrixXd>(A).householderQ();
}

Eigen::MatrixXd Rotation(int n, int i, int j, double angle) {
  Eigen::MatrixXd R = Eigen::MatrixXd::Identity(n, n);
  R(i, i) = R(j, j) = std::cos(angle);
  R(i, j) = -std::sin(angle);
  R(j, i) = std::sin(angle);
  return R;
}

// J(t) = U(t) diag(s(t)) V(t)^T with the two smallest singular values crossing at t = 0.5 and
// the singular vectors turning; 1000 ticks as at 1 kHz.
TEST(SigmaEstimator, TracksTheMinimumThroughACrossing) {
  const int n = 7;
  std::mt19937 rng(3);
  const Eigen::MatrixXd U0 = RandomOrthogonal(n, &rng);
  const Eigen::MatrixXd V0 = RandomOrthogonal(n, &rng);
  auto make_j = [&](double t, double* sigma_min) {
    Eigen::VectorXd s(n);
    s << 3.0, 2.5, 2.0, 1.5, 1.0, 0.02 + 0.06 * t, 0.08 - 0.06 * t;  // cross at t = 0.5
    *sigma_min = s.minCoeff();
    const Eigen::MatrixXd U = U0 * Rotation(n, 0, 6, 0.8 * t) * Rotation(n, 5, 6, 0.3 * t);
    const Eigen::MatrixXd V = V0 * Rotation(n, 1, 5, 0.5 * t) * Rotation(n, 5, 6, -0.4 * t);
    return MatrixJ(U * s.asDiagonal() * V.transpose());
  };
  double sigma = 0.0;
  SigmaEstimator est(n, n, 1);
  est.Reset(make_j(0.0, &sigma));
  EXPECT_NEAR(est.sigma_min(), sigma, 1e-14);
  double worst_above = 0.0;
  for (int k = 1; k <= 1000; ++k) {
    const MatrixJ J = make_j(k * 1e-3, &sigma);
    const double exact = CalcExactSigmaMin(J);
    ASSERT_NEAR(exact, sigma, 1e-12);
    const double estimate = est.Update(J);
    EXPECT_GE(estimate, exact - 1e-12) << "tick " << k;
    EXPECT_LE(estimate, exact + 1e-8) << "tick " << k;
    worst_above = std::max(worst_above, estimate - exact);
  }
  RecordProperty("worst_overestimate", std::to_string(worst_above));
}

TEST(SigmaEstimator, ExactlyZeroRowsAndColumnsTerminate) {
  // A planar Jacobian embedded in 6 rows: four zero rows; also a zero column.
  MatrixJ J = MatrixJ::Zero(6, 3);
  J(0, 0) = -1.2;
  J(0, 1) = -0.4;
  J(1, 0) = 0.9;
  J(1, 1) = 0.7;
  SigmaEstimator est(6, 3, 2);
  est.Reset(J);
  for (int k = 0; k < 10; ++k) {
    const double s = est.Update(J);
    EXPECT_TRUE(std::isfinite(s));
    EXPECT_NEAR(s, 0.0, 1e-15);  // column 3 is zero
  }
  const MatrixJ Z = MatrixJ::Zero(4, 4);
  SigmaEstimator zero(4, 4, 1);
  zero.Reset(Z);
  EXPECT_EQ(zero.Update(Z), 0.0);
}

// A near-singular 7×7 J whose every entry takes a N(0, step) random-walk step per tick, for
// 10,000 ticks: the estimate stays within [exact - 1e-12, exact + 1e-8] at every tick.
void ExpectExactOnRandomWalk(double step, int sweeps, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0.0, step);
  const int n = 7;
  MatrixJ J = MatrixJ(RandomOrthogonal(n, &rng));
  J.col(3) *= 1e-3;  // near-singular
  SigmaEstimator est(n, n, sweeps);
  est.Reset(J);
  for (int k = 0; k < 10000; ++k) {
    for (int r = 0; r < n; ++r)
      for (int c = 0; c < n; ++c) J(r, c) += g(rng);
    const double exact = CalcExactSigmaMin(J);
    const double estimate = est.Update(J);
    ASSERT_GE(estimate, exact - 1e-12) << k;
    ASSERT_LE(estimate, exact + 1e-8) << k;
  }
}

// ||dJ||_F ~ 7e-4 per tick: like a joint-space speed of about 1 rad/s at 1 kHz for these
// unit-size Jacobians. One sweep per tick suffices.
TEST(SigmaEstimator, NeverBelowTheExactValueOnARandomWalk) { ExpectExactOnRandomWalk(1e-4, 1, 9); }

// Ten times faster change needs a second sweep for the same accuracy; sweeps per tick is a
// fixed setting (scenario key solver.estimator_sweeps).
TEST(SigmaEstimator, TwoSweepsFollowAFasterRandomWalk) { ExpectExactOnRandomWalk(1e-3, 2, 10); }

TEST(SigmaEstimator, MoreRowsThanColumnsAndFewerRows) {
  std::mt19937 rng(4);
  std::normal_distribution<double> g;
  MatrixJ tall(8, 5), wide(3, 5);
  for (int r = 0; r < 8; ++r)
    for (int c = 0; c < 5; ++c) tall(r, c) = g(rng);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 5; ++c) wide(r, c) = g(rng);
  SigmaEstimator a(8, 5, 1), b(3, 5, 1);
  a.Reset(tall);
  b.Reset(wide);
  EXPECT_NEAR(a.Update(tall), CalcExactSigmaMin(tall), 1e-12);
  EXPECT_NEAR(b.Update(wide), 0.0, 1e-12);
}

// The 7×7 size runs on compile-time storage; an 8×7 J (the same J and a zero row: the same
// singular values) runs on the bounded dynamic storage. Both give the same estimates.
TEST(SigmaEstimator, FixedSizeSevenBySevenMatchesTheDynamicPath) {
  std::mt19937 rng(12);
  std::normal_distribution<double> g(0.0, 1e-4);
  MatrixJ J = MatrixJ(RandomOrthogonal(7, &rng));
  J.col(2) *= 1e-2;
  MatrixJ J8 = MatrixJ::Zero(8, 7);
  SigmaEstimator fixed(7, 7), dynamic(8, 7);
  ASSERT_TRUE(fixed.fixed_size());
  ASSERT_FALSE(dynamic.fixed_size());
  J8.topRows(7) = J;
  fixed.Reset(J);
  dynamic.Reset(J8);
  double worst = 0.0;
  for (int k = 0; k < 2000; ++k) {
    for (int r = 0; r < 7; ++r)
      for (int c = 0; c < 7; ++c) J(r, c) += g(rng);
    J8.topRows(7) = J;
    worst = std::max(worst, std::abs(fixed.Update(J) - dynamic.Update(J8)));
  }
  EXPECT_LT(worst, 1e-12);
}

// The estimator runs a sweep's rotations by anti-diagonal (i + j) instead of in the row order
// (0,1), (0,2), …; that is claimed to compute exactly the row order's result. The oracle: the
// row-ordered update written out, on the estimator's storage types (so that every dot product
// and rotation rounds the same way); the estimates must agree bit for bit.
template <class MatJ, class MatB, class MatV>
double RowOrderUpdate(const MatJ& J, MatB& B, MatV& V) {
  B.noalias() = J.lazyProduct(V);
  for (int i = 0; i < V.cols() - 1; ++i) {
    for (int j = i + 1; j < V.cols(); ++j) {
      double c, s;
      CalcJacobiRotation(B.col(i).squaredNorm(), B.col(j).squaredNorm(), B.col(i).dot(B.col(j)),
                         &c, &s);
      RotateColumns(B, i, j, c, s);
      RotateColumns(V, i, j, c, s);
    }
  }
  double sigma = std::numeric_limits<double>::infinity();
  for (int i = 0; i < V.cols(); ++i) sigma = std::min(sigma, B.col(i).norm() / V.col(i).norm());
  for (int i = 0; i < V.cols(); ++i) {
    const double inv = 1.0 / V.col(i).norm();
    V.col(i) *= inv;
    B.col(i) *= inv;
  }
  return sigma;
}

template <class MatJ, class MatB, class MatV>
void ExpectRowOrderResult(int rows, int cols, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0.0, 1e-3);
  MatrixJ J = MatrixJ(RandomOrthogonal(std::max(rows, cols), &rng)).topLeftCorner(rows, cols);
  J.col(1) *= 1e-3;
  SigmaEstimator est(rows, cols, 1);
  est.Reset(J);
  MatJ J_ref = J;
  MatV V = Eigen::JacobiSVD<MatrixJ>(J, Eigen::ComputeFullV).matrixV();
  MatB B = J_ref * V;
  for (int k = 0; k < 1000; ++k) {
    for (int r = 0; r < rows; ++r)
      for (int c = 0; c < cols; ++c) J(r, c) += g(rng);
    J_ref = J;
    ASSERT_EQ(est.Update(J), RowOrderUpdate(J_ref, B, V)) << "tick " << k;
  }
}

TEST(SigmaEstimator, WavefrontOrderComputesTheRowOrderExactly) {
  using Matrix7 = Eigen::Matrix<double, 7, 7>;
  ExpectRowOrderResult<Matrix7, Matrix7, Matrix7>(7, 7, 21);  // the compile-time 7×7 path
  ExpectRowOrderResult<MatrixJ, MatrixJ, MatrixQ>(6, 7, 22);  // bounded dynamic, wide
  ExpectRowOrderResult<MatrixJ, MatrixJ, MatrixQ>(9, 8, 23);  // tall, even n
}

TEST(SigmaEstimator, RejectsBadSizes) {
  EXPECT_THROW(SigmaEstimator(0, 3), std::invalid_argument);
  EXPECT_THROW(SigmaEstimator(3, kMaxJoints + 1), std::invalid_argument);
  EXPECT_THROW(SigmaEstimator(3, 3, 0), std::invalid_argument);
}

}  // namespace
}  // namespace augtask
