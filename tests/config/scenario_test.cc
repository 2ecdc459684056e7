#include "config/scenario.h"

#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <stdexcept>
#include <string>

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
  const std::string path =
      Edited("unknown", "  epsilon: 0.03\n", "  epsilon: 0.03\n  epsilom: 7\n");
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
  const std::string path =
      Edited("count", "initial_q: [0, -pi/8, 0, -3*pi/8, 0, 0, 0]", "initial_q: [0, 0]");
  ExpectError(path, {path, "initial_q", "7 joints"});
}

TEST(ScenarioErrors, BadTaskComponent) {
  const std::string path = Edited("component", "component: q3", "component: q9");
  ExpectError(path, {path, "q9", "7 joints"});
}

TEST(ScenarioErrors, MissingFileAndDirectory) {
  ExpectError("/nonexistent/s.yaml", {"/nonexistent/s.yaml", "No such file or directory"});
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

TEST(ScenarioErrors, BadPiExpressionNamesKeyAndValue) {
  const std::string path = Edited("pi", "initial_q: [0,", "initial_q: [\".*pi\",");
  ExpectError(path, {path, "key 'initial_q[0]': '.*pi' is not a number or a multiple of pi"});
  // (4000 characters: under the 4096-byte bound on one value, yaml_hygiene_test, so that the
  // number parser's own length guard is what answers.)
  const std::string long_text = "\"" + std::string(4000, '1') + "*pi\"";
  for (const char* bad :
       {long_text.c_str(), "\"2*pi/0\"", "\"1x\"", "\".\"", "\"pi*2\"", ".nan", "1e999"}) {
    const std::string p =
        Edited("pi_bad", "initial_q: [0,", std::string("initial_q: [") + bad + ",");
    ExpectError(p, {p, "key 'initial_q[0]'", "is not a number or a multiple of pi"});
  }
}

TEST(ScenarioErrors, HugeScalarGivesAShortMessage) {
  const std::string path =
      Edited("huge", "initial_q: [0,", "initial_q: [\"" + std::string(4000, '1') + "*pi\",");
  try {
    LoadScenario(path);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    const std::string msg = e.what();
    EXPECT_LT(msg.size(), 400u) << msg.substr(0, 400);
    EXPECT_NE(msg.find("(4003 characters)"), std::string::npos) << msg.substr(0, 400);
  }
}

TEST(Scenario, PiExpressionsParse) {
  const std::string path =
      Edited("pi_good", "initial_q: [0, -pi/8, 0, -3*pi/8, 0, 0, 0]",
             "initial_q: [\" 0.25 \", -pi/8, 0.5*pi/4, -3 * pi / 8, 1e-3, -0, pi/1e1]");
  const Scenario s = LoadScenario(path);
  EXPECT_EQ(s.initial_q[0], 0.25);
  EXPECT_DOUBLE_EQ(s.initial_q[2], 0.5 * M_PI / 4);
  EXPECT_DOUBLE_EQ(s.initial_q[3], -3 * M_PI / 8);
  EXPECT_EQ(s.initial_q[4], 1e-3);
  EXPECT_DOUBLE_EQ(s.initial_q[6], M_PI / 10);
}

TEST(ScenarioErrors, ComplexKeyNamesItsMap) {
  const std::string path =
      Edited("complex", "  epsilon: 0.03\n", "  epsilon: 0.03\n  ? [a, b]\n  : 1\n");
  ExpectError(path, {path, "key 'solver'", "complex YAML key", "'[a, b]'"});
  const std::string top = Edited("complex_top", "duration: 6.0", "duration: 6.0\n{x: 1}: 2");
  ExpectError(top, {top, "key '(top level)'", "complex YAML key"});
}

TEST(ScenarioErrors, MapOrListWhereANumberBelongs) {
  std::string path = Edited("map_number", "  epsilon: 0.03\n", "  epsilon: {a: 1}\n");
  ExpectError(path, {path, "key 'solver.epsilon'", "must be a number", "'{a: 1}'"});
  path = Edited("list_number", "duration: 6.0", "duration: [6.0]");
  ExpectError(path, {path, "key 'duration'", "must be a number", "'[6.0]'"});
}

// Each bound of docs/scenario.md: the edit, the key path, the problem, the value.
struct BadNumber {
  const char* name;
  const char* from;
  const char* to;
  std::vector<std::string> parts;
};

TEST(ScenarioErrors, EveryNumberHasItsBound) {
  const std::vector<BadNumber> cases = {
      {"period_tiny",
       "  period: 0.001",
       "  period: 1e-10",
       {"key 'solver.period'", "must be in [0.0001, 0.1] s (0.1 to 100 ms)", "'1e-10'"}},
      {"period_long", "  period: 0.001", "  period: 0.2", {"key 'solver.period'", "'0.2'"}},
      {"duration",
       "duration: 6.0",
       "duration: 1e6",
       {"key 'duration'", "must be in (0, 86400] s (one day)", "'1e+06'"}},
      {"duration_zero", "duration: 6.0", "duration: 0", {"key 'duration'", "'0'"}},
      {"watchdog_long",
       "  watchdog: 0.05",
       "  watchdog: 1e9",
       {"key 'plant.watchdog'", "must be in [2 periods, 1] s", "'1e+09'"}},
      {"watchdog_short",
       "  watchdog: 0.05",
       "  watchdog: 0.0015",
       {"key 'plant.watchdog'", "'0.0015'"}},
      {"lockstep_timeout",
       "  watchdog: 0.05",
       "  watchdog: 0.05\n  lockstep_timeout: 1e-3",
       {"key 'plant.lockstep_timeout'", "must be in [0.01, 600] s", "'0.001'"}},
      {"kp_huge",
       "kp: [3000,",
       "kp: [1e9,",
       {"key 'plant.kp[0]'", "must be in [0, 1e5] N·m/rad", "'1e+09'"}},
      {"kp_negative", "kp: [3000, 3000,", "kp: [3000, -1,", {"key 'plant.kp[1]'", "'-1'"}},
      {"kd_huge",
       "kd: [100,",
       "kd: [1e5,",
       {"key 'plant.kd[0]'", "must be in [0, 1e4] N·m·s/rad", "'100000'"}},
      {"kp_inf",
       "kp: [3000,",
       "kp: [.inf,",
       {"key 'plant.kp[0]'", "is not a number or a multiple of pi"}},
      {"armature",
       "  watchdog: 0.05",
       "  watchdog: 0.05\n  armature: 1000",
       {"key 'plant.armature'", "must be in [0, 100]", "'1000'"}},
      {"epsilon_big",
       "  epsilon: 0.03",
       "  epsilon: 5",
       {"key 'solver.epsilon'", "must be <= 1", "'5'"}},
      {"lambda_big",
       "  lambda_max: 0.03",
       "  lambda_max: 2",
       {"key 'solver.lambda_max'", "must be <= 1", "'2'"}},
      {"gain",
       "  gain: 200",
       "  gain: 2000",
       {"key 'solver.gain'", "must satisfy 0 <= gain * period < 1", "'2000'"}},
      {"amplitude",
       "amplitude: 0.3",
       "amplitude: 1e3",
       {"key 'tasks[1].reference.amplitude'", "must be in [-10, 10] m or rad", "'1000'"}},
      {"triangle_period",
       "period: 2.0}",
       "period: 1e9}",
       {"key 'tasks[1].reference.period'", "must be in (0, 86400] s", "'1e+09'"}},
      {"start",
       "start: 0}",
       "start: 1e6}",
       {"key 'tasks[6].reference.start'", "must be in [-10, 10] m or rad", "'1e+06'"}},
      {"prefix_space",
       "channel_prefix: \"augtask/\"",
       "channel_prefix: \"aug task/\"",
       {"key 'lcm.channel_prefix'", "printable characters without spaces", "'aug task/'"}},
      {"prefix_long",
       "channel_prefix: \"augtask/\"",
       "channel_prefix: \"aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa\"",
       {"key 'lcm.channel_prefix'", "at most 46"}},
      {"elevation",
       "elevation: -20}",
       "elevation: -100}",
       {"key 'render.camera.elevation'", "must be in [-90, 90] deg", "'-100'"}},
      {"distance",
       "distance: 4.0",
       "distance: 1e5",
       {"key 'render.camera.distance'", "must be in (0, 1000] m", "'100000'"}},
  };
  for (const BadNumber& c : cases) {
    SCOPED_TRACE(c.name);
    const std::string path = Edited(c.name, c.from, c.to);
    std::vector<std::string> parts = c.parts;
    parts.push_back(path);
    ExpectError(path, parts);
  }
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
