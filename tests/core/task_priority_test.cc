// The task-priority solution of eq. (6) with damped pseudo-inverses.
#include "core/task_priority.h"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <random>

namespace augtask {
namespace {

MatrixJ RandomJ(int rows, int cols, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  MatrixJ J(rows, cols);
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) J(r, c) = u(gen);
  }
  return J;
}

// §2: where J has full rank, eq. (6) gives the pure augmented solution J⁻¹ δx (eq. 4).
TEST(TaskPriority, UndampedEqualsTheAugmentedInverseAtFullRank) {
  VectorX mask(7);
  mask << 0, 0, 0, 0, 0, 0, 1;
  TaskPrioritySolver solver(mask, 7);
  const MatrixJ J = RandomJ(7, 7, 3);
  VectorX dx(7);
  dx << 0.1, -0.2, 0.3, 0.05, 0.0, -0.1, 0.2;
  VectorQ dq;
  ASSERT_TRUE(solver.Solve(J, dx, 0.0, &dq));
  const Eigen::Matrix<double, 7, 7> J7 = J;
  const Eigen::Matrix<double, 7, 1> expected = J7.lu().solve(Eigen::Matrix<double, 7, 1>(dx));
  EXPECT_LT((dq - VectorQ(expected)).norm(), 1e-10);
}

// Eq. (6) undamped: the end-effector task is executed exactly, whatever the constraint asks.
TEST(TaskPriority, UndampedExecutesTheEndEffectorTaskExactly) {
  VectorX mask(3);
  mask << 0, 0, 1;
  TaskPrioritySolver solver(mask, 3);
  const MatrixJ J = RandomJ(3, 3, 5);
  VectorX dx(3);
  dx << 0.01, -0.02, 0.05;
  VectorQ dq;
  ASSERT_TRUE(solver.Solve(J, dx, 0.0, &dq));
  EXPECT_LT((J.topRows(2) * dq - dx.head(2)).norm(), 1e-12);
}

// §2: at an artificial singularity (J_C in the row space of J_E) J_C P loses rank: undamped,
// the step blows up; damped, it stays bounded.
TEST(TaskPriority, DampingKeepsTheStepBoundedAtAnArtificialSingularity) {
  VectorX mask(3);
  mask << 0, 0, 1;
  TaskPrioritySolver solver(mask, 3);
  MatrixJ J = RandomJ(3, 3, 5);
  J.row(2) = 0.7 * J.row(0) - 0.2 * J.row(1);
  VectorX dx(3);
  dx << 0.01, -0.02, 0.05;
  VectorQ dq;
  const bool undamped = solver.Solve(J, dx, 0.0, &dq);
  EXPECT_TRUE(!undamped || dq.norm() > 1e6) << dq.transpose();
  ASSERT_TRUE(solver.Solve(J, dx, 0.01, &dq));
  EXPECT_LT(dq.norm(), 100 * dx.norm());
}

TEST(TaskPriority, NeedsBothKindsOfRows) {
  VectorX ee_only(2);
  ee_only << 0, 0;
  EXPECT_THROW(TaskPrioritySolver(ee_only, 2), std::invalid_argument);
  VectorX c_only(2);
  c_only << 1, 1;
  EXPECT_THROW(TaskPrioritySolver(c_only, 2), std::invalid_argument);
}

}  // namespace
}  // namespace augtask
