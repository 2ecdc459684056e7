#include "transport/loop_log.h"

#include <pthread.h>
#include <sched.h>
#include <time.h>
#include <unistd.h>

#include <cstdarg>
#include <cstring>

namespace augtask {

LoopLog::LoopLog(std::FILE* out, int period_ms)
    : out_(out), period_ms_(period_ms), printer_([this] { PrinterLoop(); }) {}

LoopLog::~LoopLog() {
  stop_.store(true, std::memory_order_release);
  printer_.join();
  WriteQueued();
}

bool LoopLog::Printf(const char* format, ...) noexcept {
  const uint64_t head = head_.load(std::memory_order_relaxed);
  if (head - tail_.load(std::memory_order_acquire) >= kSlots) {
    dropped_.fetch_add(1, std::memory_order_relaxed);
    return false;
  }
  char* line = lines_[head % kSlots];
  va_list args;
  va_start(args, format);
  const int n = std::vsnprintf(line, kLineBytes - 1, format, args);
  va_end(args);
  const int len = n < 0 ? 0 : (n < kLineBytes - 2 ? n : kLineBytes - 2);
  if (len == 0 || line[len - 1] != '\n') {
    line[len] = '\n';
    line[len + 1] = '\0';
  }
  head_.store(head + 1, std::memory_order_release);
  return true;
}

void LoopLog::WriteQueued() noexcept {
  const uint64_t head = head_.load(std::memory_order_acquire);
  uint64_t tail = tail_.load(std::memory_order_relaxed);
  if (tail == head) return;
  for (; tail != head; ++tail) {
    std::fputs(lines_[tail % kSlots], out_);
    tail_.store(tail + 1, std::memory_order_release);
  }
  std::fflush(out_);
}

void LoopLog::PrinterLoop() noexcept {
  // Created by a real-time thread, the printer would inherit SCHED_FIFO: drop to normal.
  const sched_param normal{0};
  pthread_setschedparam(pthread_self(), SCHED_OTHER, &normal);
  pthread_setname_np(pthread_self(), "loop-log");  // scripts/jitter_report.py knows it by name
  // Nor keep the loop's CPU pin: any core will do (on a machine with housekeeping cores the
  // kernel puts the terminal writes there; on 2 cores it still yields to the loop).
  cpu_set_t all;
  CPU_ZERO(&all);
  const long cpus = sysconf(_SC_NPROCESSORS_ONLN);
  for (long c = 0; c < cpus && c < CPU_SETSIZE; ++c) CPU_SET(static_cast<int>(c), &all);
  pthread_setaffinity_np(pthread_self(), sizeof all, &all);
  // Writes every period_ms, looking for stop_ every 10 ms so that the destructor never waits long.
  const timespec nap{0, 10000000L};
  int64_t since_write_ms = 0;
  while (!stop_.load(std::memory_order_acquire)) {
    if (since_write_ms >= period_ms_) {
      WriteQueued();
      since_write_ms = 0;
    }
    nanosleep(&nap, nullptr);
    since_write_ms += 10;
  }
}

void LoopLog::Flush() noexcept {
  const uint64_t target = head_.load(std::memory_order_acquire);
  const timespec nap{0, 1000000L};
  while (tail_.load(std::memory_order_acquire) < target && !stop_.load(std::memory_order_acquire)) {
    nanosleep(&nap, nullptr);
  }
}

}  // namespace augtask
