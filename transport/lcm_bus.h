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
///
/// LCM's udpm provider reads the socket in its own thread, started by the first Subscribe(),
/// which inherits the caller's scheduling policy and CPU affinity. A caller running SCHED_FIFO
/// at priority p (a real-time loop) gets that thread moved to SCHED_FIFO p - 1 on the same
/// CPUs: it still reads the socket as soon as the loop sleeps, but a flood of datagrams cannot
/// take the CPU from the loop (see docs/hostile-input-transport.md).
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
  /// `queue_capacity`: messages LCM keeps for this channel between drains (it drops the newest
  /// when full): the loops drain every tick; the renderer, which drains between frames, keeps
  /// more.
  void Subscribe(const std::string& channel, lcm_msg_handler_t handler, void* user,
                 int queue_capacity = 1000);

  /// Handles the messages already queued, without waiting, at most kMaxMessagesPerDrain of
  /// them (a flood on a subscribed channel cannot hold the caller longer; the rest stays
  /// queued, the socket stays readable). Returns how many. noexcept.
  int Drain() noexcept;

  /// Waits up to timeout_ms for one message and handles it (then drains the rest, as Drain()).
  /// Returns false on timeout. noexcept.
  bool WaitAndDrain(int timeout_ms) noexcept;

  /// Handles messages as they arrive until `deadline_ns` (CLOCK_MONOTONIC): ppoll on LCM's
  /// descriptor, woken by each message, returning at the deadline (the 1 kHz loops' wait:
  /// plant, augtask-pingpong's ping). Woken past the deadline already (the caller was late or
  /// stalled), it still takes what is queued: a message that arrived while the caller was not
  /// running is not the sender's fault. Under a flood (more than kBatchAfterMessages messages
  /// before the deadline) it sleeps kBatchSleepNs between drains instead of waking for each.
  /// Returns the messages handled. noexcept, no allocation.
  int DrainUntil(int64_t deadline_ns) noexcept;

  /// What was done to LCM's receive thread, one line for the log, e.g. "LCM receive thread
  /// 1234: SCHED_FIFO 79 (the caller's 80 - 1)". Empty before the first Subscribe().
  const std::string& receive_thread_summary() const { return receive_thread_summary_; }

  /// Encodes `msg` into `buffer` (capacity bytes) and publishes it. No allocation.
  /// Returns false if it does not fit or LCM refuses.
  template <typename Msg>
  bool Publish(const std::string& channel, const Msg& msg, uint8_t* buffer, int capacity) noexcept {
    const int size = msg.getEncodedSize();
    if (size > capacity || msg.encode(buffer, 0, capacity) < 0) return false;
    return lcm_publish(lcm_, channel.c_str(), buffer, static_cast<unsigned>(size)) == 0;
  }

 private:
  lcm_t* lcm_ = nullptr;
  std::string url_;
  std::string receive_thread_summary_;
};

/// Most messages one Drain() handles: a tick normally gets one to three; a burst after a stall
/// a few tens.
inline constexpr int kMaxMessagesPerDrain = 64;

/// DrainUntil's flood batching: a controller's tick brings one command (a re-send or a second
/// controller two or three); past this many in one wait, DrainUntil drains every
/// kBatchSleepNs (0.1 ms: 10% of the period, far below the deadline).
inline constexpr int kBatchAfterMessages = 4;
inline constexpr int64_t kBatchSleepNs = 100000;

/// Capacity of the encode buffers (every project message fits: the largest is ~500 bytes).
inline constexpr int kMaxMessageBytes = 2048;

}  // namespace augtask
