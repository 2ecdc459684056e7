// The feasibility checks at load (config/scenario_feasibility.cc, docs/scenario.md "Feasibility
// at load"): more task rows than joints, a singular start (an elbow height constraint at an
// elbow-up pose), fewer rows than joints, a start inside the limits' margin. Each is an error or
// a warning naming the file and the key, never a silent fully damped run.
#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "config/scenario.h"
#include "tests/common/edited_file.h"

namespace augtask {
namespace {

const std::string kSource = AUGTASK_SOURCE_DIR;

// What loading `path` throws, or "(no error)".
std::string LoadError(const std::string& path) {
  return test::ErrorOf([&] { LoadScenario(path); });
}

// scenarios/puma7_artificial.yaml with edits (from → to), its URDF path absolute.
std::string Edited(const std::string& name,
                   std::vector<std::pair<std::string, std::string>> edits) {
  edits.emplace_back("../models/", kSource + "/models/");
  return test::EditedCopy(kSource + "/scenarios/puma7_artificial.yaml",
                          "feasibility_" + name + ".yaml", edits);
}

const std::string kQ3Row =
    "  - {component: q3, priority: constraint, reference: {type: constant, start: 0}}\n";
// The elbow's height: joint 4's origin (link4), 1 m up the upper arm from the shoulder.
const std::string kElbowRow =
    "  - {component: z, link: link4, priority: constraint, reference: {type: constant}}\n";
const std::string kStart = "initial_q: [0, -pi/8, 0, -3*pi/8, 0, 0, 0]";
// A task of one's own: not the paper's study, which starts at its singularity on purpose.
const std::pair<std::string, std::string> kNoClaims = {"claims: artificial_singularity",
                                                       "claims: none"};

TEST(ScenarioFeasibility, TheShippedCaseLoadsWithoutWarnings) {
  const Scenario s = LoadScenario(kSource + "/scenarios/puma7_artificial.yaml");
  EXPECT_TRUE(s.warnings.empty()) << s.warnings.front();
}

TEST(ScenarioFeasibility, MoreRowsThanJointsIsAnErrorNamingTasks) {
  const std::string path =
      Edited("more_rows", {{kQ3Row, kQ3Row + "  - {component: q5, priority: constraint, "
                                             "reference: {type: constant}}\n"}});
  const std::string e = LoadError(path);
  EXPECT_NE(e.find(path + ": key 'tasks': 8 task rows on 7 joints"), std::string::npos) << e;
}

TEST(ScenarioFeasibility, AnElbowHeightConstraintAtAnElbowUpStartWarns) {
  // Upper arm straight up (q2 = 0): the elbow is at the top of its arc, no joint moves its
  // height at first order, the row of J is zero and σ_min = 0.
  const std::string path = Edited(
      "elbow_up",
      {kNoClaims, {kQ3Row, kElbowRow}, {kStart, "initial_q: [0, 0, 0, -3*pi/8, 0, 0, 0]"}});
  const Scenario s = LoadScenario(path);
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_NE(s.warnings[0].find(path + ": key 'initial_q': the start is singular for the task"),
            std::string::npos) << s.warnings[0];
  EXPECT_NE(s.warnings[0].find("along the rows link4.z"), std::string::npos) << s.warnings[0];
  // The same row from a start away from every singularity: no warning.
  const Scenario away = LoadScenario(Edited(
      "elbow_away",
      {kNoClaims, {kQ3Row, kElbowRow}, {kStart, "initial_q: [0.3, -0.6, 0.2, -1.2, 0.5, 0.8, 0.1]"}}));
  EXPECT_TRUE(away.warnings.empty()) << away.warnings.front();
}

TEST(ScenarioFeasibility, ThePapersSingularityStudiesStartSingularWithoutAWarning) {
  // Both seven-joint case studies start at their singularity on purpose (§4): claims says so.
  for (const char* name : {"puma7_artificial", "puma7_kinematic"}) {
    const Scenario s = LoadScenario(kSource + "/scenarios/" + name + ".yaml");
    EXPECT_TRUE(s.warnings.empty()) << s.warnings.front();
  }
  const std::string path = Edited("no_claims", {kNoClaims});
  const Scenario s = LoadScenario(path);
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_NE(s.warnings[0].find("key 'initial_q': the start is singular"), std::string::npos);
}

TEST(ScenarioFeasibility, FewerRowsThanJointsWarnsThatEveryTickIsDamped) {
  const std::string path = Edited("fewer_rows", {{kQ3Row, ""}});
  const Scenario s = LoadScenario(path);
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_NE(s.warnings[0].find(path + ": key 'tasks': 6 task rows on 7 joints"),
            std::string::npos) << s.warnings[0];
  EXPECT_NE(s.warnings[0].find("every tick is damped"), std::string::npos);
  // Without damping the normal matrix is singular: an error.
  const std::string undamped = Edited(
      "fewer_rows_undamped", {{kQ3Row, ""}, {"lambda_max: 0.03", "lambda_max: 0"}});
  const std::string e = LoadError(undamped);
  EXPECT_NE(e.find(undamped + ": key 'solver.lambda_max': 0 with 6 task rows on 7 joints"),
            std::string::npos) << e;
}

TEST(ScenarioFeasibility, AStartInsideTheMarginWarnsAndOneOutsideTheLimitsFails) {
  // puma7's joint 4 range is [-π, π] (models/puma7.urdf); the margin 0.1 rad.
  const std::string inside =
      Edited("in_margin", {{kStart, "initial_q: [0.3, -0.6, 0.2, -3.1, 0.5, 0.8, 0.1]"}});
  const Scenario s = LoadScenario(inside);
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_NE(s.warnings[0].find(inside + ": key 'initial_q[3]': -3.1 is inside "
                                        "solver.position_margin 0.1 of the lower limit"),
            std::string::npos) << s.warnings[0];
  const std::string outside =
      Edited("out_of_limits", {{kStart, "initial_q: [0.3, -0.6, 0.2, -3.2, 0.5, 0.8, 0.1]"}});
  const std::string e = LoadError(outside);
  EXPECT_NE(e.find(outside + ": key 'initial_q[3]': outside the joint limits"), std::string::npos)
      << e;
}

}  // namespace
}  // namespace augtask
