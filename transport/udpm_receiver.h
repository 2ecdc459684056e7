#pragma once

/// The processes' own receive path for LCM's udpm transport (docs/security.md,
/// issue 24): one UDP socket joined to the URL's multicast group, read in the caller's thread.
/// It decodes LCM's wire format itself, only what the project's messages use: short messages
/// ("LC02", a sequence number, the channel NUL-terminated, the payload, all in one datagram).
/// What a stranger can send costs nothing to keep: fragments ("LC03") are dropped unread (the
/// project's messages are at most kMaxMessageBytes and never fragmented, so nothing is
/// reassembled), a channel that no one subscribed is dropped without being remembered (no
/// cache of names), and the only memory is one datagram buffer. No thread, no queue but the
/// kernel's socket buffer (SO_RCVBUF, `recv_buf_size` of the URL or the system's default).

#include <lcm/lcm.h>

#include <cstdint>
#include <string>

namespace augtask {

/// What a receiver dropped, by reason (counted, never logged on the loop).
struct UdpmDrops {
  int64_t fragments = 0;        ///< "LC03" datagrams (LCM's fragments): never reassembled
  int64_t other_channel = 0;    ///< short messages on a channel no one subscribed
  int64_t malformed = 0;        ///< no LCM magic, shorter than the header, no NUL in the channel
};

class UdpmReceiver {
 public:
  /// Channels a receiver can dispatch (the project's processes subscribe 1-4).
  static constexpr int kMaxSubscriptions = 8;
  /// LCM's limit on a channel name (LCM_MAX_CHANNEL_NAME_LENGTH).
  static constexpr int kMaxChannelBytes = 63;
  /// Largest datagram read (a UDP datagram's payload): bigger ones do not exist.
  static constexpr int kBufferBytes = 65536;

  /// Opens the socket for `url` (LCM's udpm syntax, "udpm://GROUP:PORT?ttl=0&recv_buf_size=N";
  /// empty: LCM's default group 239.255.76.67:7667): SO_REUSEADDR (other processes on the
  /// group keep receiving), bound to the group and port, member of the group.
  /// @throws std::runtime_error naming the URL and the failing step.
  /// `buffer_bytes`: SO_RCVBUF when the URL gives no recv_buf_size (0: the system's default).
  explicit UdpmReceiver(const std::string& url, int buffer_bytes = 0);
  ~UdpmReceiver();
  UdpmReceiver(const UdpmReceiver&) = delete;
  UdpmReceiver& operator=(const UdpmReceiver&) = delete;

  /// Dispatches messages on exactly `channel` to `handler` (as LCM would, with `lcm` in the
  /// receive buffer, and recv_utime the datagram's arrival time by the kernel, wall-clock µs). @throws std::runtime_error past kMaxSubscriptions or on a name longer
  /// than kMaxChannelBytes.
  void Subscribe(const std::string& channel, lcm_msg_handler_t handler, void* user, lcm_t* lcm);

  int fd() const noexcept { return fd_; }

  /// Reads what the socket holds, without waiting: at most `max_datagrams` datagrams and at most
  /// `max_messages` dispatched. Returns the messages dispatched; `*datagrams` (optional) gets the
  /// datagrams read (dispatched or dropped). noexcept, no allocation.
  int Drain(int max_messages, int max_datagrams, int* datagrams = nullptr) noexcept;

  const UdpmDrops& drops() const noexcept { return drops_; }
  int64_t received() const noexcept { return received_; }  ///< messages dispatched
  int kernel_buffer_bytes() const noexcept { return kernel_buffer_bytes_; }

 private:
  struct Subscription {
    char channel[kMaxChannelBytes + 1] = {};
    lcm_msg_handler_t handler = nullptr;
    void* user = nullptr;
  };
  void Handle(int size) noexcept;

  int fd_ = -1;
  lcm_t* lcm_ = nullptr;
  int kernel_buffer_bytes_ = 0;
  int num_subscriptions_ = 0;
  Subscription subscriptions_[kMaxSubscriptions];
  UdpmDrops drops_;
  int64_t received_ = 0;
  int64_t arrival_us_ = 0;                   ///< the datagram being handled: kernel arrival
  alignas(8) uint8_t control_[64] = {};      ///< recvmsg's ancillary data (the timestamp)
  alignas(8) uint8_t buffer_[kBufferBytes];
};

/// A receive buffer's recv_utime (wall-clock µs: the kernel's arrival time through
/// UdpmReceiver) on CLOCK_MONOTONIC, given the monotonic time now; never later than now.
int64_t ArrivalMonotonicNs(int64_t recv_utime, int64_t now_monotonic_ns) noexcept;

/// The group, port and receive buffer size of an LCM udpm URL (what UdpmReceiver uses).
struct UdpmAddress {
  uint32_t group = 0;    ///< IPv4, host order
  uint16_t port = 0;     ///< host order
  int recv_buf_size = 0; ///< 0: the system's default
};
/// @throws std::runtime_error naming the URL if it is not udpm://multicast-group:port[?...].
UdpmAddress ParseUdpmUrl(const std::string& url);

}  // namespace augtask
