#include "controller/ideal_run.h"

#include <cmath>

#include "core/augmented_task_solver.h"

namespace augtask {

std::vector<RunRecord> RunIdeal(const Scenario& scenario,
                                const std::function<void(double)>& progress) {
  AugmentedTaskSolver solver = MakeSolver(scenario.solver_setup());
  Reference reference(scenario.TrajectorySpecs());
  const int n = solver.num_joints();

  // Start: exact SVD, orientation origin and reference start values at the initial q.
  VectorQ q = Eigen::Map<const Eigen::VectorXd>(scenario.initial_q.data(), n);
  VectorX x0;
  solver.Reset(q, true, &x0);
  reference.SetInitialValues(x0);

  TickResult tick = solver.MakeResult();
  ReferenceSample sample;
  const long ticks = scenario.num_ticks();
  const double dt = scenario.timing.period;
  std::vector<RunRecord> records;
  records.reserve(static_cast<std::size_t>(ticks));
  for (long k = 0; k < ticks; ++k) {
    const double t = static_cast<double>(k) * dt;
    reference.Sample(t, &sample);
    solver.Tick(q, sample, &tick);

    RunRecord r;
    r.t = t;
    r.q = q;
    r.x_desired = tick.x_desired;
    r.x_actual = tick.x_actual;
    r.error = tick.error;
    r.sigma_hat = tick.sigma_hat;
    r.sigma_exact = CalcExactSigmaMin(solver.jacobian());
    r.lambda = tick.lambda;
    r.w = tick.w;
    r.status = static_cast<int>(tick.status);
    records.push_back(r);

    q += tick.dq;
    if (progress && (k + 1) % std::lround(1.0 / dt) == 0) progress(t + dt);
  }
  return records;
}

}  // namespace augtask
