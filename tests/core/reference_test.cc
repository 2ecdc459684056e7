#include "core/reference.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#ifdef AUGTASK_MALLOC_COUNTER
#include "tests/common/malloc_counter.h"
#endif

namespace augtask {
namespace {

TrajectorySpec Sine(double amplitude, double period, double phase, double offset) {
  TrajectorySpec s;
  s.type = TrajectoryType::kSine;
  s.amplitude = amplitude;
  s.period = period;
  s.phase = phase;
  s.offset = offset;
  return s;
}

TrajectorySpec Waypoints(std::vector<double> times, std::vector<double> values) {
  TrajectorySpec s;
  s.type = TrajectoryType::kWaypoints;
  s.times = std::move(times);
  s.values = std::move(values);
  return s;
}

// Value and rate of one row of `r` at t, with its start at x0 = 0.5.
std::pair<double, double> At(const Reference& r, double t) {
  ReferenceSample out{VectorX::Zero(1), VectorX::Zero(1)};
  r.Sample(t, &out);
  return {out.value[0], out.rate[0]};
}

Reference OneRow(TrajectorySpec spec) {
  Reference r({std::move(spec)});
  VectorX x0(1);
  x0 << 0.5;
  r.SetInitialValues(x0);
  return r;
}

TEST(Reference, SineIsCentredOnStartPlusOffsetWithItsDerivativeAsRate) {
  const Reference r = OneRow(Sine(0.2, 2.0, 0.3, -0.1));
  for (double t = 0.0; t < 5.0; t += 0.137) {
    const auto [value, rate] = At(r, t);
    EXPECT_NEAR(value, 0.5 - 0.1 + 0.2 * std::sin(M_PI * t + 0.3), 1e-15);
    const double h = 1e-6;
    EXPECT_NEAR(rate, (At(r, t + h).first - At(r, t - h).first) / (2 * h), 1e-8);
  }
  EXPECT_NEAR(At(r, 0.0).first, At(r, 2.0).first, 1e-15) << "periodic";
}

TEST(Reference, WaypointsPassThroughEveryKnotAtRestAndHoldAfterTheLast) {
  const Reference r = OneRow(Waypoints({1.0, 1.5, 3.0}, {0.2, -0.1, 0.05}));
  EXPECT_DOUBLE_EQ(At(r, 0.0).first, 0.5);
  EXPECT_NEAR(At(r, 1.0).first, 0.7, 1e-15);
  EXPECT_NEAR(At(r, 1.5).first, 0.4, 1e-15);
  EXPECT_NEAR(At(r, 3.0).first, 0.55, 1e-15);
  for (double t : {0.0, 1.0, 1.5, 3.0, 3.5, 100.0}) EXPECT_NEAR(At(r, t).second, 0.0, 1e-15) << t;
  EXPECT_NEAR(At(r, 100.0).first, 0.55, 1e-15);
}

TEST(Reference, WaypointsHaveContinuousVelocityAndAccelerationAndTheirRateIsTheDerivative) {
  const Reference r = OneRow(Waypoints({0.4, 1.0, 1.7}, {0.3, 0.3, -0.2}));
  const double h = 1e-5;
  double worst_jump_v = 0.0, worst_jump_a = 0.0;
  for (double t = h; t < 2.0; t += 0.01) {
    const double v = (At(r, t + h).first - At(r, t - h).first) / (2 * h);
    EXPECT_NEAR(At(r, t).second, v, 1e-6) << t;
  }
  // At each knot: velocity and acceleration from the left equal those from the right (both 0).
  for (double knot : {0.4, 1.0, 1.7}) {
    const double vl = At(r, knot - h).second, vr = At(r, knot + h).second;
    const double al = (At(r, knot - h).second - At(r, knot - 2 * h).second) / h;
    const double ar = (At(r, knot + 2 * h).second - At(r, knot + h).second) / h;
    worst_jump_v = std::max(worst_jump_v, std::abs(vl - vr));
    worst_jump_a = std::max(worst_jump_a, std::abs(al - ar));
  }
  // A difference quotient 1.5 h from the knot sees the jerk (≤ 60 |dv| / T³ ≈ 280 m/s³ here)
  // times 3 h: ≤ 1e-2. A profile whose acceleration jumps (a cubic at rest at the knots jumps
  // by 6 |dv| / T² ≈ 11 m/s² here) is far above that.
  EXPECT_LT(worst_jump_v, 1e-6);
  EXPECT_LT(worst_jump_a, 1e-2);
  // A segment that does not move (0.3 → 0.3) stays put.
  EXPECT_NEAR(At(r, 0.7).first, 0.8, 1e-15);
}

TEST(Reference, LineAndTriangleKeepTheirShapes) {
  TrajectorySpec line;
  line.type = TrajectoryType::kLine;
  line.velocity = 0.2;
  EXPECT_NEAR(At(OneRow(line), 1.5).first, 0.8, 1e-15);
  EXPECT_DOUBLE_EQ(At(OneRow(line), 1.5).second, 0.2);
  TrajectorySpec tri;
  tri.type = TrajectoryType::kTriangle;
  tri.amplitude = 0.3;
  tri.period = 2.0;
  const Reference r = OneRow(tri);
  EXPECT_NEAR(At(r, 0.5).first, 0.8, 1e-15);
  EXPECT_NEAR(At(r, 1.5).first, 0.2, 1e-15);
  EXPECT_DOUBLE_EQ(At(r, 1.0).second, -0.6);
}

#ifdef AUGTASK_MALLOC_COUNTER  // (not in the sanitizer build: ASan replaces malloc itself)
TEST(Reference, SamplingAllocatesNothing) {
  std::vector<TrajectorySpec> specs = {Sine(0.1, 1.0, 0.0, 0.0),
                                       Waypoints({0.5, 1.0, 2.0, 4.0}, {1, 2, 3, 4})};
  Reference r(specs);
  ReferenceSample out{VectorX::Zero(2), VectorX::Zero(2)};
  testing::MallocCounter counter;
  for (int k = 0; k < 5000; ++k) r.Sample(k * 0.001, &out);
  EXPECT_EQ(counter.count(), 0);
}
#endif

TEST(Reference, BadSpecsAreRejectedWithTheReason) {
  auto message = [](TrajectorySpec s) -> std::string {
    try {
      Reference r({s});
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "accepted";
  };
  EXPECT_EQ(message(Sine(0.1, 0.0, 0.0, 0.0)), "reference of row 0: period must be > 0 s");
  EXPECT_EQ(message(Sine(NAN, 1.0, 0.0, 0.0)),
            "reference of row 0: every number of a reference must be finite");
  EXPECT_EQ(message(Waypoints({1.0, 1.0}, {0, 1})),
            "reference of row 0: waypoint 1: time 1.000000 s must be > 0 and later than the one "
            "before");
  EXPECT_EQ(message(Waypoints({0.0}, {1})),
            "reference of row 0: waypoint 0: time 0.000000 s must be > 0 and later than the one "
            "before");
  EXPECT_EQ(message(Waypoints({1.0, 2.0}, {1})),
            "reference of row 0: waypoints need as many values (1) as times (2)");
  EXPECT_EQ(message(Waypoints({}, {})), "reference of row 0: waypoints need at least one time");
  EXPECT_EQ(message(Waypoints({1.0, INFINITY}, {0, 1})),
            "reference of row 0: waypoint 1: times and values must be finite");
}

}  // namespace
}  // namespace augtask
