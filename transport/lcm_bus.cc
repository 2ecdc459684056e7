#include "transport/lcm_bus.h"

#include <dirent.h>
#include <poll.h>
#include <pthread.h>
#include <sched.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <stdexcept>
#include <vector>

#include "transport/timing_stats.h"

namespace augtask {
namespace {

// Kernel ids of this process's threads (/proc/self/task). Set-up only.
std::vector<pid_t> ThreadIds() {
  std::vector<pid_t> ids;
  if (DIR* d = opendir("/proc/self/task")) {
    while (const dirent* e = readdir(d)) {
      if (e->d_name[0] != '.') ids.push_back(static_cast<pid_t>(std::atoi(e->d_name)));
    }
    closedir(d);
  }
  std::sort(ids.begin(), ids.end());
  return ids;
}

// Moves LCM's receive threads (those started by the first subscription) one priority below a
// SCHED_FIFO caller. Returns the line for receive_thread_summary().
std::string DemoteReceiveThreads(const std::vector<pid_t>& before) {
  std::vector<pid_t> started;
  const std::vector<pid_t> after = ThreadIds();
  std::set_difference(after.begin(), after.end(), before.begin(), before.end(),
                      std::back_inserter(started));
  if (started.empty()) return "LCM receive thread: none started";
  int policy = SCHED_OTHER;
  sched_param caller{};
  pthread_getschedparam(pthread_self(), &policy, &caller);
  std::string summary;
  for (const pid_t tid : started) {
    summary += (summary.empty() ? "LCM receive thread " : ", ") + std::to_string(tid);
    if (policy != SCHED_FIFO) continue;
    sched_param p{};
    p.sched_priority = std::max(caller.sched_priority - 1, 1);
    if (sched_setscheduler(tid, SCHED_FIFO, &p) != 0) {
      return summary + ": could not lower it below the caller's SCHED_FIFO " +
             std::to_string(caller.sched_priority);
    }
  }
  if (policy != SCHED_FIFO) return summary + ": the caller's policy (not SCHED_FIFO)";
  return summary + ": SCHED_FIFO " + std::to_string(std::max(caller.sched_priority - 1, 1)) +
         " (the caller's " + std::to_string(caller.sched_priority) + " - 1), the caller's CPUs";
}

}  // namespace

LcmBus::LcmBus(const std::string& url) : url_(url) {
  lcm_ = lcm_create(url.empty() ? nullptr : url.c_str());
  if (!lcm_) {
    throw std::runtime_error("LCM cannot start on URL '" + url +
                             "' (bad URL, or no multicast route: try "
                             "'ip route add 224.0.0.0/4 dev lo')");
  }
}

LcmBus::~LcmBus() {
  if (lcm_) lcm_destroy(lcm_);
}

void LcmBus::Subscribe(const std::string& channel, lcm_msg_handler_t handler, void* user,
                       int queue_capacity) {
  const bool first = receive_thread_summary_.empty();
  const std::vector<pid_t> before = first ? ThreadIds() : std::vector<pid_t>{};
  lcm_subscription_t* sub = lcm_subscribe(lcm_, channel.c_str(), handler, user);
  if (!sub) throw std::runtime_error("LCM cannot subscribe to channel '" + channel + "'");
  // udpm starts its receive thread in the first subscribe (lcm_udpm.c, _setup_recv_parts).
  if (first) receive_thread_summary_ = DemoteReceiveThreads(before);
  // Deep queue: we drain often and keep the newest ourselves.
  lcm_subscription_set_queue_capacity(sub, queue_capacity);
}

int LcmBus::Drain() noexcept {
  int handled = 0;
  const int fd = lcm_get_fileno(lcm_);
  pollfd p{fd, POLLIN, 0};
  while (handled < kMaxMessagesPerDrain && poll(&p, 1, 0) > 0 && (p.revents & POLLIN)) {
    if (lcm_handle(lcm_) != 0) break;
    ++handled;
  }
  return handled;
}

bool LcmBus::WaitAndDrain(int timeout_ms) noexcept {
  const int r = lcm_handle_timeout(lcm_, timeout_ms);
  if (r <= 0) return false;
  Drain();
  return true;
}

// Waking for every message of a flood costs the CPU more than the messages do: LCM's receive
// thread (one priority below the caller, same CPU) hands over one datagram per wake-up, ~5
// context switches each (measured in the plant: 95k switches/s and half a CPU at 20k stranger
// commands/s, and a watchdog trip). Past kBatchAfterMessages the caller sleeps kBatchSleepNs
// between drains instead, so the receive thread queues a batch; a timely message then waits at
// most that long (the plant's round trip counts it).
int LcmBus::DrainUntil(int64_t deadline_ns) noexcept {
  const int fd = lcm_get_fileno(lcm_);
  int handled = 0;
  for (bool polled = false;; polled = true) {
    const int64_t now = MonotonicNs();
    const int64_t remaining = deadline_ns - now;
    if (remaining <= 0) {
      if (!polled) handled += Drain();
      return handled;
    }
    if (handled >= kBatchAfterMessages) {
      const int64_t wake_ns = now + std::min(remaining, kBatchSleepNs);
      const timespec until{static_cast<time_t>(wake_ns / 1000000000),
                           static_cast<long>(wake_ns % 1000000000)};
      clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &until, nullptr);
      handled += Drain();
      continue;
    }
    const timespec ts{static_cast<time_t>(remaining / 1000000000),
                      static_cast<long>(remaining % 1000000000)};
    pollfd p{fd, POLLIN, 0};
    if (ppoll(&p, 1, &ts, nullptr) > 0) handled += Drain();
  }
}

}  // namespace augtask
