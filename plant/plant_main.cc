// augtask-plant: the MuJoCo 2.2 simulation of the arm, clock master of the 1 kHz loop.
#include <cstdio>
#include <exception>
#include <string>

#include <CLI/CLI.hpp>

#include "plant/plant_node.h"

int main(int argc, char** argv) {
  CLI::App app{
      "augtask-plant: simulates the scenario's arm in MuJoCo 2.2 and serves it over LCM at the "
      "scenario's rate (1 kHz): publishes joint_state_t every tick, applies the controller's "
      "joint_command_t, holds the arm when commands stop (watchdog)."};
  std::string scenario_path, url, prefix, mode, summary, hist;
  double duration = -1.0, watchdog = -1.0, timeout = -1.0;
  bool forever = false, quiet = false;
  app.add_option("--scenario", scenario_path, "scenario YAML file")->required();
  app.add_option("--lcm-url", url, "LCM URL (default: the scenario's)");
  app.add_option("--channel-prefix", prefix, "LCM channel prefix (default: the scenario's)");
  app.add_option("--mode", mode, "timing mode: realtime or lockstep (default: the scenario's)")
      ->check(CLI::IsMember({"realtime", "lockstep"}));
  std::string servo;
  app.add_option("--servo", servo, "joint servo: ideal or pd (default: the scenario's)")
      ->check(CLI::IsMember({"ideal", "pd"}));
  app.add_option("--duration", duration, "sim seconds to run (default: the scenario's)");
  app.add_flag("--forever", forever, "run until Ctrl-C (realtime)");
  app.add_option("--watchdog", watchdog, "seconds without a valid command before holding");
  app.add_option("--lockstep-timeout", timeout, "seconds to wait for each command (lockstep)");
  app.add_option("--summary-json", summary, "write the final counters to this JSON file");
  app.add_option("--histograms", hist, "write period/wake-up/round-trip histograms (CSV) here");
  app.add_flag("--quiet", quiet, "print errors only");
  int rt_priority = 80, cpu = 0;
  bool no_mlock = false;
  app.add_option("--rt-priority", rt_priority, "SCHED_FIFO priority, 0 for none (default 80)");
  app.add_option("--cpu", cpu, "CPU to pin to, -1 for none (default 0)");
  app.add_flag("--no-mlock", no_mlock, "do not lock memory");
  CLI11_PARSE(app, argc, argv);

  augtask::Scenario s;
  try {
    s = augtask::LoadScenario(scenario_path);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "augtask-plant: error: %s\n", e.what());
    return 1;
  }
  if (!servo.empty()) s.servo = servo == "pd" ? augtask::ServoMode::kPd : augtask::ServoMode::kIdeal;
  augtask::PlantOptions o;
  o.timing = mode.empty() ? s.timing
                          : (mode == "realtime" ? augtask::TimingMode::kRealtime
                                                : augtask::TimingMode::kLockstep);
  o.lcm_url = url.empty() ? s.lcm_url : url;
  o.channel_prefix = prefix.empty() ? s.channel_prefix : prefix;
  o.duration = forever ? 0.0 : (duration > 0 ? duration : s.duration);
  o.watchdog = watchdog > 0 ? watchdog : s.watchdog;
  o.lockstep_timeout = timeout > 0 ? timeout : s.lockstep_timeout;
  o.summary_json = summary;
  o.histograms_csv = hist;
  o.quiet = quiet;
  o.rt = {!no_mlock, rt_priority, cpu};
  return augtask::RunPlant(s, o);
}
