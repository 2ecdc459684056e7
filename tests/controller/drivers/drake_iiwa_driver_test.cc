// The drake_iiwa adapter's rules (controller/drivers/drake_iiwa_driver.h) with the real node and
// solver on the iiwa14 scenario, a clock moved by hand, and statuses encoded by lcm-gen's
// lcmt_iiwa_status handed in as received bytes. Commands go out on a real LcmBus (port 8261, no
// one listens); what was sent is read back from the adapter.
#include "controller/drivers/drake_iiwa_driver.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include <nlohmann/json.hpp>

#ifdef AUGTASK_MALLOC_COUNTER
#include "tests/common/malloc_counter.h"
#endif

namespace augtask {
namespace {

constexpr int64_t kMs = 1000000;
int64_t g_now_ns = 0;
int64_t FakeClock() noexcept { return g_now_ns; }

class DrakeIiwaDriverTest : public ::testing::Test {
 protected:
  void SetUp() override {
    g_now_ns = 1000 * kMs;
    scenario_ = LoadScenario(std::string(AUGTASK_SOURCE_DIR) +
                             "/tests/data/scenarios/iiwa14_circle.yaml");
    ControllerOptions o;
    o.quiet = true;
    o.plant_silence = 0.1;
    o.channel_prefix = "drake_iiwa_driver_test/";
    double lower[7], upper[7];
    const KinematicChain chain =
        KinematicChain::FromUrdfFile(scenario_.urdf_path, scenario_.base_link, scenario_.tip_link);
    for (int i = 0; i < 7; ++i) {
      lower[i] = chain.limits(i).lower;
      upper[i] = chain.limits(i).upper;
    }
    driver_ = std::make_unique<DrakeIiwaDriver>(bus_, o.channel_prefix, lower, upper,
                                                scenario_.timing.period, o.plant_silence,
                                                &FakeClock);
    node_ = std::make_unique<ControllerNode>(scenario_, o, driver_.get());
    driver_->Attach(node_.get());
  }

  // An encoded status at utime with positions q (the scenario's initial q by default).
  std::vector<uint8_t> Status(int64_t utime, int joints = 7, const double* q = nullptr) const {
    drake::lcmt_iiwa_status st;
    st.utime = utime;
    st.num_joints = joints;
    for (auto* v : {&st.joint_position_measured, &st.joint_velocity_estimated,
                    &st.joint_position_commanded, &st.joint_position_ipo,
                    &st.joint_torque_measured, &st.joint_torque_commanded,
                    &st.joint_torque_external}) {
      v->assign(joints, 0.0);
    }
    for (int i = 0; i < joints && i < 7; ++i) {
      st.joint_position_measured[i] = q ? q[i] : scenario_.initial_q[i];
    }
    std::vector<uint8_t> buf(st.getEncodedSize());
    st.encode(buf.data(), 0, static_cast<int>(buf.size()));
    return buf;
  }

  // One period as the process runs it: 5 ms pass, the status arrives, silence check, the node acts.
  ControllerStep Deliver(const std::vector<uint8_t>& msg) {
    g_now_ns += 5 * kMs;
    driver_->HandleStatus(msg.data(), static_cast<uint32_t>(msg.size()));
    node_->CheckPlantSilence();
    return node_->ActOnNewest();
  }

  Scenario scenario_;
  LcmBus bus_{"udpm://239.255.76.67:8261?ttl=0"};
  std::unique_ptr<DrakeIiwaDriver> driver_;
  std::unique_ptr<ControllerNode> node_;
};

TEST_F(DrakeIiwaDriverTest, PeeksTheJointCountBeforeDecoding) {
  const std::vector<uint8_t> good = Status(0);
  EXPECT_EQ(PeekIiwaJointCount(good.data(), static_cast<uint32_t>(good.size())), 7);
  EXPECT_EQ(PeekIiwaJointCount(good.data(), 19), -1);
  drake::lcmt_iiwa_status st;
  EXPECT_TRUE(DecodeIiwa(good.data(), static_cast<uint32_t>(good.size()), 7, &st));
  EXPECT_FALSE(DecodeIiwa(good.data(), static_cast<uint32_t>(good.size()) - 1, 7, &st));
  const std::vector<uint8_t> eight = Status(0, 8);
  EXPECT_FALSE(DecodeIiwa(eight.data(), static_cast<uint32_t>(eight.size()), 7, &st));
}

TEST_F(DrakeIiwaDriverTest, CommandsOnlyAfterTheGuardAndInitialisesFromTheFirstStatusPassed) {
  // The driver's start guard: nothing reaches the node (nothing is commanded) for 0.3 s.
  int64_t utime = 0;
  for (; g_now_ns < 1000 * kMs + 290 * kMs; utime += 5000) {
    EXPECT_EQ(Deliver(Status(utime)), ControllerStep::kIdle);
  }
  EXPECT_EQ(driver_->commands(), 0);
  EXPECT_FALSE(node_->bound());
  EXPECT_GT(driver_->statuses_in_guard(), 50);
  // A status without a synchronised clock (utime -1, drake-iiwa-driver's first second) waits too.
  g_now_ns += 20 * kMs;
  EXPECT_EQ(Deliver(Status(-1)), ControllerStep::kIdle);
  // The first status after the guard initialises the node and is answered at once, echoing its
  // utime, in position mode, at the measured positions (nothing jumps).
  EXPECT_EQ(Deliver(Status(utime)), ControllerStep::kActed);
  EXPECT_TRUE(node_->bound());
  const drake::lcmt_iiwa_command& cmd = driver_->last_command();
  EXPECT_EQ(driver_->commands(), 1);
  EXPECT_EQ(cmd.utime, utime);
  EXPECT_EQ(cmd.num_joints, 7);
  EXPECT_EQ(cmd.num_torques, 0);
  for (int i = 0; i < 7; ++i) EXPECT_NEAR(cmd.joint_position[i], scenario_.initial_q[i], 1e-3);
  // One command per status, each echoing its utime.
  for (int k = 1; k <= 10; ++k) {
    EXPECT_EQ(Deliver(Status(utime + 5000 * k)), ControllerStep::kActed);
    EXPECT_EQ(driver_->last_command().utime, utime + 5000 * k);
  }
  EXPECT_EQ(driver_->commands(), 11);
}

TEST_F(DrakeIiwaDriverTest, ClampsCommandsInsideTheDriversLimitsLessItsMargin) {
  // Limits: the URDF's and drake-iiwa-driver's (170, 120, 170, 120, 170, 120, 175 deg) less 1 deg.
  for (int i = 0; i < 7; ++i) {
    const double limit = (DrakeIiwaDriver::kDriverLimitsDeg[i] - 1.0) * M_PI / 180.0;
    EXPECT_NEAR(driver_->command_upper(i), limit, 1e-12);
    EXPECT_NEAR(driver_->command_lower(i), -limit, 1e-12);
  }
  augtask_msgs::joint_command_t far{};
  far.num_joints = 7;
  far.utime_sim_answered = 42;
  for (int i = 0; i < 7; ++i) far.position[i] = (i % 2 ? -1.0 : 1.0) * 4.0;  // beyond every limit
  driver_->PublishCommand(far);
  EXPECT_EQ(driver_->commands_limited(), 1);
  for (int i = 0; i < 7; ++i) {
    EXPECT_EQ(driver_->last_command().joint_position[i],
              i % 2 ? driver_->command_lower(i) : driver_->command_upper(i));
  }
}

TEST_F(DrakeIiwaDriverTest, DropsBadStatusesAndStopsOnAStaleStatus) {
  int64_t utime = 0;
  for (int k = 0; k < 80; ++k, utime += 5000) Deliver(Status(utime));  // the guard, then 20
  ASSERT_TRUE(node_->bound());
  const int64_t sent = driver_->commands();
  EXPECT_EQ(sent, 20);
  // Garbage and another joint count: dropped, counted, nothing sent.
  const std::vector<uint8_t> eight = Status(utime, 8);
  EXPECT_EQ(Deliver(eight), ControllerStep::kIdle);
  std::vector<uint8_t> cut = Status(utime);
  cut.resize(cut.size() - 3);
  EXPECT_EQ(Deliver(cut), ControllerStep::kIdle);
  EXPECT_EQ(driver_->statuses_rejected(), 2);
  // Stale: no status for 0.1 s (the node's silence check after a wait): it stops commanding.
  g_now_ns += 150 * kMs;
  node_->CheckPlantSilence();
  EXPECT_FALSE(node_->bound());
  EXPECT_EQ(driver_->commands(), sent);
  // The statuses again (the driver restarted): a new episode, the guard again, then a fresh
  // initialisation at the new positions.
  double q[7];
  for (int i = 0; i < 7; ++i) q[i] = scenario_.initial_q[i] + 0.05;
  for (int k = 0; k < 40; ++k, utime += 5000) Deliver(Status(utime, 7, q));
  EXPECT_EQ(driver_->episodes(), 2);
  EXPECT_EQ(driver_->commands(), sent);  // 0.2 s < the guard
  for (int k = 0; k < 40 && driver_->commands() == sent; ++k, utime += 5000) {
    Deliver(Status(utime, 7, q));
  }
  EXPECT_EQ(driver_->commands(), sent + 1);  // the first command after the new guard
  for (int i = 0; i < 7; ++i) EXPECT_NEAR(driver_->last_command().joint_position[i], q[i], 2e-3);
  EXPECT_EQ(node_->counters().initialisations, 2);
  nlohmann::ordered_json j = nlohmann::ordered_json::parse(node_->SummaryJson());
  EXPECT_EQ(j["driver"], "drake_iiwa");
  EXPECT_EQ(j["iiwa_statuses_rejected"], 2);
  EXPECT_EQ(j["iiwa_episodes"], 2);
}

#ifdef AUGTASK_MALLOC_COUNTER
// The real-time path through the adapter: status decoded, handed to the node, the tick, the
// command encoded and published on LCM, the controller_status_t too; garbage dropped.
TEST_F(DrakeIiwaDriverTest, StatusTickAndCommandAllocateNothing) {
  std::vector<std::vector<uint8_t>> statuses;
  for (int k = 0; k < 200; ++k) statuses.push_back(Status(5000 * k));
  const std::vector<uint8_t> eight = Status(0, 8);
  for (int k = 0; k < 70; ++k) Deliver(statuses[k]);  // past the guard: commanding
  ASSERT_TRUE(node_->bound());
  const int64_t before = driver_->commands();
  int64_t allocations = 0;
  {
    testing::MallocCounter counter;
    for (int k = 70; k < 200; ++k) {
      Deliver(statuses[k]);
      Deliver(eight);
    }
    allocations = counter.count();
  }
  EXPECT_EQ(allocations, 0);
  EXPECT_EQ(driver_->commands() - before, 130);
}
#endif

}  // namespace
}  // namespace augtask
