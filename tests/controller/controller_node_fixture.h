#pragma once
// The ControllerNode test fixture (controller_node_test.cc, controller_authority_test.cc): the
// test is the node's clock and its plant.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <memory>
#include <string>

#include "controller/controller_node.h"

namespace augtask {

constexpr int64_t kSessionA = 1001;
constexpr int64_t kSessionB = 2002;
constexpr int64_t kMs = 1000000;

// The node's world in a test: a clock moved by hand, the messages it sent kept in fixed slots.
class FakeControllerIo : public ControllerIo {
 public:
  int64_t NowNs() noexcept override { return now_ns; }
  void PublishCommand(const augtask_msgs::joint_command_t& msg) noexcept override {
    command = msg;
    ++commands;
  }
  void PublishStatus(const augtask_msgs::controller_status_t& msg) noexcept override {
    status = msg;
    ++statuses;
  }
  int64_t now_ns = 5000000000;
  augtask_msgs::joint_command_t command{};
  augtask_msgs::controller_status_t status{};
  int commands = 0, statuses = 0;
};

class ControllerNodeTest : public ::testing::Test {
 protected:
  void SetUp() override { MakeNode(ControllerOptions{}); }

  void MakeNode(ControllerOptions options, const std::string& name = "") {
    scenario_ = LoadScenario(std::string(AUGTASK_SOURCE_DIR) + "/scenarios/puma7_kinematic.yaml");
    if (!name.empty()) scenario_.name = name;
    options.plant_silence = 0.5;
    options.quiet = true;
    node_.reset();
    node_ = std::make_unique<ControllerNode>(scenario_, options, &io_);
    n_ = node_->num_joints();
  }

  // The plant's state `seq` of run `session` (at the scenario's initial q), naming `in_control`.
  // `start`: the run's session_start.
  augtask_msgs::joint_state_t State(int64_t session, int64_t seq, int64_t in_control = 0,
                                    int64_t start = 0) const {
    augtask_msgs::joint_state_t st{};
    st.session_start = start;
    st.seq = seq;
    st.utime_sim = seq * 1000;
    st.session_id = session;
    st.controller_id = in_control;
    st.num_joints = n_;
    for (int i = 0; i < n_; ++i) st.position[i] = scenario_.initial_q[i];
    return st;
  }

  // Encodes (and, with `auth`, signs) a state and hands it to the node as received bytes.
  // `arrival_ns`: when it came (the io's clock), -1: now.
  void Send(const augtask_msgs::joint_state_t& st, const MessageAuth* auth = nullptr,
            int64_t arrival_ns = -1) {
    uint8_t buffer[2048];
    const int size = st.getEncodedSize();
    ASSERT_EQ(st.encode(buffer, 0, sizeof buffer), size);
    if (auth != nullptr) auth->Sign(buffer, size);
    node_->HandleState(buffer, static_cast<uint32_t>(size), arrival_ns);
  }

  // One period as the process runs it: the state arrives, the silence check, the node acts.
  ControllerStep Deliver(const augtask_msgs::joint_state_t& st) {
    io_.now_ns += kMs;
    Send(st);
    node_->CheckPlantSilence();
    return node_->ActOnNewest();
  }

  Scenario scenario_;
  FakeControllerIo io_;
  std::unique_ptr<ControllerNode> node_;
  int n_ = 0;
};

// A 32-byte key file readable by its owner only (deleted when the MessageAuth is made).
inline std::string WriteTestKey() {
  char path[] = "/tmp/augtask_controller_node_keyXXXXXX";
  const int fd = mkstemp(path);
  uint8_t key[32];
  for (int i = 0; i < 32; ++i) key[i] = static_cast<uint8_t>(5 * i + 3);
  if (fd < 0 || write(fd, key, sizeof key) != 32) return "";
  close(fd);
  chmod(path, 0600);
  return path;
}

}  // namespace augtask
