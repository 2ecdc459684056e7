// JointServo's rate limits: vmax always, and the soft start's speed ramp after a release from
// the brakes or after SoftStart() (the plant's call at the end of a gap of missed deadlines).
#include "plant/joint_servo.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <string>

#include "sim/mujoco_model.h"

namespace augtask {
namespace {

constexpr double kPeriod = 0.001;
constexpr double kVmax = 30.0;  // models/planar2.urdf

class JointServoTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string urdf = std::string(AUGTASK_SOURCE_DIR) + "/models/planar2.urdf";
    model_ = LoadMujocoModel(urdf);
    data_ = MakeMujocoData(model_.get());
    const std::vector<int> qpos = JointQposAddresses(model_.get(), {"joint1", "joint2"}, urdf);
    std::vector<int> dof;
    for (const char* name : {"joint1", "joint2"}) {
      dof.push_back(model_->jnt_dofadr[mj_name2id(model_.get(), mjOBJ_JOINT, name)]);
    }
    servo_ = std::make_unique<JointServo>(model_.get(), data_.get(), ServoMode::kIdeal, qpos, dof,
                                          std::vector<double>{0, 0}, std::vector<double>{0, 0},
                                          std::vector<double>{-3, -3}, std::vector<double>{3, 3},
                                          std::vector<double>{kVmax, kVmax}, kPeriod);
    servo_->SetPositions(q_);
  }

  // One tick towards a target 1 rad away on joint 1: returns how far the target moved.
  double StepTowardsFarTarget() {
    const double before = servo_->target()[0];
    const double far[2] = {before + 1.0, 0.0}, v[2] = {0.0, 0.0};
    servo_->SetTarget(far, v);
    servo_->Step();
    return servo_->target()[0] - before;
  }

  MjModelPtr model_;
  MjDataPtr data_;
  std::unique_ptr<JointServo> servo_;
  double q_[2] = {0.0, 0.0};
};

TEST_F(JointServoTest, TargetsAreRateLimitedToTheVelocityLimit) {
  EXPECT_NEAR(StepTowardsFarTarget(), kVmax * kPeriod, 1e-12);
  EXPECT_NEAR(StepTowardsFarTarget(), kVmax * kPeriod, 1e-12);
}

void ExpectRamp(const std::function<double()>& step) {
  for (int k = 0; k < JointServo::kSoftStartTicks; ++k) {
    const double ramp = JointServo::kSoftStartAccel * (k + 1) * kPeriod * kPeriod;
    ASSERT_NEAR(step(), std::min(ramp, kVmax * kPeriod), 1e-12) << "tick " << k << " of the ramp";
  }
  EXPECT_NEAR(step(), kVmax * kPeriod, 1e-12) << "the ramp did not end";
}

TEST_F(JointServoTest, SoftStartRampsTheTargetsSpeedWithoutBraking) {
  StepTowardsFarTarget();  // engaged, moving at vmax
  servo_->SoftStart();
  ExpectRamp([this] { return StepTowardsFarTarget(); });
}

TEST_F(JointServoTest, SoftStartContinuesFromThePresentSpeed) {
  // Moving at 5 rad/s (ideal servo: q̇ = the feed-forward), then a gap and SoftStart(): the
  // ramp starts at 5 rad/s, neither the target's speed nor the feed-forward is cut.
  const double v[2] = {5.0, 0.0};
  double far[2] = {servo_->target()[0] + 1.0, 0.0};
  servo_->SetTarget(far, v);
  servo_->Step();
  ASSERT_DOUBLE_EQ(data_->qvel[0], 5.0);
  servo_->SoftStart();
  const double before = servo_->target()[0];
  far[0] = before + 1.0;
  servo_->SetTarget(far, v);
  servo_->Step();
  const double step = servo_->target()[0] - before;
  EXPECT_GE(step, 5.0 * kPeriod - 1e-12);
  EXPECT_LE(step, (5.0 + JointServo::kSoftStartAccel * kPeriod) * kPeriod + 1e-12);
  EXPECT_DOUBLE_EQ(data_->qvel[0], 5.0) << "the feed-forward velocity was cut";
  // and it goes on ramping from there: the next tick allows one ramp step more.
  const double before2 = servo_->target()[0];
  far[0] = before2 + 1.0;
  servo_->SetTarget(far, v);
  EXPECT_NEAR(servo_->target()[0] - before2 - step, JointServo::kSoftStartAccel * kPeriod * kPeriod,
              1e-12);
}

TEST_F(JointServoTest, ReleaseFromTheBrakesRampsTheSameWay) {
  StepTowardsFarTarget();
  servo_->Hold();
  servo_->Step();
  ExpectRamp([this] { return StepTowardsFarTarget(); });
}

TEST_F(JointServoTest, HardReleaseIsNotRamped) {
  servo_->Hold(/*soft_release=*/false);
  servo_->Step();
  EXPECT_NEAR(StepTowardsFarTarget(), kVmax * kPeriod, 1e-12);
}

}  // namespace
}  // namespace augtask
