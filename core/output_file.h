#pragma once

#include <cstdio>
#include <string>

namespace augtask {

/// An output file that appears only when complete: written under a temporary name in the same
/// folder ("FOLDER/.NAME.tmp-XXXXXX") and renamed onto `path` by Commit() (a path that exists
/// and is not a regular file, such as /dev/null or a FIFO, is written in place). Destroyed without
/// Commit() (an error, an exception), it deletes the temporary file: no partial output.
class OutputFile {
 public:
  /// Creates the temporary file. @throws std::runtime_error "PATH: cannot write: REASON".
  /// `durable` false: Commit() does not fsync() (the renderer's PNG frames, many a second).
  explicit OutputFile(const std::string& path, bool durable = true);
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  /// The stream to write to.
  FILE* get() const { return file_; }
  /// Flushes, fsync()s, closes and renames the file onto its path (a full disk, an I/O error:
  /// never a short or empty file under the final name).
  /// @throws std::runtime_error "PATH: error while writing: REASON" (the temporary is deleted).
  void Commit();

  const std::string& path() const { return path_; }
  const std::string& temp_path() const { return temp_path_; }

 private:
  std::string path_;
  std::string temp_path_;
  FILE* file_ = nullptr;
  bool durable_ = true;
};

/// `text` as the whole file at `path` through an OutputFile.
/// @throws std::runtime_error "PATH: cannot write: REASON" or "PATH: error while writing: REASON".
void WriteWholeFile(const std::string& path, const std::string& text);

/// WriteWholeFile, or prints "PROGRAM: error: PATH: error while writing: REASON" to stderr and
/// returns false (for the processes' end-of-run outputs: summaries, histograms).
bool WriteWholeFileOrSay(const char* program, const std::string& path, const std::string& text);

}  // namespace augtask
