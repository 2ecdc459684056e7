#pragma once

#include <CLI/CLI.hpp>
#include <csignal>
#include <cstdio>
#include <exception>
#include <sstream>
#include <string>
#include <vector>

#include "config/loop_options.h"
#include "config/scenario.h"
#include "config/scenario_limits.h"
#include "transport/rt_setup.h"

namespace augtask {

/// Checks one flag's value; if !ok prints "NAME: error: FLAG VALUE: PROBLEM" and returns false.
inline bool CheckFlag(const char* name, const char* flag, double value, bool ok,
                      const std::string& problem) {
  if (ok) return true;
  std::ostringstream text;
  text << value;
  std::fprintf(stderr, "%s: error: %s %s: %s\n", name, flag, text.str().c_str(), problem.c_str());
  return false;
}

/// Flags every loop process takes (plant, controller): scenario, LCM, duration, outputs and the
/// real-time set-up. Register with Add(), then Load() the scenario after parsing.
struct ProcessFlags {
  std::string scenario_path, url, prefix, summary_json, histograms_csv;
  std::string auth_key;  ///< --auth-key FILE (overrides the scenario's lcm.auth_key_file)
  double duration = -1.0;
  bool forever = false, quiet = false, no_mlock = false, pm_qos = false;
  int rt_priority = 80;
  int cpu = -1;
  CLI::Option* duration_option = nullptr;

  /// Registers the flags; `default_cpu` is this process's core (plant 0, controller 1).
  void Add(CLI::App& app, int default_cpu) {
    cpu = default_cpu;
    app.add_option("--scenario", scenario_path, "scenario YAML file")->required();
    app.add_option("--lcm-url", url, "LCM URL (default: the scenario's)");
    app.add_option("--channel-prefix", prefix, "LCM channel prefix (default: the scenario's)");
    duration_option = app.add_option("--duration", duration,
                                     "seconds to run, (0, 86400] (default: the scenario's)");
    app.add_flag("--forever", forever, "run until Ctrl-C");
    app.add_option("--summary-json", summary_json, "write the final summary to this JSON file");
    app.add_option("--histograms", histograms_csv, "write the timing histograms (CSV) here");
    AddRealtime(app, default_cpu);
    app.add_flag("--quiet", quiet, "print errors only");
    app.add_option("--auth-key", auth_key,
                   "shared key file (32 random bytes, chmod 600) authenticating states and "
                   "commands (default: the scenario's lcm.auth_key_file; none: no "
                   "authentication); plant and controller need the same key");
  }

  /// Registers only the real-time set-up flags (--rt-priority, --cpu, --no-mlock, --pm-qos):
  /// Add() does; a process without a scenario (augtask-pingpong) calls this alone.
  /// `cpu_default_text` replaces "default N" in --cpu's help when the default depends on
  /// another flag.
  void AddRealtime(CLI::App& app, int default_cpu, const std::string& cpu_default_text = "") {
    cpu = default_cpu;
    app.add_option("--rt-priority", rt_priority,
                   "SCHED_FIFO priority 1..99, 0 for none (default 80)")
        ->check(CLI::Range(0, 99));
    app.add_option("--cpu", cpu,
                   "CPU to pin to 0..1023, -1 for none (" +
                       (cpu_default_text.empty() ? "default " + std::to_string(default_cpu)
                                                 : cpu_default_text) +
                       ")")
        ->check(CLI::Range(-1, 1023));
    app.add_flag("--no-mlock", no_mlock, "do not lock memory");
    app.add_flag("--pm-qos", pm_qos,
                 "hold /dev/cpu_dma_latency at 0 (no deep idle states: faster wake-ups)");
  }

  /// Loads the scenario and checks the flags against it; on error prints "NAME: error: ..."
  /// and returns false.
  bool Load(const char* name, Scenario* s) const {
    try {
      *s = LoadScenario(scenario_path);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "%s: error: %s\n", name, e.what());
      return false;
    }
    return duration_option == nullptr || duration_option->count() == 0 ||
           CheckFlag(name, "--duration", duration, duration > 0.0 && duration <= kMaxDuration,
                     kDurationRange);
  }

  std::string Url(const Scenario& s) const { return url.empty() ? s.lcm_url : url; }
  std::string Prefix(const Scenario& s) const { return prefix.empty() ? s.channel_prefix : prefix; }
  /// Seconds to run: 0 (forever) with --forever, else --duration or the scenario's.
  double Duration(const Scenario& s) const {
    return forever ? 0.0 : (duration > 0 ? duration : s.duration);
  }
  /// The auth key file: --auth-key, else the scenario's (empty: no authentication).
  std::string AuthKeyFile(const Scenario& s) const {
    return auth_key.empty() ? s.auth_key_file : auth_key;
  }
  RtSettings Rt() const { return {!no_mlock, rt_priority, cpu, pm_qos}; }
  /// The options every loop process shares, from these flags and the loaded scenario `s`.
  void FillLoopOptions(const Scenario& s, LoopOptions* o) const {
    o->lcm_url = Url(s);
    o->channel_prefix = Prefix(s);
    o->duration = Duration(s);
    o->summary_json = summary_json;
    o->histograms_csv = histograms_csv;
    o->auth_key_file = AuthKeyFile(s);
    o->rt = Rt();
    o->quiet = quiet;
  }
};

/// --package-path DIR... (plant, render): folders for the URDF's package:// meshes; apply with
/// PrependPackagePath (sim/urdf_for_mujoco.h) after parsing.
inline void AddPackagePathFlag(CLI::App& app, std::vector<std::string>* dirs) {
  app.add_option("--package-path", *dirs,
                 "folder(s) holding the URDF's package://NAME/... meshes (NAME inside, or the "
                 "folder itself named NAME); before $AUGTASK_PACKAGE_PATH and $ROS_PACKAGE_PATH");
}

/// Parses the command line like CLI11_PARSE, but every bad flag exits 1 (CLI11's own codes
/// differ per error); --help exits 0. Returns -1 to go on, else the exit code.
inline int ParseFlags(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 1;
  }
  return -1;
}

/// A closed pipe on stdout (`augtask-controller | head -1`) must not kill the process: writes
/// then fail with EPIPE instead of raising SIGPIPE.
inline void IgnoreSigpipe() { std::signal(SIGPIPE, SIG_IGN); }

/// Applies --solver-variant / --sigma-of (empty: keep the scenario's) to a loaded scenario; on
/// a bad value prints "NAME: error: --flag: ..." and returns false.
inline bool OverrideSolverVariant(const char* name, const std::string& variant,
                                  const std::string& sigma_of, Scenario* s) {
  try {
    SetSolverVariant(variant.empty() ? ToString(s->solver.variant) : variant,
                     sigma_of.empty() ? ToString(s->solver.sigma_of) : sigma_of, s);
    CheckSolverSetup(*s);  // a variant the task does not fit (task_priority without x_C) fails
    return true;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: error: --solver-variant %s --sigma-of %s: %s\n", name,
                 variant.c_str(), sigma_of.c_str(), e.what());
    return false;
  }
}

}  // namespace augtask
