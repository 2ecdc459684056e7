// CalcSchedule, eqs. (19)-(20): off outside the singular region, full at σ̂ = 0, continuous at
// ε, the equations themselves, monotone in σ̂.
#include "core/schedule.h"

#include <gtest/gtest.h>

namespace augtask {
namespace {

TEST(Schedule, OffOutsideTheSingularRegion) {
  const ScheduleParams p{0.03, 0.03, 0.1};
  for (double s : {0.03, 0.031, 0.5, 10.0}) {
    const Schedule out = CalcSchedule(s, p);
    EXPECT_EQ(out.lambda, 0.0) << s;
    EXPECT_EQ(out.w, 1.0) << s;
  }
}

TEST(Schedule, FullAtZeroSigma) {
  const ScheduleParams p{0.03, 0.02, 0.1};
  const Schedule out = CalcSchedule(0.0, p);
  EXPECT_DOUBLE_EQ(out.lambda, 0.02);
  EXPECT_DOUBLE_EQ(out.w, 0.1);
}

TEST(Schedule, ContinuousAtEpsilon) {
  const ScheduleParams p{0.01, 0.01, 0.1};
  const Schedule below = CalcSchedule(0.01 * (1.0 - 1e-12), p);
  EXPECT_LT(below.lambda, 1e-7);
  EXPECT_GT(below.w, 1.0 - 1e-5);
}

TEST(Schedule, MatchesEquations19And20) {
  const ScheduleParams p{0.03, 0.03, 0.1};
  for (double s = 0.0; s < 0.03; s += 0.001) {
    const Schedule out = CalcSchedule(s, p);
    const double shape = 1.0 - (s / 0.03) * (s / 0.03);
    EXPECT_NEAR(out.lambda * out.lambda, shape * 0.03 * 0.03, 1e-15);
    EXPECT_NEAR((out.w - 1.0) * (out.w - 1.0), shape * 0.9 * 0.9, 1e-14);
    EXPECT_GE(out.w, 0.1);
    EXPECT_LE(out.w, 1.0);
  }
}

TEST(Schedule, MonotoneInSigma) {
  const ScheduleParams p{0.03, 0.03, 0.1};
  Schedule last = CalcSchedule(0.0, p);
  for (double s = 0.0005; s <= 0.04; s += 0.0005) {
    const Schedule out = CalcSchedule(s, p);
    EXPECT_LE(out.lambda, last.lambda);
    EXPECT_GE(out.w, last.w);
    last = out;
  }
}

}  // namespace
}  // namespace augtask
