// The configuration checks a scenario against its solver without building one
// (CheckSolverSetup, CheckSolverParams): it must reject what the solver rejects, with the same
// message, and accept what the solver accepts.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <stdexcept>
#include <string>

#include "config/scenario.h"
#include "core/augmented_task_solver.h"

namespace augtask {
namespace {

const std::string kScenarios = std::string(AUGTASK_SOURCE_DIR) + "/scenarios/";

// A copy of a shipped scenario with one edit, its model paths made absolute.
std::string Edited(const std::string& scenario, const std::string& name, const std::string& from,
                   const std::string& to) {
  std::ifstream in(kScenarios + scenario + ".yaml");
  std::string text((std::istreambuf_iterator<char>(in)), {});
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
  text = std::regex_replace(text, std::regex("\\.\\./models/"),
                            std::string(AUGTASK_SOURCE_DIR) + "/models/");
  const std::string path = ::testing::TempDir() + "scenario_solver_check_" + name + ".yaml";
  std::ofstream(path) << text;
  return path;
}

// What MakeSolver throws for `s`, or "" if it builds.
std::string MakeSolverError(const Scenario& s) {
  try {
    MakeSolver(s.solver_setup());
    return "";
  } catch (const std::runtime_error& e) {
    return e.what();
  }
}

// What CheckSolverSetup throws for `s`, or "" if it passes.
std::string CheckError(const Scenario& s) {
  try {
    CheckSolverSetup(s);
    return "";
  } catch (const std::runtime_error& e) {
    return e.what();
  }
}

TEST(ScenarioSolverCheck, TaskPriorityWithoutConstraintRowsFailsAtLoad) {
  const std::string path = Edited("planar2_line", "no_constraint", "    priority: constraint\n",
                                  "    priority: end_effector\n");
  const std::string text = [&] {
    std::ifstream in(path);
    return std::string((std::istreambuf_iterator<char>(in)), {});
  }();
  std::string with_variant = text;
  const std::size_t at = with_variant.find("\nsolver:\n");
  ASSERT_NE(at, std::string::npos);
  with_variant.insert(at + 9, "  variant: task_priority\n");
  std::ofstream(path) << with_variant;
  try {
    LoadScenario(path);
    FAIL() << "no error for " << path;
  } catch (const std::runtime_error& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind(path + ": ", 0), 0u) << msg;
    EXPECT_NE(msg.find("at least one end-effector row and one constraint row"), std::string::npos)
        << msg;
  }
}

TEST(ScenarioSolverCheck, SameVerdictAndMessageAsMakeSolver) {
  // A variant override the task does not fit: planar2_line without its constraint row.
  Scenario s = LoadScenario(Edited("planar2_line", "no_constraint_override",
                                   "    priority: constraint\n", "    priority: end_effector\n"));
  EXPECT_EQ(CheckError(s), "");
  EXPECT_EQ(MakeSolverError(s), "");
  SetSolverVariant("task_priority", "J", &s);
  EXPECT_NE(CheckError(s), "");
  EXPECT_EQ(CheckError(s), MakeSolverError(s));

  // Parameters the solver rejects once loaded (the loader's own range checks come first).
  Scenario g = LoadScenario(kScenarios + "puma7_artificial.yaml");
  EXPECT_EQ(CheckError(g), "");
  g.solver.gain[1] = 1.0 / g.timing.period;  // K δt = 1
  EXPECT_NE(CheckError(g).find("must satisfy 0 <= K * period < 1"), std::string::npos)
      << CheckError(g);
  EXPECT_EQ(CheckError(g), MakeSolverError(g));
  g.solver.gain.pop_back();
  EXPECT_NE(CheckError(g).find("one entry per task row"), std::string::npos) << CheckError(g);
  EXPECT_EQ(CheckError(g), MakeSolverError(g));

  Scenario e = LoadScenario(kScenarios + "puma7_artificial.yaml");
  e.solver.schedule.epsilon = 0.0;
  EXPECT_NE(CheckError(e).find("epsilon must be > 0"), std::string::npos) << CheckError(e);
  EXPECT_EQ(CheckError(e), MakeSolverError(e));
  e = LoadScenario(kScenarios + "puma7_artificial.yaml");
  e.solver.schedule.w_min = 1.5;
  EXPECT_EQ(CheckError(e), MakeSolverError(e));
  EXPECT_NE(CheckError(e), "");
  e = LoadScenario(kScenarios + "puma7_artificial.yaml");
  e.timing.period = -1.0;
  EXPECT_EQ(CheckError(e), MakeSolverError(e));
  EXPECT_NE(CheckError(e), "");
}

TEST(ScenarioSolverCheck, SetupCarriesTheScenario) {
  const Scenario s = LoadScenario(kScenarios + "puma7_artificial.yaml");
  const SolverSetup setup = s.solver_setup();
  EXPECT_EQ(setup.urdf_path, s.urdf_path);
  EXPECT_EQ(setup.base_link, s.base_link);
  EXPECT_EQ(setup.tip_link, s.tip_link);
  EXPECT_EQ(setup.source, s.file);
  ASSERT_EQ(setup.rows.size(), s.tasks.size());
  for (std::size_t i = 0; i < s.tasks.size(); ++i)
    EXPECT_EQ(setup.rows[i].name, s.tasks[i].row.name);
  EXPECT_EQ(setup.params.gain, s.solver.gain);
  const AugmentedTaskSolver solver = MakeSolver(setup);
  EXPECT_EQ(solver.num_joints(), static_cast<int>(s.initial_q.size()));
  EXPECT_EQ(solver.num_rows(), static_cast<int>(s.tasks.size()));
}

}  // namespace
}  // namespace augtask
