// DeadlineBook: the deadline counting the plant and augtask-pingpong's ping share.
#include "transport/deadline_book.h"

#include <gtest/gtest.h>

namespace augtask {
namespace {

constexpr int64_t kPeriod = 1000000;  // 1 ms

TEST(DeadlineBookTest, CountsOnTimeMissesAndHolding) {
  DeadlineCounters c;
  DeadlineBook book(kPeriod, &c);
  book.NoteTick(DeadlineBook::Tick::kHolding);
  book.NoteTick(DeadlineBook::Tick::kOnTime);
  book.NoteTick(DeadlineBook::Tick::kMiss);
  book.NoteTick(DeadlineBook::Tick::kMiss);
  book.NoteTick(DeadlineBook::Tick::kOnTime);
  book.NoteTick(DeadlineBook::Tick::kMiss);
  EXPECT_EQ(c.holding_ticks, 1);
  EXPECT_EQ(c.on_time, 2);
  EXPECT_EQ(c.misses, 3);
  EXPECT_EQ(c.miss_episodes, 2);  // consecutive misses are one episode
  EXPECT_EQ(c.longest_miss_run, 2);
  EXPECT_EQ(c.misses_in_stall, 0);
}

TEST(DeadlineBookTest, AMissAtOrAfterALateWakeUpIsInAStall) {
  DeadlineCounters c;
  DeadlineBook book(kPeriod, &c);
  // Woken 0.6 ms late (more than half a period): this tick and the next are in a stall.
  EXPECT_EQ(book.NoteWakeUp(kPeriod, kPeriod + 600000, 0), 0);
  book.NoteTick(DeadlineBook::Tick::kMiss);
  EXPECT_EQ(book.NoteWakeUp(2 * kPeriod, 2 * kPeriod + 10000, kPeriod + 600000), 0);
  book.NoteTick(DeadlineBook::Tick::kMiss);
  EXPECT_EQ(book.NoteWakeUp(3 * kPeriod, 3 * kPeriod + 10000, 2 * kPeriod + 10000), 0);
  book.NoteTick(DeadlineBook::Tick::kMiss);
  EXPECT_EQ(c.misses, 3);
  EXPECT_EQ(c.misses_in_stall, 2);
  EXPECT_EQ(c.miss_episodes, 1);
  EXPECT_EQ(c.miss_episodes_in_stall, 1);
  EXPECT_EQ(book.wakeup().count(), 3);
  EXPECT_EQ(book.period().count(), 3);
}

TEST(DeadlineBookTest, WholePeriodsOversleptAreSkipped) {
  DeadlineCounters c;
  DeadlineBook book(kPeriod, &c);
  EXPECT_EQ(book.NoteWakeUp(kPeriod, kPeriod + 2500000, 0), 2);
  EXPECT_EQ(c.skipped, 2);
  book.NoteAnswer(150000);
  EXPECT_EQ(book.rtt().count(), 1);
  EXPECT_EQ(book.rtt().max_ns(), 150000);
}

}  // namespace
}  // namespace augtask
