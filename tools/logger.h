#pragma once

#include <string>
#include <vector>

namespace augtask {

/// The channels of a run with `prefix` that augtask-logger records: state, command,
/// controller_status, plant_status (transport/lcm_bus.h Channels) and reference (the
/// controller's streamed reference).
std::vector<std::string> RunChannelNames(const std::string& prefix);

/// The logger's receive buffer (SO_RCVBUF) unless the URL's recv_buf_size says otherwise: 16 MB
/// (the kernel caps it at net.core.rmem_max), about 4 s of a lockstep run's traffic.
inline constexpr int kLoggerReceiveBufferBytes = 16 << 20;
/// How often buffered events are written out (s): a reader of the live log is this far behind.
inline constexpr double kLoggerFlushPeriodS = 0.1;

/// Options of augtask-logger (its flags).
struct LoggerOptions {
  std::string lcm_url;                ///< LCM udpm URL
  std::vector<std::string> channels;  ///< exact names, 1..UdpmReceiver::kMaxSubscriptions
  std::string path;                   ///< the LCM log to write (created or truncated)
  bool quiet = false;                 ///< no start line (the summary and errors still print)
};

/// Records the messages on `options.channels` into an LCM log (EventLogWriter: lcm-logger's
/// format) until SIGINT or SIGTERM, through the project's own receive path (UdpmReceiver: one
/// socket, fragments dropped unread, other channels dropped without being remembered), so that
/// its memory is the same whatever arrives: one datagram buffer and one write buffer. Prints
/// "augtask-logger: recording ..." once subscribed (unless quiet) and, at exit, the events
/// written and the datagrams refused by reason. Channel names must be printable ASCII, 1 to 63
/// bytes (what the log readers and LCM accept).
/// @return 0 stopped by a signal with everything written; 1 a set-up error (bad URL, channel,
/// path) or a write error (a full disk: the log then ends at its last whole event).
int RunLogger(const LoggerOptions& options);

}  // namespace augtask
