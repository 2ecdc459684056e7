#pragma once

#include <cstdio>
#include <exception>
#include <string>

#include <CLI/CLI.hpp>

#include "common/rt_setup.h"
#include "common/scenario.h"

namespace augtask {

/// Flags every loop process takes (plant, controller): scenario, LCM, duration, outputs and the
/// real-time set-up. Register with Add(), then Load() the scenario after parsing.
struct ProcessFlags {
  std::string scenario_path, url, prefix, summary_json, histograms_csv;
  double duration = -1.0;
  bool forever = false, quiet = false, no_mlock = false, pm_qos = false;
  int rt_priority = 80;
  int cpu = -1;

  /// Registers the flags; `default_cpu` is this process's core (plant 0, controller 1).
  void Add(CLI::App& app, int default_cpu) {
    cpu = default_cpu;
    app.add_option("--scenario", scenario_path, "scenario YAML file")->required();
    app.add_option("--lcm-url", url, "LCM URL (default: the scenario's)");
    app.add_option("--channel-prefix", prefix, "LCM channel prefix (default: the scenario's)");
    app.add_option("--duration", duration, "seconds to run (default: the scenario's)");
    app.add_flag("--forever", forever, "run until Ctrl-C");
    app.add_option("--summary-json", summary_json, "write the final summary to this JSON file");
    app.add_option("--histograms", histograms_csv, "write the timing histograms (CSV) here");
    app.add_option("--rt-priority", rt_priority, "SCHED_FIFO priority, 0 for none (default 80)");
    app.add_option("--cpu", cpu,
                   "CPU to pin to, -1 for none (default " + std::to_string(default_cpu) + ")");
    app.add_flag("--no-mlock", no_mlock, "do not lock memory");
    app.add_flag("--pm-qos", pm_qos,
                 "hold /dev/cpu_dma_latency at 0 (no deep idle states: faster wake-ups)");
    app.add_flag("--quiet", quiet, "print errors only");
  }

  /// Loads the scenario; on error prints "NAME: error: ..." and returns false.
  bool Load(const char* name, Scenario* s) const {
    try {
      *s = LoadScenario(scenario_path);
      return true;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "%s: error: %s\n", name, e.what());
      return false;
    }
  }

  std::string Url(const Scenario& s) const { return url.empty() ? s.lcm_url : url; }
  std::string Prefix(const Scenario& s) const { return prefix.empty() ? s.channel_prefix : prefix; }
  /// Seconds to run: 0 (forever) with --forever, else --duration or the scenario's.
  double Duration(const Scenario& s) const {
    return forever ? 0.0 : (duration > 0 ? duration : s.duration);
  }
  RtSettings Rt() const { return {!no_mlock, rt_priority, cpu, pm_qos}; }
};

/// Applies --solver-variant / --sigma-of (empty: keep the scenario's) to a loaded scenario; on
/// a bad value prints "NAME: error: --flag: ..." and returns false.
inline bool OverrideSolverVariant(const char* name, const std::string& variant,
                                  const std::string& sigma_of, Scenario* s) {
  try {
    SetSolverVariant(variant.empty() ? ToString(s->solver.variant) : variant,
                     sigma_of.empty() ? ToString(s->solver.sigma_of) : sigma_of, s);
    MakeSolver(*s);  // a variant the task does not fit (task_priority without x_C) fails here
    return true;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: error: --solver-variant %s --sigma-of %s: %s\n", name,
                 variant.c_str(), sigma_of.c_str(), e.what());
    return false;
  }
}

}  // namespace augtask
