// The scenario's robot.tool, robot.package_dirs and tasks[i].frame (docs/scenario.md): read into
// the scenario and the solver set-up, every bad value an error naming the key.
#include <gtest/gtest.h>

#include <string>

#include "config/scenario.h"
#include "tests/config/scenario_edit.h"

namespace augtask {
namespace {

const std::string kSource = AUGTASK_SOURCE_DIR;

// A copy of the shipped puma7 scenario with one edit, its URDF path made absolute.
std::string Edited(const std::string& name, const std::string& from, const std::string& to) {
  return testing_scenario::Edited("scenarios/puma7_artificial.yaml", "robot_keys", name,
                                  {{from, to}});
}

std::string ErrorOf(const std::string& path) { return testing_scenario::LoadError(path); }

TEST(ScenarioRobotKeys, TheXarm7sToolAndToolFrameRowsAreRead) {
  const Scenario s = LoadScenario(kSource + "/examples/published/xarm7.yaml");
  EXPECT_EQ(s.tool.translation(), Eigen::Vector3d(0, 0, 0.1));
  EXPECT_TRUE(s.tool.linear().isIdentity(0));
  int tool_rows = 0;
  for (const ScenarioTask& t : s.tasks) tool_rows += t.row.tool_frame ? 1 : 0;
  EXPECT_EQ(tool_rows, 3);
  EXPECT_TRUE(s.solver_setup().tool.isApprox(s.tool));
  EXPECT_NO_THROW(CheckSolverSetup(s));
}

TEST(ScenarioRobotKeys, ToolRpyIsUrdfsRollPitchYaw) {
  const Scenario s = LoadScenario(Edited(
      "rpy", "  tip_link: ee_link\n", "  tip_link: ee_link\n  tool: {xyz: [0.1, 0, 0], rpy: [0, 0, 1.5707963267948966]}\n"));
  EXPECT_TRUE(s.tool.linear().col(0).isApprox(Eigen::Vector3d::UnitY(), 1e-12)) << "yaw turns x to y";
  EXPECT_NEAR(s.tool.translation().x(), 0.1, 1e-15);
}

TEST(ScenarioRobotKeys, PackageDirsAreRelativeToTheScenarioAndMustExist) {
  const Scenario s = LoadScenario(Edited(
      "dirs", "  tip_link: ee_link\n", "  tip_link: ee_link\n  package_dirs: [" + kSource + "/tests/data/share]\n"));
  ASSERT_EQ(s.package_dirs.size(), 1u);
  EXPECT_EQ(s.package_dirs[0], kSource + "/tests/data/share");
  const std::string missing = Edited("nodir", "  tip_link: ee_link\n",
                                     "  tip_link: ee_link\n  package_dirs: [no_such_folder]\n");
  const std::string e = ErrorOf(missing);
  EXPECT_NE(e.find("robot.package_dirs[0]"), std::string::npos) << e;
  EXPECT_NE(e.find("no such folder"), std::string::npos) << e;
}

TEST(ScenarioRobotKeys, BadToolsAndFramesNameTheirKey) {
  const std::pair<std::string, std::string> bad[] = {
      {"  tip_link: ee_link\n  tool: {xyz: [0, 0]}\n", "robot.tool.xyz"},
      {"  tip_link: ee_link\n  tool: {xyz: [0, 0, 0], rpm: [0, 0, 0]}\n", "robot.tool.rpm"},
      {"  tip_link: ee_link\n  tool: {xyz: [0, 0, 50]}\n", "robot.tool.xyz"},
  };
  for (const auto& [text, key] : bad) {
    const std::string e = ErrorOf(Edited("tool", "  tip_link: ee_link\n", text));
    EXPECT_NE(e.find(key), std::string::npos) << text << " -> " << e;
  }
  std::string e = ErrorOf(Edited("framex", "{component: x, priority", "{component: x, frame: tool, priority"));
  EXPECT_NE(e.find("tasks[0].frame"), std::string::npos) << e;
  EXPECT_NE(e.find("only orientation rows"), std::string::npos) << e;
  e = ErrorOf(Edited("framebad", "{component: x, priority", "{component: x, frame: flange, priority"));
  EXPECT_NE(e.find("must be world or tool (value 'flange')"), std::string::npos) << e;
}

}  // namespace
}  // namespace augtask
