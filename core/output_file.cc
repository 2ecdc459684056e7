#include "core/output_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <vector>

namespace augtask {

OutputFile::OutputFile(const std::string& path, bool durable) : path_(path), durable_(durable) {
  // Not a regular file (/dev/null, /dev/full, /dev/stdout, a FIFO): written in place, never
  // replaced by a rename (as root that would replace the device node).
  struct stat info {};
  if (::stat(path.c_str(), &info) == 0 && !S_ISREG(info.st_mode)) {
    if (S_ISDIR(info.st_mode)) throw std::runtime_error(path + ": cannot write: is a directory");
    file_ = std::fopen(path.c_str(), "w");
    if (file_ == nullptr) throw std::runtime_error(path + ": cannot write: " + std::strerror(errno));
    return;
  }
  const std::size_t slash = path.find_last_of('/');
  const std::string dir = slash == std::string::npos ? "" : path.substr(0, slash + 1);
  const std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  std::string pattern = dir + "." + name + ".tmp-XXXXXX";
  std::vector<char> buffer(pattern.begin(), pattern.end());
  buffer.push_back('\0');
  const int fd = mkstemp(buffer.data());
  if (fd < 0) throw std::runtime_error(path + ": cannot write: " + std::strerror(errno));
  temp_path_ = buffer.data();
  // mkstemp makes the file 0600; give it the mode fopen would have.
  const mode_t mask = umask(0);
  umask(mask);
  (void)fchmod(fd, 0666 & ~mask);
  file_ = fdopen(fd, "w");
  if (file_ == nullptr) {
    const int error = errno;
    close(fd);
    std::remove(temp_path_.c_str());
    throw std::runtime_error(path + ": cannot write: " + std::strerror(error));
  }
}

OutputFile::~OutputFile() {
  if (file_ != nullptr) std::fclose(file_);
  if (!temp_path_.empty()) std::remove(temp_path_.c_str());
}

void OutputFile::Commit() {
  int error = 0;
  errno = 0;
  if (std::fflush(file_) != 0 || std::ferror(file_)) error = errno != 0 ? errno : EIO;
  // On the disk before the rename (a crash leaves the old file or the whole new one); devices
  // and pipes cannot fsync (EINVAL, EROFS): nothing to wait for there.
  if (error == 0 && durable_ && fsync(fileno(file_)) != 0 && errno != EINVAL && errno != EROFS) {
    error = errno;
  }
  if (std::fclose(file_) != 0 && error == 0) error = errno;
  file_ = nullptr;
  if (error == 0 && !temp_path_.empty() && std::rename(temp_path_.c_str(), path_.c_str()) != 0) {
    error = errno;
  }
  if (error != 0) {
    if (!temp_path_.empty()) std::remove(temp_path_.c_str());
    temp_path_.clear();
    throw std::runtime_error(path_ + ": error while writing: " + std::strerror(error));
  }
  temp_path_.clear();
}

void WriteWholeFile(const std::string& path, const std::string& text) {
  OutputFile file(path);
  errno = 0;
  if (std::fwrite(text.data(), 1, text.size(), file.get()) != text.size()) {
    const int error = errno != 0 ? errno : EIO;
    throw std::runtime_error(path + ": error while writing: " + std::strerror(error));
  }
  file.Commit();
}

bool WriteWholeFileOrSay(const char* program, const std::string& path, const std::string& text) {
  try {
    WriteWholeFile(path, text);
    return true;
  } catch (const std::runtime_error& e) {
    std::fprintf(stderr, "%s: error: %s\n", program, e.what());
    return false;
  }
}

}  // namespace augtask
