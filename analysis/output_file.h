#pragma once

#include <cstdio>
#include <string>

namespace augtask {

/// An output file that appears only when complete: written under a temporary name in the same
/// folder ("FOLDER/.NAME.tmp-XXXXXX") and renamed onto `path` by Commit(). Destroyed without
/// Commit() (an error, an exception), it deletes the temporary file: no partial output.
class OutputFile {
 public:
  /// Creates the temporary file. @throws std::runtime_error "PATH: cannot write: REASON".
  explicit OutputFile(const std::string& path);
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  /// The stream to write to.
  FILE* get() const { return file_; }
  /// Flushes, closes and renames the file onto its path.
  /// @throws std::runtime_error "PATH: error while writing: REASON" (the temporary is deleted).
  void Commit();

  const std::string& path() const { return path_; }
  const std::string& temp_path() const { return temp_path_; }

 private:
  std::string path_;
  std::string temp_path_;
  FILE* file_ = nullptr;
};

}  // namespace augtask
