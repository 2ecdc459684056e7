// augtask-plant: the MuJoCo 2.2 simulation of the arm, clock master of the 1 kHz loop.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <string>
#include <vector>

#include "config/process_flags.h"
#include "plant/plant_process.h"
#include "sim/urdf_for_mujoco.h"

namespace {
std::string FormatSeconds(double seconds) {
  char text[32];
  std::snprintf(text, sizeof(text), "%g s", seconds);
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
  app.add_option("--mode", mode, "timing mode: realtime or lockstep (default: the scenario's)")
      ->check(CLI::IsMember({"realtime", "lockstep"}));
  app.add_option("--servo", servo,
                 "joint servo: ideal, pd or computed_torque (default: the scenario's)")
      ->check(CLI::IsMember({"ideal", "pd", "computed_torque"}));
  auto* watchdog_flag = app.add_option(
      "--watchdog", watchdog,
      "seconds of plant time (periods) without a valid command before holding, 2 periods..1 s");
  auto* timeout_flag = app.add_option("--lockstep-timeout", timeout,
                                      "seconds to wait for each command (lockstep), 0.01..600");
  std::vector<std::string> package_path;
  augtask::AddPackagePathFlag(app, &package_path);
  augtask::IgnoreSigpipe();
  if (const int code = augtask::ParseFlags(app, argc, argv); code >= 0) return code;
  augtask::PrependPackagePath(package_path);

  augtask::Scenario s;
  if (!f.Load("augtask-plant", &s)) return 1;
  const double period = s.solver.period;
  if ((watchdog_flag->count() > 0 &&
       !augtask::CheckFlag("augtask-plant", "--watchdog", watchdog,
                           watchdog >= 2 * period && watchdog <= 1.0,
                           "must be in [2 periods (" + FormatSeconds(2 * period) + "), 1] s")) ||
      (timeout_flag->count() > 0 &&
       !augtask::CheckFlag("augtask-plant", "--lockstep-timeout", timeout,
                           timeout >= 0.01 && timeout <= 600.0, "must be in [0.01, 600] s"))) {
    return 1;
  }
  if (!servo.empty()) {
    s.servo = servo == "pd"                ? augtask::ServoMode::kPd
              : servo == "computed_torque" ? augtask::ServoMode::kComputedTorque
                                           : augtask::ServoMode::kIdeal;
  }
  augtask::PlantOptions o;
  o.timing = mode.empty() ? s.timing
                          : (mode == "realtime" ? augtask::TimingMode::kRealtime
                                                : augtask::TimingMode::kLockstep);
  f.FillLoopOptions(s, &o);
  o.watchdog = watchdog > 0 ? watchdog : s.watchdog;
  o.lockstep_timeout = timeout > 0 ? timeout : s.lockstep_timeout;
  return augtask::RunPlant(s, o);
}
