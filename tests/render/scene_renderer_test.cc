// In-process tests of the renderer: MuJoCo model helpers, frame clock, images of known states.
#include "render/scene_renderer.h"

#include <gtest/gtest.h>
#include <png.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "config/scenario.h"
#include "render/frame_clock.h"
#include "render/offline_plan.h"
#include "render/png_writer.h"
#include "sim/mujoco_model.h"

namespace augtask {
namespace {

const std::string kPumaScenario =
    std::string(AUGTASK_SOURCE_DIR) + "/scenarios/puma7_artificial.yaml";
const std::string kPumaUrdf = std::string(AUGTASK_SOURCE_DIR) + "/models/puma7.urdf";
constexpr int kWidth = 320;
constexpr int kHeight = 240;

// Share of pixels (0..1) whose largest channel difference exceeds `threshold`.
double ShareDifferent(const std::vector<unsigned char>& a, const std::vector<unsigned char>& b,
                      int threshold) {
  EXPECT_EQ(a.size(), b.size());
  long differ = 0;
  const size_t pixels = a.size() / 3;
  for (size_t p = 0; p < pixels; ++p) {
    int d = 0;
    for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(a[3 * p + c] - b[3 * p + c]));
    if (d > threshold) ++differ;
  }
  return static_cast<double>(differ) / static_cast<double>(pixels);
}

// Reads a PNG's size and RGB bytes with libpng's simplified API.
bool ReadPng(const std::string& path, int* width, int* height, std::vector<unsigned char>* rgb) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&image, path.c_str())) return false;
  image.format = PNG_FORMAT_RGB;
  rgb->resize(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, rgb->data(), 0, nullptr)) return false;
  *width = static_cast<int>(image.width);
  *height = static_cast<int>(image.height);
  return true;
}

TEST(MujocoModel, LoadsUrdfAndMapsChainJoints) {
  const MjModelPtr m = LoadMujocoModel(kPumaUrdf);
  ASSERT_NE(m, nullptr);
  const std::vector<int> adr = JointQposAddresses(
      m.get(), {"joint1", "joint2", "joint3", "joint4", "joint5", "joint6", "joint7"}, kPumaUrdf);
  ASSERT_EQ(adr.size(), 7u);
  for (int j = 0; j < 7; ++j) EXPECT_EQ(adr[j], j);     // a fixed-base serial chain: qpos in order
  EXPECT_GE(BodyId(m.get(), "ee_link", kPumaUrdf), 0);  // fusestatic="false" kept the EE body
}

TEST(MujocoModel, MissingFileAndJointGiveClearErrors) {
  try {
    LoadMujocoModel("/nonexistent/robot.urdf");
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/robot.urdf"), std::string::npos);
  }
  const MjModelPtr m = LoadMujocoModel(kPumaUrdf);
  try {
    JointQposAddresses(m.get(), {"joint1", "elbow_of_nobody"}, kPumaUrdf);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("elbow_of_nobody"), std::string::npos) << e.what();
  }
  EXPECT_THROW(BodyId(m.get(), "no_such_link", kPumaUrdf), std::runtime_error);
}

TEST(FrameClock, SlotsFollowSimTime) {
  FrameClock clock(30);
  // 1 kHz states over [0, 1) s make due the 30 slots 0/30 .. 29/30 s, each exactly once.
  long due = 0;
  for (int64_t t = 0; t < 1000000; t += 1000) due += clock.Advance(t).count();
  EXPECT_EQ(due, 30);
  EXPECT_EQ(clock.CountSlots(0, 999000), 30);
  // A first state between slots starts at the next slot; a jump makes several slots due.
  FrameClock late(10);
  EXPECT_EQ(late.Advance(150000).count(), 0);  // next slot is 0.2 s
  const FrameClock::Slots jump = late.Advance(500000);
  EXPECT_EQ(jump.first, 2);
  EXPECT_EQ(jump.last, 5);
  EXPECT_EQ(late.CountSlots(150000, 500000), 4);
}

class SceneRendererTest : public ::testing::Test {
 protected:
  void SetUp() override { scenario_ = LoadScenario(kPumaScenario); }
  FrameInput Input(const std::vector<double>& q) const {
    FrameInput in;
    in.t = 0.5;
    in.q = q;
    return in;
  }
  Scenario scenario_;
};

// The frame has the requested size and is mostly not background: the clear colour is black
// and the floor (grey plane and grid) plus the arm cover most of the lower frame with the
// scenario's camera; we require at least 20% non-black pixels, which fails for an empty or
// black image (a broken GL context) and for a camera that looks away from the robot.
TEST_F(SceneRendererTest, KnownStateGivesPngOfRequestedSizeThatShowsTheScene) {
  SceneRenderer renderer(scenario_, kWidth, kHeight);
  std::vector<unsigned char> rgb;
  renderer.Render(Input(scenario_.initial_q), &rgb);
  ASSERT_EQ(rgb.size(), static_cast<size_t>(kWidth * kHeight * 3));

  const std::string path = (std::filesystem::temp_directory_path() /
                            ("augtask_render_known_" + std::to_string(::getpid()) + ".png"))
                               .string();
  WritePng(path, rgb.data(), kWidth, kHeight);
  int w = 0;
  int h = 0;
  std::vector<unsigned char> read;
  ASSERT_TRUE(ReadPng(path, &w, &h, &read));
  std::filesystem::remove(path);
  EXPECT_EQ(w, kWidth);
  EXPECT_EQ(h, kHeight);
  EXPECT_EQ(read, rgb);  // PNG is lossless and rows are top-first in both

  const std::vector<unsigned char> black(rgb.size(), 0);
  const double share = ShareDifferent(rgb, black, 8);
  std::printf("non-background share: %.3f\n", share);
  EXPECT_GT(share, 0.20);
}

// Swinging the shoulder (q1 += pi/2) and the upper arm (q2 += 0.8 rad) moves the 2.3 m arm
// across the picture. The arm covers a few % of the frame at this camera, so its old and new
// silhouettes differ in a few % of the pixels (measured 3.1% at 320x240); we require 1%,
// far above what the text overlay and trail alone can change (0 here: same t, no trail) and
// far above rasterisation noise (0: the same input renders bit-identically, next test).
TEST_F(SceneRendererTest, DifferentConfigurationsGiveDifferentImages) {
  SceneRenderer renderer(scenario_, kWidth, kHeight);
  std::vector<unsigned char> a;
  std::vector<unsigned char> b;
  std::vector<double> q = scenario_.initial_q;
  renderer.Render(Input(q), &a);
  q[0] += M_PI / 2;
  q[1] += 0.8;
  renderer.Render(Input(q), &b);
  const double share = ShareDifferent(a, b, 24);
  std::printf("changed share: %.3f\n", share);
  EXPECT_GT(share, 0.01);
}

TEST_F(SceneRendererTest, SameInputRendersIdentically) {
  SceneRenderer renderer(scenario_, kWidth, kHeight);
  std::vector<unsigned char> a;
  std::vector<unsigned char> b;
  renderer.Render(Input(scenario_.initial_q), &a);
  renderer.Render(Input(scenario_.initial_q), &b);
  EXPECT_EQ(a, b);
}

TEST_F(SceneRendererTest, RejectsNonPositiveSize) {
  EXPECT_THROW(SceneRenderer(scenario_, 0, 10), std::runtime_error);
}

}  // namespace
}  // namespace augtask

namespace augtask {
namespace {

// Entering sigma-hat < epsilon is the singular moment; a run that starts inside falls back to
// its first tick until it enters from above.
TEST(SingularMomentFinder, FirstEntryBelowEpsilonElseFirstTickBelow) {
  SingularMomentFinder entry(0.03);
  EXPECT_FALSE(entry.Feed(0.05));
  EXPECT_FALSE(entry.Feed(0.03));  // not below
  EXPECT_TRUE(entry.Feed(0.029));
  EXPECT_TRUE(entry.entered());
  EXPECT_FALSE(entry.Feed(0.01));
  EXPECT_FALSE(entry.Feed(0.05));
  EXPECT_FALSE(entry.Feed(0.02));  // a second entry is not the first

  SingularMomentFinder inside(0.03);
  EXPECT_TRUE(inside.Feed(0.0));  // fallback: inside from the start
  EXPECT_FALSE(inside.entered());
  EXPECT_FALSE(inside.Feed(0.01));
  EXPECT_FALSE(inside.Feed(0.04));
  EXPECT_TRUE(inside.Feed(0.02));  // the entry replaces the fallback
  EXPECT_TRUE(inside.entered());
}

}  // namespace
}  // namespace augtask
