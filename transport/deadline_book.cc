#include "transport/deadline_book.h"

namespace augtask {

int64_t DeadlineBook::NoteWakeUp(int64_t deadline_ns, int64_t wake_ns,
                                 int64_t previous_wake_ns) noexcept {
  wakeup_.Add(wake_ns - deadline_ns);
  stalled_ = stalled_now_;
  stalled_now_ = wake_ns - deadline_ns > period_ns_ / 2;
  period_.Add(wake_ns - previous_wake_ns);
  if (wake_ns - deadline_ns < period_ns_) return 0;
  // Stalled: skip the missed cycles, never burst to catch up.
  const int64_t missed = (wake_ns - deadline_ns) / period_ns_;
  c_->skipped += missed;
  return missed;
}

void DeadlineBook::NoteTick(Tick tick) noexcept {
  if (tick == Tick::kHolding) {
    ++c_->holding_ticks;
    miss_run_ = 0;
    return;
  }
  if (tick == Tick::kOnTime) {
    ++c_->on_time;
    miss_run_ = 0;
    return;
  }
  ++c_->misses;
  // A miss at a tick where the loop itself woke > half a period late (or the tick before)
  // coincides with a machine stall; the rest are the loop's own.
  const bool in_stall = stalled_now_ || stalled_;
  if (in_stall) ++c_->misses_in_stall;
  // Consecutive misses are one episode (what cyclictest counts once per late wake-up: a
  // controller kept off its CPU for 20 ms misses 20 ticks in one episode).
  if (miss_run_++ == 0) {
    ++c_->miss_episodes;
    if (in_stall) ++c_->miss_episodes_in_stall;
  }
  if (miss_run_ > c_->longest_miss_run) c_->longest_miss_run = miss_run_;
}

}  // namespace augtask
