#pragma once

#include <memory>
#include <string>
#include <vector>

#include "config/reference_stream_spec.h"
#include "config/scenario_driver.h"
#include "config/scenario_modes.h"
#include "core/reference.h"
#include "core/solver_params.h"
#include "core/task.h"

namespace augtask {

/// One row of the augmented task with its reference.
struct ScenarioTask {
  TaskRow row;
  TrajectorySpec reference;
  double gain = 0.0;  ///< K of this row (1/s): the row's `gain`, else solver.gain
};

/// Render camera (MuJoCo free camera), optional in the scenario.
struct CameraSpec {
  double lookat[3] = {0.0, 0.0, 0.0};  ///< m, in W
  double distance = 3.0;               ///< m
  double azimuth = 90.0;               ///< deg
  double elevation = -20.0;            ///< deg
  bool set = false;                    ///< false: the renderer chooses from the model's extent
};

/// The loop's timing: what every process of a run ticks at. The solver's δt (solver_setup()),
/// the plant's step and watchdog, the controller's clock, the renderer's frames and the
/// analyses' time axes all read it here. In the file: the period is the key `solver.period`
/// (kept where scenarios have always written it), the mode the top-level key `timing`.
struct ScenarioTiming {
  double period = 0.001;                    ///< s, the tick period δt (key solver.period)
  TimingMode mode = TimingMode::kLockstep;  ///< key timing; the plant's --mode overrides it
};

/// The scenario's `bounds` block: limits augtask-report checks over the run (exit 4 when one is
/// exceeded; docs/scenario.md "Bounds"). A negative value: not set.
struct ScenarioBounds {
  double max_e_pos = -1.0;         ///< m: max |e_pos| (end-effector position error norm)
  double max_e_rot = -1.0;         ///< rad: max |e_rot| (end-effector orientation error norm)
  double max_e_constraint = -1.0;  ///< units of the constraint rows: max |e_c|
  double max_joint_speed = -1.0;   ///< rad/s (m/s): max |q_dot| of any joint, from the run's q
  double after = 0.0;              ///< s: the error bounds apply from this time on (transients)
  bool any() const {
    return max_e_pos >= 0 || max_e_rot >= 0 || max_e_constraint >= 0 || max_joint_speed >= 0;
  }
};

/// Everything one run needs, read from a YAML scenario file (see scenarios/*.yaml).
struct Scenario {
  std::string name;  ///< scenario name (run directory out/<name>/)
  std::string file;  ///< path of the scenario file it was read from
  std::string description;
  std::string claims;     ///< which paper claims apply (see paper_claims.h), may be empty
  std::string urdf_path;  ///< absolute or relative to the current directory
  std::string base_link;
  std::string tip_link;
  /// The chain from base_link to tip_link, parsed once from the URDF by LoadScenario (and
  /// checked against the task and solver); every process builds from it, none parses again.
  std::shared_ptr<const KinematicChain> chain;
  /// robot.tool: the end effector's pose in tip_link's frame (identity: the tip link itself).
  Eigen::Isometry3d tool = Eigen::Isometry3d::Identity();
  /// robot.package_dirs: folders for the URDF's package:// meshes, relative to the scenario's
  /// folder (sim/package_path.h; besides --package-path and the URDF's own location).
  std::vector<std::string> package_dirs;
  std::vector<double> initial_q;  ///< rad or m, size n
  std::vector<ScenarioTask> tasks;
  SolverParams solver;    ///< the solver's parameters; its δt is timing.period
  double duration = 1.0;  ///< s
  ScenarioTiming timing;
  /// driver: the arm the controller drives (augtask-plant or a real arm's driver); a driver
  /// with its own status period fixes timing.period (config/scenario_driver.h).
  DriverKind driver = DriverKind::kAugtask;
  ServoMode servo = ServoMode::kIdeal;
  std::vector<double> kp;  ///< N·m/rad (pd servo), size n
  std::vector<double> kd;  ///< N·m·s/rad (pd servo), size n
  /// Physics servo settings (scenario keys plant.bandwidth, plant.substeps; docs/plant.md).
  double servo_bandwidth = 40.0;  ///< Hz, computed-torque servo: Kp = ω², Kd = 2ω, ω = 2π·f
  int servo_substeps = 4;         ///< MuJoCo steps per period for the physics servos
  /// Per-joint command limits beyond the URDF's (plant.velocity_limit, plant.acceleration_limit,
  /// plant.jerk_limit: a number for every joint or a list, one per joint). Empty: the URDF's
  /// velocity and the defaults below.
  std::vector<double> velocity_limit;      ///< rad/s (or m/s); overrides the URDF's
  std::vector<double> acceleration_limit;  ///< rad/s², default kDefaultAccelerationLimit
  std::vector<double> jerk_limit;          ///< rad/s³, default kDefaultJerkLimit
  static constexpr double kDefaultAccelerationLimit = 5e4;
  static constexpr double kDefaultJerkLimit = 1e8;
  double armature = 0.1;          ///< kg·m² (or kg) rotor inertia added to every joint (pd servo)
  double watchdog = 0.05;         ///< s without a valid command before the plant holds
  double lockstep_timeout = 2.0;  ///< s the lockstep plant waits for a command before failing
  std::string lcm_url = "udpm://239.255.76.67:7667?ttl=0";
  std::string channel_prefix = "augtask/";
  /// lcm.auth_key_file: shared key authenticating states and commands (docs/security.md),
  /// relative to the scenario file's folder; empty: none. Read by plant and controller only.
  std::string auth_key_file;
  CameraSpec camera;
  /// reference_stream: task rows whose desired values come live from reference_t messages.
  ReferenceStreamSpec reference_stream;
  ScenarioBounds bounds;  ///< bounds: generic limits checked by augtask-report
  /// What the load found doubtful but runnable, each "FILE: key 'K': PROBLEM" (fewer rows than
  /// joints, a start inside the limits' margin: docs/scenario.md "Feasibility at load"). The
  /// processes print them (PrintScenarioWarnings), the Python module warns.
  std::vector<std::string> warnings;

  /// Number of ticks in the run: round(duration / timing.period).
  long num_ticks() const;
  /// The task rows alone.
  std::vector<TaskRow> TaskRows() const;
  /// The trajectory specs alone, in row order.
  std::vector<TrajectorySpec> TrajectorySpecs() const;
  /// What the solver is built from (the core's MakeSolver(SolverSetup), in
  /// core/augmented_task_solver.h: the configuration does not include the solver).
  SolverSetup solver_setup() const;
};

/// Reads and validates a scenario file. Relative paths inside it (the URDF) are relative to
/// the scenario file's folder.
/// @throws std::runtime_error "FILE: key 'K': PROBLEM (value 'V')" for an unreadable file,
///   bad YAML, a missing or unknown key, a wrong type or an out-of-range value; also when the
///   URDF chain cannot be loaded or does not fit the task.
Scenario LoadScenario(const std::string& path);

/// Sets the solver variant and the matrix σ̂ estimates (scenario keys solver.variant and
/// solver.sigma_of; the --solver-variant / --sigma-of flags of augtask-controller and
/// augtask-offline override them), spelled as ToString(SolverVariant) and ToString(SigmaOf).
/// @throws std::invalid_argument "must be ... (value 'V')" naming the accepted values.
void SetSolverVariant(const std::string& variant, const std::string& sigma_of, Scenario* s);

/// Prints each of s.warnings as "NAME: warning: ..." on stderr.
void PrintScenarioWarnings(const char* name, const Scenario& s);

/// Checks that the solver the scenario describes can be built (the chain from the URDF, the task
/// on it, the solver parameters: CheckSolverParams), without building it.
/// @throws std::runtime_error as MakeSolver(scenario.solver_setup()) would.
void CheckSolverSetup(const Scenario& scenario);

}  // namespace augtask
