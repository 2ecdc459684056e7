// augtask-controller: the augmented-task WDLS controller, one tick per plant state over LCM.
#include <CLI/CLI.hpp>

#include "config/process_flags.h"
#include "controller/controller_process.h"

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
  app.add_option("--csv", csv, "write the run CSV of this controller's ticks here at exit");
  app.add_option("--solver-variant", variant,
                 "wdls (eq. 12), dls (w = 1), task_priority (eq. 6, damped) or pinv (eq. 4, "
                 "undamped); default: the scenario's solver.variant");
  app.add_option("--sigma-of", sigma_of,
                 "J (default) or WJ: the matrix whose smallest singular value is estimated; "
                 "default: the scenario's solver.sigma_of");
  augtask::IgnoreSigpipe();
  if (const int code = augtask::ParseFlags(app, argc, argv); code >= 0) return code;

  augtask::Scenario s;
  if (!f.Load("augtask-controller", &s)) return 1;
  if (!augtask::OverrideSolverVariant("augtask-controller", variant, sigma_of, &s)) return 1;
  augtask::ControllerOptions o;
  f.FillLoopOptions(s, &o);
  o.csv = csv;
  return augtask::RunController(s, o);
}
