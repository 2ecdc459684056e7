// augtask-controller: the augmented-task WDLS controller, one tick per plant state over LCM.
#include <cstdio>
#include <exception>
#include <string>

#include <CLI/CLI.hpp>

#include "controller/controller_node.h"

int main(int argc, char** argv) {
  CLI::App app{
      "augtask-controller: for every joint_state_t from augtask-plant, runs one fixed-time tick "
      "of weighted damped least-squares (paper eq. 12, with damping and weight from the "
      "incremental sigma estimate, eqs. 19-20) and publishes joint_command_t at once."};
  std::string scenario_path, url, prefix, summary, csv, hist;
  double duration = -1.0;
  bool forever = false, quiet = false;
  app.add_option("--scenario", scenario_path, "scenario YAML file")->required();
  app.add_option("--lcm-url", url, "LCM URL (default: the scenario's)");
  app.add_option("--channel-prefix", prefix, "LCM channel prefix (default: the scenario's)");
  app.add_option("--duration", duration, "seconds of reference to run (default: the scenario's)");
  app.add_flag("--forever", forever, "keep controlling until Ctrl-C");
  app.add_option("--summary-json", summary, "write the final summary to this JSON file");
  app.add_option("--csv", csv, "write the run CSV of this controller's ticks here at exit");
  app.add_option("--histograms", hist, "write the tick compute-time histogram (CSV) here");
  app.add_flag("--quiet", quiet, "print errors only");
  int rt_priority = 80, cpu = 1;
  bool no_mlock = false;
  app.add_option("--rt-priority", rt_priority, "SCHED_FIFO priority, 0 for none (default 80)");
  app.add_option("--cpu", cpu, "CPU to pin to, -1 for none (default 1)");
  app.add_flag("--no-mlock", no_mlock, "do not lock memory");
  CLI11_PARSE(app, argc, argv);

  augtask::Scenario s;
  try {
    s = augtask::LoadScenario(scenario_path);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "augtask-controller: error: %s\n", e.what());
    return 1;
  }
  augtask::ControllerOptions o;
  o.lcm_url = url.empty() ? s.lcm_url : url;
  o.channel_prefix = prefix.empty() ? s.channel_prefix : prefix;
  o.duration = forever ? 0.0 : (duration > 0 ? duration : s.duration);
  o.summary_json = summary;
  o.csv = csv;
  o.histograms_csv = hist;
  o.quiet = quiet;
  o.rt = {!no_mlock, rt_priority, cpu};
  return augtask::RunController(s, o);
}
