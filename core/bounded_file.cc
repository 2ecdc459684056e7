#include "core/bounded_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace augtask {
namespace {

[[noreturn]] void Fail(const std::string& path, const std::string& problem) {
  throw std::runtime_error(path + ": " + problem);
}

const char* KindOf(mode_t mode) {
  if (S_ISDIR(mode)) return "is a directory";
  if (S_ISFIFO(mode)) return "is a FIFO (named pipe)";
  if (S_ISCHR(mode)) return "is a character device";
  if (S_ISBLK(mode)) return "is a block device";
  if (S_ISSOCK(mode)) return "is a socket";
  return "is not a regular file";
}

}  // namespace

std::string DescribeBytes(std::uint64_t bytes) {
  std::string text = std::to_string(bytes) + " bytes";
  if (bytes >= (1u << 20) && bytes % (1u << 20) == 0) {
    const std::uint64_t mib = bytes >> 20;
    text += mib % 1024 == 0 ? " (" + std::to_string(mib / 1024) + " GiB)"
                            : " (" + std::to_string(mib) + " MiB)";
  }
  return text;
}

int OpenBoundedFile(const std::string& path, std::uint64_t max_bytes, const std::string& what,
                    std::uint64_t* size) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
  if (fd < 0) {
    const int error = errno;
    Fail(path, "cannot open the file: " + std::string(std::strerror(error)) + " (" + what + ")");
  }
  struct stat info {};
  if (::fstat(fd, &info) != 0 || !S_ISREG(info.st_mode)) {
    const mode_t mode = info.st_mode;
    ::close(fd);
    Fail(path, std::string(KindOf(mode)) + ", not a regular file (" + what + ")");
  }
  const auto bytes = static_cast<std::uint64_t>(info.st_size);
  if (bytes > max_bytes) {
    ::close(fd);
    Fail(path, std::to_string(bytes) + " bytes, above the limit of " + DescribeBytes(max_bytes) +
                   " for this kind of file (" + what + ")");
  }
  // A regular file never blocks; reads go on in blocking mode as usual.
  const int flags = ::fcntl(fd, F_GETFL);
  if (flags >= 0) (void)::fcntl(fd, F_SETFL, flags & ~O_NONBLOCK);
  if (size != nullptr) *size = bytes;
  return fd;
}

std::string ReadBoundedFile(const std::string& path, std::uint64_t max_bytes,
                            const std::string& what) {
  std::uint64_t size = 0;
  const int fd = OpenBoundedFile(path, max_bytes, what, &size);
  std::string text;
  text.resize(static_cast<std::size_t>(size));
  std::size_t total = 0;
  for (;;) {
    if (total == text.size()) {
      // The file may have grown since fstat(): read on, one block at a time, to the bound.
      if (text.size() > max_bytes) break;
      text.resize(text.size() + 4096);
    }
    const ssize_t got = ::read(fd, &text[total], text.size() - total);
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) {
      const int error = errno;
      ::close(fd);
      Fail(path, "cannot read the file: " + std::string(std::strerror(error)) + " (" + what + ")");
    }
    if (got == 0) break;
    total += static_cast<std::size_t>(got);
  }
  ::close(fd);
  if (total > max_bytes) {
    Fail(path, "grew beyond the limit of " + DescribeBytes(max_bytes) +
                   " for this kind of file while it was read (" + what + ")");
  }
  text.resize(total);
  return text;
}

}  // namespace augtask
