// augtask-render-test-log: writes a synthetic run log (joint states at 1 kHz, controller
// statuses) for trying augtask-render without a plant and controller.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <string>

#include "tests/render/test_log.h"

int main(int argc, char** argv) {
  CLI::App app{
      "augtask-render-test-log: write a synthetic LCM log of a scenario's robot "
      "(joints moving sinusoidally) for augtask-render"};
  std::string scenario_path;
  std::string out;
  augtask::TestLogSpec spec;
  bool no_status = false;
  app.add_option("--scenario", scenario_path, "scenario YAML file")->required();
  app.add_option("--out", out, "log file to write")->required();
  app.add_option("--duration", spec.duration, "sim seconds");
  app.add_option("--channel-prefix", spec.channel_prefix, "channel prefix");
  app.add_flag("--no-status", no_status, "no controller_status_t events");
  CLI11_PARSE(app, argc, argv);
  spec.with_status = !no_status;
  try {
    augtask::WriteTestLog(augtask::LoadScenario(scenario_path), spec, out);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "augtask-render-test-log: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
