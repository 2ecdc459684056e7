// PlantNode's rules without LCM or real time: the test is the node's clock and its network.
#include "plant/plant_node.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "plant/joint_servo.h"

#ifdef AUGTASK_MALLOC_COUNTER
#include "tests/common/malloc_counter.h"
#endif

namespace augtask {
namespace {

constexpr int64_t kControllerA = 11;
constexpr int64_t kControllerB = 22;

// The node's world in a test: a clock moved by hand, the messages it sent kept in fixed slots.
class FakePlantIo : public PlantIo {
 public:
  int64_t NowNs() noexcept override { return now_ns; }
  void PublishState(const augtask_msgs::joint_state_t& msg) noexcept override {
    state = msg;
    ++states;
  }
  void PublishStatus(const augtask_msgs::plant_status_t& msg) noexcept override {
    status = msg;
    ++statuses;
  }
  int64_t now_ns = 1000000000;
  augtask_msgs::joint_state_t state{};
  augtask_msgs::plant_status_t status{};
  int states = 0, statuses = 0;
};

class PlantNodeTest : public ::testing::Test {
 protected:
  void SetUp() override { MakeNode(PlantOptions{}); }

  void MakeNode(PlantOptions options, const std::string& name = "") {
    scenario_ = LoadScenario(std::string(AUGTASK_SOURCE_DIR) + "/scenarios/puma7_kinematic.yaml");
    if (!name.empty()) scenario_.name = name;
    options.timing = TimingMode::kRealtime;
    options.watchdog = 0.05;  // 50 ticks
    options.quiet = true;
    node_.reset();
    node_ = std::make_unique<PlantNode>(scenario_, options, &io_);
    n_ = node_->num_joints();
  }

  // A valid command answering the current state: hold the published position.
  augtask_msgs::joint_command_t Answer(int64_t controller_id) const {
    augtask_msgs::joint_command_t c{};
    c.seq_answered = node_->seq();
    c.session_id = node_->session_id();
    c.controller_id = controller_id;
    c.num_joints = n_;
    for (int i = 0; i < n_; ++i) c.position[i] = io_.state.position[i];
    return c;
  }

  // Encodes (and, with `auth`, signs) a command and hands it to the node as received bytes.
  void Send(const augtask_msgs::joint_command_t& c, const MessageAuth* auth = nullptr) {
    uint8_t buffer[2048];
    const int size = c.getEncodedSize();
    ASSERT_EQ(c.encode(buffer, 0, sizeof buffer), size);
    if (auth != nullptr) auth->Sign(buffer, size);
    node_->HandleCommand(buffer, static_cast<uint32_t>(size));
  }

  // One tick as the process runs it: state, `controller`'s answer (0: none), step, advance.
  void Tick(int64_t controller = 0) {
    node_->PublishState();
    io_.now_ns += 100000;
    if (controller != 0) Send(Answer(controller));
    io_.now_ns += 900000;
    node_->Step();
    node_->Advance();
  }

  int64_t Rejected(Reject r) const { return node_->counters().rejected_by[static_cast<int>(r)]; }

  Scenario scenario_;
  FakePlantIo io_;
  std::unique_ptr<PlantNode> node_;
  int n_ = 0;
};

TEST_F(PlantNodeTest, HoldsUntilTheFirstCommandAndGrantsControlToItsController) {
  Tick();
  EXPECT_TRUE(node_->holding());
  EXPECT_EQ(io_.state.holding, 1);
  EXPECT_EQ(node_->counters().holding_ticks, 1);
  Tick(kControllerA);
  EXPECT_FALSE(node_->holding());
  EXPECT_EQ(node_->granted_controller_id(), kControllerA);
  EXPECT_EQ(node_->counters().grants, 1);
  EXPECT_EQ(node_->counters().on_time, 1);
  node_->PublishState();
  EXPECT_EQ(io_.state.controller_id, kControllerA);  // every state names it
  EXPECT_EQ(io_.state.session_id, node_->session_id());
  EXPECT_EQ(io_.state.holding, 0);
}

TEST_F(PlantNodeTest, RefusesASecondControllerWhileTheFirstHoldsControl) {
  Tick(kControllerA);
  node_->PublishState();
  Send(Answer(kControllerB));
  EXPECT_EQ(Rejected(Reject::kOtherController), 1);
  EXPECT_FALSE(node_->answered());
  Send(Answer(kControllerA));
  EXPECT_TRUE(node_->answered());
  node_->Step();
  node_->Advance();
  EXPECT_EQ(node_->granted_controller_id(), kControllerA);
  EXPECT_EQ(node_->counters().grants, 1);
  EXPECT_EQ(node_->counters().rejected, 1);
}

TEST_F(PlantNodeTest, WatchdogHoldsAfterWatchdogTicksAndReleasesControl) {
  Tick(kControllerA);
  const int64_t answered = node_->seq() - 1;
  // Silent controller: the hold comes at the tick watchdog_ticks after the last answer.
  while (node_->seq() < answered + node_->watchdog_ticks()) {
    Tick();
    ASSERT_FALSE(node_->holding()) << "held early at seq " << node_->seq();
  }
  Tick();
  EXPECT_TRUE(node_->holding());
  EXPECT_EQ(node_->counters().watchdog_trips, 1);
  EXPECT_EQ(node_->counters().watchdog_trips_late, 0);
  EXPECT_EQ(node_->granted_controller_id(), 0);
  EXPECT_EQ(node_->counters().misses, node_->watchdog_ticks());
  // Control passes on: another controller is granted it, and the arm resumes.
  Tick(kControllerB);
  EXPECT_FALSE(node_->holding());
  EXPECT_EQ(node_->granted_controller_id(), kControllerB);
  EXPECT_EQ(node_->counters().grants, 2);
}

TEST_F(PlantNodeTest, WatchdogTripAfterLateAnswersIsCountedApart) {
  Tick(kControllerA);
  for (int k = 0; k <= node_->watchdog_ticks(); ++k) {
    // The answer to the state before arrives after the next state went out: late.
    augtask_msgs::joint_command_t late = Answer(kControllerA);
    node_->PublishState();
    late.seq_answered = node_->seq() - 1;
    for (int i = 0; i < n_; ++i) late.position[i] = io_.state.position[i];
    Send(late);
    node_->Step();
    node_->Advance();
  }
  EXPECT_TRUE(node_->holding());
  EXPECT_EQ(node_->counters().watchdog_trips, 1);
  EXPECT_EQ(node_->counters().watchdog_trips_late, 1);
  EXPECT_GT(node_->counters().late, 0);
}

TEST_F(PlantNodeTest, ResumesAfterTheWatchdogWithASoftStart) {
  Tick(kControllerA);
  while (!node_->holding()) Tick();
  // Resume with a target 0.05 rad away on joint 0: the release is ramped (the speed limited
  // to kSoftStartAccel * time since release), so the first period moves a few µrad at most.
  node_->PublishState();
  const double q0 = io_.state.position[0];
  augtask_msgs::joint_command_t c = Answer(kControllerA);
  c.position[0] = q0 + 0.05;
  Send(c);
  node_->Step();
  node_->Advance();
  node_->PublishState();
  const double dt = 1e-3;
  EXPECT_FALSE(node_->holding());
  EXPECT_LE(std::abs(io_.state.position[0] - q0), 2.0 * JointServo::kSoftStartAccel * dt * dt);
}

TEST_F(PlantNodeTest, SoftStartAfterAGapOfKSoftStartGapStatesOnly) {
  Tick(kControllerA);
  // kSoftStartGap - 1 states from one applied command to the next (kSoftStartGap - 2 misses):
  // the deadline rule alone, no soft start.
  for (int k = 0; k < PlantNode::kSoftStartGap - 2; ++k) Tick();
  Tick(kControllerA);
  EXPECT_EQ(node_->counters().soft_starts, 0);
  EXPECT_EQ(node_->counters().misses, PlantNode::kSoftStartGap - 2);
  // A gap of kSoftStartGap states (kSoftStartGap - 1 misses): the next command is ramped.
  for (int k = 0; k < PlantNode::kSoftStartGap - 1; ++k) Tick();
  Tick(kControllerA);
  EXPECT_EQ(node_->counters().soft_starts, 1);
  EXPECT_FALSE(node_->holding());
  EXPECT_EQ(node_->counters().watchdog_trips, 0);
  // The misses came in two runs.
  EXPECT_EQ(node_->counters().miss_episodes, 2);
  EXPECT_EQ(node_->counters().longest_miss_run, PlantNode::kSoftStartGap - 1);
}

TEST_F(PlantNodeTest, RejectsAndCountsInvalidCommands) {
  Tick(kControllerA);
  Tick(kControllerA);
  node_->PublishState();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto with = [this](auto change) {
    augtask_msgs::joint_command_t c = Answer(kControllerA);
    change(c);
    return c;
  };
  Send(with([nan](auto& c) { c.position[1] = nan; }));
  Send(with([](auto& c) { c.velocity[0] = std::numeric_limits<double>::infinity(); }));
  Send(with([this](auto& c) { c.position[0] = scenario_.initial_q[0] + 100.0; }));
  Send(with([](auto& c) { c.seq_answered += 1; }));  // a state not yet published
  Send(with([](auto& c) { c.seq_answered -= 2; }));  // older than the applied one
  Send(with([](auto& c) { c.session_id += 1; }));    // another plant run
  Send(with([](auto& c) { c.num_joints -= 1; }));    // another robot
  const uint8_t garbage[16] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16};
  node_->HandleCommand(garbage, sizeof garbage);
  EXPECT_EQ(Rejected(Reject::kNonFinite), 2);
  EXPECT_EQ(Rejected(Reject::kOutOfLimits), 1);
  EXPECT_EQ(Rejected(Reject::kFutureSeq), 1);
  EXPECT_EQ(Rejected(Reject::kStale), 1);
  EXPECT_EQ(Rejected(Reject::kWrongSession), 1);
  EXPECT_EQ(Rejected(Reject::kJointCount), 1);
  EXPECT_EQ(Rejected(Reject::kDecode), 1);
  EXPECT_EQ(node_->counters().rejected, 8);
  EXPECT_FALSE(node_->answered());
  // The answer to the state before: valid, but too late to apply.
  Send(with([](auto& c) { c.seq_answered -= 1; }));
  EXPECT_EQ(node_->counters().late, 1);
  EXPECT_FALSE(node_->answered());
  // The valid answer is taken.
  Send(with([](auto&) {}));
  EXPECT_TRUE(node_->answered());
  // The status reports the same counters.
  node_->PublishStatus();
  EXPECT_EQ(io_.status.rejected_commands, 8);
  EXPECT_EQ(io_.status.late_commands, 1);
}

TEST_F(PlantNodeTest, WithAKeyDropsCommandsWithoutTheRightTag) {
  char path[] = "/tmp/augtask_plant_node_keyXXXXXX";
  const int fd = mkstemp(path);
  ASSERT_GE(fd, 0);
  uint8_t key[32];
  for (int i = 0; i < 32; ++i) key[i] = static_cast<uint8_t>(7 * i + 1);
  ASSERT_EQ(write(fd, key, sizeof key), 32);
  close(fd);
  chmod(path, 0600);
  PlantOptions options;
  options.auth_key_file = path;
  MakeNode(options);
  const MessageAuth auth = MessageAuth::FromKeyFile(path);
  unlink(path);
  ASSERT_TRUE(node_->auth().enabled());
  node_->PublishState();
  Send(Answer(kControllerA));  // unsigned
  EXPECT_EQ(Rejected(Reject::kBadTag), 1);
  EXPECT_FALSE(node_->answered());
  Send(Answer(kControllerA), &auth);
  EXPECT_TRUE(node_->answered());
}

TEST_F(PlantNodeTest, SummaryJsonEscapesTheNameAndKeepsEveryKey) {
  MakeNode(PlantOptions{}, "a \"quoted\" name\\ with\nnewline");
  Tick(kControllerA);
  Tick();
  const std::string text = node_->SummaryJson(0);
  EXPECT_EQ(text.find('\n'), std::string::npos) << "one line";
  const nlohmann::json j = nlohmann::json::parse(text);  // throws on bad JSON
  EXPECT_EQ(j["scenario"], "a \"quoted\" name\\ with\nnewline");
  EXPECT_EQ(j["ticks"], 2);
  EXPECT_EQ(j["ticks_on_time"], 1);
  EXPECT_EQ(j["deadline_misses"], 1);
  EXPECT_EQ(j["miss_episodes"], 1);
  EXPECT_EQ(j["longest_miss_run"], 1);
  EXPECT_EQ(j["controller_id"], kControllerA);
  EXPECT_EQ(j["auth"], false);
  EXPECT_NE(text.find("\"exit_code\": 0"), std::string::npos) << text;  // the form scripts grep
  // Every key the summary has always had (scripts, tests and jitter_report read them).
  const char* keys[] = {"scenario",
                        "timing",
                        "servo",
                        "exit_code",
                        "session_id",
                        "ticks",
                        "ticks_on_time",
                        "deadline_misses",
                        "skipped_cycles",
                        "late_commands",
                        "rejected_commands",
                        "rejected_wrong_session",
                        "rejected_decode",
                        "rejected_joint_count",
                        "rejected_non_finite",
                        "rejected_future_seq",
                        "rejected_stale",
                        "rejected_out_of_limits",
                        "rejected_other_controller",
                        "rejected_bad_tag",
                        "auth",
                        "controller_id",
                        "control_grants",
                        "watchdog_trips",
                        "watchdog_trips_late",
                        "soft_starts_after_misses",
                        "holding_at_exit",
                        "mlock_ok",
                        "fifo_ok",
                        "affinity_ok",
                        "deadline_misses_in_stall",
                        "miss_episodes",
                        "miss_episodes_in_stall",
                        "longest_miss_run",
                        "ticks_holding",
                        "rt_setup",
                        "period_p50_ns",
                        "period_p99_ns",
                        "period_max_ns",
                        "wakeup_p50_ns",
                        "wakeup_p99_ns",
                        "wakeup_max_ns",
                        "rtt_samples",
                        "rtt_p50_us",
                        "rtt_p99_us",
                        "rtt_max_us",
                        "loop_log_dropped",
                        "servo_bandwidth_hz",
                        "servo_substeps",
                        "torque_saturated_ticks",
                        "torque_saturated_ticks_per_joint",
                        "mujoco_warnings",
                        "simulation_faulted"};
  for (const char* key : keys) EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["torque_saturated_ticks_per_joint"].size(), static_cast<std::size_t>(n_));
}

#ifdef AUGTASK_MALLOC_COUNTER
TEST_F(PlantNodeTest, TicksAndReceivesWithoutAllocating) {
  uint8_t buffer[2048];
  Tick(kControllerA);
  augtask::testing::MallocCounter counter;
  for (int k = 0; k < 200; ++k) {
    // A answers (with a miss now and then), falls silent (the watchdog trips), B takes over.
    const int64_t controller =
        k < 100 ? (k % 7 != 0 ? kControllerA : 0) : (k >= 170 ? kControllerB : 0);
    node_->PublishState();
    if (controller != 0) {
      const augtask_msgs::joint_command_t c = Answer(controller);
      const int size = c.encode(buffer, 0, sizeof buffer);
      node_->HandleCommand(buffer, static_cast<uint32_t>(size));
      node_->HandleCommand(buffer, static_cast<uint32_t>(size - 1));  // truncated: rejected
    }
    node_->NoteWakeUp(io_.now_ns, io_.now_ns + 1000, io_.now_ns - 1000000);
    node_->Step();
    if (k % 50 == 0) node_->PublishStatus();
    node_->Advance();
    io_.now_ns += 1000000;
  }
  EXPECT_EQ(node_->counters().watchdog_trips, 1);
  EXPECT_EQ(node_->granted_controller_id(), kControllerB);
  EXPECT_EQ(counter.count(), 0);
}
#endif

}  // namespace
}  // namespace augtask
