#include "transport/event_log.h"

#include "core/bounded_file.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace augtask {
namespace {

uint64_t BigEndian(const uint8_t* p, int bytes) {
  uint64_t v = 0;
  for (int i = 0; i < bytes; ++i) v = (v << 8) | p[i];
  return v;
}

std::string Hex(uint32_t v) {
  char text[16];
  std::snprintf(text, sizeof(text), "0x%08X", v);
  return text;
}

}  // namespace

EventLogReader::EventLogReader(const std::string& path)
    : path_(path), file_(nullptr, &std::fclose) {
  // Without blocking, regular files only, bounded (core/bounded_file.h): a FIFO or a device
  // given as the log is an error, not a wait or an endless read.
  int fd = -1;
  try {
    fd = OpenBoundedFile(path, kMaxLogBytes, "LCM log");
  } catch (const std::runtime_error& e) {
    throw LogFormatError(e.what());
  }
  file_.reset(fdopen(fd, "rb"));
  if (!file_) {
    const int error = errno;
    ::close(fd);
    throw LogFormatError(path + ": cannot open the LCM log: " + std::strerror(error));
  }
}

void EventLogReader::FailAt(const std::string& problem) const {
  throw LogFormatError(path_ + ": event " + std::to_string(index_) + " at byte " +
                       std::to_string(offset_) + ": " + problem);
}

void EventLogReader::Fail(const LogEvent& event, const std::string& problem) const {
  throw LogFormatError(path_ + ": event " + std::to_string(event.index) + " at byte " +
                       std::to_string(event.offset) + ": " + problem);
}

bool EventLogReader::ReadExactly(void* buffer, std::size_t size, std::size_t* got) {
  *got = size == 0 ? 0 : std::fread(buffer, 1, size, file_.get());
  position_ += static_cast<int64_t>(*got);
  if (std::ferror(file_.get())) {
    throw LogFormatError(path_ + ": read error at byte " + std::to_string(position_) + ": " +
                         std::strerror(errno));
  }
  return *got == size;
}

bool EventLogReader::Next(LogEvent* event) {
  offset_ = position_;
  // Header: a clean end of file comes exactly before a header.
  uint8_t header[kLogHeaderSize];
  std::size_t got = 0;
  if (!ReadExactly(header, sizeof(header), &got)) {
    if (got == 0) return false;
    FailAt("truncated: the file ends inside the event header (" + std::to_string(got) + " of " +
           std::to_string(kLogHeaderSize) + " bytes)");
  }
  const auto sync = static_cast<uint32_t>(BigEndian(header, 4));
  if (sync != kLogSyncWord) {
    FailAt("bad sync word " + Hex(sync) + " (expected " + Hex(kLogSyncWord) + ")");
  }
  const auto number = static_cast<int64_t>(BigEndian(header + 4, 8));
  const auto utime = static_cast<int64_t>(BigEndian(header + 12, 8));
  const auto channel_length = static_cast<int32_t>(BigEndian(header + 20, 4));
  const auto data_length = static_cast<int32_t>(BigEndian(header + 24, 4));
  if (channel_length < 1 || channel_length > kMaxLogChannelLength) {
    FailAt("channel length " + std::to_string(channel_length) + " is not in 1.." +
           std::to_string(kMaxLogChannelLength));
  }
  if (data_length < 0 || data_length > kMaxLogDataLength) {
    FailAt("data length " + std::to_string(data_length) + " is not in 0.." +
           std::to_string(kMaxLogDataLength));
  }
  if (number < 0) FailAt("event number " + std::to_string(number) + " is negative");
  if (number <= last_number_) {
    FailAt("event number " + std::to_string(number) + " does not increase (previous " +
           std::to_string(last_number_) + ")");
  }
  if (utime < 0) FailAt("timestamp " + std::to_string(utime) + " us is negative");
  if (utime < last_utime_ - kMaxLogTimestampStepBack) {
    FailAt("timestamp " + std::to_string(utime) + " us goes back more than " +
           std::to_string(kMaxLogTimestampStepBack) + " us (previous " +
           std::to_string(last_utime_) + " us)");
  }

  // Channel: printable ASCII, no NUL.
  event->channel.resize(static_cast<std::size_t>(channel_length));
  if (!ReadExactly(&event->channel[0], event->channel.size(), &got)) {
    FailAt("truncated: the file ends inside the channel name (" + std::to_string(got) + " of " +
           std::to_string(channel_length) + " bytes)");
  }
  for (std::size_t i = 0; i < event->channel.size(); ++i) {
    const auto c = static_cast<unsigned char>(event->channel[i]);
    if (c == 0) FailAt("channel name has a NUL byte at position " + std::to_string(i));
    if (c < 0x20 || c > 0x7E) {
      char byte[8];
      std::snprintf(byte, sizeof(byte), "0x%02X", c);
      FailAt(std::string("channel name has the non-printable byte ") + byte + " at position " +
             std::to_string(i));
    }
  }
  // Data.
  event->data.resize(static_cast<std::size_t>(data_length));
  if (!ReadExactly(event->data.data(), event->data.size(), &got)) {
    FailAt("truncated: the file ends inside the data (" + std::to_string(got) + " of " +
           std::to_string(data_length) + " bytes)");
  }
  event->index = index_;
  event->offset = offset_;
  event->event_number = number;
  event->utime = utime;
  last_number_ = number;
  last_utime_ = utime;
  ++index_;
  return true;
}

int64_t CheckEventLog(const std::string& path) {
  EventLogReader reader(path);
  LogEvent event;
  while (reader.Next(&event)) {
  }
  return reader.events();
}

}  // namespace augtask
