#pragma once

#include <cstdint>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace augtask {

/// One event of an LCM log file.
struct LogEvent {
  int64_t index = 0;          ///< position in the file, counting from 0 (the N of errors)
  int64_t offset = 0;         ///< byte of the file where the event starts (the B of errors)
  int64_t event_number = 0;   ///< the event number field (lcm-logger counts from 0)
  int64_t utime = 0;          ///< the timestamp field (µs, the logger's receive time)
  std::string channel;        ///< 1..kMaxLogChannelLength printable ASCII bytes
  std::vector<uint8_t> data;  ///< the message, 0..kMaxLogDataLength bytes
};

/// A log that is not a well-formed LCM log. what() is "FILE: event N at byte B: PROBLEM", or
/// "FILE: PROBLEM" for a file that cannot be opened or read.
class LogFormatError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Sync word that starts every event of an LCM log.
constexpr uint32_t kLogSyncWord = 0xEDA1DA01u;
/// Bytes of an event header: sync word, event number, timestamp, channel length, data length.
constexpr int kLogHeaderSize = 4 + 8 + 8 + 4 + 4;
/// Longest channel name accepted (LCM itself allows 63 bytes).
constexpr int kMaxLogChannelLength = 255;
/// Largest message accepted: our messages are below 2 KiB.
constexpr int kMaxLogDataLength = 1 << 20;
/// Largest step back of the timestamp from one event to the next (µs). The timestamps are
/// lcm-logger's receive times and step back by tens of µs in genuine logs (22 µs measured in
/// the two_runs_isolated test); a forged jump back of more than a second is an error.
constexpr int64_t kMaxLogTimestampStepBack = 1000000;

/// Reads an LCM log file (lcm-logger's format: per event, all big-endian, the sync word
/// 0xEDA1DA01, int64 event number, int64 timestamp µs, int32 channel length, int32 data
/// length, the channel bytes, the data bytes) as an untrusted file: every field is checked
/// before it is used, nothing is allocated from a length that was not checked, and a
/// malformed event throws instead of being skipped. An event is malformed when its sync word
/// is wrong; its channel length is not 1..kMaxLogChannelLength or its data length is not
/// 0..kMaxLogDataLength; its channel holds a NUL or a byte that is not printable ASCII; the
/// file ends inside it; its event number is negative or not greater than the previous one's;
/// or its timestamp is negative or more than kMaxLogTimestampStepBack before the previous one's.
/// Does not use liblcm (its eventlog reader computes calloc(datalen + 1), which overflows).
class EventLogReader {
 public:
  /// Opens `path` for reading.
  /// @throws LogFormatError "PATH: cannot open the LCM log: REASON" (or "PATH: cannot open the
  /// file: ...", "PATH: is a FIFO (named pipe), not a regular file (LCM log)": OpenBoundedFile).
  explicit EventLogReader(const std::string& path);

  /// Reads the next event into `event` (reusing its buffers). Returns false at the end of the
  /// file, exactly after the last event.
  /// @throws LogFormatError "PATH: event N at byte B: PROBLEM" for a malformed event, or
  ///   "PATH: read error at byte B: REASON".
  bool Next(LogEvent* event);

  /// Events read so far.
  int64_t events() const { return index_; }
  const std::string& path() const { return path_; }

  /// Throws LogFormatError "PATH: event N at byte B: PROBLEM" about `event` (for the checks of
  /// callers, e.g. a state whose time is out of range).
  [[noreturn]] void Fail(const LogEvent& event, const std::string& problem) const;

 private:
  [[noreturn]] void FailAt(const std::string& problem) const;
  // Reads exactly `size` bytes; false if the file ended first (then *got is what was read).
  bool ReadExactly(void* buffer, std::size_t size, std::size_t* got);

  std::string path_;
  std::unique_ptr<FILE, int (*)(FILE*)> file_;
  int64_t index_ = 0;         // index of the event being read
  int64_t offset_ = 0;        // byte where it starts
  int64_t position_ = 0;      // bytes read so far
  int64_t last_number_ = -1;  // previous event's number
  int64_t last_utime_ = 0;    // previous event's timestamp
};

/// Reads the whole log at `path` through EventLogReader and returns the number of events.
/// @throws LogFormatError as EventLogReader.
int64_t CheckEventLog(const std::string& path);

}  // namespace augtask
