// augtask-render-bench: throughput of the renderer (render + readPixels, then + PNG) for a
// scenario's robot at a given size. Not a test: prints frames per second.
#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>
#include <vector>

#include "common/scenario.h"
#include "render/png_writer.h"
#include "render/scene_renderer.h"

namespace {

using Clock = std::chrono::steady_clock;

// q of frame i: the initial configuration plus a slow sinusoid on every joint.
std::vector<double> BenchQ(const augtask::Scenario& s, int i) {
  std::vector<double> q = s.initial_q;
  for (size_t j = 0; j < q.size(); ++j) q[j] += 0.5 * std::sin(0.05 * i + 0.7 * j);
  return q;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"augtask-render-bench: frames per second of render + readPixels (+ PNG level 1)"};
  std::string scenario_path;
  int width = 640;
  int height = 480;
  int frames = 200;
  int msaa = 4;
  std::string png_dir = "/tmp";
  app.add_option("--scenario", scenario_path, "scenario YAML file")->required();
  app.add_option("--width", width, "pixels");
  app.add_option("--height", height, "pixels");
  app.add_option("--msaa", msaa, "multisamples per pixel (0: off)");
  app.add_option("--frames", frames, "frames per measurement")->check(CLI::Range(1, 100000));
  app.add_option("--png-dir", png_dir, "folder for the (overwritten) benchmark PNG");
  CLI11_PARSE(app, argc, argv);

  try {
    const augtask::Scenario scenario = augtask::LoadScenario(scenario_path);
    augtask::SceneRenderer renderer(scenario, width, height, msaa);
    std::vector<unsigned char> rgb;
    augtask::FrameInput in;
    const std::string png = (std::filesystem::path(png_dir) / "augtask_render_bench.png").string();

    // Warm up (shader compilation, texture upload), then time both variants.
    for (int i = 0; i < 5; ++i) {
      in.q = BenchQ(scenario, i);
      renderer.Render(in, &rgb);
    }
    auto start = Clock::now();
    for (int i = 0; i < frames; ++i) {
      in.t = i / 30.0;
      in.q = BenchQ(scenario, i);
      renderer.ObserveState(in.t, in.q);
      renderer.Render(in, &rgb);
    }
    const double render_s = std::chrono::duration<double>(Clock::now() - start).count();
    start = Clock::now();
    for (int i = 0; i < frames; ++i) {
      in.t = (frames + i) / 30.0;
      in.q = BenchQ(scenario, i);
      renderer.ObserveState(in.t, in.q);
      renderer.Render(in, &rgb);
      augtask::WritePng(png, rgb.data(), width, height, 1);
    }
    const double png_s = std::chrono::duration<double>(Clock::now() - start).count();
    std::filesystem::remove(png);
    std::printf(
        "augtask-render-bench: %s %dx%d msaa %d, %d frames: render+readPixels %.1f fps "
        "(%.2f ms), render+readPixels+PNG %.1f fps (%.2f ms)\n",
        scenario.name.c_str(), width, height, msaa, frames, frames / render_s,
        1e3 * render_s / frames, frames / png_s, 1e3 * png_s / frames);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "augtask-render-bench: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
