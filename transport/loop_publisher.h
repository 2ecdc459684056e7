#pragma once

#include <cstdint>
#include <string>

#include "transport/lcm_bus.h"
#include "transport/message_auth.h"

namespace augtask {

/// A process's publisher on the loop: one encode buffer, messages signed with the key or not.
/// No allocation, nothing thrown.
class LoopPublisher {
 public:
  explicit LoopPublisher(LcmBus& bus);
  /// Set-up: the key that Signed() signs with (none: the tag stays zero).
  void set_auth(const MessageAuth& auth);

  /// Encodes, signs and publishes `msg` on `channel` (states and commands). False if it does
  /// not fit or LCM refuses.
  template <typename Msg>
  bool Signed(const std::string& channel, const Msg& msg) noexcept {
    return PublishAuthenticated(bus_, channel, msg, buffer_, kMaxMessageBytes, auth_);
  }
  /// Encodes and publishes `msg` on `channel` without a tag (the statuses).
  template <typename Msg>
  bool Unsigned(const std::string& channel, const Msg& msg) noexcept {
    return bus_.Publish(channel, msg, buffer_, kMaxMessageBytes);
  }

 private:
  LcmBus& bus_;
  MessageAuth auth_;
  uint8_t buffer_[kMaxMessageBytes] = {};
};

}  // namespace augtask
