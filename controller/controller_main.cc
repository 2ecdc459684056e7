// augtask-controller: the augmented-task WDLS controller, one tick per plant state over LCM.
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>

#include "config/process_flags.h"
#include "controller/controller_process.h"

namespace {

// --driver: the arm the scenario's controller drives instead of its `driver`; a driver with its
// own period needs a scenario at that period (the gains were checked against it).
bool OverrideDriver(const std::string& name, augtask::Scenario* s) {
  if (!augtask::ParseDriverKind(name, &s->driver)) {
    std::fprintf(stderr, "augtask-controller: error: --driver must be %s (value '%s')\n",
                 augtask::DriverKindChoices().c_str(), name.c_str());
    return false;
  }
  const double period = augtask::DriverPeriod(s->driver);
  if (period > 0 && std::abs(s->timing.period - period) > 1e-12) {
    std::fprintf(stderr,
                 "augtask-controller: error: --driver %s: %s: solver.period is %g s, the "
                 "driver's status period is %g s (write driver: %s in the scenario)\n",
                 name.c_str(), s->file.c_str(), s->timing.period, period, name.c_str());
    return false;
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "augtask-controller: for every joint_state_t from augtask-plant, runs one fixed-time tick "
      "of weighted damped least-squares (paper eq. 12, with damping and weight from the "
      "incremental sigma estimate, eqs. 19-20) and publishes joint_command_t at once. Every step keeps "
      "the joint limits (solver.position_margin, plant.velocity_limit, plant.acceleration_limit). "
      "Exit 0; 1 on an error; 3 if another controller holds the plant; 4 if a tick failed "
      "(non-finite input or solve: a hold was commanded)."};
  augtask::ProcessFlags f;
  f.Add(app, /*default_cpu=*/1);
  std::string csv, variant, sigma_of;
  double plant_timeout = 30.0;
  app.add_option("--plant-timeout", plant_timeout,
                 "seconds without a plant (none came, or it fell silent) after which a finite "
                 "run gives up with exit 4, [0.1, 3600] (default 30; --forever waits on)")
      ->check(CLI::Range(0.1, 3600.0));
  app.add_option("--csv", csv, "write the run CSV of this controller's ticks here at exit");
  app.add_option("--solver-variant", variant,
                 "wdls (eq. 12), dls (w = 1), task_priority (eq. 6, damped) or pinv (eq. 4, "
                 "undamped); default: the scenario's solver.variant");
  app.add_option("--sigma-of", sigma_of,
                 "J (default) or WJ: the matrix whose smallest singular value is estimated; "
                 "default: the scenario's solver.sigma_of");
  std::string driver;
  double status_timeout = -1.0;
  app.add_option("--driver", driver,
                 "augtask (augtask-plant) or drake_iiwa (a KUKA iiwa through drake-iiwa-driver, or "
                 "Drake's simulated iiwa: IIWA_STATUS in, IIWA_COMMAND out, 5 ms; "
                 "docs/real-arm.md); default: the scenario's driver");
  app.add_option("--status-timeout", status_timeout,
                 "s without a state before the arm counts as gone: stop commanding, say so, "
                 "re-initialise on the next state; default 0.5 (augtask), 0.1 (drake_iiwa)")
      ->check(CLI::Range(0.01, 60.0));
  augtask::IgnoreSigpipe();
  if (const int code = augtask::ParseFlags(app, argc, argv); code >= 0) return code;

  augtask::Scenario s;
  if (!f.Load("augtask-controller", &s)) return 1;
  augtask::PrintScenarioWarnings("augtask-controller", s);
  if (!augtask::OverrideSolverVariant("augtask-controller", variant, sigma_of, &s)) return 1;
  if (!driver.empty() && !OverrideDriver(driver, &s)) return 1;
  augtask::ControllerOptions o;
  f.FillLoopOptions(s, &o);
  o.plant_silence = status_timeout > 0 ? status_timeout
                    : s.driver == augtask::DriverKind::kDrakeIiwa ? 0.1
                                                                  : o.plant_silence;
  o.csv = csv;
  o.plant_timeout = plant_timeout;
  return augtask::RunController(s, o);
}
