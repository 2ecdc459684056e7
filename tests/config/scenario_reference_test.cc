// The scenario's reference keys: every type reaches the core's TrajectorySpec as written, the
// circle and the rotation fill in their partner rows, and bad input is a clear error.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <stdexcept>
#include <string>

#include "config/scenario.h"
#include "core/reference.h"

namespace augtask {
namespace {

// A puma7 scenario whose seven rows (x y z rx ry rz, q3) have the given references.
std::string Write(const std::string& name, const std::vector<std::string>& refs) {
  const char* rows[7] = {"x", "y", "z", "rx", "ry", "rz", "q3"};
  std::string text = "name: " + name + "\nrobot: {urdf: " + std::string(AUGTASK_SOURCE_DIR) +
                     "/models/puma7.urdf, base_link: base_link, tip_link: ee_link}\n"
                     "initial_q: [0, -pi/8, 0, -3*pi/8, 0, pi/4, 0]\ntasks:\n";
  for (int i = 0; i < 7; ++i) {
    text += std::string("  - {component: ") + rows[i] +
            ", priority: " + (i < 6 ? "end_effector" : "constraint") + ", reference: " + refs[i] +
            "}\n";
  }
  text += "solver: {epsilon: 0.03, lambda_max: 0.03, w_min: 0.1, gain: 200}\nduration: 1.0\n";
  const std::string path = ::testing::TempDir() + "scenario_reference_" + name + ".yaml";
  std::ofstream(path) << text;
  return path;
}

std::vector<std::string> Constant() { return std::vector<std::string>(7, "{type: constant}"); }

std::string Error(const std::string& path) {
  try {
    LoadScenario(path);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "loaded";
}

TEST(ScenarioReference, SineAndWaypointsReachTheCoreAsWritten) {
  auto refs = Constant();
  refs[1] = "{type: sine, amplitude: 0.1, period: 2.0, phase: 0.5, offset: -0.02}";
  refs[6] = "{type: waypoints, times: [0.5, 1.0], values: [0.2, 0.0]}";
  const Scenario s = LoadScenario(Write("sine", refs));
  const TrajectorySpec& y = s.tasks[1].reference;
  EXPECT_EQ(y.type, TrajectoryType::kSine);
  EXPECT_EQ(y.amplitude, 0.1);
  EXPECT_EQ(y.period, 2.0);
  EXPECT_EQ(y.phase, 0.5);
  EXPECT_EQ(y.offset, -0.02);
  const TrajectorySpec& q3 = s.tasks[6].reference;
  EXPECT_EQ(q3.type, TrajectoryType::kWaypoints);
  EXPECT_EQ(q3.times, (std::vector<double>{0.5, 1.0}));
  EXPECT_EQ(q3.values, (std::vector<double>{0.2, 0.0}));
}

TEST(ScenarioReference, CircleStartsAtTheStartPointAndRunsInItsPlane) {
  auto refs = Constant();
  refs[0] = "{type: circle, plane: [x, z], radius: 0.05, period: 2.0}";
  refs[2] = "{type: circle}";
  const Scenario s = LoadScenario(Write("circle", refs));
  Reference r(s.TrajectorySpecs());
  r.SetInitialValues(VectorX::Zero(7));
  ReferenceSample out{VectorX::Zero(7), VectorX::Zero(7)};
  for (double t : {0.0, 0.3, 0.5, 1.0, 1.7}) {
    r.Sample(t, &out);
    // Centre (-r, 0) from the start; the point turns at 2π/T about it in the x-z plane.
    EXPECT_NEAR(out.value[0], -0.05 + 0.05 * std::cos(M_PI * t), 1e-15) << t;
    EXPECT_NEAR(out.value[2], 0.05 * std::sin(M_PI * t), 1e-15) << t;
    EXPECT_NEAR(std::hypot(out.rate[0], out.rate[2]), 0.05 * M_PI, 1e-14) << "constant speed";
    EXPECT_EQ(out.value[1], 0.0);
  }
}

TEST(ScenarioReference, RotationTurnsTheOrientationRowsAboutItsAxis) {
  auto refs = Constant();
  refs[3] = "{type: rotation}";
  refs[4] = "{type: rotation}";
  refs[5] = "{type: rotation, axis: [0, 3, 4], rate: 0.5}";
  const Scenario s = LoadScenario(Write("rotation", refs));
  EXPECT_EQ(s.tasks[3].reference.velocity, 0.0);
  EXPECT_NEAR(s.tasks[4].reference.velocity, 0.3, 1e-15);
  EXPECT_NEAR(s.tasks[5].reference.velocity, 0.4, 1e-15);
  EXPECT_EQ(s.tasks[5].reference.type, TrajectoryType::kLine);
}

TEST(ScenarioReference, BadReferencesAreClearErrors) {
  struct Case {
    int row;
    std::string ref;
    std::string message;
  };
  const std::vector<Case> cases = {
      {1, "{type: sine, amplitude: 0.1, period: 0}",
       "key 'tasks[1].reference.period': must be in (0, 86400] s (value '0')"},
      {1, "{type: spiral}",
       "key 'tasks[1].reference.type': must be one of constant, line, "
       "triangle, sine, waypoints, circle, rotation (value 'spiral')"},
      {6, "{type: waypoints, times: [1.0, 0.5], values: [0, 1]}",
       "key 'tasks[6].reference.times[1]': must be > 0, later than the one before and <= 86400 s "
       "(value '0.5')"},
      {6, "{type: waypoints, times: [1.0], values: [11]}",
       "key 'tasks[6].reference.values[0]': must be in [-10, 10] m or rad (value '11')"},
      {1, "{type: sine, amplitude: 1e6, period: 1}",
       "key 'tasks[1].reference.amplitude': must be in [-10, 10] m or rad"},
      {0, "{type: circle, plane: [x, z], radius: 20, period: 2.0}",
       "key 'tasks[0].reference.radius': must be in (0, 10] m or rad (value '20')"},
      {5, "{type: rotation, axis: [0, 0, 1], rate: 1e3}",
       "key 'tasks[5].reference.rate': must be in [-10, 10] rad/s"},
      {6, "{type: waypoints, times: [1.0], values: [0, 1]}",
       "key 'tasks[6].reference.values': must have as many entries as times (1)"},
      {0, "{type: circle, plane: [x, z], radius: 0.05, period: 2.0}",
       "key 'tasks[0].reference.type': row 'z' is on this circle: its reference must be {type: "
       "circle}"},
      {2, "{type: circle}",
       "key 'tasks[2].reference.type': row 'z' says {type: circle} but no row gives the circle's "
       "numbers (radius, period, plane)"},
      {0, "{type: circle, plane: [x, q9], radius: 0.05, period: 2.0}",
       "the circle's plane must name two different task rows (got [x, q9])"},
      {5, "{type: rotation, axis: [0, 0, 1], rate: 0.5}",
       "key 'tasks[5].reference.type': row 'rx' turns with this rotation: its reference must be "
       "{type: rotation}"},
      {1, "{type: sine, amplitude: .nan, period: 1}", "tasks[1].reference.amplitude"},
  };
  for (const Case& c : cases) {
    auto refs = Constant();
    refs[c.row] = c.ref;
    const std::string path = Write("bad", refs);
    const std::string message = Error(path);
    EXPECT_NE(message.find(c.message), std::string::npos) << c.ref << "\n  got: " << message;
    EXPECT_EQ(message.rfind(path, 0), 0u) << "names the file: " << message;
  }
}

}  // namespace
}  // namespace augtask
