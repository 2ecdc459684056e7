#include "common/scenario.h"

#include <fstream>
#include <regex>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

namespace augtask {
namespace {

const std::string kScenarios = std::string(AUGTASK_SOURCE_DIR) + "/scenarios/";

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// Writes a copy of the shipped puma7 scenario with one edit, next to the original's models.
std::string Edited(const std::string& name, const std::string& from, const std::string& to) {
  std::string text = ReadFile(kScenarios + "puma7_artificial.yaml");
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
  text = std::regex_replace(text, std::regex("\\.\\./models/"),
                            std::string(AUGTASK_SOURCE_DIR) + "/models/");
  const std::string path = ::testing::TempDir() + "scenario_test_" + name + ".yaml";
  std::ofstream(path) << text;
  return path;
}

void ExpectError(const std::string& path, const std::vector<std::string>& parts) {
  try {
    LoadScenario(path);
    FAIL() << "no error for " << path;
  } catch (const std::runtime_error& e) {
    const std::string msg = e.what();
    for (const std::string& p : parts) EXPECT_NE(msg.find(p), std::string::npos) << msg;
  }
}

TEST(Scenario, ShippedScenariosLoad) {
  for (const char* name : {"planar2_line", "puma7_artificial", "puma7_kinematic"}) {
    const Scenario s = LoadScenario(kScenarios + name + ".yaml");
    EXPECT_EQ(s.name, name);
    EXPECT_FALSE(s.claims.empty());
    EXPECT_EQ(s.tasks.size(), s.solver.gain.size());
  }
  const Scenario p = LoadScenario(kScenarios + "puma7_artificial.yaml");
  EXPECT_NEAR(p.initial_q[3], -3 * M_PI / 8, 1e-15);
  EXPECT_EQ(p.tasks.size(), 7u);
  EXPECT_EQ(p.tasks[6].row.component, TaskComponent::kJoint);
  EXPECT_EQ(p.tasks[6].row.joint, 2);
}

TEST(ScenarioErrors, MissingKeyNamesFileAndKey) {
  const std::string path = Edited("missing", "  epsilon: 0.03\n", "");
  ExpectError(path, {path, "solver.epsilon", "missing"});
}

TEST(ScenarioErrors, UnknownKeyNamesFileKeyAndValue) {
  const std::string path = Edited("unknown", "  epsilon: 0.03\n", "  epsilon: 0.03\n  epsilom: 7\n");
  ExpectError(path, {path, "solver.epsilom", "unknown key", "'7'"});
}

TEST(ScenarioErrors, WrongTypeNamesFileKeyAndValue) {
  const std::string path = Edited("type", "  epsilon: 0.03\n", "  epsilon: small\n");
  ExpectError(path, {path, "solver.epsilon", "must be a number", "'small'"});
}

TEST(ScenarioErrors, OutOfRangeEpsilonNamesFileKeyAndValue) {
  const std::string path = Edited("range", "  epsilon: 0.03\n", "  epsilon: -0.5\n");
  ExpectError(path, {path, "solver.epsilon", "must be > 0", "'-0.5'"});
}

TEST(ScenarioErrors, WrongJointCount) {
  const std::string path = Edited("count", "initial_q: [0, -pi/8, 0, -3*pi/8, 0, 0, 0]",
                                  "initial_q: [0, 0]");
  ExpectError(path, {path, "initial_q", "7 joints"});
}

TEST(ScenarioErrors, BadTaskComponent) {
  const std::string path = Edited("component", "component: q3", "component: q9");
  ExpectError(path, {path, "q9", "7 joints"});
}

TEST(ScenarioErrors, MissingFileAndDirectory) {
  ExpectError("/nonexistent/s.yaml", {"/nonexistent/s.yaml", "no such"});
  ExpectError(::testing::TempDir(), {"directory"});
}

TEST(ScenarioErrors, BadYaml) {
  const std::string path = ::testing::TempDir() + "scenario_test_bad.yaml";
  std::ofstream(path) << "name: [unclosed\n";
  ExpectError(path, {path, "YAML"});
}

TEST(ScenarioErrors, MissingUrdfNamesIt) {
  const std::string path = Edited("urdf", "puma7.urdf", "nothere.urdf");
  ExpectError(path, {"nothere.urdf", "cannot open"});
}

// Scenario keys of the solver variants (docs/claims.md) and the paper's rule w > λ.
TEST(ScenarioSolverVariant, DefaultIsTheWdlsOfTheSigmaOfJ) {
  const Scenario s = LoadScenario(kScenarios + "puma7_artificial.yaml");
  EXPECT_EQ(s.solver.variant, SolverVariant::kWdls);
  EXPECT_EQ(s.solver.sigma_of, SigmaOf::kJ);
}

TEST(ScenarioSolverVariant, KeysAreRead) {
  const std::string path =
      Edited("variant", "  estimator_sweeps: 1\n",
             "  estimator_sweeps: 1\n  variant: task_priority\n  sigma_of: WJ\n");
  const Scenario s = LoadScenario(path);
  EXPECT_EQ(s.solver.variant, SolverVariant::kTaskPriority);
  EXPECT_EQ(s.solver.sigma_of, SigmaOf::kWeightedJ);
}

TEST(ScenarioSolverVariant, BadVariantNamesKeyAndValue) {
  const std::string path =
      Edited("bad_variant", "  estimator_sweeps: 1\n", "  estimator_sweeps: 1\n  variant: svd\n");
  ExpectError(path, {path, "solver.variant", "wdls, dls, task_priority or pinv", "'svd'"});
  const std::string path2 =
      Edited("bad_sigma_of", "  estimator_sweeps: 1\n", "  estimator_sweeps: 1\n  sigma_of: JW\n");
  ExpectError(path2, {path2, "solver.sigma_of", "J or WJ", "'JW'"});
}

TEST(ScenarioSolverVariant, WMinNotAboveLambdaMaxQuotesThePapersRule) {
  const std::string path = Edited("w_le_lambda", "  w_min: 0.1\n", "  w_min: 0.03\n");
  ExpectError(path, {path, "solver.w_min", "0.03 <= lambda_max 0.03",
                     "it is convenient to choose w > lambda"});
}

TEST(ScenarioSolverVariant, OverrideSetsAndRejects) {
  Scenario s = LoadScenario(kScenarios + "puma7_artificial.yaml");
  SetSolverVariant("pinv", "J", &s);
  EXPECT_EQ(s.solver.variant, SolverVariant::kPinv);
  EXPECT_THROW(SetSolverVariant("nope", "J", &s), std::invalid_argument);
  EXPECT_THROW(SetSolverVariant("dls", "W", &s), std::invalid_argument);
}

}  // namespace
}  // namespace augtask
