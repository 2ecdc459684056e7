// The renderer's fast paths against what MuJoCo draws itself: the text overlay painted on the
// CPU (OverlayPainter) against mjr_overlay, byte for byte; and the whole picture of the
// default style (one-ring cylinders and boxes, batched lines, painted text) against the
// reference style (SceneRenderer::Style::kMujoco: everything through MuJoCo, as before).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "config/scenario.h"
#include "render/osmesa_context.h"
#include "render/overlay_painter.h"
#include "render/scene_renderer.h"
#include "sim/mujoco_model.h"

namespace augtask {
namespace {

const std::string kPumaScenario =
    std::string(AUGTASK_SOURCE_DIR) + "/scenarios/puma7_artificial.yaml";
const std::string kPumaUrdf = std::string(AUGTASK_SOURCE_DIR) + "/models/puma7.urdf";
const std::string kFeaturesUrdf =
    std::string(AUGTASK_SOURCE_DIR) + "/tests/data/urdf/features.urdf";

// Rows of an RGB image reversed (GL's bottom row first <-> top row first).
std::vector<unsigned char> Flip(const std::vector<unsigned char>& rgb, int width, int height) {
  std::vector<unsigned char> out(rgb.size());
  const size_t row = static_cast<size_t>(width) * 3;
  for (int r = 0; r < height; ++r) {
    std::memcpy(out.data() + r * row, rgb.data() + (height - 1 - r) * row, row);
  }
  return out;
}

struct Overlay {
  int gridpos;
  const char* text;
  const char* text2;
};

// Every overlay the renderer draws, plus the corners and texts it does not use: an empty
// text, a trailing newline, two columns on the right; over a multisampled buffer (offline)
// and a plain one (live).
class OverlayPainterTest : public ::testing::TestWithParam<int> {};

TEST_P(OverlayPainterTest, PaintsWhatMjrOverlayDrawsByteForByte) {
  constexpr int kWidth = 640;
  constexpr int kHeight = 480;
  OsMesaContext gl(kWidth, kHeight);
  MjModelPtr model = LoadMujocoModel(kPumaUrdf, {}, {});
  model->vis.quality.offsamples = GetParam();
  mjrContext con;
  mjr_defaultContext(&con);
  mjr_makeContext(model.get(), &con, mjFONTSCALE_150);
  mjr_setBuffer(mjFB_OFFSCREEN, &con);
  ASSERT_EQ(con.currentBuffer, mjFB_OFFSCREEN);
  const OverlayPainter painter(con);

  // A background with every level in every channel (bottom row first, for mjr_drawPixels).
  std::vector<unsigned char> background(static_cast<size_t>(kWidth) * kHeight * 3);
  for (size_t i = 0; i < background.size(); ++i) {
    background[i] = static_cast<unsigned char>((i * 7 + (i / 1920) * 13) & 0xff);
  }
  const mjrRect viewport = {0, 0, kWidth, kHeight};
  const Overlay overlays[] = {
      {mjGRID_TOPLEFT, "sim time\nsigma_hat\nepsilon\nlambda\nw\nstatus",
       "12.345 s\n0.02999\n0.03000\n0.01234\n0.4321\ndegraded"},
      {mjGRID_TOPRIGHT, "puma7_artificial", nullptr},
      {mjGRID_BOTTOMLEFT, "green: desired end-effector\nyellow: end-effector path (2 s)", nullptr},
      {mjGRID_BOTTOMRIGHT, "trailing newline\n", nullptr},
      {mjGRID_TOPRIGHT, "left\ncolumn", "right\n~!@#$%^&*()_+{}|:<>?"},
      {mjGRID_BOTTOMLEFT, "", nullptr},
  };
  for (const Overlay& o : overlays) {
    mjr_drawPixels(background.data(), nullptr, viewport, &con);
    mjr_overlay(mjFONT_NORMAL, o.gridpos, viewport, o.text, o.text2, &con);
    std::vector<unsigned char> drawn(background.size());
    mjr_readPixels(drawn.data(), nullptr, viewport, &con);

    std::vector<unsigned char> painted = Flip(background, kWidth, kHeight);
    painter.Paint(o.gridpos, o.text, o.text2, painted.data(), kWidth, kHeight);
    const std::vector<unsigned char> expected = Flip(drawn, kWidth, kHeight);
    long differ = 0;
    for (size_t i = 0; i < expected.size(); ++i) differ += expected[i] != painted[i];
    EXPECT_EQ(differ, 0) << "overlay \"" << o.text << "\" at grid position " << o.gridpos;
    EXPECT_NE(drawn, background) << "mjr_overlay drew nothing: the comparison would be empty";
  }
  mjr_freeContext(&con);
}

INSTANTIATE_TEST_SUITE_P(Multisamples, OverlayPainterTest, ::testing::Values(4, 0));

// Share of pixels whose largest channel difference exceeds `threshold`.
double ShareDifferent(const std::vector<unsigned char>& a, const std::vector<unsigned char>& b,
                      int threshold) {
  long differ = 0;
  for (size_t p = 0; p < a.size() / 3; ++p) {
    int d = 0;
    for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(a[3 * p + c] - b[3 * p + c]));
    differ += d > threshold;
  }
  return static_cast<double>(differ) / static_cast<double>(a.size() / 3);
}

// Renders `frames` frames 0.5 s apart of a motion of every joint, with the trail, in both styles,
// and checks that the pictures agree: the default style moves no silhouette and no line, it
// changes how the highlight is interpolated along a side and where a line's edge samples fall.
// Every other frame has the target sphere on the end-effector (over the grid and the trail's
// newest segment, which are drawn after it). Measured at 640x480 (2026-12-15): 0.16-0.29% of
// pixels differ at all, none by more than 24 levels; the bounds leave room for other poses but
// fail for a moved or missing part (without the trail: 0.07-0.24% by more than 64 levels from
// t = 1 s; the arm alone is ~3% of the picture, a grid line ~0.2%).
void ExpectSamePicture(const Scenario& scenario, int frames) {
  constexpr int kWidth = 640;
  constexpr int kHeight = 480;
  SceneRenderer batched(scenario, kWidth, kHeight, 4, SceneRenderer::Style::kBatched);
  SceneRenderer reference(scenario, kWidth, kHeight, 4, SceneRenderer::Style::kMujoco);
  FrameInput in;
  in.has_status = true;
  in.sigma_hat = 0.0123;
  in.lambda = 0.02;
  in.w = 0.5;
  in.x_desired.assign(scenario.tasks.size(), 0.3);
  std::vector<unsigned char> a, b;
  auto q_at = [&](double t) {
    std::vector<double> q = scenario.initial_q;
    for (size_t j = 0; j < q.size(); ++j) q[j] += 0.4 * std::sin(1.3 * t + 0.7 * j);
    return q;
  };
  for (int ms = 0; ms <= 500 * frames; ++ms) {
    batched.ObserveState(1e-3 * ms, q_at(1e-3 * ms));
    reference.ObserveState(1e-3 * ms, q_at(1e-3 * ms));
    if (ms % 500 != 0 || ms == 0) continue;
    in.t = 1e-3 * ms;
    in.q = q_at(in.t);
    if (ms % 1000 == 0) {  // the target on the end-effector
      const std::array<double, 3> p = reference.CalcEndEffectorPosition(in.q);
      for (size_t i = 0; i < scenario.tasks.size(); ++i) {
        const TaskComponent c = scenario.tasks[i].row.component;
        if (c == TaskComponent::kPositionX) in.x_desired[i] = p[0];
        if (c == TaskComponent::kPositionY) in.x_desired[i] = p[1];
        if (c == TaskComponent::kPositionZ) in.x_desired[i] = p[2];
      }
    } else {
      in.x_desired.assign(scenario.tasks.size(), 0.3);
    }
    batched.Render(in, &a);
    reference.Render(in, &b);
    const double any = ShareDifferent(a, b, 0);
    const double visible = ShareDifferent(a, b, 24);
    const double strong = ShareDifferent(a, b, 64);
    std::printf("%s t=%.1f s: pixels differing %.3f%%, by > 24 levels %.4f%%, by > 64 %.4f%%\n",
                scenario.urdf_path.c_str(), in.t, 100 * any, 100 * visible, 100 * strong);
    EXPECT_LT(any, 0.02);
    EXPECT_LT(visible, 0.001);
    EXPECT_LT(strong, 0.0002);
  }
}

TEST(SceneRendererStyles, BatchedDrawsThePictureMujocoDrawsForPuma7) {
  ExpectSamePicture(LoadScenario(kPumaScenario), 4);
}

// A box (the base) and a cylinder on another robot, with MuJoCo's default camera.
TEST(SceneRendererStyles, BatchedDrawsThePictureMujocoDrawsForABoxAndACylinder) {
  Scenario scenario = LoadScenario(kPumaScenario);
  scenario.urdf_path = kFeaturesUrdf;
  scenario.base_link = "world_base";
  scenario.tip_link = "tip";
  scenario.chain.reset();  // the puma's: whoever needs the new URDF's chain parses it
  scenario.initial_q = {0.1, 0.5, 0.3};
  scenario.camera = {};
  ExpectSamePicture(scenario, 3);
}

}  // namespace
}  // namespace augtask
