// augtask-render-bench: throughput of the renderer (render + readPixels, then + PNG) for a
// scenario's robot at a given size, and what each stage and each part of the picture costs.
// Not a test: prints frames per second and milliseconds per frame.
#include <sys/wait.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <exception>
#include <filesystem>
#include <string>
#include <vector>

#include "config/scenario.h"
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

// Frame i of the bench (30 fps of sim time) for one renderer: the trail observes every state of
// a 1 kHz run up to the frame, as offline; then the frame's input.
class BenchFrames {
 public:
  BenchFrames(const augtask::Scenario& scenario, augtask::SceneRenderer* renderer)
      : scenario_(scenario), renderer_(renderer) {
    in.has_status = true;
    in.x_desired.assign(scenario.tasks.size(), 0.0);
  }
  void Advance(int i) {
    const double t = i / 30.0;
    for (; tick_ <= static_cast<int>(std::lround(t * 1000)); ++tick_) {
      renderer_->ObserveState(1e-3 * tick_, BenchQ(scenario_, tick_ / 33));
    }
    in.t = t;
    in.q = BenchQ(scenario_, i);
  }
  augtask::FrameInput in;

 private:
  const augtask::Scenario& scenario_;
  augtask::SceneRenderer* renderer_;
  int tick_ = 0;
};

double CpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

double Seconds(Clock::time_point since) {
  return std::chrono::duration<double>(Clock::now() - since).count();
}

// Worker <-> parent handshake of --workers: one byte each way per phase, then the worker's
// CPU seconds of the phase (all its threads, llvmpipe's included).
struct Pipes {
  int to_parent[2] = {-1, -1};
  int to_worker[2] = {-1, -1};
};

void WaitByte(int fd) {
  char c = 0;
  if (read(fd, &c, 1) != 1) _exit(3);
}

void SendByte(int fd) {
  const char c = 'g';
  if (write(fd, &c, 1) != 1) _exit(3);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"augtask-render-bench: frames per second of render + readPixels (+ PNG level 1)"};
  std::string scenario_path;
  int width = 640;
  int height = 480;
  int frames = 200;
  int msaa = 4;
  bool stages = false;
  std::string png_dir = "/tmp";
  augtask::SceneRenderer::Parts parts;
  bool no_floor = false, no_trail = false, no_overlay = false, no_markers = false;
  app.add_option("--scenario", scenario_path, "scenario YAML file")->required();
  app.add_option("--width", width, "pixels");
  app.add_option("--height", height, "pixels");
  app.add_option("--msaa", msaa, "multisamples per pixel (0: off)");
  app.add_option("--frames", frames, "frames per measurement")->check(CLI::Range(1, 100000));
  app.add_option("--png-dir", png_dir, "folder for the (overwritten) benchmark PNG");
  app.add_flag("--stages", stages,
               "also a third pass with glFinish between stages: ms per frame of scene, draw, "
               "read and PNG");
  app.add_flag("--no-floor", no_floor, "without ground plane and grid");
  app.add_flag("--no-trail", no_trail, "without the end-effector path");
  app.add_flag("--no-overlay", no_overlay, "without the text");
  app.add_flag("--no-markers", no_markers, "without the desired end-effector sphere");
  bool mujoco_draw = false;
  app.add_flag(
      "--mujoco-draw", mujoco_draw,
      "everything drawn by MuJoCo as before (its display lists, one mjGEOM_LINE per grid "
      "line and trail segment, mjr_overlay): the reference the default is measured against");
  int workers = 1;
  app.add_option(
         "--workers", workers,
         "processes rendering at once, each with its own context, frames split between them "
         "as augtask-render --log does (default 1); prints their total frames per second")
      ->check(CLI::Range(1, 64));
  std::string save_png;
  app.add_option("--save-png", save_png, "also keep the last frame as this PNG");
  CLI11_PARSE(app, argc, argv);
  parts.floor = !no_floor;
  parts.trail = !no_trail;
  parts.overlay = !no_overlay;
  parts.markers = !no_markers;

  const augtask::SceneRenderer::Style style = mujoco_draw ? augtask::SceneRenderer::Style::kMujoco
                                                          : augtask::SceneRenderer::Style::kBatched;
  if (workers > 1 && (stages || !save_png.empty())) {
    std::fprintf(stderr,
                 "augtask-render-bench: --stages and --save-png measure one context: "
                 "leave out --workers\n");
    return 2;
  }
  if (workers > 1) {
    // N processes, forked before any GL context, each rendering every N-th frame with its own
    // context: the offline path's parallelism. Phases start together (after each worker's
    // warm-up) and end when the last worker is done.
    augtask::Scenario scenario;
    try {
      scenario = augtask::LoadScenario(scenario_path);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "augtask-render-bench: error: %s\n", e.what());
      return 1;
    }
    const int share = (frames + workers - 1) / workers;
    std::vector<Pipes> pipes(workers);
    std::vector<pid_t> pids;
    // Closing the write ends makes every worker still waiting for a go byte exit; then reap.
    auto stop_workers = [&]() {
      for (const Pipes& p : pipes) {
        if (p.to_worker[1] >= 0) close(p.to_worker[1]);
      }
      for (const pid_t pid : pids) waitpid(pid, nullptr, 0);
    };
    std::fflush(nullptr);
    for (int w = 0; w < workers; ++w) {
      if (pipe(pipes[w].to_parent) != 0 || pipe(pipes[w].to_worker) != 0) {
        std::perror("augtask-render-bench: pipe");
        stop_workers();
        return 1;
      }
      const pid_t pid = fork();
      if (pid < 0) {
        std::perror("augtask-render-bench: fork");
        stop_workers();
        return 1;
      }
      if (pid > 0) {
        pids.push_back(pid);
        close(pipes[w].to_parent[1]);  // the worker's ends: EOF when it exits
        close(pipes[w].to_worker[0]);
        continue;
      }
      // The worker keeps its own two ends only (the parent's ends of earlier workers too would
      // keep their pipes open after the parent closes them).
      for (int other = 0; other < w; ++other) {
        close(pipes[other].to_parent[0]);
        close(pipes[other].to_worker[1]);
      }
      close(pipes[w].to_parent[0]);
      close(pipes[w].to_worker[1]);
      try {
        augtask::SceneRenderer renderer(scenario, width, height, msaa, style);
        renderer.set_parts(parts);
        std::vector<unsigned char> rgb;
        BenchFrames bench(scenario, &renderer);
        const std::string png = (std::filesystem::path(png_dir) /
                                 ("augtask_render_bench_" + std::to_string(w) + ".png"))
                                    .string();
        auto render = [&](int i) {
          bench.Advance(i);
          renderer.Render(bench.in, &rgb);
        };
        for (int i = 0; i < 5; ++i) render(i);  // warm-up
        SendByte(pipes[w].to_parent[1]);
        int next = 5 + w;
        for (int phase = 0; phase < 2; ++phase) {
          WaitByte(pipes[w].to_worker[0]);
          const double cpu0 = CpuSeconds();
          for (int k = 0; k < share; ++k, next += workers) {
            render(next);
            if (phase == 1) augtask::WritePng(png, rgb.data(), width, height, 1);
          }
          const double cpu = CpuSeconds() - cpu0;
          if (write(pipes[w].to_parent[1], &cpu, sizeof(cpu)) != sizeof(cpu)) _exit(3);
        }
        std::filesystem::remove(png);
      } catch (const std::exception& e) {
        std::fprintf(stderr, "augtask-render-bench: worker %d: error: %s\n", w, e.what());
        _exit(1);
      }
      _exit(0);
    }
    bool ok = true;
    auto read_all = [&](bool with_cpu, double* cpu_sum) {
      for (int w = 0; w < workers; ++w) {
        if (!with_cpu) {
          char c = 0;
          ok = ok && read(pipes[w].to_parent[0], &c, 1) == 1;
          continue;
        }
        double cpu = 0.0;
        ok = ok && read(pipes[w].to_parent[0], &cpu, sizeof(cpu)) == sizeof(cpu);
        *cpu_sum += cpu;
      }
    };
    read_all(false, nullptr);
    double wall[2] = {0, 0}, cpu[2] = {0, 0};
    for (int phase = 0; phase < 2 && ok; ++phase) {
      const auto start = Clock::now();
      for (int w = 0; w < workers; ++w) SendByte(pipes[w].to_worker[1]);
      read_all(true, &cpu[phase]);
      wall[phase] = Seconds(start);
    }
    for (Pipes& p : pipes) {  // workers still waiting for a go byte (after a failure) exit
      close(p.to_worker[1]);
      p.to_worker[1] = -1;
    }
    for (const pid_t pid : pids) {
      int status = 0;
      waitpid(pid, &status, 0);
      ok = ok && WIFEXITED(status) && WEXITSTATUS(status) == 0;
    }
    if (!ok) {
      std::fprintf(stderr, "augtask-render-bench: a worker failed\n");
      return 1;
    }
    const int total = share * workers;
    std::printf(
        "augtask-render-bench: %s %dx%d msaa %d%s, %d workers, %d frames: render+readPixels %.1f "
        "fps "
        "(%.2f ms, CPU %.2f ms), render+readPixels+PNG %.1f fps (%.2f ms, CPU %.2f ms)\n",
        scenario.name.c_str(), width, height, msaa, mujoco_draw ? " (--mujoco-draw)" : "", workers,
        total, total / wall[0], 1e3 * wall[0] / total, 1e3 * cpu[0] / total, total / wall[1],
        1e3 * wall[1] / total, 1e3 * cpu[1] / total);
    return 0;
  }

  try {
    const augtask::Scenario scenario = augtask::LoadScenario(scenario_path);
    augtask::SceneRenderer renderer(scenario, width, height, msaa, style);
    renderer.set_parts(parts);
    std::vector<unsigned char> rgb;
    const std::string png = (std::filesystem::path(png_dir) / "augtask_render_bench.png").string();
    BenchFrames bench(scenario, &renderer);
    const augtask::FrameInput& in = bench.in;
    auto advance = [&](int i) { bench.Advance(i); };

    // Warm up (shader compilation, texture upload), then time both variants.
    for (int i = 0; i < 5; ++i) {
      advance(i);
      renderer.Render(in, &rgb);
    }
    int i = 5;
    auto start = Clock::now();
    double cpu0 = CpuSeconds();
    for (int k = 0; k < frames; ++k) {
      advance(i++);
      renderer.Render(in, &rgb);
    }
    const double render_s = Seconds(start);
    const double render_cpu = CpuSeconds() - cpu0;
    start = Clock::now();
    cpu0 = CpuSeconds();
    for (int k = 0; k < frames; ++k) {
      advance(i++);
      renderer.Render(in, &rgb);
      augtask::WritePng(png, rgb.data(), width, height, 1);
    }
    const double png_s = Seconds(start);
    const double png_cpu = CpuSeconds() - cpu0;
    std::printf(
        "augtask-render-bench: %s %dx%d msaa %d%s, %d frames: render+readPixels %.1f fps "
        "(%.2f ms, CPU %.2f ms), render+readPixels+PNG %.1f fps (%.2f ms, CPU %.2f ms)\n",
        scenario.name.c_str(), width, height, msaa, mujoco_draw ? " (--mujoco-draw)" : "", frames,
        frames / render_s, 1e3 * render_s / frames, 1e3 * render_cpu / frames, frames / png_s,
        1e3 * png_s / frames, 1e3 * png_cpu / frames);
    if (stages) {
      renderer.set_profile(true);
      const augtask::SceneRenderer::StageTimes before = renderer.stage_times();
      double encode_s = 0.0;
      for (int k = 0; k < frames; ++k) {
        advance(i++);
        renderer.Render(in, &rgb);
        const double t = CpuSeconds();
        augtask::WritePng(png, rgb.data(), width, height, 1);
        encode_s += CpuSeconds() - t;
      }
      const augtask::SceneRenderer::StageTimes& after = renderer.stage_times();
      const double f = 1e3 / frames;
      std::printf(
          "augtask-render-bench: stages (CPU ms per frame, glFinish between): scene %.2f, draw "
          "%.2f, read %.2f, PNG %.2f (%.0f kB)\n",
          f * (after.scene - before.scene), f * (after.draw - before.draw),
          f * (after.read - before.read), f * encode_s, std::filesystem::file_size(png) / 1024.0);
    }
    if (!save_png.empty()) {
      std::filesystem::copy_file(png, save_png, std::filesystem::copy_options::overwrite_existing);
    }
    std::filesystem::remove(png);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "augtask-render-bench: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
