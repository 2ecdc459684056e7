#include "transport/lcm_bus.h"

#include <poll.h>
#include <time.h>

#include <algorithm>
#include <stdexcept>

#include "transport/timing_stats.h"

namespace augtask {

LcmBus::LcmBus(const std::string& url, int receive_buffer_bytes) : url_(url) {
  lcm_ = lcm_create(url.empty() ? nullptr : url.c_str());
  if (!lcm_) {
    throw std::runtime_error("LCM cannot start on URL '" + url +
                             "' (bad URL, or no multicast route: try "
                             "'ip route add 224.0.0.0/4 dev lo')");
  }
  if (!url.empty() && url.rfind("udpm://", 0) != 0) return;  // memq:// etc.: LCM's own path
  try {
    receiver_ = std::make_unique<UdpmReceiver>(url, receive_buffer_bytes);
  } catch (...) {
    lcm_destroy(lcm_);
    throw;
  }
}

LcmBus::~LcmBus() {
  if (lcm_) lcm_destroy(lcm_);
}

void LcmBus::Subscribe(const std::string& channel, lcm_msg_handler_t handler, void* user) {
  if (receiver_) {
    receiver_->Subscribe(channel, handler, user, lcm_);
  } else if (!lcm_subscribe(lcm_, channel.c_str(), handler, user)) {
    throw std::runtime_error("LCM cannot subscribe to channel '" + channel + "'");
  }
}

int LcmBus::fd() const noexcept { return receiver_ ? receiver_->fd() : lcm_get_fileno(lcm_); }

// Not udpm (memq://: in-process, no network): LCM's own receive path, one lcm_handle per message.
int LcmBus::DrainLcm(int* datagrams) noexcept {
  int handled = 0;
  pollfd p{lcm_get_fileno(lcm_), POLLIN, 0};
  while (handled < kMaxMessagesPerDrain && poll(&p, 1, 0) > 0 && (p.revents & POLLIN)) {
    if (lcm_handle(lcm_) != 0) break;
    ++handled;
  }
  if (datagrams != nullptr) *datagrams = handled;
  return handled;
}

int LcmBus::DrainSome(int* datagrams) noexcept {
  if (!receiver_) return DrainLcm(datagrams);
  return receiver_->Drain(kMaxMessagesPerDrain, kMaxDatagramsPerDrain, datagrams);
}

std::string LcmBus::receive_summary() const {
  if (!receiver_) return "receive: LCM's own receive thread (not udpm)";
  return "receive: own UDP socket read in the loop's thread (no LCM receive thread, no "
         "fragment reassembly, no channel cache), kernel buffer " +
         std::to_string(receiver_->kernel_buffer_bytes()) + " bytes";
}

int LcmBus::Drain() noexcept { return DrainSome(nullptr); }

bool LcmBus::WaitAndDrain(int timeout_ms) noexcept {
  pollfd p{fd(), POLLIN, 0};
  if (poll(&p, 1, timeout_ms) <= 0 || !(p.revents & POLLIN)) return false;
  int datagrams = 0;
  DrainSome(&datagrams);
  return datagrams > 0;
}

// Waking for every datagram of a flood costs the CPU more than the datagrams do (measured in
// the plant with LCM's receive thread: 95k switches/s and half a CPU at 20k stranger
// commands/s, and a watchdog trip). Past kBatchAfterDatagrams the caller sleeps kBatchSleepNs
// between drains instead, so the kernel queues a batch; a timely message then waits at most
// that long (the plant's round trip counts it).
int LcmBus::DrainUntil(int64_t deadline_ns) noexcept {
  const int sock_fd = fd();
  int handled = 0, datagrams = 0;
  for (bool polled = false;; polled = true) {
    const int64_t now = MonotonicNs();
    const int64_t remaining = deadline_ns - now;
    if (remaining <= 0) {
      if (!polled) handled += Drain();
      return handled;
    }
    int read = 0;
    if (datagrams >= kBatchAfterDatagrams) {
      const int64_t wake_ns = now + std::min(remaining, kBatchSleepNs);
      const timespec until{static_cast<time_t>(wake_ns / 1000000000),
                           static_cast<long>(wake_ns % 1000000000)};
      clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &until, nullptr);
      handled += DrainSome(&read);
      datagrams += read;
      continue;
    }
    const timespec ts{static_cast<time_t>(remaining / 1000000000),
                      static_cast<long>(remaining % 1000000000)};
    pollfd p{sock_fd, POLLIN, 0};
    if (ppoll(&p, 1, &ts, nullptr) > 0) {
      handled += DrainSome(&read);
      datagrams += read;
    }
  }
}

}  // namespace augtask
