// AugmentedTaskSolver and MakeSolver (core/augmented_task_solver.h) on the two-link planar arm:
// set-up refusals, Reset's task values, the tick closing the loop on a fixed target, the
// augmented Jacobian against finite differences, and MakeSolver's "SOURCE: PROBLEM" errors.
// (No allocation in the tick and the guard: tick_alloc_test; the paper's runs: case_studies_test.)
#include "core/augmented_task_solver.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

namespace augtask {
namespace {

const std::string kPlanar2 = std::string(AUGTASK_SOURCE_DIR) + "/models/planar2.urdf";

KinematicChain Planar2() { return KinematicChain::FromUrdfFile(kPlanar2, "base_link", "ee_link"); }

AugmentedTask XYTask() {
  return AugmentedTask(
      {ParseTaskRow("x", TaskPriority::kEndEffector), ParseTaskRow("y", TaskPriority::kConstraint)},
      2);
}

constexpr double kPeriod = 0.001;  // s, the loop's tick

SolverParams Params() {
  SolverParams p;
  p.schedule = {0.05, 0.05, 0.1};
  p.gain = {100.0, 100.0};
  return p;
}

VectorQ Q(double q1, double q2) { return (VectorQ(2) << q1, q2).finished(); }

// The planar arm's x, y solver, Reset at q (its task values into x0).
AugmentedTaskSolver ResetAt(const VectorQ& q, VectorX* x0) {
  AugmentedTaskSolver solver(Planar2(), XYTask(), Params(), kPeriod);
  solver.Reset(q, true, x0);
  return solver;
}

TEST(AugmentedTaskSolver, SetUpRefusesATaskForAnotherChainAndBadParameters) {
  const AugmentedTask three_joints({ParseTaskRow("x", TaskPriority::kEndEffector)}, 3);
  SolverParams one_gain = Params();
  one_gain.gain = {100.0};
  EXPECT_THROW(AugmentedTaskSolver(Planar2(), three_joints, one_gain, kPeriod),
               std::invalid_argument);
  SolverParams bad = Params();
  bad.schedule.epsilon = -1.0;
  EXPECT_THROW(AugmentedTaskSolver(Planar2(), XYTask(), bad, kPeriod), std::invalid_argument);
  SolverParams no_sweeps = Params();
  no_sweeps.estimator_sweeps = 0;
  EXPECT_THROW(AugmentedTaskSolver(Planar2(), XYTask(), no_sweeps, kPeriod), std::invalid_argument);
}

TEST(AugmentedTaskSolver, AccessorsAndMakeResultAreSizedForTheTask) {
  const AugmentedTaskSolver solver(Planar2(), XYTask(), Params(), kPeriod);
  EXPECT_EQ(solver.num_joints(), 2);
  EXPECT_EQ(solver.num_rows(), 2);
  EXPECT_EQ(solver.chain().num_joints(), 2);
  EXPECT_EQ(solver.task().num_rows(), 2);
  EXPECT_EQ(solver.params().gain, Params().gain);
  const TickResult r = solver.MakeResult();
  EXPECT_EQ(r.dq.size(), 2);
  EXPECT_EQ(r.x_desired.size(), 2);
  EXPECT_EQ(r.x_actual.size(), 2);
  EXPECT_EQ(r.error.size(), 2);
}

TEST(AugmentedTaskSolver, ResetWritesTheTaskValuesAndTheJacobianAtQ) {
  const VectorQ q = Q(0.3, 1.1);
  VectorX x0;
  AugmentedTaskSolver solver = ResetAt(q, &x0);
  ASSERT_EQ(x0.size(), 2);
  EXPECT_NEAR(x0[0], std::cos(0.3) + std::cos(1.4), 1e-12);
  EXPECT_NEAR(x0[1], std::sin(0.3) + std::sin(1.4), 1e-12);
  MatrixJ J;
  solver.CalcTaskJacobian(q, &J);
  EXPECT_NEAR((J - solver.jacobian()).norm(), 0.0, 1e-15);
}

TEST(AugmentedTaskSolver, CalcTaskJacobianMatchesFiniteDifferencesOfTheTaskValues) {
  AugmentedTaskSolver solver(Planar2(), XYTask(), Params(), kPeriod);
  const VectorQ q = Q(-0.4, 0.8);
  MatrixJ J;
  solver.CalcTaskJacobian(q, &J);
  const double h = 1e-6;
  for (int j = 0; j < 2; ++j) {
    VectorQ qp = q, qm = q;
    qp[j] += h;
    qm[j] -= h;
    VectorX xp, xm;
    solver.Reset(qp, true, &xp);
    solver.Reset(qm, true, &xm);
    EXPECT_NEAR((J.col(j) - (xp - xm) / (2 * h)).norm(), 0.0, 1e-8) << "column " << j;
  }
}

TEST(AugmentedTaskSolver, TicksCloseTheLoopOnAFixedTarget) {
  VectorQ q = Q(0.3, 1.1);
  VectorX x0;
  AugmentedTaskSolver solver = ResetAt(q, &x0);
  ReferenceSample ref{x0 + VectorX::Constant(2, 0.05), VectorX::Zero(2)};
  TickResult out = solver.MakeResult();
  const double e0 = (ref.value - x0).norm();
  for (int k = 0; k < 200; ++k) {
    ASSERT_EQ(solver.Tick(q, ref, &out), TickStatus::kOk) << "tick " << k;
    q += out.dq;
  }
  EXPECT_EQ(out.x_desired, ref.value);
  EXPECT_NEAR((out.x_desired - out.x_actual - out.error).norm(), 0.0, 1e-15);
  EXPECT_LT(out.error.norm(), 0.01 * e0);  // 200 ticks of K = 100/s: e shrinks by ~e^-20
  EXPECT_EQ(out.lambda, 0.0);
  EXPECT_EQ(out.w, 1.0);
  EXPECT_GT(out.sigma_hat, 0.05);
}

TEST(AugmentedTaskSolver, NearTheStretchedOutSingularityTheTickIsDegradedAndDamped) {
  const VectorQ q = Q(0.0, 1e-3);  // arm stretched: σ_min(J) ≈ q2/2
  VectorX x0;
  AugmentedTaskSolver solver = ResetAt(q, &x0);
  ReferenceSample ref{x0, VectorX::Zero(2)};
  TickResult out = solver.MakeResult();
  EXPECT_EQ(solver.Tick(q, ref, &out), TickStatus::kDegraded);
  EXPECT_GT(out.lambda, 0.0);
  EXPECT_LT(out.w, 1.0);
  EXPECT_TRUE(out.dq.allFinite());
}

TEST(MakeSolver, BuildsFromASetUpAndPrefixesItsErrorsWithTheSource) {
  SolverSetup setup;
  setup.urdf_path = kPlanar2;
  setup.base_link = "base_link";
  setup.tip_link = "ee_link";
  setup.rows = {ParseTaskRow("x", TaskPriority::kEndEffector),
                ParseTaskRow("y", TaskPriority::kEndEffector)};
  setup.params = Params();
  setup.period = kPeriod;
  setup.source = "my.yaml";
  EXPECT_EQ(MakeSolver(setup).num_rows(), 2);
  setup.params.gain = {1.0};
  try {
    MakeSolver(setup);
    FAIL() << "one gain for two rows was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("my.yaml: ", 0), 0u) << e.what();
  }
  setup.urdf_path = kPlanar2 + ".missing";
  EXPECT_THROW(MakeSolver(setup), std::runtime_error);
}

}  // namespace
}  // namespace augtask
