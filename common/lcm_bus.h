#pragma once

#include <lcm/lcm.h>

#include <cstdint>
#include <string>

namespace augtask {

/// The project's LCM channels: `<prefix>state`, `<prefix>command`, `<prefix>controller_status`,
/// `<prefix>plant_status`. Built once at set-up; the real-time path uses the c_str()s.
struct Channels {
  explicit Channels(const std::string& prefix)
      : state(prefix + "state"),
        command(prefix + "command"),
        controller_status(prefix + "controller_status"),
        plant_status(prefix + "plant_status") {}
  std::string state;
  std::string command;
  std::string controller_status;
  std::string plant_status;
};

/// Thin owner of an lcm_t (LCM's C API, so that receiving and publishing allocate nothing:
/// the C++ API builds a std::string per callback and news a buffer per publish).
class LcmBus {
 public:
  /// @throws std::runtime_error naming the URL if LCM cannot start on it.
  explicit LcmBus(const std::string& url);
  ~LcmBus();
  LcmBus(const LcmBus&) = delete;
  LcmBus& operator=(const LcmBus&) = delete;

  lcm_t* get() const { return lcm_; }
  const std::string& url() const { return url_; }

  /// Raw subscription; `handler` gets the undecoded bytes (decode and validate yourself).
  void Subscribe(const std::string& channel, lcm_msg_handler_t handler, void* user);

  /// Handles every message already queued, without waiting. Returns how many. noexcept.
  int Drain() noexcept;

  /// Waits up to timeout_ms for one message and handles it (then drains the rest).
  /// Returns false on timeout. noexcept.
  bool WaitAndDrain(int timeout_ms) noexcept;

  /// Encodes `msg` into `buffer` (capacity bytes) and publishes it. No allocation.
  /// Returns false if it does not fit or LCM refuses.
  template <typename Msg>
  bool Publish(const std::string& channel, const Msg& msg, uint8_t* buffer,
               int capacity) noexcept {
    const int size = msg.getEncodedSize();
    if (size > capacity || msg.encode(buffer, 0, capacity) < 0) return false;
    return lcm_publish(lcm_, channel.c_str(), buffer, static_cast<unsigned>(size)) == 0;
  }

 private:
  lcm_t* lcm_ = nullptr;
  std::string url_;
};

/// Capacity of the encode buffers (every project message fits: the largest is ~500 bytes).
inline constexpr int kMaxMessageBytes = 2048;

}  // namespace augtask
