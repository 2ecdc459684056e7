#pragma once

#include <atomic>
#include <cstdint>
#include <cstdio>
#include <thread>

namespace augtask {

/// Messages from a real-time loop to the terminal, with no I/O on the loop. The loop formats a
/// line into the next slot of a fixed ring (snprintf into memory: no allocation, lock or system
/// call) and goes on; a printer thread at normal priority (SCHED_OTHER) writes the lines out
/// every `period_ms` (rounded up to 10 ms). One producer thread (the loop) only. A full ring drops the new line and
/// counts it.
class LoopLog {
 public:
  explicit LoopLog(std::FILE* out = stdout, int period_ms = 20);
  ~LoopLog();  ///< prints what is queued, stops the printer
  LoopLog(const LoopLog&) = delete;
  LoopLog& operator=(const LoopLog&) = delete;

  /// Queues one line (a newline is added if missing). Real-time safe. False if dropped.
  bool Printf(const char* format, ...) noexcept __attribute__((format(printf, 2, 3)));
  /// Off the real-time path: returns once everything queued so far is written.
  void Flush() noexcept;
  int64_t dropped() const noexcept { return dropped_.load(std::memory_order_relaxed); }

  static constexpr int kSlots = 64;
  static constexpr int kLineBytes = 256;

 private:
  void PrinterLoop() noexcept;
  void WriteQueued() noexcept;

  std::FILE* out_;
  int period_ms_;
  char lines_[kSlots][kLineBytes] = {};
  std::atomic<uint64_t> head_{0};  ///< next slot to fill (the loop's)
  std::atomic<uint64_t> tail_{0};  ///< next slot to print (the printer's)
  std::atomic<int64_t> dropped_{0};
  std::atomic<bool> stop_{false};
  std::thread printer_;
};

}  // namespace augtask
