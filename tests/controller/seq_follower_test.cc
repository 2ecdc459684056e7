// The controller's seq rule (controller/seq_follower.h) without LCM: the plant's own sequence
// is followed through losses and real jumps, and forged jumps ahead never move it.
#include "controller/seq_follower.h"

#include <gtest/gtest.h>

namespace augtask {
namespace {

constexpr int64_t kMs = 1000000;

bool Acted(SeqVerdict v) { return v == SeqVerdict::kAccept || v == SeqVerdict::kAdopted; }

// The plant's states reset + 1 .. end - 1, 1 ms apart; before each, forge(seq, now) may send
// forged states and returns how many of them were acted on. Counts both sides.
struct Tally {
  int real_rejected = 0, forged_acted = 0;
};
template <typename Forge>
Tally AmongThePlantsStates(SeqFollower* f, int64_t reset, int64_t end, Forge forge) {
  Tally t;
  f->Reset(reset);
  for (int64_t s = reset + 1; s < end; ++s) {
    const int64_t now = (s - reset) * kMs;
    t.forged_acted += forge(s, now);
    if (f->Next(s, now + kMs / 2) != SeqVerdict::kAccept) ++t.real_rejected;
  }
  return t;
}

TEST(SeqFollower, FollowsConsecutiveStatesAndRepeats) {
  SeqFollower f;
  f.Reset(100);
  EXPECT_EQ(f.Next(100, 0), SeqVerdict::kRepeat);  // lockstep re-send of the first state
  for (int64_t s = 101; s < 200; ++s) EXPECT_EQ(f.Next(s, s * kMs), SeqVerdict::kAccept);
  EXPECT_EQ(f.Next(199, 200 * kMs), SeqVerdict::kRepeat);
  EXPECT_EQ(f.Next(150, 200 * kMs), SeqVerdict::kOld);  // a duplicate or a replay
  EXPECT_EQ(f.last(), 199);
}

// Issue 24: a jump of 2 or of 10 is held like a far one (forged states at seq + 10..+12 were
// taken at once before); the plant's next state on the followed line cancels it.
TEST(SeqFollower, EvenASmallJumpIsHeldUntilConfirmed) {
  SeqFollower f;
  f.Reset(0);
  EXPECT_EQ(f.Next(2, kMs), SeqVerdict::kHeld);
  EXPECT_EQ(f.Next(1, kMs), SeqVerdict::kAccept);
  EXPECT_FALSE(f.has_candidate());
  EXPECT_EQ(f.Next(1 + SeqFollower::kWindow, 2 * kMs), SeqVerdict::kHeld);
  EXPECT_EQ(f.last(), 1);
}

// The three forged states (seq + 10, + 11, + 12 of the newest real one) among the
// plant's own states: none acted on, every real state accepted, nothing lost.
TEST(SeqFollower, ForgedStatesTenAheadAmongThePlantsAreNeverAdopted) {
  SeqFollower f;
  const Tally t = AmongThePlantsStates(&f, 1000, 1400, [&f](int64_t, int64_t now) {
    int acted = 0;
    for (int k = 10; k <= 12; ++k) acted += Acted(f.Next(f.last() + k, now + k));
    return acted;
  });
  EXPECT_EQ(t.forged_acted, 0);
  EXPECT_EQ(t.real_rejected, 0);
  EXPECT_EQ(f.last(), 1399);
}

// One real state lost: the plant's next ones confirm the jump after kConfirmNs.
TEST(SeqFollower, OneLostStateIsAdoptedAfterTheConfirmTime) {
  SeqFollower f;
  f.Reset(0);
  int64_t s = 2;
  for (; f.Next(s, (s - 2) * kMs) == SeqVerdict::kHeld; ++s) {
  }
  EXPECT_EQ(s - 2, SeqFollower::kConfirmNs / kMs);
  EXPECT_EQ(f.last(), s);
  EXPECT_EQ(f.adopted_held(), s - 2);
  EXPECT_FALSE(f.adopted_far());
}

// The attack: seven states with seq + 1000, + 2000, ... 2 ms apart, between the
// plant's own states. None is acted on, none moves what is followed, and every real state
// is accepted.
TEST(SeqFollower, ForgedJumpsBetweenThePlantsStatesAreNeverAdopted) {
  SeqFollower f;
  int64_t forged = 0;
  const Tally t = AmongThePlantsStates(&f, 5000, 5100, [&](int64_t s, int64_t now) {
    if (s % 2 != 0 || forged >= 7) return 0;
    ++forged;
    // The forger copies the newest state it saw (the last one accepted).
    return static_cast<int>(Acted(f.Next(f.last() + forged * 1000, now)));
  });
  EXPECT_EQ(t.forged_acted, 0);
  EXPECT_EQ(t.real_rejected, 0);
  EXPECT_EQ(f.last(), 5099);
}

// A forger that continues its own line (consecutive forged states, as augtask-inject's
// future-seq does when it re-sniffs before each packet) is not adopted either while the
// plant's states keep coming.
TEST(SeqFollower, AForgedLineIsNotAdoptedWhileThePlantSpeaks) {
  SeqFollower f;
  f.Reset(0);
  for (int64_t s = 1; s < 1000; ++s) {
    const int64_t now = s * kMs;
    const SeqVerdict v = f.Next(s + 1000000, now);
    EXPECT_EQ(v, SeqVerdict::kHeld) << s;
    EXPECT_EQ(f.Next(s, now + 1), SeqVerdict::kAccept) << s;
  }
}

// A real jump (the plant's states lost on the link for a while): the plant's next states
// continue the candidate line alone, which is adopted once it ran kConfirmNs.
TEST(SeqFollower, ARealJumpIsAdoptedOnceThePlantsNextStatesConfirmIt) {
  SeqFollower f;
  f.Reset(0);
  int64_t now = 0;
  int held = 0;
  int64_t s = 500;
  SeqVerdict v = SeqVerdict::kHeld;
  for (; s < 600; ++s, now += kMs) {
    v = f.Next(s, now);
    if (v != SeqVerdict::kHeld) break;
    ++held;
  }
  EXPECT_EQ(v, SeqVerdict::kAdopted);
  EXPECT_EQ(held, SeqFollower::kConfirmNs / kMs);
  EXPECT_EQ(f.last(), s);
  EXPECT_EQ(f.adopted_held(), held);
  EXPECT_TRUE(f.adopted_far());
  EXPECT_EQ(f.Next(s + 1, now + kMs), SeqVerdict::kAccept);
  EXPECT_EQ(f.Next(1, now + kMs), SeqVerdict::kOld);
}

// States drained at once after a stall of the controller all arrive at the same time: a jump
// among them is not adopted by the burst alone.
TEST(SeqFollower, ABurstAtOneInstantDoesNotConfirmAJump) {
  SeqFollower f;
  f.Reset(0);
  for (int64_t s = 100; s < 200; ++s) EXPECT_EQ(f.Next(s, kMs), SeqVerdict::kHeld);
  EXPECT_EQ(f.Next(200, kMs + SeqFollower::kConfirmNs), SeqVerdict::kAdopted);
}

}  // namespace
}  // namespace augtask
