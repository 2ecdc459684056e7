// The scenario's `driver` key (config/scenario_driver.h): the driver's period is solver.period's
// default and the only value allowed; unknown drivers are named.
#include "config/scenario.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>

#include "tests/common/edited_file.h"

namespace augtask {
namespace {

const std::string kIiwa =
    std::string(AUGTASK_SOURCE_DIR) + "/tests/data/scenarios/iiwa14_circle.yaml";

// A copy of the iiwa scenario with one edit (in the test's temporary folder, its URDF absolute).
std::string Edited(const std::string& name, const std::string& from, const std::string& to) {
  return test::EditedCopy(kIiwa, "scenario_driver_test_" + name + ".yaml",
                          {{from, to},
                           {"../urdf/iiwa14.urdf",
                            std::string(AUGTASK_SOURCE_DIR) + "/tests/data/urdf/iiwa14.urdf"}});
}

// The error loading `path` gives ("(no error)" if none); the file is removed.
std::string ErrorOf(const std::string& path) {
  const std::string e = test::ErrorOf([&] { LoadScenario(path); });
  std::remove(path.c_str());
  return e;
}

TEST(ScenarioDriver, DrakeIiwaFixesTheFiveMillisecondPeriod) {
  const Scenario s = LoadScenario(kIiwa);
  EXPECT_EQ(s.driver, DriverKind::kDrakeIiwa);
  EXPECT_DOUBLE_EQ(s.timing.period, 0.005);
  // Without solver.period: the driver's.
  const std::string path = Edited("no_period", "  period: 0.005\n", "");
  const Scenario d = LoadScenario(path);
  std::remove(path.c_str());
  EXPECT_DOUBLE_EQ(d.timing.period, 0.005);
  EXPECT_EQ(DriverPeriod(DriverKind::kAugtask), 0.0);
}

TEST(ScenarioDriver, AnotherPeriodOrDriverIsNamed) {
  const std::string msg = ErrorOf(Edited("period", "  period: 0.005\n", "  period: 0.001\n"));
  EXPECT_NE(msg.find("key 'solver.period'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("drake_iiwa"), std::string::npos) << msg;
  const std::string bad = ErrorOf(Edited("bad", "\ndriver: drake_iiwa\n", "\ndriver: franka\n"));
  EXPECT_NE(bad.find("key 'driver'"), std::string::npos) << bad;
  EXPECT_NE(bad.find("augtask or drake_iiwa (value 'franka')"), std::string::npos) << bad;
  // Without the key: augtask, the scenario's own period.
  const std::string path = Edited("none", "\ndriver: drake_iiwa\n", "\n");
  const Scenario s = LoadScenario(path);
  std::remove(path.c_str());
  EXPECT_EQ(s.driver, DriverKind::kAugtask);
  DriverKind k = DriverKind::kAugtask;
  EXPECT_TRUE(ParseDriverKind("drake_iiwa", &k));
  EXPECT_EQ(k, DriverKind::kDrakeIiwa);
  EXPECT_FALSE(ParseDriverKind("DRAKE_IIWA", &k));
}

}  // namespace
}  // namespace augtask
