// AugmentedTask and ParseTaskRow (core/task.h): the row names, the set-up checks, and the
// tick-time calculations (Jacobian rows, values, errors, rows on other links) against the
// chain's own kinematics and finite differences.
#include "core/task.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

namespace augtask {
namespace {

const std::string kModels = std::string(AUGTASK_SOURCE_DIR) + "/models/";

KinematicChain Planar2() {
  return KinematicChain::FromUrdfFile(kModels + "planar2.urdf", "base_link", "ee_link");
}

TEST(ParseTaskRow, EveryComponentNameAndItsPriority) {
  const std::pair<const char*, TaskComponent> names[] = {
      {"x", TaskComponent::kPositionX},     {"y", TaskComponent::kPositionY},
      {"z", TaskComponent::kPositionZ},     {"rx", TaskComponent::kOrientationX},
      {"ry", TaskComponent::kOrientationY}, {"rz", TaskComponent::kOrientationZ}};
  for (const auto& [name, component] : names) {
    const TaskRow row = ParseTaskRow(name, TaskPriority::kConstraint);
    EXPECT_EQ(row.component, component) << name;
    EXPECT_EQ(row.priority, TaskPriority::kConstraint) << name;
    EXPECT_EQ(row.joint, -1) << name;
    EXPECT_EQ(row.name, name);
  }
  const TaskRow q3 = ParseTaskRow("q3", TaskPriority::kEndEffector);
  EXPECT_EQ(q3.component, TaskComponent::kJoint);
  EXPECT_EQ(q3.joint, 2);  // 1-based in the name, as the paper
  EXPECT_EQ(ParseTaskRow("q16", TaskPriority::kEndEffector).joint, 15);
}

TEST(ParseTaskRow, UnknownNamesAndJointsOutOfRangeAreRefusedByName) {
  for (const char* bad : {"", "X", "q", "q0", "q17", "q1x", "rw", "q1000"}) {
    try {
      ParseTaskRow(bad, TaskPriority::kEndEffector);
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(std::string("'") + bad + "'"), std::string::npos)
          << e.what();
    }
  }
}

TEST(AugmentedTask, RowsMaskAndOrientationFlag) {
  const AugmentedTask task({ParseTaskRow("x", TaskPriority::kEndEffector),
                            ParseTaskRow("q2", TaskPriority::kConstraint),
                            ParseTaskRow("rz", TaskPriority::kConstraint)},
                           2);
  EXPECT_EQ(task.num_rows(), 3);
  EXPECT_EQ(task.num_joints(), 2);
  EXPECT_EQ(task.row(1).name, "q2");
  EXPECT_EQ(task.rows().size(), 3u);
  EXPECT_EQ(task.constraint_mask(), (VectorX(3) << 0.0, 1.0, 1.0).finished());
  EXPECT_TRUE(task.has_orientation_rows());
  EXPECT_FALSE(task.has_link_rows());
}

TEST(AugmentedTask, SetUpRefusesNoRowsTooManyRowsAndAJointBeyondTheChain) {
  EXPECT_THROW(AugmentedTask({}, 2), std::invalid_argument);
  EXPECT_THROW(AugmentedTask(std::vector<TaskRow>(kMaxTaskRows + 1,
                                                  ParseTaskRow("x", TaskPriority::kEndEffector)),
                             2),
               std::invalid_argument);
  EXPECT_THROW(AugmentedTask({ParseTaskRow("q3", TaskPriority::kConstraint)}, 2),
               std::invalid_argument);
}

TEST(AugmentedTask, JacobianRowsAreTheGeometricRowsOrUnitJointRows) {
  const KinematicChain chain = Planar2();
  const AugmentedTask task({ParseTaskRow("y", TaskPriority::kEndEffector),
                            ParseTaskRow("rz", TaskPriority::kEndEffector),
                            ParseTaskRow("q1", TaskPriority::kConstraint)},
                           2);
  VectorQ q(2);
  q << 0.4, 0.9;
  Eigen::Isometry3d X_WE;
  Jacobian6 J_WE(6, 2);
  chain.CalcPoseAndJacobian(q, &X_WE, &J_WE);
  MatrixJ J(3, 2);
  task.CalcJacobian(J_WE, &J);
  EXPECT_EQ(J.row(0), J_WE.row(1));
  EXPECT_EQ(J.row(1), J_WE.row(5));
  EXPECT_EQ(J.row(2), (Eigen::RowVector2d() << 1.0, 0.0).finished());
}

TEST(AugmentedTask, ValuesAndErrorsOfPositionJointAndOrientationRows) {
  const KinematicChain chain = Planar2();
  const AugmentedTask task({ParseTaskRow("x", TaskPriority::kEndEffector),
                            ParseTaskRow("q2", TaskPriority::kConstraint),
                            ParseTaskRow("rz", TaskPriority::kConstraint)},
                           2);
  VectorQ q0(2), q(2);
  q0 << 0.1, 0.2;
  q << 0.4, 0.9;
  Eigen::Isometry3d X_W0, X_WE;
  chain.CalcPose(q0, &X_W0);
  chain.CalcPose(q, &X_WE);
  const Eigen::Quaterniond q_W0(X_W0.linear()), q_WE(X_WE.linear());
  VectorX x(3);
  task.CalcValues(X_WE, q_WE, q_W0, q, &x);
  EXPECT_NEAR(x[0], std::cos(0.4) + std::cos(1.3), 1e-12);
  EXPECT_EQ(x[1], 0.9);
  EXPECT_NEAR(x[2], 1.3 - 0.3, 1e-12);  // planar: rz is the change of q1 + q2
  // The other overload, given r = log(R_WE R_W0ᵀ) directly, agrees.
  VectorX x_r(3);
  task.CalcValues(X_WE, Eigen::Vector3d(0.0, 0.0, 1.0), q, &x_r);
  EXPECT_NEAR((x - x_r).norm(), 0.0, 1e-12);
  // Errors: x_d − x, the orientation row as log(R_WD R_WEᵀ).
  VectorX x_d(3), e(3);
  x_d << 1.5, 1.0, 1.2;
  task.CalcErrors(q_WE, q_W0, x_d, x, &e);
  EXPECT_NEAR(e[0], 1.5 - x[0], 1e-12);
  EXPECT_NEAR(e[1], 0.1, 1e-12);
  EXPECT_NEAR(e[2], 0.2, 1e-12);
}

TEST(AugmentedTask, RowOnAnotherLinkMatchesItsFrameAndFiniteDifferences) {
  const KinematicChain chain = Planar2();
  TaskRow elbow = ParseTaskRow("x", TaskPriority::kConstraint);
  elbow.link = "link2";  // link2's origin is the elbow: (cos q1, sin q1)
  elbow.name = "link2.x";
  AugmentedTask task({ParseTaskRow("y", TaskPriority::kEndEffector), elbow}, 2);
  task.BindLinks(chain);
  ASSERT_TRUE(task.has_link_rows());
  auto value_and_jacobian = [&](const VectorQ& q, VectorX* x, MatrixJ* J) {
    Eigen::Isometry3d X_WE;
    Jacobian6 J_WE(6, 2);
    ChainFrames frames;
    chain.CalcPoseAndJacobian(q, &X_WE, &J_WE, &frames);
    task.CalcJacobian(J_WE, J);
    task.CalcValues(X_WE, Eigen::Vector3d::Zero(), q, x);
    task.CalcLinkRows(chain, frames, J, x);
  };
  VectorQ q(2);
  q << 0.7, -0.5;
  VectorX x(2);
  MatrixJ J(2, 2);
  value_and_jacobian(q, &x, &J);
  EXPECT_NEAR(x[1], std::cos(0.7), 1e-12);
  const double h = 1e-6;
  for (int j = 0; j < 2; ++j) {
    VectorQ qp = q, qm = q;
    qp[j] += h;
    qm[j] -= h;
    VectorX xp(2), xm(2);
    MatrixJ Jp(2, 2), Jm(2, 2);
    value_and_jacobian(qp, &xp, &Jp);
    value_and_jacobian(qm, &xm, &Jm);
    EXPECT_NEAR(J(1, j), (xp[1] - xm[1]) / (2 * h), 1e-8) << "column " << j;
  }
}

TEST(AugmentedTask, BindLinksRefusesAnOrientationRowALinkOffTheChainAndTheBase) {
  const KinematicChain chain = Planar2();
  TaskRow rz = ParseTaskRow("rz", TaskPriority::kConstraint);
  rz.link = "link1";
  AugmentedTask orientation({rz}, 2);
  EXPECT_THROW(orientation.BindLinks(chain), std::invalid_argument);
  TaskRow nowhere = ParseTaskRow("x", TaskPriority::kConstraint);
  nowhere.link = "no_such_link";
  AugmentedTask off_chain({nowhere}, 2);
  EXPECT_THROW(off_chain.BindLinks(chain), std::invalid_argument);
  TaskRow base = ParseTaskRow("x", TaskPriority::kConstraint);
  base.link = "base_link";  // moves with no joint
  AugmentedTask fixed({base}, 2);
  EXPECT_THROW(fixed.BindLinks(chain), std::invalid_argument);
}

}  // namespace
}  // namespace augtask
