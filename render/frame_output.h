#pragma once

#include <memory>
#include <string>
#include <vector>

#include "render/video_writer.h"

namespace augtask {

/// Where rendered frames go: `<out>/frames/frame_NNNNNN.png` (N = 0, 1, ... in the order
/// written) and, optionally, `<out>/video.mp4`. Everything is written to temporary names first
/// (`<out>/.frames.partial-PID/`, `<out>/.video.partial-PID.mp4`) and renamed by Commit(), so
/// a failed or interrupted run leaves no partial frames behind under the final names; the
/// destructor deletes the temporaries of a run that was not committed.
class FrameOutput {
 public:
  /// Creates `out_dir` (with parents) and the temporary frames folder; starts ffmpeg if
  /// `video`.
  /// @throws std::runtime_error naming the folder if it cannot be created or written, and
  ///   as VideoWriter.
  FrameOutput(const std::string& out_dir, int width, int height, int fps, bool video);
  ~FrameOutput();
  FrameOutput(const FrameOutput&) = delete;
  FrameOutput& operator=(const FrameOutput&) = delete;

  /// Writes the next frame (width×height×3 bytes, top row first) as PNG and to the video.
  /// @throws std::runtime_error naming the file on a write error.
  void Write(const std::vector<unsigned char>& rgb);

  /// Temporary path of frame `index` (`<out>/.frames.partial-PID/frame_NNNNNN.png`), for
  /// writers that fill frames out of order (the offline workers); after all of 0..n-1 are
  /// written there, call AddWrittenFrames(n) and send each frame to WriteVideoFrame in order.
  std::string TempFramePath(long index) const;
  void AddWrittenFrames(long n) { frames_written_ += n; }
  /// Sends the next video frame (width×height×3 bytes, top row first); no-op without video.
  /// @throws std::runtime_error if ffmpeg no longer accepts data.
  void WriteVideoFrame(const unsigned char* rgb);
  /// Temporary path of a side file `<out>/NAME` (frames.csv, singular_moment.png), moved to
  /// `<out>/NAME` by Commit() if it exists then (an old `<out>/NAME` is removed either way).
  std::string TempSidePath(const std::string& name);

  /// Finishes the video and moves the frames to `<out>/frames/` (replacing an old one) and the
  /// video to `<out>/video.mp4`.
  /// @throws std::runtime_error naming the path if ffmpeg fails or a rename fails.
  void Commit();

  /// Deletes the temporaries now (also done by the destructor if not committed).
  void Abort() noexcept;

  long frames_written() const { return frames_written_; }
  /// Final folder of the frames, and final video path ("" without video).
  std::string frames_dir() const;
  std::string video_path() const;
  /// Encoder in use ("" without video).
  std::string video_encoder() const;

 private:
  std::string out_dir_;
  std::string temp_frames_dir_;
  std::string temp_video_path_;
  int width_;
  int height_;
  bool video_;
  bool committed_ = false;
  long frames_written_ = 0;
  std::string encoder_;
  std::unique_ptr<VideoWriter> writer_;
  std::vector<std::string> side_names_;
};

}  // namespace augtask
