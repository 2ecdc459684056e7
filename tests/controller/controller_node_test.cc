// ControllerNode's rules without LCM or real time: the test is the node's clock and its plant.
#include "controller/controller_node.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/controller/controller_node_fixture.h"

#ifdef AUGTASK_MALLOC_COUNTER
#include "tests/common/malloc_counter.h"
#endif

namespace augtask {
namespace {

TEST_F(ControllerNodeTest, BindsToTheFirstPlantRunAndAnswersEveryState) {
  EXPECT_EQ(Deliver(State(kSessionA, 40)), ControllerStep::kActed);
  EXPECT_TRUE(node_->bound());
  EXPECT_EQ(node_->session_id(), kSessionA);
  EXPECT_EQ(io_.commands, 1);
  EXPECT_EQ(io_.command.seq_answered, 40);
  EXPECT_EQ(io_.command.session_id, kSessionA);
  EXPECT_EQ(io_.command.controller_id, node_->controller_id());
  EXPECT_EQ(io_.command.hold, 0);
  EXPECT_EQ(io_.statuses, 1);
  EXPECT_EQ(io_.status.seq_answered, 40);
  EXPECT_EQ(Deliver(State(kSessionA, 41, node_->controller_id())), ControllerStep::kActed);
  EXPECT_EQ(io_.command.seq_answered, 41);
  EXPECT_EQ(node_->counters().ticks, 2);
  EXPECT_EQ(node_->counters().initialisations, 1);
  EXPECT_EQ(node_->ActOnNewest(), ControllerStep::kIdle);  // nothing new
  EXPECT_EQ(io_.commands, 2);
}

TEST_F(ControllerNodeTest, IgnoresAnotherSessionWhileBoundAndTakesItOnAfterPlantSilence) {
  Deliver(State(kSessionA, 0));
  Deliver(State(kSessionA, 1));
  // A second plant run while the first one is alive: dropped, counted, not answered.
  EXPECT_EQ(Deliver(State(kSessionB, 0)), ControllerStep::kIdle);
  EXPECT_EQ(node_->counters().states_wrong_session, 1);
  EXPECT_EQ(node_->session_id(), kSessionA);
  EXPECT_EQ(io_.commands, 2);
  // Still within plant_silence of the last state of A (0.5 s): still dropped.
  io_.now_ns += 400 * kMs;
  EXPECT_EQ(Deliver(State(kSessionB, 1)), ControllerStep::kIdle);
  EXPECT_EQ(node_->counters().states_wrong_session, 2);
  // A silent for longer than plant_silence: the controller lets go ...
  io_.now_ns += 200 * kMs;
  node_->CheckPlantSilence();
  EXPECT_FALSE(node_->bound());
  EXPECT_EQ(node_->counters().plant_losses, 1);
  // ... and initialises from B's next state.
  EXPECT_EQ(Deliver(State(kSessionB, 700)), ControllerStep::kActed);
  EXPECT_EQ(node_->session_id(), kSessionB);
  EXPECT_EQ(node_->counters().initialisations, 2);
  EXPECT_EQ(io_.command.session_id, kSessionB);
  EXPECT_EQ(io_.command.seq_answered, 700);
}

TEST_F(ControllerNodeTest, FollowsTheSeqDroppingOldStatesAndHoldingJumps) {
  for (int64_t k = 0; k < 5; ++k) Deliver(State(kSessionA, k));
  // A replay of an older state: dropped.
  EXPECT_EQ(Deliver(State(kSessionA, 2)), ControllerStep::kIdle);
  EXPECT_EQ(node_->counters().states_bad_seq, 1);
  EXPECT_EQ(node_->counters().states_seq_held, 0);
  // The same state again (a lockstep re-send): the same command again, no new tick.
  const int64_t ticks = node_->counters().ticks;
  EXPECT_EQ(Deliver(State(kSessionA, 4)), ControllerStep::kActed);
  EXPECT_EQ(io_.command.seq_answered, 4);
  EXPECT_EQ(node_->counters().ticks, ticks);
  // A jump far ahead is held while the plant's own states go on ...
  EXPECT_EQ(Deliver(State(kSessionA, 500)), ControllerStep::kIdle);
  EXPECT_EQ(node_->counters().states_seq_held, 1);
  EXPECT_EQ(Deliver(State(kSessionA, 5)), ControllerStep::kActed);
  EXPECT_EQ(io_.command.seq_answered, 5);
  // ... and adopted once it ran alone for kConfirmNs (the plant really went there).
  int64_t seq = 600;
  ControllerStep step = ControllerStep::kIdle;
  for (int i = 0; i < 10 && step == ControllerStep::kIdle; ++i)
    step = Deliver(State(kSessionA, seq++));
  EXPECT_EQ(step, ControllerStep::kActed);
  EXPECT_EQ(node_->counters().seq_jumps_adopted, 1);
  EXPECT_EQ(io_.command.seq_answered, seq - 1);
  EXPECT_GE(node_->counters().seq_gaps, 590);
  EXPECT_EQ(node_->counters().states_rejected, node_->counters().states_bad_seq);
}

// The controller did not run for 0.8 s while its plant went on: what queued meanwhile is read in
// one burst and judged by when each state arrived. A stranger's state that came right after the
// plant's last one read is dropped as another session's (by the read time, the plant would have
// looked silent for 0.8 s), and a forged jump between the plant's states is not adopted.
TEST_F(ControllerNodeTest, StatesQueuedWhileTheControllerStalledAreJudgedByTheirArrival) {
  for (int64_t k = 0; k < 5; ++k) Deliver(State(kSessionA, k));
  const int64_t t0 = io_.now_ns;
  io_.now_ns += 800 * kMs;
  Send(State(kSessionB, 0), nullptr, t0 + kMs / 10);
  for (int64_t k = 0; k < 800; ++k) {
    Send(State(kSessionA, 5 + k), nullptr, t0 + k * kMs + kMs / 2);
    Send(State(kSessionA, 5 + k + 1000000), nullptr, t0 + k * kMs + kMs * 3 / 4);
  }
  node_->CheckPlantSilence();
  EXPECT_EQ(node_->ActOnNewest(), ControllerStep::kActed);
  EXPECT_TRUE(node_->bound());
  EXPECT_EQ(node_->session_id(), kSessionA);
  EXPECT_EQ(node_->counters().states_wrong_session, 1);
  EXPECT_EQ(node_->counters().seq_jumps_adopted, 0);
  EXPECT_EQ(node_->counters().states_seq_held, 800);
  EXPECT_EQ(node_->counters().initialisations, 1);
  EXPECT_EQ(io_.command.seq_answered, 804);
}

TEST_F(ControllerNodeTest, GivesUpWhenAnotherControllerHoldsThePlant) {
  Deliver(State(kSessionA, 0));
  const int64_t other = node_->controller_id() + 1;
  int64_t seq = 1;
  EXPECT_EQ(Deliver(State(kSessionA, seq++, other)), ControllerStep::kIgnored);
  EXPECT_EQ(Deliver(State(kSessionA, seq++, other)), ControllerStep::kIgnored);
  // One state naming this controller again resets the count.
  EXPECT_EQ(Deliver(State(kSessionA, seq++, node_->controller_id())), ControllerStep::kActed);
  // Persisting: kOtherControllerStates states over kOtherControllerNs, none naming us.
  ControllerStep step = ControllerStep::kIgnored;
  int ignored = 0;
  while (step == ControllerStep::kIgnored && ignored < 1000) {
    step = Deliver(State(kSessionA, seq++, other));
    if (step == ControllerStep::kIgnored) ++ignored;
  }
  EXPECT_EQ(step, ControllerStep::kRefused);
  // Deliver moves the clock 1 ms per state: the time bound (100 ms) is the later one here.
  EXPECT_GE(ignored + 1, ControllerNode::kOtherControllerStates);
  EXPECT_GE((ignored) * kMs, ControllerNode::kOtherControllerNs);
  EXPECT_LE(ignored * kMs, ControllerNode::kOtherControllerNs + kMs);
  EXPECT_EQ(node_->other_controller_id(), other);
  EXPECT_EQ(io_.commands, 2);  // nothing sent while the plant named the other one
}

TEST_F(ControllerNodeTest, CommandsAHoldWhenTheDurationIsOver) {
  ControllerOptions options;
  options.duration = 0.005;  // 5 ticks
  MakeNode(options);
  for (int64_t k = 0; k < 5; ++k)
    EXPECT_EQ(Deliver(State(kSessionA, 100 + k)), ControllerStep::kActed);
  EXPECT_EQ(io_.command.hold, 0);
  EXPECT_EQ(Deliver(State(kSessionA, 105)), ControllerStep::kFinished);
  EXPECT_TRUE(node_->finished());
  EXPECT_EQ(io_.command.hold, 1);
  EXPECT_EQ(io_.command.seq_answered, 105);
  for (int i = 0; i < n_; ++i) EXPECT_EQ(io_.command.position[i], scenario_.initial_q[i]);
  EXPECT_EQ(node_->counters().ticks, 5);
}

TEST_F(ControllerNodeTest, RejectsAndCountsInvalidStates) {
  Deliver(State(kSessionA, 0));
  augtask_msgs::joint_state_t st = State(kSessionA, 1);
  st.position[2] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(Deliver(st), ControllerStep::kIdle);
  st = State(kSessionA, 1);
  st.num_joints = n_ + 1;
  EXPECT_EQ(Deliver(st), ControllerStep::kIdle);
  st = State(kSessionA, 1);
  st.position[0] = 100.0;  // far beyond the limit
  EXPECT_EQ(Deliver(st), ControllerStep::kIdle);
  EXPECT_EQ(node_->counters().states_out_of_limits, 1);
  const uint8_t garbage[5] = {9, 9, 9, 9, 9};
  node_->HandleState(garbage, sizeof garbage);
  EXPECT_EQ(node_->ActOnNewest(), ControllerStep::kIdle);
  EXPECT_EQ(node_->counters().states_rejected, 4);
  EXPECT_EQ(io_.commands, 1);
  // Two valid states before the node acts: the older one is superseded.
  io_.now_ns += kMs;
  Send(State(kSessionA, 1));
  Send(State(kSessionA, 2));
  EXPECT_EQ(node_->ActOnNewest(), ControllerStep::kActed);
  EXPECT_EQ(io_.command.seq_answered, 2);
  EXPECT_EQ(node_->counters().states_skipped, 1);
  EXPECT_EQ(io_.status.states_rejected, 4);
}

TEST_F(ControllerNodeTest, WithAKeyDropsStatesWithoutTheRightTag) {
  const std::string path = WriteTestKey();
  ASSERT_FALSE(path.empty());
  ControllerOptions options;
  options.auth_key_file = path;
  MakeNode(options);
  const MessageAuth auth = MessageAuth::FromKeyFile(path);
  unlink(path.c_str());
  Send(State(kSessionA, 0));  // unsigned
  EXPECT_EQ(node_->ActOnNewest(), ControllerStep::kIdle);
  EXPECT_EQ(node_->counters().states_bad_tag, 1);
  Send(State(kSessionA, 0), &auth);
  EXPECT_EQ(node_->ActOnNewest(), ControllerStep::kActed);
}

TEST_F(ControllerNodeTest, SummaryJsonEscapesTheNameAndKeepsEveryKey) {
  MakeNode(ControllerOptions{}, "tab\there \"and\" back\\slash");
  Deliver(State(kSessionA, 0));
  Deliver(State(kSessionB, 0));
  const std::string text = node_->SummaryJson();
  EXPECT_EQ(text.find('\n'), std::string::npos) << "one line";
  const nlohmann::json j = nlohmann::json::parse(text);
  EXPECT_EQ(j["scenario"], "tab\there \"and\" back\\slash");
  EXPECT_EQ(j["finished"], false);
  EXPECT_EQ(j["ticks"], 1);
  EXPECT_EQ(j["states_wrong_session"], 1);
  EXPECT_EQ(j["controller_id"], node_->controller_id());
  const char* keys[] = {"scenario",
                        "finished",
                        "ticks",
                        "max_e_pos_m",
                        "max_e_rot_rad",
                        "max_e_c",
                        "failed_ticks",
                        "states_rejected",
                        "states_wrong_session",
                        "states_bad_seq",
                        "states_out_of_limits",
                        "states_seq_held",
                        "seq_jumps_adopted",
                        "states_bad_tag",
                        "auth",
                        "controller_id",
                        "other_controller_id",
                        "states_skipped",
                        "seq_gaps",
                        "initialisations",
                        "plant_losses",
                        "states_old_run",
                        "seq_losses_confirmed",
                        "states_held_confirmed",
                        "newer_runs",
                        "states_other_controller",
                        "compute_p50_ns",
                        "compute_p99_ns",
                        "compute_p999_ns",
                        "compute_max_ns",
                        "mlock_ok",
                        "fifo_ok",
                        "affinity_ok",
                        "rt_setup",
                        "loop_log_dropped"};
  for (const char* key : keys) EXPECT_TRUE(j.contains(key)) << key;
}

#ifdef AUGTASK_MALLOC_COUNTER
TEST_F(ControllerNodeTest, TicksAndReceivesWithoutAllocating) {
  Deliver(State(kSessionA, 0));
  uint8_t buffer[2048];
  const int64_t ticks = node_->counters().ticks;
  augtask::testing::MallocCounter counter;
  for (int64_t k = 1; k < 300; ++k) {
    // The plant's states, a replay, a stranger's run, a jump ahead, garbage.
    const augtask_msgs::joint_state_t states[] = {State(kSessionA, k), State(kSessionA, k - 1),
                                                  State(kSessionB, k), State(kSessionA, k + 50)};
    io_.now_ns += kMs;
    for (const auto& st : states) {
      const int size = st.encode(buffer, 0, sizeof buffer);
      node_->HandleState(buffer, static_cast<uint32_t>(size));
    }
    node_->HandleState(buffer, 7);
    node_->CheckPlantSilence();
    node_->ActOnNewest();
  }
  EXPECT_EQ(counter.count(), 0);
  EXPECT_EQ(node_->counters().ticks - ticks, 299);
}
#endif

}  // namespace
}  // namespace augtask
