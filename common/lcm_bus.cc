#include "common/lcm_bus.h"

#include <poll.h>

#include <stdexcept>

namespace augtask {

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

void LcmBus::Subscribe(const std::string& channel, lcm_msg_handler_t handler, void* user) {
  lcm_subscription_t* sub = lcm_subscribe(lcm_, channel.c_str(), handler, user);
  if (!sub) throw std::runtime_error("LCM cannot subscribe to channel '" + channel + "'");
  // Deep queue: we drain every tick and keep the newest ourselves.
  lcm_subscription_set_queue_capacity(sub, 1000);
}

int LcmBus::Drain() noexcept {
  int handled = 0;
  const int fd = lcm_get_fileno(lcm_);
  pollfd p{fd, POLLIN, 0};
  while (poll(&p, 1, 0) > 0 && (p.revents & POLLIN)) {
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

}  // namespace augtask
