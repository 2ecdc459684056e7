#include "render/video_writer.h"

#include <sys/wait.h>

#include <cstdlib>
#include <stdexcept>
#include <string>

namespace augtask {
namespace {

// Quotes a path for /bin/sh.
std::string ShellQuote(const std::string& s) {
  std::string quoted = "'";
  for (char c : s) {
    if (c == '\'') {
      quoted += "'\\''";
    } else {
      quoted += c;
    }
  }
  return quoted + "'";
}

bool HasFfmpeg() { return std::system("command -v ffmpeg >/dev/null 2>&1") == 0; }

}  // namespace

bool VideoWriter::HasLibx264() {
  std::FILE* p = popen("ffmpeg -hide_banner -encoders 2>/dev/null", "r");
  if (p == nullptr) return false;
  bool found = false;
  char line[512];
  while (std::fgets(line, sizeof(line), p) != nullptr) {
    if (std::string(line).find(" libx264 ") != std::string::npos) found = true;
  }
  pclose(p);
  return found;
}

VideoWriter::VideoWriter(const std::string& path, int width, int height, int fps)
    : path_(path),
      frame_bytes_(static_cast<size_t>(width > 0 ? width : 0) *
                   static_cast<size_t>(height > 0 ? height : 0) * 3) {
  if (width <= 0 || height <= 0 || width % 2 != 0 || height % 2 != 0) {
    throw std::runtime_error("video: width and height must be even and positive for yuv420p (got " +
                             std::to_string(width) + "x" + std::to_string(height) + ")");
  }
  if (fps <= 0) throw std::runtime_error("video: fps must be positive");
  if (!HasFfmpeg())
    throw std::runtime_error("video: ffmpeg not found on PATH (apt install ffmpeg)");

  // Raw rgb24 frames on stdin; H.264 if available, else MPEG-4 part 2.
  encoder_ = HasLibx264() ? "libx264" : "mpeg4";
  const std::string codec =
      encoder_ == "libx264" ? "-c:v libx264 -preset veryfast -crf 20" : "-c:v mpeg4 -q:v 3";
  const std::string size = std::to_string(width) + "x" + std::to_string(height);
  const std::string command =
      "ffmpeg -hide_banner -loglevel error -nostats -y -f rawvideo -pix_fmt rgb24 -s " + size +
      " -r " + std::to_string(fps) + " -i - " + codec + " -pix_fmt yuv420p -f mp4 " +
      ShellQuote(path_);
  pipe_ = popen(command.c_str(), "w");
  if (pipe_ == nullptr) throw std::runtime_error("video: cannot start ffmpeg: " + command);
}

VideoWriter::~VideoWriter() {
  if (pipe_ != nullptr) pclose(pipe_);
}

void VideoWriter::Write(const unsigned char* rgb) {
  if (pipe_ == nullptr) throw std::runtime_error(path_ + ": video already closed");
  if (std::fwrite(rgb, 1, frame_bytes_, pipe_) != frame_bytes_) {
    throw std::runtime_error(path_ + ": ffmpeg stopped accepting frames (see its message above)");
  }
}

void VideoWriter::Close() {
  if (pipe_ == nullptr) return;
  const int status = pclose(pipe_);
  pipe_ = nullptr;
  if (status == -1 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw std::runtime_error(path_ + ": ffmpeg failed (exit status " + std::to_string(status) +
                             ")");
  }
}

}  // namespace augtask
