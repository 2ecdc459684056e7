#pragma once

#include <cstdint>
#include <memory>
#include <string>

namespace augtask {

/// Writes an LCM log file in lcm-logger's format (the one EventLogReader reads, event_log.h: per
/// event, big-endian, the sync word 0xEDA1DA01, int64 event number counting from 0, int64
/// timestamp µs, int32 channel length, int32 data length, the channel, the data), so that
/// lcm-logplayer, LCM's Python EventLog and the project's readers read it unchanged.
///
/// Buffered in one block of kBufferBytes allocated at construction: Append() copies an event
/// into it, Flush() writes it out. Only whole events reach the file; a write that fails (a full
/// disk, an I/O error) is truncated back to the last flushed event, so that what the file holds
/// is always a well-formed log, and the writer then refuses everything (error() says why).
///
/// The file is written in place, not under a temporary name renamed at the end (OutputFile):
/// a log is the record of a run as it happens, read while it is written (tail, a crashed run's
/// post-mortem), and a logger killed or a machine that fails mid-run keeps what was flushed.
class EventLogWriter {
 public:
  /// Size of the write buffer (and of the largest event, header included).
  static constexpr int kBufferBytes = 256 * 1024;

  /// Creates or truncates `path` (mode 0666 less the umask). Opened without blocking: a FIFO
  /// without a reader is an error, not a wait.
  /// @throws std::runtime_error "PATH: cannot write the LCM log: REASON".
  explicit EventLogWriter(const std::string& path);
  ~EventLogWriter();
  EventLogWriter(const EventLogWriter&) = delete;
  EventLogWriter& operator=(const EventLogWriter&) = delete;

  /// Adds one event (`channel_bytes` 1..255 bytes, `data_bytes` >= 0, `utime` µs), numbered
  /// events() (so 0, 1, 2, ...). Flushes first if the buffer is full. Returns false, writing
  /// nothing, if the event is larger than the buffer (too_large() counts them) or the writer
  /// has failed. noexcept; no allocation.
  bool Append(const char* channel, int channel_bytes, const void* data, int data_bytes,
              int64_t utime) noexcept;

  /// Writes the buffered events to the file. Returns false (error() set) if a write failed.
  bool Flush() noexcept;

  /// Flushes, fsync()s (a regular file) and closes. Returns false (error() set) on any failure.
  bool Close() noexcept;

  int64_t events() const noexcept { return events_; }  ///< appended (numbered) so far
  int64_t events_written() const noexcept { return events_written_; }  ///< in the file
  int64_t bytes_written() const noexcept { return written_; }          ///< in the file
  int64_t too_large() const noexcept { return too_large_; }
  bool failed() const noexcept { return !error_.empty(); }
  /// "PATH: error while writing the LCM log at byte B: REASON", empty if none.
  const std::string& error() const noexcept { return error_; }
  const std::string& path() const noexcept { return path_; }

 private:
  void Fail(const char* what, int error) noexcept;

  std::string path_;
  int fd_ = -1;
  bool regular_ = false;
  std::unique_ptr<uint8_t[]> buffer_;
  int used_ = 0;
  int64_t events_ = 0;
  int64_t events_written_ = 0;
  int64_t written_ = 0;
  int64_t too_large_ = 0;
  std::string error_;
};

}  // namespace augtask
