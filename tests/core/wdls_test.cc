#include "core/wdls.h"

#include <cmath>
#include <random>

#include <Eigen/LU>
#include <Eigen/SVD>
#include <gtest/gtest.h>

namespace augtask {
namespace {

MatrixJ RandomMatrix(int rows, int cols, std::mt19937* rng) {
  std::normal_distribution<double> g;
  MatrixJ J(rows, cols);
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) J(r, c) = g(*rng);
  return J;
}

VectorX RandomVector(int n, std::mt19937* rng) {
  std::normal_distribution<double> g;
  VectorX v(n);
  for (int i = 0; i < n; ++i) v[i] = g(*rng);
  return v;
}

TEST(Wdls, UndampedUnweightedSquareSolveIsTheInverse) {
  std::mt19937 rng(1);
  for (int n : {2, 7, 16}) {
    for (int trial = 0; trial < 20; ++trial) {
      const MatrixJ J = RandomMatrix(n, n, &rng);
      const VectorX dx = RandomVector(n, &rng);
      VectorX mask = VectorX::Zero(n);
      mask[n - 1] = 1.0;  // a constraint row, weighted by w = 1
      WdlsSolver solver(n, n);
      VectorQ dq;
      ASSERT_TRUE(solver.Solve(J, mask, dx, 0.0, 1.0, &dq));
      const Eigen::MatrixXd Jd = J;
      const Eigen::VectorXd expected = Jd.partialPivLu().solve(Eigen::VectorXd(dx));
      // Relative to the solution's size (conditioning of random J varies).
      EXPECT_LT((Eigen::VectorXd(dq) - expected).norm(), 1e-10 * (1.0 + expected.norm()))
          << "n=" << n << " trial " << trial;
    }
  }
}

TEST(Wdls, DampedWeightedSolveEqualsSvdFormEq13) {
  std::mt19937 rng(2);
  for (int n : {2, 7}) {
    for (int trial = 0; trial < 20; ++trial) {
      MatrixJ J = RandomMatrix(n, n, &rng);
      const VectorX dx = RandomVector(n, &rng);
      VectorX mask = VectorX::Zero(n);
      mask[n - 1] = 1.0;
      const double lambda = 0.05 + 0.01 * trial;
      const double w = 0.1 + 0.04 * trial;
      WdlsSolver solver(n, n);
      VectorQ dq;
      ASSERT_TRUE(solver.Solve(J, mask, dx, lambda, w, &dq));
      // Eq. (13): dq = sum_i sigma_i / (sigma_i^2 + lambda^2) v_i u_i^T (W dx), SVD of W J.
      Eigen::MatrixXd W = Eigen::MatrixXd::Identity(n, n);
      W(n - 1, n - 1) = w;
      const Eigen::MatrixXd Jw = W * Eigen::MatrixXd(J);
      const Eigen::VectorXd dxw = W * Eigen::VectorXd(dx);
      Eigen::JacobiSVD<Eigen::MatrixXd> svd(Jw, Eigen::ComputeFullU | Eigen::ComputeFullV);
      Eigen::VectorXd expected = Eigen::VectorXd::Zero(n);
      for (int i = 0; i < n; ++i) {
        const double s = svd.singularValues()[i];
        expected += s / (s * s + lambda * lambda) * svd.matrixV().col(i) *
                    svd.matrixU().col(i).dot(dxw);
      }
      EXPECT_LT((Eigen::VectorXd(dq) - expected).norm(), 1e-10) << "n=" << n << " trial " << trial;
    }
  }
}

// The 7×7 size runs on compile-time storage; the same task with an extra zero row (8×7, the
// same normal equations) runs on the bounded dynamic storage. Both give the same step.
TEST(Wdls, FixedSizeSevenBySevenMatchesTheDynamicPath) {
  std::mt19937 rng(5);
  WdlsSolver fixed(7, 7), dynamic(8, 7);
  ASSERT_TRUE(fixed.fixed_size());
  ASSERT_FALSE(dynamic.fixed_size());
  for (int trial = 0; trial < 20; ++trial) {
    const MatrixJ J = RandomMatrix(7, 7, &rng);
    const VectorX dx = RandomVector(7, &rng);
    VectorX mask = VectorX::Zero(7);
    mask[6] = 1.0;
    MatrixJ J8 = MatrixJ::Zero(8, 7);
    J8.topRows(7) = J;
    VectorX dx8 = VectorX::Zero(8), mask8 = VectorX::Zero(8);
    dx8.head(7) = dx;
    mask8.head(7) = mask;
    const double lambda = 0.01 * trial, w = 0.1 + 0.04 * trial;
    VectorQ a, b;
    ASSERT_TRUE(fixed.Solve(J, mask, dx, lambda, w, &a));
    ASSERT_TRUE(dynamic.Solve(J8, mask8, dx8, lambda, w, &b));
    EXPECT_LT((a - b).norm(), 1e-12 * (1.0 + b.norm())) << trial;
  }
}

// The released step from the weighted solve's factor (Woodbury) is the direct solve with the
// released weight: 7×7 (fixed storage) and 9×7, 5×4 (dynamic), with 0 to 3 constraint rows,
// damped and undamped, at every w of the schedule's range.
TEST(Wdls, ReleasedStepFromTheFactorEqualsTheDirectSolve) {
  std::mt19937 rng(11);
  struct Size { int rows, cols, constraints; };
  for (const Size size : {Size{7, 7, 1}, Size{7, 7, 0}, Size{7, 7, 3}, Size{9, 7, 2},
                          Size{5, 4, 1}}) {
    WdlsSolver solver(size.rows, size.cols), direct(size.rows, size.cols);
    for (int trial = 0; trial < 20; ++trial) {
      const MatrixJ J = RandomMatrix(size.rows, size.cols, &rng);
      const VectorX dx = RandomVector(size.rows, &rng);
      VectorX mask = VectorX::Zero(size.rows);
      mask.tail(size.constraints).setOnes();
      const double lambda = trial % 2 == 0 ? 0.0 : 0.02 * trial;
      const double w = 0.1 + 0.045 * trial, w_released = 1e-3;
      if (lambda == 0.0 && size.rows - size.constraints < size.cols) continue;  // singular A₁
      VectorQ dq0, dq1, expected;
      ASSERT_TRUE(solver.Solve(J, mask, dx, lambda, w, &dq0));
      ASSERT_TRUE(solver.SolveReleased(J, mask, dx, w, w_released, dq0, &dq1));
      ASSERT_TRUE(direct.Solve(J, mask, dx, lambda, w_released, &expected));
      EXPECT_LT((dq1 - expected).norm(), 1e-9 * (1.0 + expected.norm()))
          << size.rows << "x" << size.cols << " m=" << size.constraints << " trial " << trial;
    }
  }
}

// Without a valid factor (the weighted solve failed) there is no released step either.
TEST(Wdls, ReleasedStepAfterAFailedSolveIsZero) {
  const MatrixJ J = MatrixJ::Zero(2, 2);
  VectorX dx(2), mask(2);
  dx << 1.0, 1.0;
  mask << 0.0, 1.0;
  WdlsSolver solver(2, 2);
  VectorQ dq0, dq1 = VectorQ::Ones(2);
  EXPECT_FALSE(solver.Solve(J, mask, dx, 0.0, 1.0, &dq0));
  EXPECT_FALSE(solver.SolveReleased(J, mask, dx, 1.0, 1e-3, dq0, &dq1));
  EXPECT_EQ(dq1, VectorQ::Zero(2));
}

TEST(Wdls, RectangularTasksAndZeroRowsAreHandled) {
  // A 6-row task of a 2-joint arm with four zero rows (planar arm's z, rx, ry rows): damped.
  MatrixJ J = MatrixJ::Zero(6, 2);
  J(0, 0) = -1.0;
  J(0, 1) = -0.5;
  J(1, 0) = 1.0;
  J(5, 0) = 1.0;
  J(5, 1) = 1.0;
  VectorX dx = VectorX::Zero(6);
  dx[0] = 1e-3;
  WdlsSolver solver(6, 2);
  VectorQ dq;
  ASSERT_TRUE(solver.Solve(J, VectorX::Zero(6), dx, 0.01, 1.0, &dq));
  EXPECT_TRUE(dq.allFinite());
}

TEST(Wdls, SingularUndampedSolveFailsSafelyWithZeroStep) {
  const MatrixJ J = MatrixJ::Zero(2, 2);
  VectorX dx(2);
  dx << 1.0, 1.0;
  WdlsSolver solver(2, 2);
  VectorQ dq = VectorQ::Ones(2);
  EXPECT_FALSE(solver.Solve(J, VectorX::Zero(2), dx, 0.0, 1.0, &dq));
  EXPECT_EQ(dq, VectorQ::Zero(2));
}

// The saturation's G (StepLimits): the lower triangle of A⁻¹, on the fixed 7×7 and the dynamic
// storage, against Eigen's inverse of A = J̃ᵀJ̃ + λ²I.
TEST(Wdls, InverseIsTheNormalMatrixsInverse) {
  std::mt19937 rng(9);
  for (int rows : {7, 6}) {
    for (int trial = 0; trial < 10; ++trial) {
      const MatrixJ J = RandomMatrix(rows, 7, &rng);
      const VectorX dx = RandomVector(rows, &rng);
      VectorX mask = VectorX::Zero(rows);
      mask[rows - 1] = 1.0;
      const double lambda = 0.05, w = 0.3;
      WdlsSolver solver(rows, 7);
      VectorQ dq;
      ASSERT_TRUE(solver.Solve(J, mask, dx, lambda, w, &dq));
      MatrixQ G;
      ASSERT_TRUE(solver.Inverse(&G));
      Eigen::MatrixXd Jw = J;
      Jw.row(rows - 1) *= w;
      const Eigen::MatrixXd A =
          Jw.transpose() * Jw + lambda * lambda * Eigen::MatrixXd::Identity(7, 7);
      const Eigen::MatrixXd expected = A.inverse();
      for (int j = 0; j < 7; ++j) {
        for (int i = j; i < 7; ++i) EXPECT_NEAR(G(i, j), expected(i, j), 1e-9 * expected.norm());
      }
    }
  }
}

}  // namespace
}  // namespace augtask
