// augtask-offline: the ideal kinematic run of a scenario (no plant, no network) to CSV.
#include <csignal>
#include <cstdio>
#include <exception>
#include <string>

#include <CLI/CLI.hpp>

#include "analysis/scenario_bounds.h"
#include "controller/ideal_run.h"
#include "core/augmented_task_solver.h"
#include "config/process_flags.h"

int main(int argc, char** argv) {
  CLI::App app{
      "augtask-offline: run a scenario's ideal kinematic simulation in-process "
      "(q += dq at the scenario's period, no plant, no LCM) and write the run CSV. Every step keeps "
      "the joint limits the controller keeps (position margin, velocity, acceleration). Exit: 0 "
      "done, 1 an error, 4 a tick failed (non-finite input or solve) or a bound of the scenario's "
      "`bounds` exceeded (as augtask-report)."};
  std::string scenario_path;
  std::string csv_path;
  std::string variant, sigma_of;
  bool quiet = false;
  app.add_option("--scenario", scenario_path, "scenario YAML file")->required();
  app.add_option("--csv", csv_path, "output CSV file (default: <scenario name>_ideal.csv)");
  app.add_flag("--quiet", quiet, "no progress lines");
  app.add_option("--solver-variant", variant,
                 "wdls (eq. 12), dls (w = 1), task_priority (eq. 6, damped) or pinv (eq. 4, "
                 "undamped); default: the scenario's solver.variant");
  app.add_option("--sigma-of", sigma_of,
                 "J (default) or WJ: the matrix whose smallest singular value is estimated");
  CLI11_PARSE(app, argc, argv);
  augtask::IgnoreSigpipe();  // a closed stdout (| head) must not kill us

  try {
    augtask::Scenario scenario = augtask::LoadScenario(scenario_path);
    augtask::PrintScenarioWarnings("augtask-offline", scenario);
    augtask::SetSolverVariant(
        variant.empty() ? augtask::ToString(scenario.solver.variant) : variant,
        sigma_of.empty() ? augtask::ToString(scenario.solver.sigma_of) : sigma_of, &scenario);
    if (csv_path.empty()) csv_path = scenario.name + "_ideal.csv";
    const auto records = augtask::RunIdeal(scenario, [&](double t) {
      if (!quiet) std::fprintf(stderr, "augtask-offline: %s t = %.1f / %.1f s\n",
                               scenario.name.c_str(), t, scenario.duration);
    });
    augtask::WriteRunCsv(scenario, records, csv_path);
    long failed = 0, limited = 0;
    for (const auto& r : records) {
      failed += r.status == static_cast<int>(augtask::TickStatus::kFailed);
      limited += r.status == static_cast<int>(augtask::TickStatus::kLimited);
    }
    std::printf("augtask-offline: %s: %zu ticks (failed %ld, limited %ld) -> %s\n",
                scenario.name.c_str(), records.size(), failed, limited, csv_path.c_str());
    if (failed > 0) return 4;  // a hold instead of a step: not a clean run
    return augtask::BoundsExitCode("augtask-offline", scenario, records);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "augtask-offline: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
