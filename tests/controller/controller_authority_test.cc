// Issue 24, item 2: authority that a few datagrams cannot take away (docs/security.md).
// Without a key: forged states naming another controller stop this one only once that has
// persisted and never while the plant keeps granting us; small forged seq jumps are held.
// With a key: a dead plant run's replayed signed state neither keeps it bound nor stops the
// new run from being served.
#include <gtest/gtest.h>

#include "tests/controller/controller_node_fixture.h"

namespace augtask {
namespace {

// The attack: three forged states copying the session, seq + 10, + 11, + 12, naming
// another controller, then the plant's own states (naming us) go on.
TEST_F(ControllerNodeTest, ThreeForgedStatesNamingAnotherControllerDoNotStopIt) {
  const int64_t us = node_->controller_id(), other = us ^ 0x3c3c3c3c3c3cLL;
  Deliver(State(kSessionA, 0));
  for (int64_t seq = 1; seq < 400; ++seq) {
    if (seq % 50 == 0) {
      for (int k = 10; k <= 12; ++k) Send(State(kSessionA, seq - 1 + k, other));
    }
    ASSERT_EQ(Deliver(State(kSessionA, seq, us)), ControllerStep::kActed) << seq;
  }
  EXPECT_EQ(node_->counters().seq_gaps, 0);
  EXPECT_EQ(node_->counters().states_seq_held, 3 * 7);
  EXPECT_EQ(node_->counters().seq_jumps_adopted, 0);
  EXPECT_EQ(node_->counters().ticks, 400);
}

// Forged states on the followed seq (seq + 1, before the plant's own) naming another
// controller, every tick for a second: the plant's own state of the same seq (a repeat) names
// us each time, so the controller never gives up.
TEST_F(ControllerNodeTest, NeverGivesUpWhileItsOwnCommandsAreGranted) {
  const int64_t us = node_->controller_id(), other = us + 7;
  Deliver(State(kSessionA, 0));
  int refused = 0;
  for (int64_t seq = 1; seq < 1000; ++seq) {
    io_.now_ns += kMs;
    Send(State(kSessionA, seq, other));  // the forger wins the race ...
    Send(State(kSessionA, seq, us));     // ... the plant's own follows
    node_->CheckPlantSilence();
    if (node_->ActOnNewest() == ControllerStep::kRefused) ++refused;
  }
  EXPECT_EQ(refused, 0);
  EXPECT_EQ(node_->counters().states_other_controller, 999);
}

// A forger alone (the plant silent) naming another controller 1000 times at one instant: not
// enough, the time bound is not reached.
TEST_F(ControllerNodeTest, ABurstNamingAnotherControllerIsNotEnough) {
  const int64_t other = node_->controller_id() + 1;
  Deliver(State(kSessionA, 0));
  for (int64_t seq = 1; seq <= 1000; ++seq) Send(State(kSessionA, seq, other));
  EXPECT_EQ(node_->ActOnNewest(), ControllerStep::kIgnored);
}

// No key: the dead plant's last state replayed every 10 ms is a repeat: answered, but it does
// not keep the run bound; the new run is taken on after plant_silence.
TEST_F(ControllerNodeTest, ARepeatedStateDoesNotKeepADeadPlantBound) {
  for (int64_t k = 0; k < 10; ++k) Deliver(State(kSessionA, k));
  int64_t waited_ms = 0;
  while (node_->bound() && waited_ms < 2000) {
    io_.now_ns += 10 * kMs;
    waited_ms += 10;
    Send(State(kSessionA, 9));
    node_->CheckPlantSilence();
    node_->ActOnNewest();
    Send(State(kSessionB, waited_ms));
  }
  EXPECT_FALSE(node_->bound());
  EXPECT_LE(waited_ms, 510);
  EXPECT_EQ(Deliver(State(kSessionB, 5000)), ControllerStep::kActed);
  EXPECT_EQ(node_->session_id(), kSessionB);
}

// A lockstep plant re-sends its state while it waits for us; after the controller was stalled
// past plant_silence (no other run on the link), that repeat binds the run again and is answered.
TEST_F(ControllerNodeTest, AfterAStallTheSameRunsRepeatIsTakenOnIfNoOtherRunSpoke) {
  for (int64_t k = 0; k < 10; ++k) Deliver(State(kSessionA, k));
  io_.now_ns += 800 * kMs;  // stalled
  node_->CheckPlantSilence();
  EXPECT_FALSE(node_->bound());
  EXPECT_EQ(Deliver(State(kSessionA, 9)), ControllerStep::kActed);
  EXPECT_EQ(node_->session_id(), kSessionA);
  EXPECT_EQ(io_.command.seq_answered, 9);
}

class ControllerNodeKeyTest : public ControllerNodeTest {
 protected:
  void SetUp() override {
    const std::string path = WriteTestKey();
    ASSERT_FALSE(path.empty());
    ControllerOptions options;
    options.auth_key_file = path;
    MakeNode(options);
    auth_ = MessageAuth::FromKeyFile(path);
    unlink(path.c_str());
  }
  ControllerStep DeliverSigned(const augtask_msgs::joint_state_t& st) {
    io_.now_ns += kMs;
    Send(st, &auth_);
    node_->CheckPlantSilence();
    return node_->ActOnNewest();
  }
  MessageAuth auth_;
};

constexpr int64_t kStartA = 1'700'000'000'000'000, kStartB = kStartA + 60'000'000;

// The attack with a key: plant A dies, its last signed state is replayed at 100 Hz, a
// new plant B starts. B is served from its first state on; A's replays are dropped as an older
// run's, never answered again.
TEST_F(ControllerNodeKeyTest, AReplayedDeadRunDoesNotStopTheNewRun) {
  for (int64_t k = 0; k < 10; ++k) DeliverSigned(State(kSessionA, k, 0, kStartA));
  const int commands_a = io_.commands;
  int acted_b = 0;
  for (int64_t k = 0; k < 4000; ++k) {
    if (k % 10 == 0) Send(State(kSessionA, 9, 0, kStartA), &auth_);  // the replay
    if (DeliverSigned(State(kSessionB, k, 0, kStartB)) == ControllerStep::kActed) ++acted_b;
    if (io_.command.session_id != kSessionB) ADD_FAILURE() << "answered A at " << k;
  }
  EXPECT_EQ(acted_b, 4000);
  EXPECT_EQ(io_.commands, commands_a + 4000);
  EXPECT_EQ(node_->counters().newer_runs, 1);
  EXPECT_EQ(node_->counters().states_old_run, 400 - 1);  // the first replay came while A was bound
  EXPECT_EQ(node_->session_id(), kSessionB);
}

// A recorded stream of the dead run (increasing seqs, signed) replayed once the new run spoke:
// every state of it is dropped; and a controller that starts during the replay binds to A
// but leaves it at B's first state.
TEST_F(ControllerNodeKeyTest, AReplayedStreamOfAnOlderRunIsDropped) {
  EXPECT_EQ(DeliverSigned(State(kSessionA, 100, 0, kStartA)), ControllerStep::kActed);
  EXPECT_EQ(node_->session_id(), kSessionA);
  EXPECT_EQ(DeliverSigned(State(kSessionB, 0, 0, kStartB)), ControllerStep::kActed);
  EXPECT_EQ(node_->session_id(), kSessionB);
  for (int64_t k = 1; k < 200; ++k) {
    Send(State(kSessionA, 100 + k, 0, kStartA), &auth_);
    EXPECT_EQ(DeliverSigned(State(kSessionB, k, 0, kStartB)), ControllerStep::kActed);
  }
  EXPECT_EQ(node_->counters().states_old_run, 199);
  EXPECT_EQ(node_->counters().initialisations, 2);
}

}  // namespace
}  // namespace augtask
