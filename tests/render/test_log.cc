#include "tests/render/test_log.h"

#include <augtask_msgs/controller_status_t.hpp>
#include <augtask_msgs/joint_state_t.hpp>
#include <cmath>
#include <lcm/lcm-cpp.hpp>
#include <stdexcept>
#include <vector>

#include "core/kinematic_chain.h"

namespace augtask {
namespace {

// Appends one encoded message to the log.
template <typename Message>
void WriteEvent(lcm::LogFile* log, const std::string& channel, int64_t utime, const Message& msg,
                const std::string& path) {
  std::vector<unsigned char> buffer(static_cast<size_t>(msg.getEncodedSize()));
  msg.encode(buffer.data(), 0, static_cast<int>(buffer.size()));
  lcm::LogEvent event;
  event.eventnum = 0;
  event.timestamp = utime;
  event.channel = channel;
  event.datalen = static_cast<int32_t>(buffer.size());
  event.data = buffer.data();
  if (log->writeEvent(&event) != 0) throw std::runtime_error(path + ": cannot write event");
}

}  // namespace

std::vector<double> TestLogQ(const Scenario& scenario, const TestLogSpec& spec, double t) {
  std::vector<double> q = scenario.initial_q;
  for (size_t j = 0; j < q.size(); ++j) {
    q[j] +=
        spec.amplitude * std::sin(2.0 * M_PI * spec.frequency * t + 0.9 * static_cast<double>(j));
  }
  return q;
}

void WriteTestLog(const Scenario& scenario, const TestLogSpec& spec, const std::string& path) {
  lcm::LogFile log(path, "w");
  if (!log.good()) throw std::runtime_error(path + ": cannot create LCM log");
  const KinematicChain chain =
      KinematicChain::FromUrdfFile(scenario.urdf_path, scenario.base_link, scenario.tip_link);
  const int n = chain.num_joints();
  const long ticks = std::lround(spec.duration * 1000.0);
  for (long i = 0; i < ticks; ++i) {
    const int64_t utime = i * 1000;
    const double t = 1e-6 * static_cast<double>(utime);
    const std::vector<double> q = TestLogQ(scenario, spec, t);

    // The state, as the plant publishes it.
    augtask_msgs::joint_state_t state{};
    state.utime_sim = utime;
    state.utime_wall = utime;
    state.seq = i;
    state.session_id = 42;
    state.num_joints = n;
    for (int j = 0; j < n; ++j) state.position[j] = q[j];
    WriteEvent(&log, spec.channel_prefix + "state", utime, state, path);
    if (!spec.with_status) continue;

    // The controller's status: desired position rows 5 cm off the actual in y.
    VectorQ qv(n);
    for (int j = 0; j < n; ++j) qv[j] = q[j];
    Eigen::Isometry3d X_WE;
    chain.CalcPose(qv, &X_WE);
    augtask_msgs::controller_status_t status{};
    status.utime_wall = utime;
    status.seq_answered = i;
    status.utime_sim = utime;
    status.sigma_hat = 0.05 + 0.04 * std::cos(2.0 * M_PI * t);
    status.damping = 0.01 * (1.0 + std::sin(2.0 * M_PI * t));
    status.w = 0.5 + 0.4 * std::sin(M_PI * t);
    status.num_rows = static_cast<int32_t>(scenario.tasks.size());
    for (size_t r = 0; r < scenario.tasks.size(); ++r) {
      const TaskRow& row = scenario.tasks[r].row;
      double x = 0.0;
      if (row.component == TaskComponent::kPositionX) x = X_WE.translation().x();
      if (row.component == TaskComponent::kPositionY) x = X_WE.translation().y() + 0.05;
      if (row.component == TaskComponent::kPositionZ) x = X_WE.translation().z();
      status.x_desired[r] = x;
      status.x_actual[r] = x;
    }
    status.status = status.damping > 0.015 ? 1 : 0;
    WriteEvent(&log, spec.channel_prefix + "controller_status", utime, status, path);
  }
}

}  // namespace augtask
