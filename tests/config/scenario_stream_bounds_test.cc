// The scenario's reference_stream and bounds blocks: read as written with their defaults, bad
// input is a clear error naming the file and the key, and the bounds check can fail.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <string>

#include "config/scenario.h"
#include "analysis/scenario_bounds.h"

namespace augtask {
namespace {

// A puma7 scenario (rows x y z rx ry rz, q3: all constant) with `extra` appended.
std::string Write(const std::string& name, const std::string& extra) {
  const char* rows[7] = {"x", "y", "z", "rx", "ry", "rz", "q3"};
  std::string text = "name: " + name + "\nrobot: {urdf: " + std::string(AUGTASK_SOURCE_DIR) +
                     "/models/puma7.urdf, base_link: base_link, tip_link: ee_link}\n"
                     "initial_q: [0, -pi/8, 0, -3*pi/8, 0, pi/4, 0]\ntasks:\n";
  for (int i = 0; i < 7; ++i) {
    text += std::string("  - {component: ") + rows[i] +
            ", priority: " + (i < 6 ? "end_effector" : "constraint") +
            ", reference: {type: constant}}\n";
  }
  text += "solver: {epsilon: 0.03, lambda_max: 0.03, w_min: 0.1, gain: 200}\nduration: 1.0\n";
  text += extra;
  const std::string path = ::testing::TempDir() + "scenario_stream_" + name + ".yaml";
  std::ofstream(path) << text;
  return path;
}

std::string Error(const std::string& path) {
  try {
    LoadScenario(path);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "loaded";
}

TEST(ScenarioStream, TheBlockIsReadAsWrittenWithItsDefaults) {
  const Scenario none = LoadScenario(Write("none", ""));
  EXPECT_FALSE(none.reference_stream.enabled);
  EXPECT_FALSE(none.bounds.any());
  const Scenario s =
      LoadScenario(Write("stream",
                         "reference_stream: {rows: [z, x, q3], max_rate: [0.1, 0.2, 0.3]}\n"
                         "bounds: {max_e_pos: 1e-3, max_joint_speed: 2, after: 0.5}\n"));
  const ReferenceStreamSpec& r = s.reference_stream;
  EXPECT_TRUE(r.enabled);
  EXPECT_EQ(r.rows, (std::vector<int>{2, 0, 6}));
  EXPECT_EQ(r.publisher_id, 0);
  EXPECT_EQ(r.timeout, 0.2);
  EXPECT_EQ(r.extrapolate, 0.05);
  EXPECT_EQ(r.max_rate, (std::vector<double>{0.1, 0.2, 0.3}));
  EXPECT_EQ(r.max_offset, (std::vector<double>{1.0, 1.0, 1.0}));
  EXPECT_EQ(s.bounds.max_e_pos, 1e-3);
  EXPECT_LT(s.bounds.max_e_rot, 0.0) << "not set";
  EXPECT_EQ(s.bounds.max_joint_speed, 2.0);
  EXPECT_EQ(s.bounds.after, 0.5);
  const Scenario t =
      LoadScenario(Write("stream2",
                         "reference_stream: {rows: [y], publisher_id: 12345, timeout: 0.01, "
                         "max_rate: 0.5, max_offset: 0.1}\n"));
  EXPECT_EQ(t.reference_stream.publisher_id, 12345);
  EXPECT_EQ(t.reference_stream.extrapolate, 0.01) << "at most the timeout";
  EXPECT_EQ(t.reference_stream.max_offset, (std::vector<double>{0.1}));
}

TEST(ScenarioStream, BadBlocksAreClearErrors) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"reference_stream: {rows: [w], max_rate: 0.1}",
       "key 'reference_stream.rows[0]': names no task row of this scenario (value 'w')"},
      {"reference_stream: {rows: [x, x], max_rate: 0.1}",
       "key 'reference_stream.rows[1]': names a row twice (value 'x')"},
      {"reference_stream: {rows: [], max_rate: 0.1}",
       "key 'reference_stream.rows': must be a list of 1 to 16 task components"},
      {"reference_stream: {rows: [x]}", "key 'reference_stream.max_rate': missing"},
      {"reference_stream: {rows: [x], max_rate: 0}",
       "key 'reference_stream.max_rate[0]': must be in (0, 10] units/s (value '0')"},
      {"reference_stream: {rows: [x, y], max_rate: [1, 2, 3]}",
       "key 'reference_stream.max_rate': has 3 entries for 2 rows"},
      {"reference_stream: {rows: [x], max_rate: 1, max_offset: 11}",
       "key 'reference_stream.max_offset[0]': must be in (0, 10] units (value '11')"},
      {"reference_stream: {rows: [x], max_rate: 1, timeout: 0.001}",
       "key 'reference_stream.timeout': must be in [2 periods, 10] s (value '0.001')"},
      {"reference_stream: {rows: [x], max_rate: 1, timeout: 0.1, extrapolate: 0.2}",
       "key 'reference_stream.extrapolate': must be in [0, timeout] s (value '0.2')"},
      {"reference_stream: {rows: [x], max_rate: 1, publisher_id: 1.5}",
       "key 'reference_stream.publisher_id': must be a whole number in [0, 2^53]"},
      {"reference_stream: {rows: [x], max_rate: 1, publisher_id: -1}",
       "key 'reference_stream.publisher_id': must be a whole number in [0, 2^53]"},
      {"reference_stream: {rows: [x], max_rate: .nan}", "reference_stream.max_rate"},
      {"reference_stream: {rows: [x], max_rate: 1, channel: foo}",
       "key 'reference_stream.channel': unknown key"},
      {"bounds: {max_e_pos: -1}", "key 'bounds.max_e_pos': must be in [0, 1000] (value '-1')"},
      {"bounds: {max_e_rot: .inf}", "bounds.max_e_rot"},
      {"bounds: {after: 0.5}", "key 'bounds': sets no bound"},
      {"bounds: {max_e_pos: 1, after: 1.0}",
       "key 'bounds.after': must be in [0, duration) s (value '1')"},
      {"bounds: {max_e_position: 1}", "key 'bounds.max_e_position': unknown key"},
  };
  for (const auto& [extra, want] : cases) {
    const std::string path = Write("bad", extra + "\n");
    const std::string message = Error(path);
    EXPECT_NE(message.find(want), std::string::npos) << extra << "\n  got: " << message;
    EXPECT_EQ(message.rfind(path, 0), 0u) << "names the file: " << message;
  }
}

// Records of a puma7 run at 1 kHz: the x row's error and q1 as given, everything else 0.
std::vector<RunRecord> Records(const Scenario& s, const std::vector<double>& e_x,
                               const std::vector<double>& q1) {
  std::vector<RunRecord> out;
  for (std::size_t k = 0; k < e_x.size(); ++k) {
    RunRecord r;
    r.t = 0.001 * static_cast<double>(k);
    r.q = VectorQ::Zero(7);
    r.q[0] = q1[k];
    r.x_desired = r.x_actual = r.error = VectorX::Zero(static_cast<int>(s.tasks.size()));
    r.error[0] = e_x[k];
    out.push_back(r);
  }
  return out;
}

TEST(ScenarioBounds, EachBoundPassesWhenMetAndFailsWhenExceeded) {
  const Scenario s = LoadScenario(
      Write("bounds", "bounds: {max_e_pos: 1e-3, max_joint_speed: 2, after: 0.002}\n"));
  // A transient of 5e-3 at t = 0.001 s (before `after`), then 9e-4.
  auto ok = CheckScenarioBounds(s, Records(s, {0, 5e-3, 9e-4, 9e-4}, {0, 1e-3, 2e-3, 3e-3}));
  ASSERT_EQ(ok.size(), 2u);
  EXPECT_TRUE(ok[0].pass) << ok[0].measured;
  EXPECT_EQ(ok[0].claim, "bounds.max_e_pos");
  EXPECT_TRUE(ok[1].pass) << ok[1].measured << " (1 rad/s)";
  auto bad = CheckScenarioBounds(s, Records(s, {0, 0, 1.1e-3, 0}, {0, 0, 0, 3e-3}));
  EXPECT_FALSE(bad[0].pass) << "1.1e-3 m after `after`";
  EXPECT_NE(bad[0].measured.find("0.0011 m at t = 0.002 s"), std::string::npos) << bad[0].measured;
  EXPECT_FALSE(bad[1].pass) << "3 rad/s";
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(CheckScenarioBounds(s, Records(s, {0, 0, nan, 0}, {0, 0, 0, 0}))[0].pass)
      << "NaN fails";
  EXPECT_FALSE(CheckScenarioBounds(s, {})[0].pass) << "no records fails";
  EXPECT_TRUE(CheckScenarioBounds(LoadScenario(Write("nobounds", "")), {}).empty());
}

}  // namespace
}  // namespace augtask
