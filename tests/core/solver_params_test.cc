// The solver's plain data (core/solver_params.h): the scenario spellings of the variants and of
// σ̂'s matrix both ways, and CheckSolverParams refusing each out-of-range parameter by name.
#include "core/solver_params.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace augtask {
namespace {

TEST(SolverVariant, EverySpellingParsesBackToItsVariant) {
  for (SolverVariant v : {SolverVariant::kWdls, SolverVariant::kDls, SolverVariant::kTaskPriority,
                          SolverVariant::kPinv}) {
    SolverVariant parsed = SolverVariant::kWdls;
    ASSERT_TRUE(ParseSolverVariant(ToString(v), &parsed)) << ToString(v);
    EXPECT_EQ(parsed, v);
  }
  EXPECT_STREQ(ToString(SolverVariant::kTaskPriority), "task_priority");
}

TEST(SolverVariant, AnUnknownNameLeavesTheOutputAlone) {
  SolverVariant v = SolverVariant::kDls;
  EXPECT_FALSE(ParseSolverVariant("WDLS", &v));
  EXPECT_FALSE(ParseSolverVariant("", &v));
  EXPECT_EQ(v, SolverVariant::kDls);
}

TEST(SigmaOf, BothSpellingsRoundTripAndOthersAreRefused) {
  SigmaOf s = SigmaOf::kJ;
  ASSERT_TRUE(ParseSigmaOf("WJ", &s));
  EXPECT_EQ(s, SigmaOf::kWeightedJ);
  EXPECT_STREQ(ToString(s), "WJ");
  ASSERT_TRUE(ParseSigmaOf("J", &s));
  EXPECT_EQ(s, SigmaOf::kJ);
  EXPECT_STREQ(ToString(s), "J");
  EXPECT_FALSE(ParseSigmaOf("j", &s));
  EXPECT_EQ(s, SigmaOf::kJ);
}

constexpr double kPeriod = 0.001;  // s, the loop's tick

class CheckSolverParamsTest : public ::testing::Test {
 protected:
  // Two end-effector rows and one constraint row on a three-joint chain.
  AugmentedTask task_{
      {ParseTaskRow("x", TaskPriority::kEndEffector), ParseTaskRow("y", TaskPriority::kEndEffector),
       ParseTaskRow("q3", TaskPriority::kConstraint)},
      3};
  SolverParams Good() const {
    SolverParams p;
    p.gain = {100.0, 100.0, 10.0};
    return p;
  }
  // The message of the std::invalid_argument that CheckSolverParams throws, "" if none.
  std::string Refusal(const SolverParams& p) const {
    try {
      CheckSolverParams(p, kPeriod, task_);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "";
  }
};

TEST_F(CheckSolverParamsTest, TheDefaultsWithOneGainPerRowPass) {
  EXPECT_EQ(Refusal(Good()), "");
  SolverParams p = Good();
  p.variant = SolverVariant::kTaskPriority;
  EXPECT_EQ(Refusal(p), "");
}

TEST_F(CheckSolverParamsTest, EachOutOfRangeParameterIsNamed) {
  SolverParams p = Good();
  p.schedule.epsilon = 0.0;
  EXPECT_NE(Refusal(p).find("epsilon"), std::string::npos);
  p = Good();
  p.schedule.lambda_max = -1e-9;
  EXPECT_NE(Refusal(p).find("lambda_max"), std::string::npos);
  for (double w_min : {0.0, 1.5}) {
    p = Good();
    p.schedule.w_min = w_min;
    EXPECT_NE(Refusal(p).find("w_min"), std::string::npos) << w_min;
  }
  p = Good();
  p.gain.pop_back();
  EXPECT_NE(Refusal(p).find("one entry per task row"), std::string::npos);
  p = Good();
  p.gain[2] = -1.0;
  EXPECT_NE(Refusal(p).find("row 'q3'"), std::string::npos);
  p = Good();
  p.gain[1] = 1e6;  // K δt ≥ 1 at a 1 ms period
  EXPECT_NE(Refusal(p).find("row 'y'"), std::string::npos);
}

TEST_F(CheckSolverParamsTest, ThePeriodIsCheckedWithTheGains) {
  SolverParams p = Good();
  EXPECT_THROW(CheckSolverParams(p, 0.0, task_), std::invalid_argument);
  p.gain[0] = 500.0;  // K δt = 0.5 at 1 ms, 5 at 10 ms
  EXPECT_NO_THROW(CheckSolverParams(p, 0.001, task_));
  EXPECT_THROW(CheckSolverParams(p, 0.01, task_), std::invalid_argument);
}

TEST_F(CheckSolverParamsTest, TaskPriorityNeedsAConstraintRow) {
  const AugmentedTask no_constraint({ParseTaskRow("x", TaskPriority::kEndEffector)}, 3);
  SolverParams p;
  p.gain = {100.0};
  EXPECT_NO_THROW(CheckSolverParams(p, kPeriod, no_constraint));
  p.variant = SolverVariant::kTaskPriority;
  EXPECT_THROW(CheckSolverParams(p, kPeriod, no_constraint), std::invalid_argument);
}

}  // namespace
}  // namespace augtask
