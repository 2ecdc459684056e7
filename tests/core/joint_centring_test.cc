// The optional joint-centring objective (core/joint_centring.h, docs/design.md "Joint
// centring"): its z, the damping term's target in the WDLS solve, and the ablation on a published
// 7-joint arm (the Panda, six task rows): with it on the arm keeps farther from its limits than
// without, at equal tracking (≤ 1 mm, ≤ 1 mrad).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "config/scenario.h"
#include "controller/ideal_run.h"
#include "core/augmented_task_solver.h"

namespace augtask {
namespace {

const std::string kSource = AUGTASK_SOURCE_DIR;

TEST(JointCentring, PullsEachLimitedJointTowardsItsMiddle) {
  const KinematicChain chain =
      KinematicChain::FromUrdfFile(kSource + "/models/puma7.urdf", "base_link", "ee_link");
  const JointCentring off(chain, 0.0, 0.001), on(chain, 2.0, 0.001);
  EXPECT_FALSE(off.on());
  ASSERT_TRUE(on.on());
  VectorQ q = VectorQ::Constant(7, 1.0), z;
  on.Calc(q, &z);
  // puma7's range is [-π, π] on every joint: middle 0, z = −k δt q.
  for (int i = 0; i < 7; ++i) EXPECT_NEAR(z[i], -2.0 * 0.001 * 1.0, 1e-15);
}

TEST(JointCentring, IsTheDampingTermsTargetInTheWdlsSolve) {
  // One row on two joints: the null space is (1, -1)/√2. With λ > 0 the step's null-space part
  // is z's, whatever λ; its range part solves the row.
  MatrixJ J(1, 2);
  J << 1.0, 1.0;
  VectorX mask = VectorX::Zero(1), dx = VectorX::Constant(1, 0.01);
  VectorQ z(2), dq_z(2), dq(2);
  z << 0.003, -0.001;
  WdlsSolver wdls(1, 2);
  for (const double lambda : {1e-3, 0.04}) {
    ASSERT_TRUE(wdls.Solve(J, mask, dx, lambda, 1.0, z, &dq_z));
    const Eigen::Vector2d n(1.0 / std::sqrt(2.0), -1.0 / std::sqrt(2.0));
    // To rounding: machine ε times the condition number 2/λ² of the normal matrix.
    EXPECT_NEAR(n.dot(Eigen::Vector2d(dq_z)), n.dot(Eigen::Vector2d(z)), 1e-16 / (lambda * lambda))
        << lambda;
    // Normal equations: (JᵀJ + λ²I) δq = Jᵀδx + λ² z.
    const Eigen::Matrix2d A = Eigen::MatrixXd(J).transpose() * Eigen::MatrixXd(J) +
                              lambda * lambda * Eigen::Matrix2d::Identity();
    const Eigen::Vector2d b =
        Eigen::MatrixXd(J).transpose() * Eigen::VectorXd(dx) + lambda * lambda * Eigen::Vector2d(z);
    EXPECT_LT((A * Eigen::Vector2d(dq_z) - b).norm(), 1e-15);
  }
  // z = 0 is eq. (12) bit for bit.
  ASSERT_TRUE(wdls.Solve(J, mask, dx, 0.04, 1.0, VectorQ::Zero(2), &dq_z));
  ASSERT_TRUE(wdls.Solve(J, mask, dx, 0.04, 1.0, &dq));
  EXPECT_EQ(dq_z, dq);
}

struct Ablation {
  double min_distance = std::numeric_limits<double>::infinity();  // rad, to a URDF limit
  double max_e_pos = 0.0, max_e_rot = 0.0;                        // m, rad
  long failed = 0, limited = 0;
  int joint = -1;  // 0-based, the joint closest to a limit
  double t = 0.0;  // s, when
};

// The ideal run of the scenario (augtask-offline's: q += δq) with joint centring at `gain` (1/s).
Ablation RunWithCentring(Scenario s, double gain) {
  s.solver.joint_centring = gain;
  const KinematicChain& chain = *s.chain;
  Ablation a;
  for (const RunRecord& r : RunIdeal(s)) {
    a.failed += r.status == static_cast<int>(TickStatus::kFailed);
    a.limited += r.status == static_cast<int>(TickStatus::kLimited);
    const ErrorNorms e = CalcErrorNorms(s, r);
    a.max_e_pos = std::max(a.max_e_pos, e.position);
    a.max_e_rot = std::max(a.max_e_rot, e.orientation);
    for (int i = 0; i < chain.num_joints(); ++i) {
      const JointLimits& lim = chain.limits(i);
      const double d = std::min(r.q[i] - lim.lower, lim.upper - r.q[i]);
      if (d < a.min_distance) {
        a.min_distance = d;
        a.joint = i;
        a.t = r.t;
      }
    }
  }
  return a;
}

void Print(const char* label, double gain, const Ablation& a) {
  std::printf("%s, joint centring k = %g/s: min distance to a limit %.3f rad (joint %d, t = %.3f s), "
              "max |e_pos| %.3g m, max |e_rot| %.3g rad, limited %ld ticks, failed %ld\n",
              label, gain, a.min_distance, a.joint + 1, a.t, a.max_e_pos, a.max_e_rot, a.limited,
              a.failed);
}

// The ablation (docs/design.md "Joint centring"): the Panda's tool turns -2 rad about z and back
// (q7 towards its lower limit), six rows on seven joints; then -2.5 rad, where without the
// objective q7 reaches the limits' margin. Printed: min distance to a limit, max errors.
TEST(JointCentringAblation, ThePandaKeepsFartherFromItsLimitsAtEqualTracking) {
  constexpr double kGain = 1.0;
  Scenario s = LoadScenario(kSource + "/tests/data/scenarios/centring_panda.yaml");
  ASSERT_EQ(s.solver.joint_centring, 0.0) << "the scenario as shipped: off";
  const Ablation off = RunWithCentring(s, 0.0), on = RunWithCentring(s, kGain);
  Print("turn -2 rad", 0.0, off);
  Print("turn -2 rad", kGain, on);
  EXPECT_EQ(off.failed + on.failed, 0);
  EXPECT_EQ(off.limited, 0);
  EXPECT_GT(on.min_distance, off.min_distance + 0.1);
  for (const Ablation* a : {&off, &on}) {
    EXPECT_LE(a->max_e_pos, 1e-3);
    EXPECT_LE(a->max_e_rot, 1e-3);
  }
  // Further: without the objective q7 runs into the margin (0.1 rad) and is held there at its
  // bound while the other joints keep the tool on track (saturation in the null space, the
  // limits binding for hundreds of ticks); with it q7 keeps away and they bind far less.
  s.tasks[5].reference.values[0] = -2.5;
  const Ablation off_far = RunWithCentring(s, 0.0), on_far = RunWithCentring(s, kGain);
  Print("turn -2.5 rad", 0.0, off_far);
  Print("turn -2.5 rad", kGain, on_far);
  EXPECT_LE(off_far.min_distance, s.solver.limits.position_margin + 1e-9);
  EXPECT_GT(off_far.limited, 10 * on_far.limited);
  EXPECT_LE(off_far.max_e_pos, 1e-3);
  EXPECT_LE(off_far.max_e_rot, 1e-3);
  EXPECT_GT(on_far.min_distance, 0.3);
  EXPECT_LE(on_far.max_e_pos, 1e-3);
  EXPECT_LE(on_far.max_e_rot, 1e-3);
}

}  // namespace
}  // namespace augtask
