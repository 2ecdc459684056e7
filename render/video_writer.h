#pragma once

#include <cstdio>
#include <string>

namespace augtask {

/// Encodes RGB frames into a video file by piping raw rgb24 frames to an `ffmpeg` process
/// (`ffmpeg -f rawvideo -pix_fmt rgb24 -s WxH -r FPS -i - ...`), H.264 (libx264, yuv420p) when
/// ffmpeg has it, else MPEG-4 part 2. Write SIGPIPE must be ignored by the process (a dying
/// ffmpeg then shows as a failed write instead of killing the caller).
class VideoWriter {
 public:
  /// Starts ffmpeg writing `path` (overwritten).
  /// @throws std::runtime_error if ffmpeg is not on PATH, width or height is odd or not
  ///   positive (yuv420p needs even sizes), fps is not positive, or ffmpeg cannot be started.
  VideoWriter(const std::string& path, int width, int height, int fps);
  /// Closes the pipe if still open (without reporting; call Close() to check).
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  /// Sends one frame (width×height×3 bytes, top row first).
  /// @throws std::runtime_error if ffmpeg no longer accepts data.
  void Write(const unsigned char* rgb);

  /// Ends the stream and waits for ffmpeg.
  /// @throws std::runtime_error if ffmpeg failed (non-zero exit).
  void Close();

  const std::string& path() const { return path_; }
  /// "libx264" or "mpeg4".
  const std::string& encoder() const { return encoder_; }

  /// True if `ffmpeg -hide_banner -encoders` lists libx264.
  static bool HasLibx264();

 private:
  std::string path_;
  std::string encoder_;
  size_t frame_bytes_;
  std::FILE* pipe_ = nullptr;
};

}  // namespace augtask
