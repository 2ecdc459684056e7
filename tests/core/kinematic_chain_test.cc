#include "core/kinematic_chain.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>
#include <stdexcept>
#include <string>

namespace augtask {
namespace {

const std::string kModels = std::string(AUGTASK_SOURCE_DIR) + "/models/";

struct RobotCase {
  std::string urdf;
  std::string name;
};

class ChainTest : public ::testing::TestWithParam<RobotCase> {
 protected:
  KinematicChain Load() const {
    return KinematicChain::FromUrdfFile(kModels + GetParam().urdf, "base_link", "ee_link");
  }
};

VectorQ RandomQ(const KinematicChain& chain, std::mt19937* rng) {
  std::uniform_real_distribution<double> u(-M_PI, M_PI);
  VectorQ q(chain.num_joints());
  for (int i = 0; i < q.size(); ++i) q[i] = u(*rng);
  return q;
}

TEST_P(ChainTest, JacobianMatchesCentralFiniteDifferences) {
  const KinematicChain chain = Load();
  std::mt19937 rng(12345);
  const double h = 1e-6;
  for (int trial = 0; trial < 100; ++trial) {
    const VectorQ q = RandomQ(chain, &rng);
    Eigen::Isometry3d X_WE;
    Jacobian6 J(6, chain.num_joints());
    chain.CalcPoseAndJacobian(q, &X_WE, &J);
    for (int i = 0; i < chain.num_joints(); ++i) {
      VectorQ qp = q, qm = q;
      qp[i] += h;
      qm[i] -= h;
      Eigen::Isometry3d Xp, Xm;
      chain.CalcPose(qp, &Xp);
      chain.CalcPose(qm, &Xm);
      const Eigen::Vector3d v = (Xp.translation() - Xm.translation()) / (2 * h);
      const Eigen::AngleAxisd dR(Xp.linear() * Xm.linear().transpose());
      const Eigen::Vector3d w = dR.angle() * dR.axis() / (2 * h);
      EXPECT_LT((J.col(i).head<3>() - v).norm(), 1e-6) << "trial " << trial << " joint " << i;
      EXPECT_LT((J.col(i).tail<3>() - w).norm(), 1e-6) << "trial " << trial << " joint " << i;
    }
  }
}

TEST_P(ChainTest, PoseAndJacobianAgreeOnPose) {
  const KinematicChain chain = Load();
  std::mt19937 rng(7);
  const VectorQ q = RandomQ(chain, &rng);
  Eigen::Isometry3d A, B;
  Jacobian6 J(6, chain.num_joints());
  chain.CalcPose(q, &A);
  chain.CalcPoseAndJacobian(q, &B, &J);
  EXPECT_LT((A.matrix() - B.matrix()).norm(), 1e-15);
}

INSTANTIATE_TEST_SUITE_P(Robots, ChainTest,
                         ::testing::Values(RobotCase{"planar2.urdf", "planar2"},
                                           RobotCase{"puma7.urdf", "puma7"}),
                         [](const ::testing::TestParamInfo<RobotCase>& p) { return p.param.name; });

// Standard DH: T_i = Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i), the paper's Fig. 4 table.
Eigen::Isometry3d DhPuma7(const VectorQ& q) {
  const double alpha_deg[7] = {90, -90, 90, -90, 90, -90, 0};
  const double d[7] = {0, 0, 1.0, 0, 1.0, 0, 0.3};
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  for (int i = 0; i < 7; ++i) {
    X = X * Eigen::AngleAxisd(q[i], Eigen::Vector3d::UnitZ()) * Eigen::Translation3d(0, 0, d[i]) *
        Eigen::AngleAxisd(alpha_deg[i] * M_PI / 180.0, Eigen::Vector3d::UnitX());
  }
  return X;
}

TEST(Puma7Model, UrdfChainReproducesDhForwardKinematics) {
  const KinematicChain chain =
      KinematicChain::FromUrdfFile(kModels + "puma7.urdf", "base_link", "ee_link");
  ASSERT_EQ(chain.num_joints(), 7);
  std::mt19937 rng(2024);
  for (int trial = 0; trial < 200; ++trial) {
    const VectorQ q = RandomQ(chain, &rng);
    Eigen::Isometry3d X;
    chain.CalcPose(q, &X);
    EXPECT_LT((X.matrix() - DhPuma7(q).matrix()).cwiseAbs().maxCoeff(), 1e-12) << trial;
  }
}

TEST(Planar2Model, ForwardKinematicsIsTwoUnitLinks) {
  const KinematicChain chain =
      KinematicChain::FromUrdfFile(kModels + "planar2.urdf", "base_link", "ee_link");
  ASSERT_EQ(chain.num_joints(), 2);
  VectorQ q(2);
  q << 0.3, -1.1;
  Eigen::Isometry3d X;
  chain.CalcPose(q, &X);
  EXPECT_NEAR(X.translation().x(), std::cos(0.3) + std::cos(0.3 - 1.1), 1e-12);
  EXPECT_NEAR(X.translation().y(), std::sin(0.3) + std::sin(0.3 - 1.1), 1e-12);
  EXPECT_NEAR(X.translation().z(), 0.0, 1e-12);
}

TEST(Planar2Model, LimitsComeFromTheUrdf) {
  const KinematicChain chain =
      KinematicChain::FromUrdfFile(kModels + "planar2.urdf", "base_link", "ee_link");
  EXPECT_NEAR(chain.limits(0).lower, -3.14159265, 1e-9);
  EXPECT_NEAR(chain.limits(1).upper, 3.14159265, 1e-9);
  EXPECT_GT(chain.limits(1).velocity, 0.0);
}

// ---- Malformed input: each case throws a message naming the file and the cause. ----

// A file of this test's own (ctest runs the tests of one binary in parallel processes).
std::string WriteTemp(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() +
                           ::testing::UnitTest::GetInstance()->current_test_info()->name() + "_" +
                           name;
  std::ofstream(path) << text;
  return path;
}

std::string Link(const std::string& name) {
  return "<link name='" + name +
         "'><inertial><mass value='1'/>"
         "<inertia ixx='1' ixy='0' ixz='0' iyy='1' iyz='0' izz='1'/></inertial></link>";
}
std::string Joint(const std::string& name, const std::string& type, const std::string& parent,
                  const std::string& child) {
  return "<joint name='" + name + "' type='" + type + "'><parent link='" + parent +
         "'/><child link='" + child +
         "'/><axis xyz='0 0 1'/>"
         "<limit lower='-1' upper='1' effort='1' velocity='1'/></joint>";
}

void ExpectLoadError(const std::string& path, const std::string& base, const std::string& tip,
                     const std::string& cause) {
  try {
    KinematicChain::FromUrdfFile(path, base, tip);
    FAIL() << "no exception for " << path;
  } catch (const std::runtime_error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(path), std::string::npos) << msg;
    EXPECT_NE(msg.find(cause), std::string::npos) << msg;
  }
}

const std::string kTwoLinks =
    "<robot name='r'>" + Link("a") + Link("b") + Joint("j", "revolute", "a", "b") + "</robot>";

TEST(KinematicChainErrors, MissingFileNamesTheFile) {
  ExpectLoadError("/nonexistent/robot.urdf", "a", "b", "cannot open");
}

TEST(KinematicChainErrors, DirectoryGivenAsFile) {
  ExpectLoadError(::testing::TempDir(), "a", "b", "directory");
}

TEST(KinematicChainErrors, UnparseableXml) {
  ExpectLoadError(WriteTemp("bad.urdf", "<robot name='r'><link name='a'></robot"), "a", "b",
                  "could not parse");
}

TEST(KinematicChainErrors, EmptyFile) {
  ExpectLoadError(WriteTemp("empty.urdf", ""), "a", "b", "empty");
}

TEST(KinematicChainErrors, MissingBaseLink) {
  ExpectLoadError(WriteTemp("two.urdf", kTwoLinks), "nope", "b", "base link 'nope' not found");
}

TEST(KinematicChainErrors, MissingTipLink) {
  ExpectLoadError(WriteTemp("two.urdf", kTwoLinks), "a", "nope", "tip link 'nope' not found");
}

TEST(KinematicChainErrors, NoPathBetweenBranches) {
  // a -> b and a -> c: c is not below b.
  const std::string text = "<robot name='r'>" + Link("a") + Link("b") + Link("c") +
                           Joint("j1", "revolute", "a", "b") + Joint("j2", "revolute", "a", "c") +
                           "</robot>";
  ExpectLoadError(WriteTemp("branch.urdf", text), "b", "c", "no path");
}

TEST(KinematicChainErrors, UnsupportedJointType) {
  const std::string text = "<robot name='r'>" + Link("a") + Link("b") +
                           Joint("float", "floating", "a", "b") + "</robot>";
  ExpectLoadError(WriteTemp("floating.urdf", text), "a", "b", "unsupported type");
}

TEST(KinematicChainErrors, MoreJointsThanCapacity) {
  std::string text = "<robot name='r'>" + Link("l0");
  for (int i = 1; i <= kMaxJoints + 1; ++i) {
    text +=
        Link("l" + std::to_string(i)) + Joint("j" + std::to_string(i), "revolute",
                                              "l" + std::to_string(i - 1), "l" + std::to_string(i));
  }
  text += "</robot>";
  ExpectLoadError(WriteTemp("long.urdf", text), "l0", "l" + std::to_string(kMaxJoints + 1),
                  "more than 16 movable joints");
}

TEST(KinematicChain, FixedAndPrismaticJointsAreSupported) {
  const std::string text = "<robot name='r'>" + Link("a") + Link("b") + Link("c") + Link("d") +
                           "<joint name='f' type='fixed'><parent link='a'/><child link='b'/>"
                           "<origin xyz='0 0 0.5'/></joint>" +
                           Joint("p", "prismatic", "b", "c") + Joint("r", "continuous", "c", "d") +
                           "</robot>";
  const KinematicChain chain =
      KinematicChain::FromUrdfFile(WriteTemp("mixed.urdf", text), "a", "d");
  ASSERT_EQ(chain.num_joints(), 2);
  EXPECT_EQ(chain.joint_type(0), JointType::kPrismatic);
  EXPECT_TRUE(std::isinf(chain.limits(1).upper));  // continuous: unbounded
  VectorQ q(2);
  q << 0.25, 0.0;
  Eigen::Isometry3d X;
  Jacobian6 J(6, 2);
  chain.CalcPoseAndJacobian(q, &X, &J);
  EXPECT_NEAR(X.translation().z(), 0.75, 1e-15);
  EXPECT_NEAR(J(2, 0), 1.0, 1e-15);  // prismatic along z
  EXPECT_NEAR(J(5, 1), 1.0, 1e-15);  // revolute about z
}

}  // namespace
}  // namespace augtask

namespace augtask {
namespace {

// A point on another link of the chain (a task row on the elbow, say): its position is the
// forward kinematics of the chain cut at that link, and its Jacobian row matches central finite
// differences of that position; joints after the link do not move it.
TEST(ChainLinkPoints, PositionAndJacobianRowOfEveryLinkOnThePath) {
  const std::string urdf = std::string(AUGTASK_SOURCE_DIR) + "/examples/own_robot/arm7.urdf";
  const KinematicChain chain = KinematicChain::FromUrdfFile(urdf, "base_link", "tool0");
  std::mt19937 rng(7);
  for (const char* link : {"link2", "link4", "link6", "flange"}) {
    SCOPED_TRACE(link);
    const ChainLink where = chain.FindLink(link);
    ASSERT_GE(where.joint, 0);
    const KinematicChain cut = KinematicChain::FromUrdfFile(urdf, "base_link", link);
    for (int trial = 0; trial < 5; ++trial) {
      const VectorQ q = RandomQ(chain, &rng);
      Eigen::Isometry3d X_WE;
      Jacobian6 J_WE(6, chain.num_joints());
      ChainFrames frames;
      chain.CalcPoseAndJacobian(q, &X_WE, &J_WE, &frames);
      const Eigen::Vector3d p_W = frames.X_WL[where.joint] * where.X_JL.translation();
      Eigen::Isometry3d X_WL;
      cut.CalcPose(q.head(cut.num_joints()), &X_WL);
      EXPECT_LT((p_W - X_WL.translation()).norm(), 1e-12);
      for (int axis = 0; axis < 3; ++axis) {
        Eigen::RowVectorXd row(chain.num_joints());
        chain.CalcPointJacobianRow(frames, where.joint, p_W, axis, row);
        for (int j = 0; j < chain.num_joints(); ++j) {
          const double h = 1e-6;
          VectorQ qp = q, qm = q;
          qp[j] += h;
          qm[j] -= h;
          Eigen::Isometry3d Xp, Xm;
          if (j < cut.num_joints()) {
            cut.CalcPose(qp.head(cut.num_joints()), &Xp);
            cut.CalcPose(qm.head(cut.num_joints()), &Xm);
          } else {
            Xp = Xm = X_WL;
          }
          const double fd = (Xp.translation()[axis] - Xm.translation()[axis]) / (2 * h);
          EXPECT_NEAR(row[j], fd, 1e-8) << "axis " << axis << ", joint " << j;
        }
      }
    }
  }
  EXPECT_EQ(chain.FindLink("base_link").joint, -1);
  EXPECT_THROW(chain.FindLink("no_such_link"), std::invalid_argument);
}

}  // namespace
}  // namespace augtask
