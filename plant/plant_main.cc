// augtask-plant: the MuJoCo 2.2 simulation of the arm, clock master of the 1 kHz loop.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <string>
#include <vector>

#include "config/process_flags.h"
#include "config/scenario_limits.h"
#include "plant/plant_process.h"
#include "sim/urdf_for_mujoco.h"

namespace {
std::string FormatNumber(double value) {
  char text[32];
  std::snprintf(text, sizeof(text), "%g", value);
  return text;
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "augtask-plant: simulates the scenario's arm in MuJoCo 2.2 and serves it over LCM at the "
      "scenario's rate (1 kHz): publishes joint_state_t every tick, applies the controller's "
      "joint_command_t, holds the arm when commands stop (watchdog)."};
  augtask::ProcessFlags f;
  f.Add(app, /*default_cpu=*/0);
  std::string mode, servo;
  double watchdog = -1.0, timeout = -1.0;
  app.add_option("--mode", mode,
                 "timing mode: " + augtask::TimingModeChoices() + " (default: the scenario's)")
      ->check(CLI::IsMember(augtask::TimingModeNames()));
  app.add_option("--servo", servo,
                 "joint servo: " + augtask::ServoModeChoices() + " (default: the scenario's)")
      ->check(CLI::IsMember(augtask::ServoModeNames()));
  auto* watchdog_flag =
      app.add_option("--watchdog", watchdog,
                     "seconds of plant time (periods) without a valid command before holding, " +
                         FormatNumber(augtask::kMinWatchdogPeriods) + " periods.." +
                         FormatNumber(augtask::kMaxWatchdog) + " s");
  auto* timeout_flag = app.add_option("--lockstep-timeout", timeout,
                                      "seconds to wait for each command (lockstep), " +
                                          FormatNumber(augtask::kMinLockstepTimeout) + ".." +
                                          FormatNumber(augtask::kMaxLockstepTimeout));
  std::vector<std::string> package_path;
  augtask::AddPackagePathFlag(app, &package_path);
  augtask::IgnoreSigpipe();
  if (const int code = augtask::ParseFlags(app, argc, argv); code >= 0) return code;
  augtask::PrependPackagePath(package_path);

  augtask::Scenario s;
  if (!f.Load("augtask-plant", &s)) return 1;
  const double period = s.timing.period;
  const double min_watchdog = augtask::kMinWatchdogPeriods * period;
  if ((watchdog_flag->count() > 0 &&
       !augtask::CheckFlag("augtask-plant", "--watchdog", watchdog,
                           watchdog >= min_watchdog && watchdog <= augtask::kMaxWatchdog,
                           "must be in [2 periods (" + FormatNumber(min_watchdog) + " s), " +
                               FormatNumber(augtask::kMaxWatchdog) + "] s")) ||
      (timeout_flag->count() > 0 &&
       !augtask::CheckFlag(
           "augtask-plant", "--lockstep-timeout", timeout,
           timeout >= augtask::kMinLockstepTimeout && timeout <= augtask::kMaxLockstepTimeout,
           augtask::kLockstepTimeoutRange))) {
    return 1;
  }
  // (CLI::IsMember above admits only the names these parse.)
  if (!servo.empty()) augtask::ParseServoMode(servo, &s.servo);
  augtask::PlantOptions o;
  o.timing = s.timing.mode;
  if (!mode.empty()) augtask::ParseTimingMode(mode, &o.timing);
  f.FillLoopOptions(s, &o);
  o.watchdog = watchdog > 0 ? watchdog : s.watchdog;
  o.lockstep_timeout = timeout > 0 ? timeout : s.lockstep_timeout;
  return augtask::RunPlant(s, o);
}
