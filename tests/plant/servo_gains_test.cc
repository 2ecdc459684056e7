// Load-time checks of the plant's servo: gains against the discrete-time stability bound of the
// step (MakeServoGains), and the driver's limits from the URDF and the scenario (a moving joint
// without a velocity limit is an error unless the scenario sets one).
#include "plant/servo_gains.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <regex>
#include <stdexcept>
#include <string>

#include "sim/mujoco_model.h"

namespace augtask {
namespace {

const std::string kSource = AUGTASK_SOURCE_DIR;

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

class ServoGainsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    s_ = LoadScenario(kSource + "/scenarios/puma7_artificial.yaml");
    model_ = LoadMujocoModel(s_.urdf_path);
    data_ = MakeMujocoData(model_.get());
    for (int i = 1; i <= 7; ++i) names_.push_back("joint" + std::to_string(i));
    qpos_ = JointQposAddresses(model_.get(), names_, s_.urdf_path);
    for (const std::string& name : names_) {
      dof_.push_back(model_->jnt_dofadr[mj_name2id(model_.get(), mjOBJ_JOINT, name.c_str())]);
      model_->dof_armature[dof_.back()] = s_.armature;
    }
  }

  std::string Error() {
    try {
      MakeServoGains(s_, model_.get(), data_.get(), qpos_, dof_);
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    return "";
  }

  Scenario s_;
  MjModelPtr model_;
  MjDataPtr data_;
  std::vector<std::string> names_;
  std::vector<int> qpos_, dof_;
};

TEST_F(ServoGainsTest, ShippedPdGainsAndDefaultBandwidthPass) {
  s_.servo = ServoMode::kPd;
  EXPECT_EQ(Error(), "");
  s_.servo = ServoMode::kComputedTorque;
  EXPECT_EQ(Error(), "");
  const ServoGains g = MakeServoGains(s_, model_.get(), data_.get(), qpos_, dof_);
  const double omega = 2 * M_PI * s_.servo_bandwidth;
  EXPECT_DOUBLE_EQ(g.kp[0], omega * omega);
  EXPECT_DOUBLE_EQ(g.kd[0], 2 * omega);
}

TEST_F(ServoGainsTest, HugePdGainIsALoadErrorNamingTheKey) {
  s_.servo = ServoMode::kPd;
  s_.kp[6] = 1e9;  // the kp: 1e9 (MuJoCo then reset the arm to qpos0)
  const std::string e = Error();
  EXPECT_NE(e.find("puma7_artificial.yaml: key 'plant.kp[6]'"), std::string::npos) << e;
  EXPECT_NE(e.find("stability bound"), std::string::npos) << e;
  EXPECT_NE(e.find("(value '1e+09')"), std::string::npos) << e;
}

TEST_F(ServoGainsTest, PdBoundIsTheDerivedOne) {
  // Just inside and just outside kp·h²/m + 2·kd·h/m < 4 for the wrist's joint 7.
  s_.servo = ServoMode::kPd;
  s_.servo_substeps = 1;
  s_.kd[6] = 0.0;
  s_.kp[6] = 1e3;
  ASSERT_EQ(Error(), "");
  s_.kp[6] = 1e8;
  const std::string e = Error();
  ASSERT_NE(e, "");
  const std::size_t at = e.find("inertia ");
  ASSERT_NE(at, std::string::npos) << e;
  const double m = std::stod(e.substr(at + 8));
  const double h = s_.timing.period;
  s_.kp[6] = 0.999 * 4.0 * m / (h * h);
  EXPECT_EQ(Error(), "") << "just inside the bound";
  s_.kp[6] = 1.01 * 4.0 * m / (h * h);
  EXPECT_NE(Error(), "") << "just outside the bound";
}

TEST_F(ServoGainsTest, NegativeGainIsALoadError) {
  s_.servo = ServoMode::kPd;
  s_.kd[2] = -1.0;
  EXPECT_NE(Error().find("key 'plant.kd[2]': must be >= 0"), std::string::npos) << Error();
}

TEST_F(ServoGainsTest, BandwidthBeyondTheStepIsALoadError) {
  s_.servo = ServoMode::kComputedTorque;
  s_.servo_substeps = 1;
  s_.servo_bandwidth = 140.0;  // ω·h = 0.88 > 0.83
  const std::string e = Error();
  EXPECT_NE(e.find("key 'plant.bandwidth'"), std::string::npos) << e;
  EXPECT_NE(e.find("(value '140')"), std::string::npos) << e;
  s_.servo_substeps = 2;  // h halves: ω·h = 0.44
  EXPECT_EQ(Error(), "");
}

// A copy of the puma7 scenario whose URDF gives joint1 velocity="0", with `plant_extra` added to
// its plant block.
std::string ScenarioWithoutVelocity(const std::string& name, const std::string& plant_extra) {
  std::string urdf = ReadFile(kSource + "/models/puma7.urdf");
  const std::size_t at = urdf.find("velocity=\"100.0\"");
  urdf.replace(at, 16, "velocity=\"0\"");
  const std::string urdf_path = ::testing::TempDir() + "servo_gains_test_" + name + ".urdf";
  std::ofstream(urdf_path) << urdf;
  std::string text = ReadFile(kSource + "/scenarios/puma7_artificial.yaml");
  text = std::regex_replace(text, std::regex("\\.\\./models/puma7\\.urdf"), urdf_path);
  text = std::regex_replace(text, std::regex("  servo: ideal\n"), "  servo: ideal\n" + plant_extra);
  const std::string path = ::testing::TempDir() + "servo_gains_test_" + name + ".yaml";
  std::ofstream(path) << text;
  return path;
}

TEST(DriverLimitsLoadTest, MissingVelocityLimitIsALoadError) {
  const std::string path = ScenarioWithoutVelocity("missing", "");
  try {
    LoadScenario(path);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("key 'plant.velocity_limit'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("joint1"), std::string::npos) << msg;
  }
}

TEST(DriverLimitsLoadTest, ScenarioVelocityLimitStandsInForTheUrdfs) {
  const Scenario s = LoadScenario(ScenarioWithoutVelocity("set", "  velocity_limit: 50\n"));
  ASSERT_EQ(s.velocity_limit.size(), 7u);
  EXPECT_EQ(s.velocity_limit[0], 50.0);
  EXPECT_EQ(s.acceleration_limit[3], Scenario::kDefaultAccelerationLimit);
  EXPECT_EQ(s.jerk_limit[6], Scenario::kDefaultJerkLimit);
}

TEST(DriverLimitsLoadTest, LimitListsAreCheckedAgainstTheJoints) {
  try {
    LoadScenario(ScenarioWithoutVelocity("short", "  velocity_limit: 50\n  jerk_limit: [1, 2]\n"));
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("key 'plant.jerk_limit': has 2 entries"),
              std::string::npos)
        << e.what();
  }
  try {
    LoadScenario(
        ScenarioWithoutVelocity("zero", "  velocity_limit: 50\n  acceleration_limit: 0\n"));
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("key 'plant.acceleration_limit[0]': must be > 0"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace augtask
