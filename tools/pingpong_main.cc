// augtask-pingpong: the 1 kHz structure of the plant-controller pair with none of its work
// (no MuJoCo, no solver), over the same transport: the baseline scripts/jitter compares the
// loop's deadline misses with (tools/pingpong.h).
#include <CLI/CLI.hpp>
#include <string>

#include "config/process_flags.h"
#include "tools/pingpong.h"

int main(int argc, char** argv) {
  CLI::App app{
      "augtask-pingpong: a two-process 1 kHz ping-pong over LCM with the pair's messages "
      "(joint_state_t out, joint_command_t back, 7 joints) and real-time set-up. --role ping is "
      "the plant's loop without MuJoCo (absolute 1 ms deadlines, counted as the plant counts "
      "them; writes the plant's summary keys and histograms), --role pong the controller's "
      "without the solver (answers the newest state at once). Start the pong first."};
  augtask::ProcessFlags f;
  std::string role;
  app.add_option("--role", role, "ping (the plant's side) or pong (the controller's)")
      ->required()
      ->check(CLI::IsMember({"ping", "pong"}));
  std::string url = "udpm://239.255.76.67:7667?ttl=0";
  std::string prefix = "augtask_pingpong_";
  double duration = -1.0;
  app.add_option("--lcm-url", url, "LCM URL (default " + url + ")");
  app.add_option("--channel-prefix", prefix, "LCM channel prefix (default " + prefix + ")");
  auto* duration_flag = app.add_option(
      "--duration", duration,
      "seconds to run, (0, 86400]; ping: default 10; pong: default until SIGINT/SIGTERM");
  app.add_option("--summary-json", f.summary_json, "write the final summary to this JSON file");
  app.add_option("--histograms", f.histograms_csv,
                 "ping: write the period, wake-up and round-trip histograms (CSV) here");
  app.add_flag("--quiet", f.quiet, "print errors only");
  int work_us = 0;
  app.add_option("--work-us", work_us,
                 "ping: busy-wait this many µs after each deadline before publishing, as the "
                 "plant steps MuJoCo there (an experiment; default 0)")
      ->check(CLI::Range(0, 900));
  // Default CPUs as the pair's: the ping on the plant's (0), the pong on the controller's (1).
  f.AddRealtime(app, /*default_cpu=*/0, "default: 0 for ping, 1 for pong");
  bool status = false;
  app.add_flag("--status", status,
               "pong: publish a controller_status_t after each command, as the controller does "
               "(an experiment)");
  augtask::IgnoreSigpipe();
  if (const int code = augtask::ParseFlags(app, argc, argv); code >= 0) return code;
  if (duration_flag->count() > 0 && !augtask::CheckFlag("augtask-pingpong", "--duration", duration,
                                                        duration > 0.0 && duration <= 86400.0,
                                                        "must be in (0, 86400] s (one day)")) {
    return 1;
  }
  augtask::PingPongOptions o;
  o.ping = role == "ping";
  o.lcm_url = url;
  o.channel_prefix = prefix;
  o.duration = duration > 0 ? duration : (o.ping ? 10.0 : 0.0);
  o.summary_json = f.summary_json;
  o.histograms_csv = f.histograms_csv;
  o.quiet = f.quiet;
  o.work_us = work_us;
  o.status = status;
  if (app.get_option("--cpu")->count() == 0) f.cpu = o.ping ? 0 : 1;
  o.rt = f.Rt();
  return augtask::RunPingPong(o);
}
