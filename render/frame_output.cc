#include "render/frame_output.h"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <system_error>

#include "render/png_writer.h"

namespace augtask {

namespace fs = std::filesystem;

FrameOutput::FrameOutput(const std::string& out_dir, int width, int height, int fps, bool video)
    : out_dir_(out_dir), width_(width), height_(height), video_(video) {
  // Output folder and a fresh temporary frames folder inside it.
  std::error_code ec;
  fs::create_directories(out_dir_, ec);
  if (ec || !fs::is_directory(out_dir_)) {
    throw std::runtime_error("output folder '" + out_dir_ + "' cannot be created: " +
                             (ec ? ec.message() : std::string("not a directory")));
  }
  const std::string pid = std::to_string(static_cast<long>(getpid()));
  temp_frames_dir_ = (fs::path(out_dir_) / (".frames.partial-" + pid)).string();
  fs::remove_all(temp_frames_dir_, ec);
  if (!fs::create_directory(temp_frames_dir_, ec) || ec) {
    throw std::runtime_error("output folder '" + out_dir_ + "' is not writable: " +
                             (ec ? ec.message() : std::string("cannot create a folder in it")));
  }
  if (video_) {
    temp_video_path_ = (fs::path(out_dir_) / (".video.partial-" + pid + ".mp4")).string();
    try {
      writer_ = std::make_unique<VideoWriter>(temp_video_path_, width_, height_, fps);
    } catch (...) {
      Abort();
      throw;
    }
    encoder_ = writer_->encoder();
  }
}

FrameOutput::~FrameOutput() {
  if (!committed_) Abort();
}

std::string FrameOutput::frames_dir() const { return (fs::path(out_dir_) / "frames").string(); }

std::string FrameOutput::video_path() const {
  return video_ ? (fs::path(out_dir_) / "video.mp4").string() : std::string();
}

std::string FrameOutput::video_encoder() const { return encoder_; }

void FrameOutput::Write(const std::vector<unsigned char>& rgb) {
  WritePng(TempFramePath(frames_written_), rgb.data(), width_, height_, 1);
  if (writer_) writer_->Write(rgb.data());
  ++frames_written_;
}

std::string FrameOutput::TempFramePath(long index) const {
  char name[32];
  std::snprintf(name, sizeof(name), "frame_%06ld.png", index);
  return (fs::path(temp_frames_dir_) / name).string();
}

void FrameOutput::WriteVideoFrame(const unsigned char* rgb) {
  if (writer_) writer_->Write(rgb);
}

std::string FrameOutput::TempSidePath(const std::string& name) {
  side_names_.push_back(name);
  return (fs::path(out_dir_) / ("." + name + ".partial-" + std::to_string(getpid()))).string();
}

void FrameOutput::Commit() {
  // Finish the video first: a failed encode must not replace the old results.
  if (writer_) {
    writer_->Close();
    writer_.reset();
  }
  std::error_code ec;
  const std::string frames = frames_dir();
  fs::remove_all(frames, ec);
  if (ec) throw std::runtime_error(frames + ": cannot replace the old frames: " + ec.message());
  fs::rename(temp_frames_dir_, frames, ec);
  if (ec) throw std::runtime_error(frames + ": cannot move the frames there: " + ec.message());
  if (video_) {
    fs::rename(temp_video_path_, video_path(), ec);
    if (ec)
      throw std::runtime_error(video_path() + ": cannot move the video there: " + ec.message());
  }
  for (const std::string& name : side_names_) {
    const fs::path final_path = fs::path(out_dir_) / name;
    const fs::path temp =
        fs::path(out_dir_) / ("." + name + ".partial-" + std::to_string(getpid()));
    fs::remove(final_path, ec);
    if (!fs::exists(temp)) continue;
    fs::rename(temp, final_path, ec);
    if (ec)
      throw std::runtime_error(final_path.string() + ": cannot move it there: " + ec.message());
  }
  committed_ = true;
}

void FrameOutput::Abort() noexcept {
  writer_.reset();  // closes the pipe; ffmpeg ends
  std::error_code ec;
  if (!temp_frames_dir_.empty()) fs::remove_all(temp_frames_dir_, ec);
  if (!temp_video_path_.empty()) fs::remove(temp_video_path_, ec);
  for (const std::string& name : side_names_) {
    fs::remove(fs::path(out_dir_) / ("." + name + ".partial-" + std::to_string(getpid())), ec);
  }
}

}  // namespace augtask
