// augtask-log2csv: converts a run's LCM log into the run CSV (and a states CSV).
#include <csignal>
#include <cstdio>
#include <exception>
#include <string>

#include <CLI/CLI.hpp>

#include "analysis/log_to_csv.h"
#include "config/process_flags.h"

int main(int argc, char** argv) {
  CLI::App app{
      "augtask-log2csv: reads an LCM log of a run (lcm-logger format) and writes the run CSV "
      "(one row per controller tick, the columns of augtask-offline) and a CSV of every state."};
  std::string scenario_path, log_path, csv, states_csv, commands_csv, plant_csv, prefix;
  app.add_option("--scenario", scenario_path, "scenario YAML file of the run")->required();
  app.add_option("--log", log_path, "LCM log file")->required();
  app.add_option("--csv", csv, "run CSV to write")->required();
  app.add_option("--states-csv", states_csv, "states CSV to write (optional)");
  app.add_option("--commands-csv", commands_csv, "commands CSV to write (optional)");
  app.add_option("--plant-status-csv", plant_csv, "plant status CSV to write (optional)");
  app.add_option("--channel-prefix", prefix, "channel prefix of the run (default: the scenario's)");
  CLI11_PARSE(app, argc, argv);
  augtask::IgnoreSigpipe();  // a closed stdout (| head) must not kill us
  try {
    const augtask::Scenario s = augtask::LoadScenario(scenario_path);
    const augtask::LogContents log = augtask::ReadRunLog(
        s, prefix.empty() ? s.channel_prefix : prefix, log_path, states_csv, commands_csv, plant_csv);
    augtask::WriteRunCsv(s, log.records, csv);
    std::printf("augtask-log2csv: %s: %ld states, %ld commands, %ld controller statuses, "
                "%ld plant statuses, %ld undecodable -> %zu rows in %s\n",
                log_path.c_str(), log.states, log.commands, log.statuses, log.plant_statuses,
                log.undecodable, log.records.size(), csv.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "augtask-log2csv: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
