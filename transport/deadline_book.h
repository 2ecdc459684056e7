#pragma once

#include <cstdint>

#include "transport/timing_stats.h"

namespace augtask {

/// The deadline counters of a loop that publishes state k and needs its answer before tick
/// k + 1 (the plant, and augtask-pingpong's ping), as their summaries report them.
struct DeadlineCounters {
  int64_t on_time = 0;          ///< ticks whose answer arrived before the next tick
  int64_t misses = 0;           ///< deadline misses: engaged ticks without a timely answer
  int64_t skipped = 0;          ///< whole periods the loop itself overslept (never caught up)
  int64_t misses_in_stall = 0;  ///< misses at a tick where the loop itself woke late
  int64_t miss_episodes = 0;    ///< runs of consecutive misses
  int64_t miss_episodes_in_stall = 0;  ///< runs that started in a stall
  int64_t longest_miss_run = 0;        ///< longest run of consecutive misses (ticks)
  int64_t holding_ticks = 0;           ///< ticks not engaged (no controller bound, or held)
};

/// Counts one such loop's ticks: its wake-ups, periods and round trips (LatencyHistogram) and
/// the deadline counters. The rules (one definition for the plant and the ping-pong):
///   - NoteWakeUp() after waiting for deadline k + 1: a wake-up more than half a period late is a
///     stall of the loop itself; whole periods overslept are skipped, never caught up;
///   - NoteAnswer() when the answer to state k arrives (its round trip: from the publish);
///   - NoteTick() once per tick: holding, on time (answered before the deadline) or a miss; a
///     miss at a stalled tick or the one after is the machine's (in a stall); consecutive misses
///     are one episode.
/// Every method is noexcept and allocates nothing.
class DeadlineBook {
 public:
  enum class Tick { kHolding, kOnTime, kMiss };

  /// `period_ns` > 0; `counters` is where the counts go (it must outlive the book).
  DeadlineBook(int64_t period_ns, DeadlineCounters* counters)
      : period_ns_(period_ns), c_(counters) {}

  /// The loop woke at `wake_ns` for `deadline_ns`; `previous_wake_ns` is its wake-up before.
  /// Returns the whole periods overslept (the loop moves its deadline on by as many).
  int64_t NoteWakeUp(int64_t deadline_ns, int64_t wake_ns, int64_t previous_wake_ns) noexcept;
  /// The answer to the current state arrived `rtt_ns` after it was published.
  void NoteAnswer(int64_t rtt_ns) noexcept { rtt_.Add(rtt_ns); }
  /// Ends the tick.
  void NoteTick(Tick tick) noexcept;

  const LatencyHistogram& wakeup() const { return wakeup_; }
  const LatencyHistogram& period() const { return period_; }
  const LatencyHistogram& rtt() const { return rtt_; }

 private:
  int64_t period_ns_;
  DeadlineCounters* c_;
  LatencyHistogram period_, wakeup_, rtt_;
  bool stalled_ = false, stalled_now_ = false;
  int64_t miss_run_ = 0;  ///< consecutive misses so far
};

}  // namespace augtask
