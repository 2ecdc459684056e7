#include "transport/event_log_writer.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "transport/event_log.h"

namespace augtask {
namespace {

uint8_t* PutBigEndian(uint8_t* p, uint64_t v, int bytes) {
  for (int i = bytes - 1; i >= 0; --i) {
    p[i] = static_cast<uint8_t>(v & 0xFF);
    v >>= 8;
  }
  return p + bytes;
}

}  // namespace

EventLogWriter::EventLogWriter(const std::string& path) : path_(path) {
  // O_NONBLOCK: a FIFO without a reader fails (ENXIO) instead of blocking in open(); cleared
  // afterwards so that writes to a pipe wait as writes do.
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC | O_NONBLOCK, 0666);
  if (fd_ < 0) {
    throw std::runtime_error(path + ": cannot write the LCM log: " + std::strerror(errno));
  }
  struct stat info {};
  if (::fstat(fd_, &info) == 0) regular_ = S_ISREG(info.st_mode);
  const int flags = ::fcntl(fd_, F_GETFL);
  if (flags >= 0) (void)::fcntl(fd_, F_SETFL, flags & ~O_NONBLOCK);
  buffer_.reset(new uint8_t[kBufferBytes]);
}

EventLogWriter::~EventLogWriter() {
  if (fd_ >= 0) ::close(fd_);
}

void EventLogWriter::Fail(const char* what, int error) noexcept {
  if (!error_.empty()) return;
  error_ = path_ + ": error while writing the LCM log at byte " + std::to_string(written_) + ": " +
           what + std::strerror(error);
}

bool EventLogWriter::Append(const char* channel, int channel_bytes, const void* data,
                            int data_bytes, int64_t utime) noexcept {
  if (failed()) return false;
  const int64_t size = int64_t{kLogHeaderSize} + channel_bytes + data_bytes;
  if (channel_bytes < 1 || channel_bytes > kMaxLogChannelLength || data_bytes < 0 ||
      size > kBufferBytes) {
    ++too_large_;
    return false;
  }
  if (used_ + size > kBufferBytes && !Flush()) return false;
  // Header, channel, data: one whole event in the buffer.
  uint8_t* p = buffer_.get() + used_;
  p = PutBigEndian(p, kLogSyncWord, 4);
  p = PutBigEndian(p, static_cast<uint64_t>(events_), 8);
  p = PutBigEndian(p, static_cast<uint64_t>(utime), 8);
  p = PutBigEndian(p, static_cast<uint32_t>(channel_bytes), 4);
  p = PutBigEndian(p, static_cast<uint32_t>(data_bytes), 4);
  std::memcpy(p, channel, static_cast<std::size_t>(channel_bytes));
  if (data_bytes > 0) std::memcpy(p + channel_bytes, data, static_cast<std::size_t>(data_bytes));
  used_ += static_cast<int>(size);
  ++events_;
  return true;
}

bool EventLogWriter::Flush() noexcept {
  if (failed()) return false;
  int done = 0;
  while (done < used_) {
    const ssize_t n = ::write(fd_, buffer_.get() + done, static_cast<std::size_t>(used_ - done));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int error = n < 0 ? errno : ENOSPC;
      // Back to the last whole event: a short write left part of this block on the disk.
      if (done > 0 && regular_) (void)::ftruncate(fd_, written_);
      Fail("", error);
      return false;
    }
    done += static_cast<int>(n);
  }
  written_ += used_;
  events_written_ = events_;
  used_ = 0;
  return true;
}

bool EventLogWriter::Close() noexcept {
  if (fd_ < 0) return !failed();
  const bool flushed = Flush();
  // On the disk at the end of a run (regular files: a device or pipe has nothing to sync).
  if (flushed && regular_ && ::fsync(fd_) != 0) Fail("fsync: ", errno);
  if (::close(fd_) != 0 && !failed()) Fail("close: ", errno);
  fd_ = -1;
  return !failed();
}

}  // namespace augtask
