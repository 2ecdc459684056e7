#pragma once

#include <cstdint>

namespace augtask {

/// Fixed frame rate of *sim* time: frame slot k is due at sim time SlotTime(k) = k / fps
/// (µs, rounded down). The first state starts the clock at the first slot at or after its
/// time; each later state makes due every slot at or before its time not yet due.
class FrameClock {
 public:
  /// Slots k = first..last (empty when last < first).
  struct Slots {
    int64_t first = 0;
    int64_t last = -1;
    int64_t count() const { return last >= first ? last - first + 1 : 0; }
  };

  /// Precondition: fps > 0.
  explicit FrameClock(int fps) : fps_(fps) {}

  /// Sim time of slot k (µs).
  int64_t SlotTime(int64_t k) const { return k * 1000000 / fps_; }

  /// The slots that a state at sim time utime_sim (µs, non-decreasing across calls) makes due.
  Slots Advance(int64_t utime_sim) {
    if (!started_) {
      started_ = true;
      next_ = FirstSlotAtOrAfter(utime_sim);
    }
    Slots slots;
    slots.first = next_;
    slots.last = LastSlotAtOrBefore(utime_sim);
    if (slots.last >= next_) next_ = slots.last + 1;
    return slots;
  }

  /// Number of slots between states at sim times first and last (µs), both included.
  int64_t CountSlots(int64_t first_utime, int64_t last_utime) const {
    const int64_t n = LastSlotAtOrBefore(last_utime) - FirstSlotAtOrAfter(first_utime) + 1;
    return n > 0 ? n : 0;
  }

  int fps() const { return fps_; }

 private:
  int64_t LastSlotAtOrBefore(int64_t utime) const {
    if (utime < 0) return -1;
    int64_t k = utime * fps_ / 1000000;
    while (SlotTime(k + 1) <= utime) ++k;  // guard against rounding
    while (k > 0 && SlotTime(k) > utime) --k;
    return k;
  }
  int64_t FirstSlotAtOrAfter(int64_t utime) const {
    if (utime <= 0) return 0;
    int64_t k = LastSlotAtOrBefore(utime);
    return SlotTime(k) == utime ? k : k + 1;
  }

  int fps_;
  bool started_ = false;
  int64_t next_ = 0;
};

}  // namespace augtask
