// The computed-torque servo on the seven-joint arm: its torque is MuJoCo's inverse dynamics
// (mj_inverse) for the commanded acceleration, the URDF effort clips it and the clipping is
// counted, and a MuJoCo warning (an unstable step) brakes the arm where it was, for good.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <string>

#include "plant/joint_servo.h"
#include "sim/mujoco_model.h"

namespace augtask {
namespace {

constexpr double kPeriod = 0.001;
constexpr double kInf = std::numeric_limits<double>::infinity();
const char* const kJoints[7] = {"joint1", "joint2", "joint3", "joint4",
                                "joint5", "joint6", "joint7"};

class Puma7ServoTest : public ::testing::Test {
 protected:
  void SetUp() override {
    urdf_ = std::string(AUGTASK_SOURCE_DIR) + "/models/puma7.urdf";
    model_ = LoadMujocoModel(urdf_);
    data_ = MakeMujocoData(model_.get());
    qpos_ = JointQposAddresses(model_.get(), {kJoints, kJoints + 7}, urdf_);
    for (const char* name : kJoints) {
      dof_.push_back(model_->jnt_dofadr[mj_name2id(model_.get(), mjOBJ_JOINT, name)]);
      model_->dof_armature[dof_.back()] = 0.1;
    }
  }

  ServoConfig Config(ServoMode mode, double kp, double kd, double effort, int substeps) const {
    ServoConfig c;
    c.mode = mode;
    c.qpos_adr = qpos_;
    c.dof_adr = dof_;
    c.kp.assign(7, kp);
    c.kd.assign(7, kd);
    c.limits.assign(7, {-3.14, 3.14, 100.0, kInf, kInf});
    c.effort.assign(7, effort);
    c.period = kPeriod;
    c.substeps = substeps;
    return c;
  }

  std::string urdf_;
  MjModelPtr model_;
  MjDataPtr data_;
  std::vector<int> qpos_, dof_;
};

TEST_F(Puma7ServoTest, ComputedTorqueMatchesMujocoInverseDynamics) {
  const double omega = 2 * M_PI * 40.0;
  JointServo servo(model_.get(), data_.get(),
                   Config(ServoMode::kComputedTorque, omega * omega, 2 * omega, kInf, 1));
  MjDataPtr check = MakeMujocoData(model_.get());
  std::mt19937 random(7);
  std::uniform_real_distribution<double> position(-2.0, 2.0), speed(-2.0, 2.0);
  double worst = 0.0;
  for (int trial = 0; trial < 50; ++trial) {
    double q[7], qd[7], q_target[7], v_target[7];
    for (int i = 0; i < 7; ++i) {
      q[i] = position(random);
      qd[i] = speed(random);
      v_target[i] = speed(random);
      q_target[i] = q[i] + v_target[i] * kPeriod + 1e-3 * speed(random);  // and a position error
    }
    servo.SetPositions(q);  // at rest at q: the target's previous velocity is 0
    for (int i = 0; i < 7; ++i) data_->qvel[dof_[i]] = qd[i];
    servo.SetTarget(q_target, v_target);
    servo.Step();  // one substep: the torque of the state (q, qd)
    // The acceleration the servo commands at s = 0 of the period.
    mj_resetData(model_.get(), check.get());
    for (int i = 0; i < 7; ++i) {
      check->qpos[qpos_[i]] = q[i];
      check->qvel[dof_[i]] = qd[i];
      const double q_d = servo.target()[i] - servo.target_velocity()[i] * kPeriod;
      check->qacc[dof_[i]] = servo.target_acceleration()[i] +
                             2 * omega * (servo.target_velocity()[i] - qd[i]) +
                             omega * omega * (q_d - q[i]);
    }
    mj_inverse(model_.get(), check.get());
    for (int i = 0; i < 7; ++i) {
      const double expected = check->qfrc_inverse[dof_[i]];
      ASSERT_NEAR(servo.torque()[i], expected, 1e-9 * (1.0 + std::abs(expected)))
          << "trial " << trial << " joint " << i;
      worst = std::max(worst, std::abs(expected));
    }
  }
  EXPECT_GT(worst, 10.0) << "the trials should exercise real torques";
  EXPECT_EQ(servo.saturated_steps_any(), 0);
}

TEST_F(Puma7ServoTest, TorqueIsClippedToTheEffortAndCounted) {
  const double omega = 2 * M_PI * 40.0;
  const double effort = 5.0;  // N·m: far less than gravity needs at the start pose
  JointServo servo(model_.get(), data_.get(),
                   Config(ServoMode::kComputedTorque, omega * omega, 2 * omega, effort, 4));
  const double q[7] = {0, -M_PI / 8, 0, -3 * M_PI / 8, 0, 0, 0}, v[7] = {};
  servo.SetPositions(q);
  for (int k = 0; k < 10; ++k) {
    servo.SetTarget(q, v);
    servo.Step();
    for (int i = 0; i < 7; ++i) ASSERT_LE(std::abs(servo.torque()[i]), effort);
  }
  EXPECT_EQ(servo.saturated_steps_any(), 10);
  EXPECT_EQ(servo.saturated_steps(1), 10) << "the shoulder carries the arm";
  // With the URDF's 300 N·m the same hold does not saturate.
  JointServo strong(model_.get(), data_.get(),
                    Config(ServoMode::kComputedTorque, omega * omega, 2 * omega, 300.0, 4));
  strong.SetPositions(q);
  for (int k = 0; k < 10; ++k) {
    strong.SetTarget(q, v);
    strong.Step();
  }
  EXPECT_EQ(strong.saturated_steps_any(), 0);
  double qs[7], vs[7];
  strong.GetState(qs, vs);
  for (int i = 0; i < 7; ++i) EXPECT_NEAR(qs[i], q[i], 1e-6) << "joint " << i;
}

TEST_F(Puma7ServoTest, MujocoWarningBrakesTheArmWhereItWas) {
  // A PD far beyond its stability bound (the plant refuses it at load, MakeServoGains): MuJoCo
  // reports a bad acceleration and resets the arm to qpos0; the servo must not let it teleport.
  JointServo servo(model_.get(), data_.get(), Config(ServoMode::kPd, 1e12, 0.0, kInf, 1));
  const double q[7] = {0.3, -M_PI / 8, 0.2, -3 * M_PI / 8, 0.1, 0.2, 0.3};
  servo.SetPositions(q);
  double target[7], v[7] = {};
  for (int i = 0; i < 7; ++i) target[i] = q[i] + 0.05;
  int k = 0;
  for (; k < 200 && !servo.faulted(); ++k) {
    servo.SetTarget(target, v);
    servo.Step();
  }
  ASSERT_TRUE(servo.faulted()) << "no MuJoCo warning in 200 steps";
  EXPECT_GE(servo.warnings(), 1);
  EXPECT_GE(servo.fault_warning(), 0);
  double q_fault[7], v_fault[7];
  servo.GetState(q_fault, v_fault);
  bool at_qpos0 = true;
  for (int i = 0; i < 7; ++i) {
    EXPECT_TRUE(std::isfinite(q_fault[i]));
    EXPECT_EQ(v_fault[i], 0.0);
    if (q_fault[i] != 0.0) at_qpos0 = false;
  }
  EXPECT_FALSE(at_qpos0) << "the arm teleported to qpos0";
  // Held for good: later targets do not move it.
  for (int j = 0; j < 20; ++j) {
    servo.SetTarget(target, v);
    servo.Step();
  }
  double q_later[7], v_later[7];
  servo.GetState(q_later, v_later);
  for (int i = 0; i < 7; ++i) EXPECT_EQ(q_later[i], q_fault[i]) << "joint " << i;
}

TEST_F(Puma7ServoTest, StableGainsRaiseNoWarning) {
  const double omega = 2 * M_PI * 40.0;
  JointServo servo(model_.get(), data_.get(),
                   Config(ServoMode::kComputedTorque, omega * omega, 2 * omega, 300.0, 4));
  const double q[7] = {0.3, -M_PI / 8, 0.2, -3 * M_PI / 8, 0.1, 0.2, 0.3};
  servo.SetPositions(q);
  double target[7], v[7] = {};
  for (int i = 0; i < 7; ++i) target[i] = q[i] + 0.05;
  for (int k = 0; k < 200; ++k) {
    servo.SetTarget(target, v);
    servo.Step();
  }
  EXPECT_FALSE(servo.faulted());
  EXPECT_EQ(servo.warnings(), 0);
}

}  // namespace
}  // namespace augtask
