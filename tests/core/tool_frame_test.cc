// The tool frame (KinematicChain::SetTool) and orientation rows in the tool frame
// (TaskRow::tool_frame, core/task.h), against the chain's own kinematics and finite differences.
#include <gtest/gtest.h>

#include <random>
#include <stdexcept>
#include <string>

#include "core/kinematic_chain.h"
#include "core/task.h"

namespace augtask {
namespace {

const std::string kArm7 = std::string(AUGTASK_SOURCE_DIR) + "/examples/own_robot/arm7.urdf";

Eigen::Isometry3d Tool() {
  Eigen::Isometry3d X_TE = Eigen::Isometry3d::Identity();
  X_TE.translation() = Eigen::Vector3d(0.02, -0.03, 0.15);
  X_TE.linear() = (Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()) *
                   Eigen::AngleAxisd(-0.3, Eigen::Vector3d::UnitX()))
                      .toRotationMatrix();
  return X_TE;
}

VectorQ RandomQ(int n, std::mt19937* rng) {
  VectorQ q(n);
  for (int i = 0; i < n; ++i) q[i] = std::uniform_real_distribution<double>(-1.2, 1.2)(*rng);
  return q;
}

TEST(ToolFrame, PoseIsTheTipsTimesTheOffsetAndTheJacobianItsDerivative) {
  const KinematicChain tip = KinematicChain::FromUrdfFile(kArm7, "base_link", "link7");
  KinematicChain tool = tip;
  tool.SetTool(Tool());
  std::mt19937 rng(3);
  for (int trial = 0; trial < 10; ++trial) {
    const VectorQ q = RandomQ(tip.num_joints(), &rng);
    Eigen::Isometry3d X_WT, X_WE;
    tip.CalcPose(q, &X_WT);
    tool.CalcPose(q, &X_WE);
    EXPECT_TRUE((X_WT * Tool()).isApprox(X_WE, 1e-12));
    Jacobian6 J(6, tool.num_joints());
    Eigen::Isometry3d X_J;
    ChainFrames frames;
    tool.CalcPoseAndJacobian(q, &X_J, &J, &frames);
    EXPECT_TRUE(frames.X_WE.isApprox(X_WE, 1e-12));
    const double h = 1e-6;
    for (int j = 0; j < tool.num_joints(); ++j) {
      VectorQ qp = q, qm = q;
      qp[j] += h;
      qm[j] -= h;
      Eigen::Isometry3d Xp, Xm;
      tool.CalcPose(qp, &Xp);
      tool.CalcPose(qm, &Xm);
      const Eigen::Vector3d v = (Xp.translation() - Xm.translation()) / (2 * h);
      EXPECT_LT((v - J.col(j).head<3>()).norm(), 1e-7) << "the tool point's velocity, joint " << j;
    }
  }
  tool.SetTool(Eigen::Isometry3d::Identity());  // replaces, does not compose
  Eigen::Isometry3d a, b;
  tool.CalcPose(VectorQ::Zero(7), &a);
  tip.CalcPose(VectorQ::Zero(7), &b);
  EXPECT_TRUE(a.isApprox(b, 1e-15));
}

// e(q + h dq) with x_d = x(q) is -h J dq to first order: values, errors and Jacobian rows agree.
void ExpectConsistent(bool tool_frame) {
  KinematicChain chain = KinematicChain::FromUrdfFile(kArm7, "base_link", "link7");
  chain.SetTool(Tool());
  std::vector<TaskRow> rows;
  for (const char* c : {"x", "y", "z", "rx", "ry", "rz"}) {
    rows.push_back(ParseTaskRow(c, TaskPriority::kEndEffector));
    rows.back().tool_frame = tool_frame && c[0] == 'r';
  }
  rows.push_back(ParseTaskRow("q3", TaskPriority::kConstraint));
  AugmentedTask task(rows, 7);
  task.BindLinks(chain);
  EXPECT_EQ(task.orientation_in_tool_frame(), tool_frame);
  std::mt19937 rng(11);
  const VectorQ q0 = RandomQ(7, &rng);
  Eigen::Isometry3d X0;
  chain.CalcPose(q0, &X0);
  const Eigen::Quaterniond q_W0(X0.linear());
  for (int trial = 0; trial < 5; ++trial) {
    const VectorQ q = RandomQ(7, &rng);
    Eigen::Isometry3d X_WE;
    Jacobian6 J_WE(6, 7);
    ChainFrames frames;
    chain.CalcPoseAndJacobian(q, &X_WE, &J_WE, &frames);
    MatrixJ J(7, 7);
    VectorX x(7), xd(7), e(7);
    task.CalcJacobian(J_WE, &J);
    task.CalcValues(X_WE, Eigen::Quaterniond(X_WE.linear()), q_W0, q, &xd);
    task.CalcLinkRows(chain, frames, &J, &xd);
    if (tool_frame) {
      const Eigen::Matrix3d expected = X_WE.linear().transpose() * J_WE.bottomRows<3>();
      EXPECT_LT((J.middleRows<3>(3) - expected).norm(), 1e-12) << "R_WE^T times the angular rows";
    }
    const VectorQ dq = RandomQ(7, &rng);
    const double h = 1e-6;
    const VectorQ qh = q + h * dq;
    Eigen::Isometry3d X_h;
    chain.CalcPose(qh, &X_h);
    const Eigen::Quaterniond q_h(X_h.linear());
    task.CalcValues(X_h, q_h, q_W0, qh, &x);
    task.CalcErrors(q_h, q_W0, xd, x, &e);
    EXPECT_LT((e + h * J * dq).norm(), 1e-10) << (tool_frame ? "tool" : "world") << " " << trial;
  }
}

TEST(ToolFrame, OrientationRowsInTheToolFrameAgreeWithTheirJacobian) { ExpectConsistent(true); }
TEST(ToolFrame, OrientationRowsInTheWorldFrameStillDo) { ExpectConsistent(false); }

TEST(ToolFrame, OrientationRowsMustAgreeOnTheirFrame) {
  std::vector<TaskRow> rows = {ParseTaskRow("rx", TaskPriority::kEndEffector),
                               ParseTaskRow("ry", TaskPriority::kEndEffector)};
  rows[1].tool_frame = true;
  try {
    AugmentedTask task(rows, 7);
    FAIL() << "mixed frames accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("task row 'ry': the orientation rows must all be"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace augtask
