#include "tools/logger.h"

#include <poll.h>

#include <cinttypes>
#include <cstdio>
#include <cstring>
#include <exception>
#include <memory>
#include <stdexcept>

#include "transport/event_log_writer.h"
#include "transport/lcm_bus.h"
#include "transport/stop_signal.h"
#include "transport/timing_stats.h"
#include "transport/udpm_receiver.h"

namespace augtask {
namespace {

// Most datagrams read between two checks of the clock and the stop request.
constexpr int kDatagramsPerDrain = 4096;
// At the stop, what is already queued is still recorded, up to this many datagrams (a flood
// cannot keep the logger from exiting).
constexpr int kDatagramsAtStop = 65536;

struct Recorder {
  EventLogWriter* writer;
  int64_t per_channel[UdpmReceiver::kMaxSubscriptions] = {};
};

struct Target {
  Recorder* recorder;
  int index;
};

void OnMessage(const lcm_recv_buf_t* rbuf, const char* channel, void* user) {
  const auto* target = static_cast<const Target*>(user);
  Recorder* r = target->recorder;
  if (r->writer->Append(channel, static_cast<int>(std::strlen(channel)), rbuf->data,
                        static_cast<int>(rbuf->data_size), rbuf->recv_utime)) {
    ++r->per_channel[target->index];
  }
}

// A channel the log readers accept: 1..63 printable ASCII bytes.
void CheckChannel(const std::string& channel) {
  if (channel.empty() ||
      channel.size() > static_cast<std::size_t>(UdpmReceiver::kMaxChannelBytes)) {
    throw std::runtime_error("channel '" + channel + "': a channel name is 1 to " +
                             std::to_string(UdpmReceiver::kMaxChannelBytes) + " bytes");
  }
  for (const char c : channel) {
    if (c < 0x20 || c > 0x7E) {
      throw std::runtime_error("channel '" + channel + "': not printable ASCII");
    }
  }
}

// Reads what is queued, at most `max_datagrams`; returns the datagrams read.
int DrainUpTo(UdpmReceiver* receiver, int max_datagrams) {
  int datagrams = 0;
  receiver->Drain(max_datagrams, max_datagrams, &datagrams);
  return datagrams;
}

}  // namespace

std::vector<std::string> RunChannelNames(const std::string& prefix) {
  const Channels ch(prefix);
  return {ch.state, ch.command, ch.controller_status, ch.plant_status, prefix + "reference"};
}

int RunLogger(const LoggerOptions& o) {
  InstallStopHandlers();
  std::unique_ptr<EventLogWriter> writer;
  std::unique_ptr<UdpmReceiver> receiver;
  Recorder recorder{};
  Target targets[UdpmReceiver::kMaxSubscriptions];
  try {
    if (o.channels.empty()) throw std::runtime_error("no channel to record");
    if (o.channels.size() > static_cast<std::size_t>(UdpmReceiver::kMaxSubscriptions)) {
      throw std::runtime_error(std::to_string(o.channels.size()) + " channels: at most " +
                               std::to_string(UdpmReceiver::kMaxSubscriptions));
    }
    for (const std::string& c : o.channels) CheckChannel(c);
    receiver = std::make_unique<UdpmReceiver>(o.lcm_url, kLoggerReceiveBufferBytes);
    writer = std::make_unique<EventLogWriter>(o.path);
    recorder.writer = writer.get();
    for (std::size_t i = 0; i < o.channels.size(); ++i) {
      targets[i] = {&recorder, static_cast<int>(i)};
      receiver->Subscribe(o.channels[i], &OnMessage, &targets[i], nullptr);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "augtask-logger: error: %s\n", e.what());
    return 1;
  }
  if (!o.quiet) {
    std::printf(
        "augtask-logger: recording %zu channels (%s%s) of %s into %s (receive buffer %d "
        "bytes)\n",
        o.channels.size(), o.channels[0].c_str(), o.channels.size() > 1 ? ", ..." : "",
        o.lcm_url.c_str(), o.path.c_str(), receiver->kernel_buffer_bytes());
    std::fflush(stdout);
  }

  // Wait for datagrams (woken by a signal too), record them, write out every flush period.
  const int64_t flush_period_ns = static_cast<int64_t>(kLoggerFlushPeriodS * 1e9);
  int64_t next_flush_ns = MonotonicNs() + flush_period_ns;
  pollfd fds{receiver->fd(), POLLIN, 0};
  while (!StopRequested() && !writer->failed()) {
    const int64_t wait_ms = (next_flush_ns - MonotonicNs() + 999999) / 1000000;  // rounded up
    if (::poll(&fds, 1, wait_ms > 0 ? static_cast<int>(wait_ms) : 0) > 0) {
      DrainUpTo(receiver.get(), kDatagramsPerDrain);
    }
    if (MonotonicNs() >= next_flush_ns) {
      writer->Flush();
      next_flush_ns = MonotonicNs() + flush_period_ns;
    }
  }
  // What was queued before the stop is part of the run.
  for (int read = 0; read < kDatagramsAtStop && !writer->failed();) {
    const int got = DrainUpTo(receiver.get(), kDatagramsAtStop - read);
    if (got == 0) break;
    read += got;
  }
  writer->Close();

  const UdpmDrops& d = receiver->drops();
  std::printf("augtask-logger: %s: %" PRId64 " events written (%" PRId64 " bytes)", o.path.c_str(),
              writer->events_written(), writer->bytes_written());
  if (writer->failed()) {
    std::printf(", %" PRId64 " not (write error)", writer->events() - writer->events_written());
  }
  std::printf("; received");
  for (std::size_t i = 0; i < o.channels.size(); ++i) {
    std::printf(" %s %" PRId64 ",", o.channels[i].c_str(), recorder.per_channel[i]);
  }
  std::printf(" refused %" PRId64 " datagrams (%" PRId64 " fragments, %" PRId64
              " on other channels, %" PRId64 " malformed, %" PRId64 " too large)\n",
              d.fragments + d.other_channel + d.malformed + writer->too_large(), d.fragments,
              d.other_channel, d.malformed, writer->too_large());
  std::fflush(stdout);
  if (writer->failed()) {
    std::fprintf(stderr, "augtask-logger: error: %s\n", writer->error().c_str());
    return 1;
  }
  return 0;
}

}  // namespace augtask
