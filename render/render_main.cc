// augtask-render: renders a run off-screen (OSMesa + MuJoCo) to PNG frames and an MP4, live
// from LCM or offline from an LCM log.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "config/process_flags.h"
#include "render/render_run.h"
#include "sim/urdf_for_mujoco.h"

int main(int argc, char** argv) {
  CLI::App app{
      "augtask-render: render the robot off-screen (OSMesa, MuJoCo 2.2) at a fixed frame rate "
      "of sim time into <out>/frames/frame_NNNNNN.png (and <out>/video.mp4 with --video). "
      "Live: subscribes to <prefix>state and <prefix>controller_status and drops (and counts) "
      "frames when behind. Offline (--log): renders every frame slot of an LCM log."};
  augtask::RenderOptions o;
  app.add_option("--scenario", o.scenario_path, "scenario YAML file")->required();
  app.add_option("--log", o.log_path, "render this LCM log offline (e.g. out/<scenario>/log.lcm)");
  app.add_option("--out", o.out_dir, "output folder (default: out/<scenario name>)");
  app.add_option("--lcm-url", o.lcm_url, "LCM URL for live mode (default: the scenario's)");
  auto* prefix = app.add_option("--channel-prefix", o.channel_prefix,
                                "channel prefix (default: the scenario's)");
  app.add_option("--width", o.width, "image width (pixels)")->check(CLI::Range(16, 8192));
  app.add_option("--height", o.height, "image height (pixels)")->check(CLI::Range(16, 8192));
  app.add_option("--fps", o.fps, "frames per second of sim time")->check(CLI::Range(1, 1000));
  auto* msaa = app.add_option("--msaa", o.msaa,
                              "multisamples per pixel (default: 4 offline, 0 live, where 4x "
                              "would cost ~2.4x in llvmpipe and drop frames)")
                   ->check(CLI::Range(0, 16));
  app.add_option("--workers", o.workers,
                 "offline: worker processes rendering frame slots in turn (default: one per CPU; "
                 "the frames are byte-identical for any number)")
      ->check(CLI::Range(0, 64));
  bool live_normal = false;
  app.add_flag("--live-normal-priority", live_normal,
               "live: stay at normal scheduling (default: SCHED_IDLE, so that the renderer only "
               "gets CPU time the loop does not want and drops frames instead)");
  app.add_flag("--video", o.video, "also encode <out>/video.mp4 with ffmpeg (H.264 or MPEG-4)");
  app.add_option("--until", o.until,
                 "live: stop at this sim time (s, 0..86400; default: scenario duration)")
      ->check(CLI::Range(0.0, 86400.0));
  app.add_option("--idle-timeout", o.idle_timeout,
                 "live: stop after this many wall seconds without a state (0.01..3600)")
      ->check(CLI::Range(0.01, 3600.0));
  app.add_option("--wait-timeout", o.wait_timeout,
                 "live: fail if no state arrives within this many wall seconds (0.01..3600)")
      ->check(CLI::Range(0.01, 3600.0));
  app.add_option("--render-delay-ms", o.render_delay_ms,
                 "debug: sleep this long after each frame (makes live mode drop frames)")
      ->check(CLI::Range(0, 10000));
  app.add_flag("--quiet", o.quiet, "no progress lines");
  std::vector<std::string> package_path;
  augtask::AddPackagePathFlag(app, &package_path);
  augtask::IgnoreSigpipe();
  if (const int code = augtask::ParseFlags(app, argc, argv); code >= 0) return code;
  augtask::PrependPackagePath(package_path);
  o.channel_prefix_set = prefix->count() > 0;
  o.live_idle = !live_normal;
  if (msaa->count() == 0) o.msaa = o.log_path.empty() ? 0 : 4;  // live: speed over smooth edges

  try {
    const augtask::RenderSummary summary = augtask::RunRender(o);
    std::printf("augtask-render: %s\n", augtask::FormatSummary(summary).c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "augtask-render: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
