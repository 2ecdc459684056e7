#include "analysis/output_file.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <vector>

namespace augtask {

OutputFile::OutputFile(const std::string& path) : path_(path) {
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
  if (std::fflush(file_) != 0 || std::ferror(file_)) error = errno ? errno : EIO;
  if (std::fclose(file_) != 0 && error == 0) error = errno;
  file_ = nullptr;
  if (error == 0 && std::rename(temp_path_.c_str(), path_.c_str()) != 0) error = errno;
  if (error != 0) {
    std::remove(temp_path_.c_str());
    temp_path_.clear();
    throw std::runtime_error(path_ + ": error while writing: " + std::strerror(error));
  }
  temp_path_.clear();
}

}  // namespace augtask
