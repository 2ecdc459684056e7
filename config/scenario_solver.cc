// The scenario's solver block (docs/scenario.md "Solver"): the schedules' thresholds, the
// rows' gains, the estimator, the variant; and the check that the solver it describes can be
// built on the URDF's chain.
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "config/scenario_limits.h"
#include "config/scenario_sections.h"

namespace augtask {
namespace {

// solver.variant, solver.sigma_of (ablations, docs/claims.md) and the paper's rule w > λ.
void ReadSolverVariant(MapReader& solver, Scenario* s) {
  const std::string variant = solver.String("variant", "wdls");
  const std::string sigma_of = solver.String("sigma_of", "J");
  try {
    SetSolverVariant(variant, sigma_of, s);
  } catch (const std::invalid_argument& e) {
    solver.Fail(
        solver.Key(ParseSolverVariant(variant, &s->solver.variant) ? "sigma_of" : "variant"),
        e.what());
  }
  // §3: "the region inside which the manipulator is treated as singular is established by λ;
  // choosing a much too low value of w would unnecessarily enlarge the region where damping is
  // active. Therefore, it is convenient to choose w > λ." w ≥ w_min and λ ≤ λ_max.
  const ScheduleParams& p = s->solver.schedule;
  if (!(p.w_min > p.lambda_max)) {
    std::ostringstream text;
    text << "w_min " << p.w_min << " <= lambda_max " << p.lambda_max
         << ": the paper (§3) says \"it is convenient to choose w > lambda\" (a much too low w "
            "would unnecessarily enlarge the region where damping is active); choose "
            "w_min > lambda_max";
    solver.Fail(solver.Key("w_min"), text.str());
  }
}

}  // namespace

void ReadSolver(MapReader& top, Scenario* s) {
  MapReader solver = top.Map("solver");
  ScheduleParams& schedule = s->solver.schedule;
  schedule.epsilon = solver.Number("epsilon");
  Require(schedule.epsilon > 0.0, solver, "epsilon", "must be > 0", schedule.epsilon);
  Require(schedule.epsilon <= kMaxThreshold, solver, "epsilon", "must be <= 1", schedule.epsilon);
  schedule.lambda_max = solver.Number("lambda_max");
  Require(schedule.lambda_max >= 0.0, solver, "lambda_max", "must be >= 0", schedule.lambda_max);
  Require(schedule.lambda_max <= kMaxThreshold, solver, "lambda_max", "must be <= 1",
          schedule.lambda_max);
  schedule.w_min = solver.Number("w_min");
  Require(schedule.w_min > 0.0 && schedule.w_min <= 1.0, solver, "w_min", "must be in (0, 1]",
          schedule.w_min);
  // The loop's period (Scenario::timing), written in the solver block since the first
  // scenarios: the solver's gains are checked against it here.
  double& period = s->timing.period;
  period = solver.Number("period", period);
  Require(period >= kMinPeriod && period <= kMaxPeriod, solver, "period",
          "must be in [0.0001, 0.1] s (0.1 to 100 ms)", period);
  // K δt < 1 on every row: the row's own gain, else the solver's.
  const double gain = solver.Number("gain");
  Require(gain >= 0.0 && gain * period < 1.0, solver, "gain", "must satisfy 0 <= gain * period < 1",
          gain);
  const YAML::Node tasks = top.Get("tasks");
  for (std::size_t i = 0; i < s->tasks.size(); ++i) {
    MapReader t(tasks[i], top.file(), "tasks[" + std::to_string(i) + "]");
    s->tasks[i].gain = t.Number("gain", gain);
    Require(s->tasks[i].gain >= 0.0 && s->tasks[i].gain * period < 1.0, t, "gain",
            "must satisfy 0 <= gain * period < 1", s->tasks[i].gain);
    s->solver.gain.push_back(s->tasks[i].gain);
  }
  const double sweeps = solver.Number("estimator_sweeps", 1);
  Require(sweeps >= 1 && sweeps <= 10 && sweeps == std::floor(sweeps), solver, "estimator_sweeps",
          "must be a whole number in 1..10", sweeps);
  s->solver.estimator_sweeps = static_cast<int>(sweeps);
  // The joint limits' position margin (docs/scenario.md "Joint limits"); the velocity and
  // acceleration limits are the driver's (plant.velocity_limit, plant.acceleration_limit).
  double& margin = s->solver.limits.position_margin;
  margin = solver.Number("position_margin", margin);
  Require(margin >= 0.0 && margin <= 1.0, solver, "position_margin", "must be in [0, 1] rad (m)",
          margin);
  // The optional joint-centring objective (docs/scenario.md "Solver"): off unless given.
  double& centring = s->solver.joint_centring;
  centring = solver.Number("joint_centring", 0.0);
  Require(centring >= 0.0 && centring * period < 1.0, solver, "joint_centring",
          "must satisfy 0 <= joint_centring * period < 1 (1/s)", centring);
  ReadSolverVariant(solver, s);
  solver.CheckNoUnknownKeys();
}

// The chain from the scenario's URDF, after checking that the task and the solver parameters
// fit it (what MakeSolver(s.solver_setup()) checks, without building the solver).
// Throws std::runtime_error as MakeSolver.
KinematicChain CheckedChain(const Scenario& s) {
  KinematicChain chain =
      s.chain ? *s.chain : KinematicChain::FromUrdfFile(s.urdf_path, s.base_link, s.tip_link);
  chain.SetTool(s.tool);
  try {
    AugmentedTask task(s.TaskRows(), chain.num_joints());
    task.BindLinks(chain);
    CheckSolverParams(s.solver, s.timing.period, task);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(s.file + ": " + e.what());
  }
  return chain;
}

void CheckSolverSetup(const Scenario& s) { CheckedChain(s); }

void SetSolverVariant(const std::string& variant, const std::string& sigma_of, Scenario* s) {
  SolverVariant v;
  SigmaOf o;
  if (!ParseSolverVariant(variant, &v)) {
    throw std::invalid_argument("must be wdls, dls, task_priority or pinv (value '" + variant +
                                "')");
  }
  if (!ParseSigmaOf(sigma_of, &o)) {
    throw std::invalid_argument("must be J or WJ (value '" + sigma_of + "')");
  }
  s->solver.variant = v;
  s->solver.sigma_of = o;
}

SolverSetup Scenario::solver_setup() const {
  SolverSetup setup;
  setup.chain = chain;
  setup.urdf_path = urdf_path;
  setup.base_link = base_link;
  setup.tip_link = tip_link;
  setup.tool = tool;
  setup.rows = TaskRows();
  setup.params = solver;
  // One set of limits: the solver commands within the ones the driver enforces.
  setup.params.limits.velocity = velocity_limit;
  setup.params.limits.acceleration = acceleration_limit;
  setup.period = timing.period;
  setup.source = file;
  return setup;
}

}  // namespace augtask
