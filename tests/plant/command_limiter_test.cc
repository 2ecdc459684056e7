// CommandLimiter, in the manner of libfranka's rate-limiting tests: for each limit (position,
// velocity, acceleration, jerk) a command that violates it comes out limited and counted, and one
// within every limit passes through bit for bit.
#include "plant/command_limiter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace augtask {
namespace {

constexpr double kDt = 0.001;
constexpr double kInf = std::numeric_limits<double>::infinity();

// One joint in [-1, 1] at rest at 0, with the given rate limits.
CommandLimiter MakeLimiter(double velocity, double acceleration, double jerk) {
  CommandLimiter l({{-1.0, 1.0, velocity, acceleration, jerk}}, kDt);
  const double q0 = 0.0;
  l.Reset(&q0);
  return l;
}

struct Out {
  double q, v;
  unsigned reasons;
};

Out Apply(CommandLimiter& l, double q, double v) {
  Out o{};
  o.reasons = l.Apply(&q, &v, kInf, &o.q, &o.v);
  return o;
}

constexpr unsigned Bit(LimitReason r) { return 1u << static_cast<int>(r); }

TEST(CommandLimiterTest, PositionBeyondTheLimitIsClamped) {
  CommandLimiter l = MakeLimiter(kInf, kInf, kInf);
  const Out o = Apply(l, 1.5, 0.0);
  EXPECT_EQ(o.q, 1.0);
  EXPECT_EQ(o.reasons, Bit(LimitReason::kPosition));
  EXPECT_EQ(l.count(LimitReason::kPosition), 1);
}

TEST(CommandLimiterTest, PositionWithinPassesExactly) {
  CommandLimiter l = MakeLimiter(kInf, kInf, kInf);
  const Out o = Apply(l, 0.7312345678901234, 0.25);
  EXPECT_EQ(o.q, 0.7312345678901234);
  EXPECT_EQ(o.v, 0.25);
  EXPECT_EQ(o.reasons, 0u);
  EXPECT_EQ(l.count(LimitReason::kPosition), 0);
}

TEST(CommandLimiterTest, VelocityBeyondTheLimitIsRateLimited) {
  CommandLimiter l = MakeLimiter(2.0, kInf, kInf);
  const Out o = Apply(l, 0.01, 10.0);  // 10 rad/s
  EXPECT_DOUBLE_EQ(o.q, 2.0 * kDt);
  EXPECT_EQ(o.v, 2.0);
  EXPECT_EQ(o.reasons, Bit(LimitReason::kVelocity));
  EXPECT_EQ(l.count(LimitReason::kVelocity), 1);
  // Held at the limit while the command stays far: 2 rad/s every tick.
  const Out o2 = Apply(l, 0.02, 10.0);
  EXPECT_DOUBLE_EQ(o2.q, 4.0 * kDt);
  EXPECT_EQ(l.count(LimitReason::kVelocity), 2);
}

TEST(CommandLimiterTest, VelocityWithinPassesExactly) {
  CommandLimiter l = MakeLimiter(2.0, kInf, kInf);
  const Out o = Apply(l, 0.0019, 1.9);
  EXPECT_EQ(o.q, 0.0019);
  EXPECT_EQ(o.v, 1.9);
  EXPECT_EQ(o.reasons, 0u);
}

TEST(CommandLimiterTest, AccelerationBeyondTheLimitIsRateLimited) {
  CommandLimiter l = MakeLimiter(kInf, 100.0, kInf);
  // From rest, 2e-4 rad in one tick: v = 0.2 rad/s, a = 200 rad/s².
  const Out o = Apply(l, 2e-4, 0.2);
  EXPECT_NEAR(o.q, 100.0 * kDt * kDt, 1e-15);
  EXPECT_NEAR(o.v, 100.0 * kDt, 1e-12) << "the feed-forward follows the limited motion";
  EXPECT_EQ(o.reasons, Bit(LimitReason::kAcceleration));
  EXPECT_EQ(l.count(LimitReason::kAcceleration), 1);
  EXPECT_NEAR(l.acceleration()[0], 100.0, 1e-6);
}

TEST(CommandLimiterTest, AccelerationWithinPassesExactly) {
  CommandLimiter l = MakeLimiter(kInf, 100.0, kInf);
  const Out o = Apply(l, 5e-5, 0.05);  // a = 50 rad/s²
  EXPECT_EQ(o.q, 5e-5);
  EXPECT_EQ(o.v, 0.05);
  EXPECT_EQ(o.reasons, 0u);
}

TEST(CommandLimiterTest, JerkBeyondTheLimitIsRateLimited) {
  CommandLimiter l = MakeLimiter(kInf, kInf, 1e4);
  // From rest, 1e-4 rad in one tick: j = q / δt³ = 1e5 rad/s³.
  const Out o = Apply(l, 1e-4, 0.1);
  EXPECT_NEAR(o.q, 1e4 * kDt * kDt * kDt, 1e-15);
  EXPECT_EQ(o.reasons, Bit(LimitReason::kJerk));
  EXPECT_EQ(l.count(LimitReason::kJerk), 1);
}

TEST(CommandLimiterTest, JerkWithinPassesExactly) {
  CommandLimiter l = MakeLimiter(kInf, kInf, 1e4);
  const Out o = Apply(l, 5e-6, 0.005);  // j = 5e3 rad/s³
  EXPECT_EQ(o.q, 5e-6);
  EXPECT_EQ(o.reasons, 0u);
}

// A sine inside every limit passes bit for bit over a whole period; a fast one comes out with
// its velocity, acceleration and jerk within the limits (it stays below the velocity limit, where
// the jerk can be held), and converges back to the command once it is slow again.
TEST(CommandLimiterTest, TrajectoriesInsideAndOutsideTheLimits) {
  const double vmax = 10.0, amax = 200.0, jmax = 2e4;
  for (const double amplitude : {0.01, 0.25}) {
    CommandLimiter l = MakeLimiter(vmax, amax, jmax);
    const double w = 2.0 * M_PI * 5.0;  // 5 Hz: peak v = A w, a = A w², j = A w³
    double q_prev = 0.0, v_prev = 0.0, a_prev = 0.0;
    int changed = 0;
    for (int k = 1; k <= 1000; ++k) {
      const double q = amplitude * (1.0 - std::cos(w * k * kDt));
      const double v = amplitude * w * std::sin(w * k * kDt);
      const Out o = Apply(l, q, v);
      if (o.reasons) ++changed;
      if (amplitude == 0.01) {
        ASSERT_EQ(o.q, q) << "tick " << k;
        ASSERT_EQ(o.v, v) << "tick " << k;
      }
      const double vo = (o.q - q_prev) / kDt, ao = (vo - v_prev) / kDt, jo = (ao - a_prev) / kDt;
      ASSERT_LE(std::abs(vo), vmax * (1 + 1e-9)) << "tick " << k;
      ASSERT_LE(std::abs(ao), amax * (1 + 1e-6)) << "tick " << k;
      ASSERT_LE(std::abs(jo), jmax * (1 + 1e-3)) << "tick " << k;
      q_prev = o.q;
      v_prev = vo;
      a_prev = ao;
    }
    if (amplitude == 0.01) {
      EXPECT_EQ(changed, 0);
    } else {
      EXPECT_GT(changed, 100) << "peak a = " << amplitude * w * w << " rad/s² > " << amax;
    }
  }
}

TEST(CommandLimiterTest, SpeedCapLimitsWithoutCountingTheVelocityLimit) {
  CommandLimiter l = MakeLimiter(2.0, kInf, kInf);
  const double q = 0.001, v = 1.0;
  double qo = 0, vo = 0;
  const unsigned reasons = l.Apply(&q, &v, 0.5, &qo, &vo);
  EXPECT_DOUBLE_EQ(qo, 0.5 * kDt);
  EXPECT_EQ(vo, 0.5);
  EXPECT_EQ(reasons, 0u);
  EXPECT_EQ(l.count(LimitReason::kVelocity), 0);
}

}  // namespace
}  // namespace augtask
