// The controller's seq rule (controller/seq_follower.h) without LCM: the plant's own sequence
// is followed through losses and real jumps, and forged jumps ahead never move it.
#include "controller/seq_follower.h"

#include <gtest/gtest.h>

namespace augtask {
namespace {

constexpr int64_t kMs = 1000000;

TEST(SeqFollower, FollowsConsecutiveStatesAndRepeats) {
  SeqFollower f;
  f.Reset(100);
  EXPECT_EQ(f.Next(100, 0), SeqVerdict::kRepeat);  // lockstep re-send of the first state
  for (int64_t s = 101; s < 200; ++s) EXPECT_EQ(f.Next(s, s * kMs), SeqVerdict::kAccept);
  EXPECT_EQ(f.Next(199, 200 * kMs), SeqVerdict::kRepeat);
  EXPECT_EQ(f.Next(150, 200 * kMs), SeqVerdict::kOld);  // a duplicate or a replay
  EXPECT_EQ(f.last(), 199);
}

TEST(SeqFollower, LossesWithinTheWindowPassAtOnce) {
  SeqFollower f;
  f.Reset(0);
  EXPECT_EQ(f.Next(SeqFollower::kWindow, kMs), SeqVerdict::kAccept);
  EXPECT_EQ(f.Next(2 * SeqFollower::kWindow + 1, 2 * kMs), SeqVerdict::kHeld);
}

// The attack: seven states with seq + 1000, + 2000, ... 2 ms apart, between the
// plant's own states. None is acted on, none moves what is followed, and every real state
// is accepted.
TEST(SeqFollower, ForgedJumpsBetweenThePlantsStatesAreNeverAdopted) {
  SeqFollower f;
  f.Reset(5000);
  int real_rejected = 0, forged_acted = 0;
  int64_t forged = 0;
  for (int64_t s = 5001; s < 5100; ++s) {
    const int64_t now = (s - 5000) * kMs;
    if (s % 2 == 0 && forged < 7) {
      ++forged;
      // The forger copies the newest state it saw (the last one accepted).
      const SeqVerdict v = f.Next(f.last() + forged * 1000, now);
      if (v == SeqVerdict::kAccept || v == SeqVerdict::kAdopted) ++forged_acted;
    }
    if (f.Next(s, now + kMs / 2) != SeqVerdict::kAccept) ++real_rejected;
  }
  EXPECT_EQ(forged_acted, 0);
  EXPECT_EQ(real_rejected, 0);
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
