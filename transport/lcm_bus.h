#pragma once

#include <lcm/lcm.h>

#include <cstdint>
#include <memory>
#include <string>

#include "transport/udpm_receiver.h"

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

/// Thin owner of an lcm_t for publishing (LCM's C API, so that publishing allocates nothing:
/// the C++ API news a buffer per publish) and of the process's own receive path
/// (UdpmReceiver: one socket on the same group, read in the caller's thread).
///
/// LCM's own receive path is not used (no lcm_subscribe, no lcm_handle): it runs a thread that
/// reassembles fragments of up to 256 MB and caches every channel name it ever sees, which a
/// stranger on the link turns into memory (docs/security.md, issue 24).
class LcmBus {
 public:
  /// `receive_buffer_bytes`: the receive socket's kernel buffer (SO_RCVBUF) unless the URL's
  /// recv_buf_size says otherwise; 0: the system's default.
  /// @throws std::runtime_error naming the URL if LCM cannot start on it.
  explicit LcmBus(const std::string& url, int receive_buffer_bytes = 0);
  ~LcmBus();
  LcmBus(const LcmBus&) = delete;
  LcmBus& operator=(const LcmBus&) = delete;

  lcm_t* get() const { return lcm_; }
  const std::string& url() const { return url_; }
  /// The receive socket (readable when a datagram is queued), for poll().
  int fd() const noexcept;
  /// The own receive path (udpm URLs); null for other providers (memq://), which use LCM's.
  const UdpmReceiver* receiver() const noexcept { return receiver_.get(); }

  /// Raw subscription to exactly `channel` (not a regex); `handler` gets the undecoded bytes
  /// (decode and validate yourself). What waits between drains is the kernel's socket buffer
  /// (the URL's recv_buf_size, else the system's default): the loops drain every tick, the
  /// renderer between frames.
  /// @throws std::runtime_error past UdpmReceiver::kMaxSubscriptions channels.
  void Subscribe(const std::string& channel, lcm_msg_handler_t handler, void* user);

  /// Handles the messages already queued, without waiting, at most kMaxMessagesPerDrain of
  /// them and kMaxDatagramsPerDrain datagrams read (a flood cannot hold the caller longer; the
  /// rest stays queued, the socket stays readable). Returns the messages handled. noexcept.
  int Drain() noexcept;

  /// Waits up to timeout_ms for a datagram, then drains as Drain(). Returns false on timeout
  /// (true if something was read, even junk). noexcept.
  bool WaitAndDrain(int timeout_ms) noexcept;

  /// Handles messages as they arrive until `deadline_ns` (CLOCK_MONOTONIC): ppoll on LCM's
  /// descriptor, woken by each message, returning at the deadline (the 1 kHz loops' wait:
  /// plant, augtask-pingpong's ping). Woken past the deadline already (the caller was late or
  /// stalled), it still takes what is queued: a message that arrived while the caller was not
  /// running is not the sender's fault. Under a flood (more than kBatchAfterDatagrams datagrams
  /// before the deadline) it sleeps kBatchSleepNs between drains instead of waking for each.
  /// Returns the messages handled. noexcept, no allocation.
  int DrainUntil(int64_t deadline_ns) noexcept;

  /// How messages are received, one line for the log (the own socket, its kernel buffer).
  std::string receive_summary() const;

  /// Encodes `msg` into `buffer` (capacity bytes) and publishes it. No allocation.
  /// Returns false if it does not fit or LCM refuses.
  template <typename Msg>
  bool Publish(const std::string& channel, const Msg& msg, uint8_t* buffer, int capacity) noexcept {
    const int size = msg.getEncodedSize();
    if (size > capacity || msg.encode(buffer, 0, capacity) < 0) return false;
    return lcm_publish(lcm_, channel.c_str(), buffer, static_cast<unsigned>(size)) == 0;
  }

 private:
  int DrainSome(int* datagrams) noexcept;
  int DrainLcm(int* datagrams) noexcept;

  lcm_t* lcm_ = nullptr;
  std::string url_;
  std::unique_ptr<UdpmReceiver> receiver_;
};

/// Most messages one Drain() handles: a tick normally gets one to three; a burst after a stall
/// a few tens.
inline constexpr int kMaxMessagesPerDrain = 64;
/// Most datagrams one Drain() reads, junk included (about 1 us each).
inline constexpr int kMaxDatagramsPerDrain = 256;

/// DrainUntil's flood batching: a controller's tick brings one command (a re-send or a second
/// controller two or three) and the group's other messages a few datagrams; past this many
/// datagrams in one wait, DrainUntil drains every
/// kBatchSleepNs (0.1 ms: 10% of the period, far below the deadline).
inline constexpr int kBatchAfterDatagrams = 8;
inline constexpr int64_t kBatchSleepNs = 100000;

/// Capacity of the encode buffers (every project message fits: the largest is ~500 bytes).
inline constexpr int kMaxMessageBytes = 2048;

/// The live renderer's receive buffer (it drains between frames): 8 MB, ~2 s of a 1 kHz run.
inline constexpr int kRenderReceiveBufferBytes = 8 << 20;

}  // namespace augtask
