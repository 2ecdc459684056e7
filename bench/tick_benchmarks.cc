// The tick (AugmentedTaskSolver::Tick) and its parts alone, all production code. Three ways to
// feed the tick:
//   - static:     the same q and reference sample every tick after one Reset (the issue's
//                 method). Beware: at a fixed J the warm-started σ̂ estimator converges, and its
//                 rotations then take the cheap identity branch, so this is a best case, not the
//                 cost in a run;
//   - moving:     q sweeps slowly (±0.5 mrad) around the near or far configuration;
//   - trajectory: the q and reference sequence of the first second of the puma7_artificial
//                 ideal run, replayed forth and back (what the controller really sees).

#include <string>

#include "bench/tick_bench.h"
#include "core/sigma_estimator.h"
#include "core/wdls.h"

namespace augtask {
namespace bench {
namespace {

void SetTickCounters(benchmark::State& state, const TickResult& r) {
  state.counters["sigma_hat"] = r.sigma_hat;
  state.counters["lambda"] = r.lambda;
  state.counters["status"] = static_cast<double>(static_cast<int>(r.status));
}

void BM_Tick(benchmark::State& state, TickCase* c) {
  for (auto _ : state) {
    c->solver->Tick(c->q, c->sample, &c->result);
    benchmark::DoNotOptimize(c->result.dq.data());
    benchmark::ClobberMemory();
  }
  SetTickCounters(state, c->result);
}

void BM_TickTrajectory(benchmark::State& state, const Trajectory* t, TickCase* c) {
  VectorX x0;
  c->solver->Reset(t->q[0], true, &x0);
  PingPong index(static_cast<int>(t->q.size()));
  for (auto _ : state) {
    const std::size_t k = static_cast<std::size_t>(index.Next());
    c->solver->Tick(t->q[k], t->sample[k], &c->result);
    benchmark::DoNotOptimize(c->result.dq.data());
    benchmark::ClobberMemory();
  }
  state.counters["sigma_min"] = t->min_sigma;
  state.counters["sigma_max"] = t->max_sigma;
}

// Ticks along a slow sweep of q (MakeSweep) with the case's fixed reference sample.
void BM_TickMoving(benchmark::State& state, const std::vector<VectorQ>* qs, TickCase* c) {
  VectorX x0;
  c->solver->Reset((*qs)[0], false, &x0);
  PingPong index(static_cast<int>(qs->size()));
  double limited = 0.0, ticks = 0.0;
  for (auto _ : state) {
    c->solver->Tick((*qs)[static_cast<std::size_t>(index.Next())], c->sample, &c->result);
    benchmark::DoNotOptimize(c->result.dq.data());
    benchmark::ClobberMemory();
    limited += c->result.status == TickStatus::kLimited ? 1.0 : 0.0;
    ticks += 1.0;
  }
  SetTickCounters(state, c->result);
  state.counters["limited_fraction"] = limited / ticks;
}

// Parts of the tick alone (puma7 size), each the solver's own call.

void BM_FkJacobian(benchmark::State& state, TickCase* c) {
  const AugmentedTaskSolver& s = *c->solver;
  Eigen::Isometry3d X_WE;
  Jacobian6 J_WE = Jacobian6::Zero(6, s.num_joints());
  MatrixJ J = MatrixJ::Zero(s.num_rows(), s.num_joints());
  for (auto _ : state) {
    s.chain().CalcPoseAndJacobian(c->q, &X_WE, &J_WE);
    s.task().CalcJacobian(J_WE, &J);
    benchmark::DoNotOptimize(J.data());
    benchmark::DoNotOptimize(X_WE.data());
    benchmark::ClobberMemory();
  }
}

// Task values and errors as the tick computes them: unit quaternions, one matrix → quaternion
// conversion of R_WE.
void BM_TaskError(benchmark::State& state, TickCase* c) {
  const AugmentedTaskSolver& s = *c->solver;
  Eigen::Isometry3d X_WE;
  s.chain().CalcPose(c->q, &X_WE);
  VectorX x = VectorX::Zero(s.num_rows());
  VectorX e = VectorX::Zero(s.num_rows());
  for (auto _ : state) {
    benchmark::DoNotOptimize(X_WE.data());
    const Eigen::Quaterniond q_WE(X_WE.linear());
    s.task().CalcValues(X_WE, q_WE, c->q_W0, c->q, &x);
    s.task().CalcErrors(q_WE, c->q_W0, c->sample.value, x, &e);
    benchmark::DoNotOptimize(e.data());
    benchmark::ClobberMemory();
  }
}

void BM_SigmaUpdateStatic(benchmark::State& state, TickCase* c) {
  const MatrixJ J = c->solver->jacobian();
  SigmaEstimator estimator(static_cast<int>(J.rows()), static_cast<int>(J.cols()), 1);
  estimator.Reset(J);
  double sigma = 0.0;
  for (auto _ : state) {
    sigma = estimator.Update(J);
    benchmark::DoNotOptimize(sigma);
  }
  state.counters["sigma_hat"] = sigma;
}

void BM_SigmaUpdateTrajectory(benchmark::State& state, const Trajectory* t) {
  const std::vector<Eigen::MatrixXd>& Js = t->J;
  SigmaEstimator estimator(static_cast<int>(Js[0].rows()), static_cast<int>(Js[0].cols()), 1);
  estimator.Reset(Js[0]);
  PingPong index(static_cast<int>(Js.size()));
  for (auto _ : state) {
    benchmark::DoNotOptimize(estimator.Update(Js[static_cast<std::size_t>(index.Next())]));
  }
}

void BM_Schedule(benchmark::State& state, double sigma_hat, ScheduleParams params) {
  for (auto _ : state) {
    benchmark::DoNotOptimize(sigma_hat);
    benchmark::DoNotOptimize(CalcSchedule(sigma_hat, params));
  }
}

void BM_WdlsSolve(benchmark::State& state, TickCase* c) {
  const AugmentedTaskSolver& s = *c->solver;
  const MatrixJ J = s.jacobian();
  WdlsSolver wdls(s.num_rows(), s.num_joints());
  const VectorX dx = VectorX::Constant(s.num_rows(), 1e-4);
  const Schedule schedule = CalcSchedule(c->result.sigma_hat, s.params().schedule);
  VectorQ dq = VectorQ::Zero(s.num_joints());
  for (auto _ : state) {
    wdls.Solve(J, s.task().constraint_mask(), dx, schedule.lambda, schedule.w, &dq);
    benchmark::DoNotOptimize(dq.data());
    benchmark::ClobberMemory();
  }
  state.counters["lambda"] = schedule.lambda;
}

}  // namespace

void RegisterTickBenchmarks(Cases* cases) {
  Cases& c = *cases;
  benchmark::RegisterBenchmark("tick/puma7/far", BM_Tick, c.puma_far);
  benchmark::RegisterBenchmark("tick/puma7/near", BM_Tick, c.puma_near);
  benchmark::RegisterBenchmark("tick/puma7/far_centring", BM_Tick, c.puma_far_centring);
  benchmark::RegisterBenchmark("tick/puma7/near_centring", BM_Tick, c.puma_near_centring);
  benchmark::RegisterBenchmark("tick/puma7/trajectory", BM_TickTrajectory, &c.trajectory,
                               c.puma_trajectory);
  benchmark::RegisterBenchmark("tick/puma7/far_moving", BM_TickMoving, &c.sweeps[0],
                               c.puma_far_moving);
  benchmark::RegisterBenchmark("tick/puma7/near_moving", BM_TickMoving, &c.sweeps[1],
                               c.puma_near_moving);
  // Limits on (above) / off / binding every tick: the limit stage's cost, and the same work
  // whatever binds.
  benchmark::RegisterBenchmark("tick/puma7/far/limits_off", BM_Tick, c.puma_far_off);
  benchmark::RegisterBenchmark("tick/puma7/near/limits_off", BM_Tick, c.puma_near_off);
  benchmark::RegisterBenchmark("tick/puma7/far_moving/limits_off", BM_TickMoving, &c.sweeps[0],
                               c.puma_far_moving_off);
  benchmark::RegisterBenchmark("tick/puma7/near_moving/limits_off", BM_TickMoving,
                               &c.sweeps[1], c.puma_near_moving_off);
  benchmark::RegisterBenchmark("tick/puma7/far_moving/limits_binding", BM_TickMoving,
                               &c.sweeps[0], c.puma_far_moving_binding);
  benchmark::RegisterBenchmark("tick/puma7/near_moving/limits_binding", BM_TickMoving,
                               &c.sweeps[1], c.puma_near_moving_binding);
  benchmark::RegisterBenchmark("tick/planar2/far", BM_Tick, c.planar_far);
  benchmark::RegisterBenchmark("tick/planar2/near", BM_Tick, c.planar_near);
  benchmark::RegisterBenchmark("tick/planar2/far_moving", BM_TickMoving, &c.sweeps[2],
                               c.planar_far_moving);
  benchmark::RegisterBenchmark("tick/planar2/near_moving", BM_TickMoving, &c.sweeps[3],
                               c.planar_near_moving);
  for (std::size_t i = 0; i < c.random_static.size(); ++i) {
    const std::string name = "tick/random/n=" + std::to_string(c.random_static[i]->q.size());
    benchmark::RegisterBenchmark(name.c_str(), BM_Tick, c.random_static[i]);
    benchmark::RegisterBenchmark((name + "/moving").c_str(), BM_TickMoving, &c.sweeps[4 + i],
                                 c.random_moving[i]);
  }

  benchmark::RegisterBenchmark("part/fk_jacobian/puma7", BM_FkJacobian, c.puma_far);
  benchmark::RegisterBenchmark("part/task_error/puma7", BM_TaskError, c.puma_far);
  benchmark::RegisterBenchmark("part/sigma_update/puma7/static", BM_SigmaUpdateStatic, c.puma_far);
  benchmark::RegisterBenchmark("part/sigma_update/puma7/trajectory", BM_SigmaUpdateTrajectory,
                               &c.trajectory);
  benchmark::RegisterBenchmark("part/wdls_solve/puma7", BM_WdlsSolve, c.puma_near);
  benchmark::RegisterBenchmark("part/schedule/far", BM_Schedule, c.puma_far->result.sigma_hat,
                               c.puma_far->solver->params().schedule);
  benchmark::RegisterBenchmark("part/schedule/near", BM_Schedule, c.puma_near->result.sigma_hat,
                               c.puma_near->solver->params().schedule);
}

}  // namespace bench
}  // namespace augtask
