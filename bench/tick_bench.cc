// tick_bench: cost of augtask's fixed-time tick (AugmentedTaskSolver::Tick), with two baselines
// measured in the same run:
//   - the same pipeline with Orocos KDL (ChainFkSolverPos_recursive, ChainJntToJacSolver,
//     ChainIkSolverVel_wdls with setLambda, plus Eigen::JacobiSVD of the augmented J for σ), and
//   - the same pipeline with plain dynamic-size Eigen (our FK/Jacobian, JacobiSVD for σ_min, LDLT
//     solve of eq. 12 on Eigen::MatrixXd).
// It also times the parts of the tick alone (FK + Jacobian, task errors, σ̂ update, WDLS solve),
// and the tick for random chains of n = 2, 7 and 14 joints to show how the cost grows.
//
// Usage: tick_bench [Google Benchmark flags]. Unless told otherwise it repeats every benchmark
// 5 times in random order (--benchmark_repetitions=5 --benchmark_enable_random_interleaving=true
// --benchmark_min_warmup_time=0.1); the summary printed at the end uses the median of the
// repetitions (real time) and checks the targets of the issue: puma7 tick median ≤ 1.0 µs, ≥ 8×
// faster than the KDL pipeline, near/far cost ratio ≤ 1.05.
//
// "Near" is a configuration inside the singular region (σ̂ < ε, damping active), "far" a
// well-conditioned one. Three ways to feed the tick:
//   - static:     the same q and reference sample every tick after one Reset (the issue's
//                 method). Beware: at a fixed J the warm-started σ̂ estimator converges, and its
//                 rotations then take the cheap identity branch (SigmaEstimator::Sweep), so this
//                 is a best case, not the cost in a run;
//   - moving:     q sweeps slowly (±0.5 mrad) around the near or far configuration;
//   - trajectory: the q and reference sequence of the first second of the puma7_artificial
//                 ideal run, replayed forth and back (what the controller really sees).
// The section "Experiments" at the end times candidate optimisations of the tick (copies of the
// controller's code with changes, checked against the original). The controller has since
// taken three of them: the compile-time 7×7 WDLS solve (c), quaternion task errors (h), and the
// 7×7 storage of the σ̂ estimator (f) with its cheaper rotation formula, but not (f)'s
// round-robin order: one warm-started round-robin sweep tracks σ_n to ~1e-5 on the unit tests'
// random walk, against ~1e-12 for the cyclic order. Instead the controller runs the cyclic
// (row) order's rotations by anti-diagonal, the same result with 11 dependent steps instead of
// 21 (σ̂ update on the replay 0.80 → 0.61 µs). The copies keep the older code as their base.

#include <benchmark/benchmark.h>
#include <unistd.h>

#include <Eigen/Cholesky>
#include <Eigen/SVD>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolvervel_wdls.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl/frames.hpp>
#include <kdl/jacobian.hpp>
#include <kdl/jntarray.hpp>
#include <limits>
#include <map>
#include <memory>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "bench/message_auth_bench.h"
#include "config/scenario.h"
#include "controller/augmented_task_solver.h"
#include "controller/kinematic_chain.h"
#include "controller/reference.h"
#include "controller/sigma_estimator.h"
#include "controller/task.h"
#include "controller/wdls.h"

namespace augtask {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::string ScenarioPath(const std::string& file) {
  return std::string(AUGTASK_SOURCE_DIR) + "/scenarios/" + file;
}

// Configurations of the issue (rad).
const std::vector<double> kPuma7Near = {0.0, -kPi / 8, 0.0, -3 * kPi / 8, 0.0, 0.0, 0.0};  // q6 = 0
const std::vector<double> kPuma7Far = {0.3, -0.6, 0.2, -1.2, 0.5, 0.8, 0.1};
const std::vector<double> kPlanar2Near = {0.0, 0.001};
const std::vector<double> kPlanar2Far = {0.0, 1.5};

VectorQ ToVectorQ(const std::vector<double>& q) {
  return Eigen::Map<const Eigen::VectorXd>(q.data(), static_cast<Eigen::Index>(q.size()));
}

// ---------------------------------------------------------------------------------------------
// Copies of the tick's task-error code (private in AugmentedTaskSolver), to time it alone and to
// reuse it in the Eigen baseline.

bool IsOrientation(TaskComponent c) {
  return c == TaskComponent::kOrientationX || c == TaskComponent::kOrientationY ||
         c == TaskComponent::kOrientationZ;
}

Eigen::Vector3d LogRotation(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

Eigen::Matrix3d ExpRotation(const Eigen::Vector3d& r) {
  const double angle = r.norm();
  if (angle < 1e-300) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(angle, r / angle).toRotationMatrix();
}

// Task values x and errors e per row, as AugmentedTaskSolver::Tick computed them with 3×3
// matrices and AngleAxis (the base of the variants below; the tick now computes them with
// quaternions, see (h)): position and
// joint rows e = x_d − x; orientation rows x = log(R_WE R_W0ᵀ), e = log(R_WD R_WEᵀ) with
// R_WD = exp(r_d) R_W0.
void CalcTaskValuesAndErrors(const AugmentedTask& task, const Eigen::Isometry3d& X_WE,
                             const Eigen::Matrix3d& R_W0, const Eigen::Ref<const VectorQ>& q,
                             const ReferenceSample& ref, VectorX* x, VectorX* e) {
  Eigen::Vector3d r_W0E = Eigen::Vector3d::Zero();
  if (task.has_orientation_rows()) r_W0E = LogRotation(X_WE.linear() * R_W0.transpose());
  task.CalcValues(X_WE, r_W0E, q, x);
  *e = ref.value - *x;
  if (task.has_orientation_rows()) {
    Eigen::Vector3d r_d = Eigen::Vector3d::Zero();
    for (int i = 0; i < task.num_rows(); ++i) {
      if (IsOrientation(task.row(i).component)) {
        r_d[static_cast<int>(task.row(i).component) - 3] = ref.value[i];
      }
    }
    const Eigen::Vector3d e_R = LogRotation(ExpRotation(r_d) * R_W0 * X_WE.linear().transpose());
    for (int i = 0; i < task.num_rows(); ++i) {
      if (IsOrientation(task.row(i).component)) {
        (*e)[i] = e_R[static_cast<int>(task.row(i).component) - 3];
      }
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Set-up of one tick case: a solver after Reset(q), and a fixed reference sample.

struct TickCase {
  std::unique_ptr<AugmentedTaskSolver> solver;
  VectorQ q;
  ReferenceSample sample;
  TickResult result;
  Eigen::Matrix3d R_W0 = Eigen::Matrix3d::Identity();  // orientation origin set by Reset
};

// Solver of a shipped scenario, reset at q; the reference is the scenario's, started at the task
// values of q (as the ideal run does), sampled at t = 0.
std::unique_ptr<TickCase> MakeScenarioCase(const std::string& file, const std::vector<double>& q) {
  const Scenario scenario = LoadScenario(ScenarioPath(file));
  auto c = std::make_unique<TickCase>();
  c->solver = std::make_unique<AugmentedTaskSolver>(MakeSolver(scenario.solver_setup()));
  if (static_cast<int>(q.size()) != c->solver->num_joints()) {
    throw std::runtime_error(file + ": benchmark configuration has the wrong size");
  }
  c->q = ToVectorQ(q);
  VectorX x0;
  c->solver->Reset(c->q, true, &x0);
  Reference reference(scenario.TrajectorySpecs());
  reference.SetInitialValues(x0);
  reference.Sample(0.0, &c->sample);
  c->result = c->solver->MakeResult();
  Eigen::Isometry3d X_WE;
  c->solver->chain().CalcPose(c->q, &X_WE);
  c->R_W0 = X_WE.linear();
  return c;
}

// URDF text of a random serial chain: n revolute joints with random origins (within 0.3 m,
// any rotation) and random unit axes, then a fixed joint to the tip link "tip_link".
std::string MakeRandomChainUrdf(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::ostringstream s;
  s.precision(17);
  s << "<?xml version=\"1.0\"?>\n<robot name=\"random" << n << "\">\n";
  s << "  <link name=\"base_link\"/>\n";
  std::string parent = "base_link";
  for (int i = 1; i <= n; ++i) {
    const std::string child = "link" + std::to_string(i);
    Eigen::Vector3d axis(normal(rng), normal(rng), normal(rng));
    axis.normalize();
    s << "  <link name=\"" << child << "\"/>\n";
    s << "  <joint name=\"joint" << i << "\" type=\"revolute\">\n";
    s << "    <parent link=\"" << parent << "\"/>\n    <child link=\"" << child << "\"/>\n";
    s << "    <origin xyz=\"" << 0.3 * uniform(rng) << " " << 0.3 * uniform(rng) << " "
      << 0.3 * uniform(rng) << "\" rpy=\"" << kPi * uniform(rng) << " " << kPi * uniform(rng) << " "
      << kPi * uniform(rng) << "\"/>\n";
    s << "    <axis xyz=\"" << axis.x() << " " << axis.y() << " " << axis.z() << "\"/>\n";
    s << "    <limit lower=\"-3.1\" upper=\"3.1\" effort=\"100\" velocity=\"10\"/>\n";
    s << "  </joint>\n";
    parent = child;
  }
  s << "  <link name=\"tip_link\"/>\n";
  s << "  <joint name=\"tip_joint\" type=\"fixed\">\n    <parent link=\"" << parent
    << "\"/>\n    <child link=\"tip_link\"/>\n    <origin xyz=\"0.2 0 0\" rpy=\"0 0 0\"/>\n";
  s << "  </joint>\n</robot>\n";
  return s.str();
}

// A square task on a random n-joint chain: n = 2: x (end effector), y (constraint); n ≥ 6: the
// full pose (end effector) and constraint rows q1..q(n−6). Reset at a random q; the reference is
// the task values there plus 0.01 per row, at rest.
std::unique_ptr<TickCase> MakeRandomCase(int n, unsigned seed) {
  KinematicChain chain = KinematicChain::FromUrdfString(
      MakeRandomChainUrdf(n, seed), "base_link", "tip_link", "random chain n=" + std::to_string(n));
  std::vector<TaskRow> rows;
  if (n == 2) {
    rows.push_back(ParseTaskRow("x", TaskPriority::kEndEffector));
    rows.push_back(ParseTaskRow("y", TaskPriority::kConstraint));
  } else if (n >= 6) {
    for (const char* name : {"x", "y", "z", "rx", "ry", "rz"}) {
      rows.push_back(ParseTaskRow(name, TaskPriority::kEndEffector));
    }
    for (int j = 1; j <= n - 6; ++j) {
      rows.push_back(ParseTaskRow("q" + std::to_string(j), TaskPriority::kConstraint));
    }
  } else {
    throw std::invalid_argument("random chains have n = 2 or n >= 6 joints");
  }
  SolverParams params;
  params.schedule = {0.03, 0.03, 0.1};
  params.gain.assign(rows.size(), 200.0);
  params.period = 0.001;
  params.estimator_sweeps = 1;
  auto c = std::make_unique<TickCase>();
  c->solver = std::make_unique<AugmentedTaskSolver>(std::move(chain),
                                                    AugmentedTask(std::move(rows), n), params);
  std::mt19937 rng(seed + 1000u);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  c->q.resize(n);
  for (int i = 0; i < n; ++i) c->q[i] = uniform(rng);
  VectorX x0;
  c->solver->Reset(c->q, true, &x0);
  c->sample.value = x0.array() + 0.01;
  c->sample.rate.setZero(x0.size());
  c->result = c->solver->MakeResult();
  return c;
}

// q, reference sample and augmented J of every tick of the first `ticks` of a scenario's ideal
// run (q_{k+1} = q_k + δq_k), computed once at set-up.
struct Trajectory {
  std::vector<VectorQ> q;
  std::vector<ReferenceSample> sample;
  std::vector<Eigen::MatrixXd> J;
  double min_sigma = 0.0;  // smallest σ̂ along the way
  double max_sigma = 0.0;
};

Trajectory MakeTrajectory(const std::string& file, int ticks) {
  const Scenario scenario = LoadScenario(ScenarioPath(file));
  AugmentedTaskSolver solver = MakeSolver(scenario.solver_setup());
  Reference reference(scenario.TrajectorySpecs());
  VectorQ q = ToVectorQ(scenario.initial_q);
  VectorX x0;
  solver.Reset(q, true, &x0);
  reference.SetInitialValues(x0);
  TickResult result = solver.MakeResult();
  Trajectory t;
  t.min_sigma = 1e300;
  for (int k = 0; k < ticks; ++k) {
    ReferenceSample sample;
    reference.Sample(k * scenario.solver.period, &sample);
    solver.Tick(q, sample, &result);
    t.q.push_back(q);
    t.sample.push_back(sample);
    t.J.push_back(solver.jacobian());
    t.min_sigma = std::min(t.min_sigma, result.sigma_hat);
    t.max_sigma = std::max(t.max_sigma, result.sigma_hat);
    q += result.dq;
  }
  return t;
}

// Configurations q0 + s·d, d = (1, …, 1)/√n, s from −amplitude to +amplitude in `steps` steps:
// a slow motion that keeps q near q0 (in or out of the singular region) while J changes.
std::vector<VectorQ> MakeSweep(const VectorQ& base, int steps, double amplitude) {
  const VectorQ d = VectorQ::Ones(base.size()) / std::sqrt(static_cast<double>(base.size()));
  std::vector<VectorQ> qs;
  for (int k = 0; k < steps; ++k) {
    const double s = amplitude * (2.0 * k / (steps - 1) - 1.0);
    qs.push_back(base + s * d);
  }
  return qs;
}

// Index walking 0, 1, …, N−1, N−1, N−2, …, 0, 0, 1, … (a continuous replay, no jump).
class PingPong {
 public:
  explicit PingPong(int size) : size_(size) {}
  int Next() {
    const int i = i_;
    i_ += step_;
    if (i_ == size_ || i_ < 0) {
      step_ = -step_;
      i_ += step_;
    }
    return i;
  }

 private:
  int size_;
  int i_ = 0;
  int step_ = 1;
};

// ---------------------------------------------------------------------------------------------
// Benchmarks of the tick.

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
    const int k = index.Next();
    c->solver->Tick(t->q[static_cast<std::size_t>(k)], t->sample[static_cast<std::size_t>(k)],
                    &c->result);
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
  for (auto _ : state) {
    c->solver->Tick((*qs)[static_cast<std::size_t>(index.Next())], c->sample, &c->result);
    benchmark::DoNotOptimize(c->result.dq.data());
    benchmark::ClobberMemory();
  }
  SetTickCounters(state, c->result);
}

// ---------------------------------------------------------------------------------------------
// Parts of the tick alone (puma7 size).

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

void BM_TaskError(benchmark::State& state, TickCase* c) {
  const AugmentedTaskSolver& s = *c->solver;
  Eigen::Isometry3d X_WE;
  s.chain().CalcPose(c->q, &X_WE);
  VectorX x = VectorX::Zero(s.num_rows());
  VectorX e = VectorX::Zero(s.num_rows());
  for (auto _ : state) {
    benchmark::DoNotOptimize(X_WE.data());
    CalcTaskValuesAndErrors(s.task(), X_WE, c->R_W0, c->q, c->sample, &x, &e);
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

// ---------------------------------------------------------------------------------------------
// Baseline 1: the same pipeline with Orocos KDL, puma7 built from its DH table (Fig. 4).
//
// ChainIkSolverVel_wdls solves for a 6-row Cartesian twist only: it cannot take the 7th
// (constraint q3) row nor the weight w. So this baseline solves the 6-row end-effector task with
// KDL's WDLS (its own Householder SVD of the 6×7 J_E, damping setLambda(λ), with its own
// σ-based scaling below eps = ε), and computes σ of the 7×7 augmented J = [J_E; e_3ᵀ] with an
// exact Eigen::JacobiSVD to get λ from eq. (19), as our tick does with σ̂. CartToJnt computes
// the Jacobian again internally (KDL's API has no way to pass it in).

KDL::Chain MakePuma7KdlChain() {
  const double alpha[7] = {kPi / 2, -kPi / 2, kPi / 2, -kPi / 2, kPi / 2, -kPi / 2, 0.0};
  const double d[7] = {0.0, 0.0, 1.0, 0.0, 1.0, 0.0, 0.3};
  KDL::Chain chain;
  for (int i = 0; i < 7; ++i) {
    chain.addSegment(
        KDL::Segment(KDL::Joint(KDL::Joint::RotZ), KDL::Frame::DH(0.0, alpha[i], d[i], 0.0)));
  }
  return chain;
}

struct KdlCase {
  // Constructed in place (the solvers keep a reference to `chain`): use via unique_ptr only.
  KdlCase(const std::vector<double>& q_values, const Scenario& scenario)
      : chain(MakePuma7KdlChain()),
        fk(chain),
        jac_solver(chain),
        ik(chain, scenario.solver.schedule.epsilon),
        q(7),
        qdot(7),
        jac(7),
        J_aug(Eigen::MatrixXd::Zero(7, 7)),
        svd(7, 7),
        params(scenario.solver) {
    for (int i = 0; i < 7; ++i) q(i) = q_values[static_cast<std::size_t>(i)];
    // Reference: hold the pose at q, moving along y at the scenario's triangle rate.
    fk.JntToCart(q, X_desired);
    X_desired.p.y(X_desired.p.y() + 0.01);
    rate = KDL::Twist(KDL::Vector(0.0, 0.6, 0.0), KDL::Vector::Zero());
  }

  // One tick; returns λ.
  double Tick() {
    // Forward kinematics and geometric Jacobian (linear rows first, reference point at E, in W).
    fk.JntToCart(q, X_WE);
    jac_solver.JntToJac(q, jac);
    // Augmented J = [J_E; e_3ᵀ] and its exact σ_min; λ from eq. (19).
    J_aug.topRows<6>() = jac.data;
    J_aug.row(6).setZero();
    J_aug(6, 2) = 1.0;
    svd.compute(J_aug);
    const Schedule schedule = CalcSchedule(svd.singularValues()(6), params.schedule);
    ik.setLambda(schedule.lambda);
    // Closed-loop increment δx = ẋ_d δt + K e δt (pose error as a twist in W) and the solve.
    const KDL::Twist e = KDL::diff(X_WE, X_desired);
    const KDL::Twist dx = rate * params.period + e * (params.gain[0] * params.period);
    ik.CartToJnt(q, dx, qdot);
    return schedule.lambda;
  }

  KDL::Chain chain;
  KDL::ChainFkSolverPos_recursive fk;
  KDL::ChainJntToJacSolver jac_solver;
  KDL::ChainIkSolverVel_wdls ik;
  KDL::JntArray q;
  KDL::JntArray qdot;
  KDL::Jacobian jac;
  KDL::Frame X_WE;
  KDL::Frame X_desired;
  KDL::Twist rate;
  Eigen::MatrixXd J_aug;
  Eigen::JacobiSVD<Eigen::MatrixXd> svd;
  SolverParams params;
};

void BM_KdlPipeline(benchmark::State& state, KdlCase* k) {
  double lambda = 0.0;
  for (auto _ : state) {
    lambda = k->Tick();
    benchmark::DoNotOptimize(k->qdot.data.data());
    benchmark::ClobberMemory();
  }
  state.counters["lambda"] = lambda;
  state.counters["sigma"] = k->svd.singularValues()(6);
}

// KDL pieces alone, to see where the baseline spends its time.
void BM_KdlFk(benchmark::State& state, KdlCase* k) {
  for (auto _ : state) {
    k->fk.JntToCart(k->q, k->X_WE);
    benchmark::DoNotOptimize(&k->X_WE);
    benchmark::ClobberMemory();
  }
}

void BM_KdlJacobian(benchmark::State& state, KdlCase* k) {
  for (auto _ : state) {
    k->jac_solver.JntToJac(k->q, k->jac);
    benchmark::DoNotOptimize(k->jac.data.data());
    benchmark::ClobberMemory();
  }
}

void BM_KdlAugmentedSvd(benchmark::State& state, KdlCase* k) {
  k->jac_solver.JntToJac(k->q, k->jac);
  k->J_aug.topRows<6>() = k->jac.data;
  k->J_aug.row(6).setZero();
  k->J_aug(6, 2) = 1.0;
  for (auto _ : state) {
    k->svd.compute(k->J_aug);
    benchmark::DoNotOptimize(k->svd.singularValues().data());
    benchmark::ClobberMemory();
  }
}

void BM_KdlWdls(benchmark::State& state, KdlCase* k) {
  const KDL::Twist dx(KDL::Vector(1e-4, 1e-4, 1e-4), KDL::Vector(1e-4, 1e-4, 1e-4));
  k->ik.setLambda(0.03);
  for (auto _ : state) {
    k->ik.CartToJnt(k->q, dx, k->qdot);
    benchmark::DoNotOptimize(k->qdot.data.data());
    benchmark::ClobberMemory();
  }
}

// ---------------------------------------------------------------------------------------------
// Baseline 2: our FK/Jacobian and task errors, then dynamic-size Eigen: exact JacobiSVD for σ_min
// and an LDLT solve of eq. (12) on Eigen::MatrixXd (work buffers sized once, at set-up).

struct EigenCase {
  explicit EigenCase(TickCase* c_in)
      : c(c_in),
        n(c_in->solver->num_joints()),
        rows(c_in->solver->num_rows()),
        J_WE(Jacobian6::Zero(6, n)),
        J_bounded(MatrixJ::Zero(rows, n)),
        J(Eigen::MatrixXd::Zero(rows, n)),
        Jw(Eigen::MatrixXd::Zero(rows, n)),
        A(Eigen::MatrixXd::Zero(n, n)),
        b(Eigen::VectorXd::Zero(n)),
        dq(Eigen::VectorXd::Zero(n)),
        dxw(Eigen::VectorXd::Zero(rows)),
        x(VectorX::Zero(rows)),
        e(VectorX::Zero(rows)),
        svd(rows, n),
        ldlt(n) {}

  double Tick() {
    const AugmentedTaskSolver& s = *c->solver;
    const SolverParams& p = s.params();
    // FK, geometric and augmented Jacobian (ours), copied to a dynamic matrix.
    s.chain().CalcPoseAndJacobian(c->q, &X_WE, &J_WE);
    s.task().CalcJacobian(J_WE, &J_bounded);
    J = J_bounded;
    // Task errors and δx = ẋ_d δt + K e δt (K per row, as the tick).
    CalcTaskValuesAndErrors(s.task(), X_WE, c->R_W0, c->q, c->sample, &x, &e);
    // Exact σ_min and the schedules, eqs. (19)–(20).
    svd.compute(J);
    const double sigma = rows < n ? 0.0 : svd.singularValues()(n - 1);
    const Schedule schedule = CalcSchedule(sigma, p.schedule);
    // Eq. (12) by LDLT: A = J̃ᵀJ̃ + λ²I, b = J̃ᵀ W δx, J̃ = W J.
    const VectorX& mask = s.task().constraint_mask();
    for (int r = 0; r < rows; ++r) {
      const double weight = 1.0 + mask[r] * (schedule.w - 1.0);
      const double k = p.gain[static_cast<std::size_t>(r)];
      Jw.row(r) = weight * J.row(r);
      dxw[r] = weight * p.period * (c->sample.rate[r] + k * e[r]);
    }
    A.noalias() = Jw.transpose() * Jw;
    A.diagonal().array() += schedule.lambda * schedule.lambda;
    b.noalias() = Jw.transpose() * dxw;
    ldlt.compute(A);
    dq = b;
    ldlt.solveInPlace(dq);
    return sigma;
  }

  TickCase* c;
  int n;
  int rows;
  Eigen::Isometry3d X_WE;
  Jacobian6 J_WE;
  MatrixJ J_bounded;
  Eigen::MatrixXd J;
  Eigen::MatrixXd Jw;
  Eigen::MatrixXd A;
  Eigen::VectorXd b;
  Eigen::VectorXd dq;
  Eigen::VectorXd dxw;
  VectorX x;
  VectorX e;
  Eigen::JacobiSVD<Eigen::MatrixXd> svd;
  Eigen::LDLT<Eigen::MatrixXd> ldlt;
};

void BM_EigenSvdLdlt(benchmark::State& state, EigenCase* k) {
  double sigma = 0.0;
  for (auto _ : state) {
    sigma = k->Tick();
    benchmark::DoNotOptimize(k->dq.data());
    benchmark::ClobberMemory();
  }
  state.counters["sigma"] = sigma;
}

// =============================================================================================
// Experiments: candidate optimisations of the tick, copied here to measure them. This is NOT the
// controller's code (controller/ is unchanged); each variant is checked against the original in
// CheckExperiments() and its result printed with the summary.

// (a) The σ̂ estimator of controller/sigma_estimator.cc with two changes, each switchable:
//   lazy:        B = J V as a coefficient-based product. Eigen sends a bounded-dynamic product
//                with rows + cols + depth ≥ 20 (7 + 7 + 7 = 21) to its blocked GEMM kernel,
//                whose set-up costs more than the 343 multiply-adds themselves.
//   round_robin: the n(n−1)/2 rotations of a sweep in round-robin ("parallel", Brent–Luk)
//                order: ⌊n/2⌋ rotations per round on disjoint column pairs, their angles
//                computed first, then applied. In the cyclic order (0,1), (0,2), … each angle
//                needs the columns the previous rotation wrote, so the two square roots and
//                two divisions of every angle form one long latency chain; in a round they
//                are independent and overlap. σ̂ then comes from squared norms (one root).
// Same fixed work (a sweep is still every pair once), same identity rotation rule.
class SigmaEstimatorVariant {
 public:
  SigmaEstimatorVariant(int rows, int cols, bool lazy, bool round_robin)
      : rows_(rows), cols_(cols), lazy_(lazy) {
    V_.setIdentity(cols, cols);
    B_.setZero(rows, cols);
    if (!round_robin) {
      for (int i = 0; i < cols - 1; ++i) {
        for (int j = i + 1; j < cols; ++j) {
          pairs_[static_cast<std::size_t>(num_pairs_++)] = {i, j};
          round_end_[static_cast<std::size_t>(num_rounds_++)] = num_pairs_;
        }
      }
    } else {
      // Circle method on m = n rounded up to even players; player m−1 ≥ n is a bye.
      const int m = cols + cols % 2;
      std::array<int, kMaxJoints> p{};
      for (int i = 0; i < m; ++i) p[static_cast<std::size_t>(i)] = i;
      for (int r = 0; r < m - 1; ++r) {
        for (int k = 0; k < m / 2; ++k) {
          const int a = p[static_cast<std::size_t>(k)];
          const int b = p[static_cast<std::size_t>(m - 1 - k)];
          if (a < cols && b < cols) {
            pairs_[static_cast<std::size_t>(num_pairs_++)] = {std::min(a, b), std::max(a, b)};
          }
        }
        round_end_[static_cast<std::size_t>(num_rounds_++)] = num_pairs_;
        std::rotate(p.begin() + 1, p.begin() + m - 1, p.begin() + m);
      }
    }
  }

  double Reset(const Eigen::Ref<const MatrixJ>& J) {
    Eigen::JacobiSVD<MatrixJ> svd(J, Eigen::ComputeFullV);
    V_ = svd.matrixV();
    B_.noalias() = J * V_;
    return rows_ < cols_ ? 0.0 : svd.singularValues()(cols_ - 1);
  }

  double Update(const Eigen::Ref<const MatrixJ>& J) noexcept {
    if (lazy_) {
      B_.noalias() = J.lazyProduct(V_);
    } else {
      B_.noalias() = J * V_;
    }
    constexpr double kEps2 =
        std::numeric_limits<double>::epsilon() * std::numeric_limits<double>::epsilon();
    int begin = 0;
    for (int r = 0; r < num_rounds_; ++r) {
      const int end = round_end_[static_cast<std::size_t>(r)];
      // Angles of the round's rotations (independent of each other).
      std::array<double, kMaxJoints / 2> cs{};
      std::array<double, kMaxJoints / 2> sn{};
      for (int k = begin; k < end; ++k) {
        const auto [i, j] = pairs_[static_cast<std::size_t>(k)];
        const double alpha = B_.col(i).squaredNorm();
        const double beta = B_.col(j).squaredNorm();
        const double gamma = B_.col(i).dot(B_.col(j));
        double c = 1.0;
        double s = 0.0;
        if (gamma * gamma > kEps2 * alpha * beta && gamma != 0.0) {
          const double zeta = (beta - alpha) / (2.0 * gamma);
          const double t =
              std::copysign(1.0, zeta) / (std::abs(zeta) + std::sqrt(1.0 + zeta * zeta));
          c = 1.0 / std::sqrt(1.0 + t * t);
          s = c * t;
        }
        cs[static_cast<std::size_t>(k - begin)] = c;
        sn[static_cast<std::size_t>(k - begin)] = s;
      }
      // Apply them to the columns of B and V.
      for (int k = begin; k < end; ++k) {
        const auto [i, j] = pairs_[static_cast<std::size_t>(k)];
        const double c = cs[static_cast<std::size_t>(k - begin)];
        const double s = sn[static_cast<std::size_t>(k - begin)];
        RotateColumns(B_, i, j, c, s);
        RotateColumns(V_, i, j, c, s);
      }
      begin = end;
    }
    // σ̂² = min ‖J v_i‖² / ‖v_i‖²; renormalise V (and B) to unit columns.
    double ratio2 = std::numeric_limits<double>::infinity();
    for (int i = 0; i < cols_; ++i) {
      const double v2 = V_.col(i).squaredNorm();
      ratio2 = std::min(ratio2, B_.col(i).squaredNorm() / v2);
      const double inv = 1.0 / std::sqrt(v2);
      V_.col(i) *= inv;
      B_.col(i) *= inv;
    }
    return std::sqrt(ratio2);
  }

 private:
  int rows_;
  int cols_;
  bool lazy_;
  MatrixQ V_;
  MatrixJ B_;
  std::array<std::array<int, 2>, kMaxJoints*(kMaxJoints - 1) / 2> pairs_{};
  std::array<int, kMaxJoints * kMaxJoints> round_end_{};
  int num_pairs_ = 0;
  int num_rounds_ = 0;
};

// (b) WdlsSolver::Solve of controller/wdls.cc with A = J̃ᵀJ̃ as a coefficient-based product
// (same reason as in (a)); everything else unchanged.
class WdlsVariant {
 public:
  WdlsVariant(int rows, int cols) : rows_(rows), cols_(cols), llt_(cols) {
    Jw_.setZero(rows, cols);
    dxw_.setZero(rows);
    A_.setZero(cols, cols);
    b_.setZero(cols);
  }

  bool Solve(const Eigen::Ref<const MatrixJ>& J, const Eigen::Ref<const VectorX>& is_constraint,
             const Eigen::Ref<const VectorX>& dx, double lambda, double w, VectorQ* dq) noexcept {
    for (int r = 0; r < rows_; ++r) {
      const double weight = 1.0 + is_constraint[r] * (w - 1.0);
      Jw_.row(r) = weight * J.row(r);
      dxw_[r] = weight * dx[r];
    }
    A_.noalias() = Jw_.transpose().lazyProduct(Jw_);
    A_.diagonal().array() += lambda * lambda;
    b_.noalias() = Jw_.transpose().lazyProduct(dxw_);
    llt_.compute(A_);
    if (llt_.info() != Eigen::Success) {
      dq->setZero(cols_);
      return false;
    }
    *dq = b_;
    llt_.solveInPlace(*dq);
    if (!dq->allFinite()) {
      dq->setZero(cols_);
      return false;
    }
    return true;
  }

 private:
  int rows_;
  int cols_;
  MatrixJ Jw_;
  VectorX dxw_;
  MatrixQ A_;
  VectorQ b_;
  Eigen::LLT<MatrixQ> llt_;
};

// (c) The same solve with compile-time 7×7 sizes (fully unrolled; a solver templated on n, or
// dispatching on n at construction, would get this).
class Wdls7 {
 public:
  using Matrix7d = Eigen::Matrix<double, 7, 7>;
  using Vector7d = Eigen::Matrix<double, 7, 1>;
  bool Solve(const Matrix7d& J, const Vector7d& is_constraint, const Vector7d& dx, double lambda,
             double w, Vector7d* dq) noexcept {
    const Vector7d weight = Vector7d::Ones() + is_constraint * (w - 1.0);
    Jw_ = weight.asDiagonal() * J;
    const Vector7d dxw = weight.cwiseProduct(dx);
    A_.noalias() = Jw_.transpose() * Jw_;
    A_.diagonal().array() += lambda * lambda;
    llt_.compute(A_);
    if (llt_.info() != Eigen::Success) {
      dq->setZero();
      return false;
    }
    dq->noalias() = Jw_.transpose() * dxw;
    llt_.solveInPlace(*dq);
    return dq->allFinite();
  }

 private:
  Matrix7d Jw_;
  Matrix7d A_;
  Eigen::LLT<Matrix7d> llt_;
};

// (d) FK and geometric Jacobian for chains whose joints all turn about their own frame's z axis
// (puma7 from its DH table; any URDF chain can be brought to this form at load time by folding
// a constant rotation R_a with R_a e_z = axis into the joint's origin and R_aᵀ into the next
// origin). Rotating R_WL by Rz(q) touches two columns, R ← [c r₀ + s r₁, c r₁ − s r₀, r₂]:
// 12 multiply-adds instead of building an AngleAxis matrix (Rodrigues) and a 3×3 product.
class ZAxisChain {
 public:
  ZAxisChain(std::vector<Eigen::Isometry3d> X_PJ, const Eigen::Isometry3d& X_LE)
      : n_(static_cast<int>(X_PJ.size())), X_LE_(X_LE) {
    for (int i = 0; i < n_; ++i)
      X_PJ_[static_cast<std::size_t>(i)] = X_PJ[static_cast<std::size_t>(i)];
  }

  void CalcPoseAndJacobian(const Eigen::Ref<const VectorQ>& q, Eigen::Isometry3d* X_WE,
                           Jacobian6* J_WE) const noexcept {
    std::array<Eigen::Vector3d, kMaxJoints> z_W;
    std::array<Eigen::Vector3d, kMaxJoints> p_WJ;
    Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    for (int i = 0; i < n_; ++i) {
      const Eigen::Isometry3d& X = X_PJ_[static_cast<std::size_t>(i)];
      p += R * X.translation();
      R = R * X.linear();
      z_W[static_cast<std::size_t>(i)] = R.col(2);
      p_WJ[static_cast<std::size_t>(i)] = p;
      const double c = std::cos(q[i]);
      const double s = std::sin(q[i]);
      const Eigen::Vector3d r0 = R.col(0);
      R.col(0) = c * r0 + s * R.col(1);
      R.col(1) = c * R.col(1) - s * r0;
    }
    X_WE->linear() = R * X_LE_.linear();
    X_WE->translation() = p + R * X_LE_.translation();
    X_WE->makeAffine();
    const Eigen::Vector3d p_WE = X_WE->translation();
    for (int i = 0; i < n_; ++i) {
      const Eigen::Vector3d& z = z_W[static_cast<std::size_t>(i)];
      J_WE->col(i).head<3>() = z.cross(p_WE - p_WJ[static_cast<std::size_t>(i)]);
      J_WE->col(i).tail<3>() = z;
    }
  }

 private:
  int n_;
  std::array<Eigen::Isometry3d, kMaxJoints> X_PJ_{};
  Eigen::Isometry3d X_LE_;
};

// puma7 from its DH table (as models/puma7.urdf): joint i's origin is the rest of DH step i−1,
// Tz(d) Rx(α); the tip adds Tz(d₇).
ZAxisChain MakePuma7ZAxisChain() {
  const double alpha[7] = {kPi / 2, -kPi / 2, kPi / 2, -kPi / 2, kPi / 2, -kPi / 2, 0.0};
  const double d[7] = {0.0, 0.0, 1.0, 0.0, 1.0, 0.0, 0.3};
  const auto step = [&](int i) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.translation() = Eigen::Vector3d(0.0, 0.0, d[i]);
    X.linear() = Eigen::AngleAxisd(alpha[i], Eigen::Vector3d::UnitX()).toRotationMatrix();
    return X;
  };
  std::vector<Eigen::Isometry3d> X_PJ;
  X_PJ.push_back(Eigen::Isometry3d::Identity());
  for (int i = 0; i < 6; ++i) X_PJ.push_back(step(i));
  return ZAxisChain(X_PJ, step(6));
}

// (e) The whole puma7 tick with (a) lazy + round-robin, (b) and (d): the same steps, outputs and
// bounded-dynamic types as AugmentedTaskSolver::Tick (a drop-in for the controller's code).
class TickVariant {
 public:
  explicit TickVariant(const AugmentedTaskSolver& original)
      : chain_(MakePuma7ZAxisChain()),
        task_(original.task()),
        params_(original.params()),
        estimator_(original.num_rows(), original.num_joints(), true, true),
        wdls_(original.num_rows(), original.num_joints()) {
    J_WE_.setZero(6, original.num_joints());
    J_.setZero(original.num_rows(), original.num_joints());
    dx_.setZero(original.num_rows());
    gain_ = Eigen::Map<const Eigen::VectorXd>(params_.gain.data(),
                                              static_cast<Eigen::Index>(params_.gain.size()));
  }

  void Reset(const Eigen::Ref<const VectorQ>& q) {
    Eigen::Isometry3d X_WE;
    chain_.CalcPoseAndJacobian(q, &X_WE, &J_WE_);
    R_W0_ = X_WE.linear();
    task_.CalcJacobian(J_WE_, &J_);
    estimator_.Reset(J_);
  }

  TickStatus Tick(const Eigen::Ref<const VectorQ>& q, const ReferenceSample& ref,
                  TickResult* out) noexcept {
    if (!q.allFinite() || !ref.value.allFinite() || !ref.rate.allFinite()) {
      out->dq.setZero();
      out->status = TickStatus::kFailed;
      return out->status;
    }
    Eigen::Isometry3d X_WE;
    chain_.CalcPoseAndJacobian(q, &X_WE, &J_WE_);
    task_.CalcJacobian(J_WE_, &J_);
    out->x_desired = ref.value;
    CalcTaskValuesAndErrors(task_, X_WE, R_W0_, q, ref, &out->x_actual, &out->error);
    dx_ = params_.period * (ref.rate + gain_.cwiseProduct(out->error));
    out->sigma_hat = estimator_.Update(J_);
    const Schedule schedule = CalcSchedule(out->sigma_hat, params_.schedule);
    out->lambda = schedule.lambda;
    out->w = schedule.w;
    if (!wdls_.Solve(J_, task_.constraint_mask(), dx_, schedule.lambda, schedule.w, &out->dq)) {
      out->status = TickStatus::kFailed;
      return out->status;
    }
    out->status = schedule.lambda > 0.0 ? TickStatus::kDegraded : TickStatus::kOk;
    return out->status;
  }

 private:
  ZAxisChain chain_;
  AugmentedTask task_;
  SolverParams params_;
  SigmaEstimatorVariant estimator_;
  WdlsVariant wdls_;
  Eigen::Matrix3d R_W0_ = Eigen::Matrix3d::Identity();
  Jacobian6 J_WE_;
  MatrixJ J_;
  VectorX gain_;
  VectorX dx_;
};

// (f) The σ̂ estimator with compile-time sizes R×N (what a solver templated on the size, or
// dispatching to a 7×7 instance at construction, would run): unrolled column operations, lazy
// product, round-robin order, σ̂ from squared norms.
template <int R, int N>
class FixedSigmaEstimator {
 public:
  using MatJ = Eigen::Matrix<double, R, N>;
  using MatV = Eigen::Matrix<double, N, N>;

  FixedSigmaEstimator() {
    V_.setIdentity();
    B_.setZero();
    constexpr int m = N + N % 2;
    std::array<int, m> p{};
    for (int i = 0; i < m; ++i) p[static_cast<std::size_t>(i)] = i;
    int k_pair = 0;
    for (int r = 0; r < m - 1; ++r) {
      for (int k = 0; k < m / 2; ++k) {
        const int a = p[static_cast<std::size_t>(k)];
        const int b = p[static_cast<std::size_t>(m - 1 - k)];
        if (a < N && b < N)
          pairs_[static_cast<std::size_t>(k_pair++)] = {std::min(a, b), std::max(a, b)};
      }
      round_end_[static_cast<std::size_t>(r)] = k_pair;
      std::rotate(p.begin() + 1, p.begin() + m - 1, p.begin() + m);
    }
  }

  double Reset(const MatJ& J) {
    Eigen::JacobiSVD<MatJ> svd(J, Eigen::ComputeFullV);
    V_ = svd.matrixV();
    B_.noalias() = J * V_;
    return svd.singularValues()(N - 1);
  }

  double Update(const MatJ& J) noexcept {
    B_.noalias() = J.lazyProduct(V_);
    constexpr double kEps2 =
        std::numeric_limits<double>::epsilon() * std::numeric_limits<double>::epsilon();
    constexpr int m = N + N % 2;
    int begin = 0;
    for (int r = 0; r < m - 1; ++r) {
      const int end = round_end_[static_cast<std::size_t>(r)];
      std::array<double, m / 2> cs{};
      std::array<double, m / 2> sn{};
      for (int k = begin; k < end; ++k) {
        const auto [i, j] = pairs_[static_cast<std::size_t>(k)];
        const double alpha = B_.col(i).squaredNorm();
        const double beta = B_.col(j).squaredNorm();
        const double gamma = B_.col(i).dot(B_.col(j));
        double c = 1.0;
        double s = 0.0;
        if (gamma * gamma > kEps2 * alpha * beta && gamma != 0.0) {
          // The same angle as SigmaEstimator (t = sign(ζ)/(|ζ| + √(1+ζ²)), ζ = τ/g) written
          // with τ = β − α, g = 2γ, u = |τ| + √(τ² + g²): c = u/h, s = sign(τ) g/h,
          // h = √(u² + g²). Two roots and one division in a chain instead of two of each.
          const double tau = beta - alpha;
          const double g = 2.0 * gamma;
          const double u = std::abs(tau) + std::sqrt(tau * tau + g * g);
          const double inv_h = 1.0 / std::sqrt(u * u + g * g);
          c = u * inv_h;
          s = std::copysign(1.0, tau) * g * inv_h;
        }
        cs[static_cast<std::size_t>(k - begin)] = c;
        sn[static_cast<std::size_t>(k - begin)] = s;
      }
      for (int k = begin; k < end; ++k) {
        const auto [i, j] = pairs_[static_cast<std::size_t>(k)];
        const double c = cs[static_cast<std::size_t>(k - begin)];
        const double s = sn[static_cast<std::size_t>(k - begin)];
        const Eigen::Matrix<double, R, 1> bi = B_.col(i);
        B_.col(i) = c * bi - s * B_.col(j);
        B_.col(j) = s * bi + c * B_.col(j);
        const Eigen::Matrix<double, N, 1> vi = V_.col(i);
        V_.col(i) = c * vi - s * V_.col(j);
        V_.col(j) = s * vi + c * V_.col(j);
      }
      begin = end;
    }
    const Eigen::Matrix<double, 1, N> v2 = V_.colwise().squaredNorm();
    const Eigen::Matrix<double, 1, N> b2 = B_.colwise().squaredNorm();
    const double ratio2 = b2.cwiseQuotient(v2).minCoeff();
    const Eigen::Matrix<double, 1, N> inv = v2.cwiseSqrt().cwiseInverse();
    V_ = V_ * inv.asDiagonal();
    B_ = B_ * inv.asDiagonal();
    return std::sqrt(ratio2);
  }

 private:
  MatV V_;
  MatJ B_;
  std::array<std::array<int, 2>, N*(N - 1) / 2> pairs_{};
  std::array<int, N + N % 2> round_end_{};
};

// (h) Task values and errors with unit quaternions instead of 3×3 matrices and AngleAxis
// conversions: what the tick does since 2026-12-12, so this calls the controller's own
// AugmentedTask::CalcValues / CalcErrors (one matrix→quaternion conversion of R_WE per tick).
void CalcTaskValuesAndErrorsQuaternion(const AugmentedTask& task, const Eigen::Isometry3d& X_WE,
                                       const Eigen::Quaterniond& q_W0,
                                       const Eigen::Ref<const VectorQ>& q,
                                       const ReferenceSample& ref, VectorX* x, VectorX* e) {
  const Eigen::Quaterniond q_WE(X_WE.linear());
  task.CalcValues(X_WE, q_WE, q_W0, q, x);
  task.CalcErrors(q_WE, q_W0, ref.value, *x, e);
}

// (g) The whole puma7 tick with compile-time 7×7 sizes: (d) z-axis FK, (f) estimator, (c) solve;
// with kQuaternionErrors also (h).
template <bool kQuaternionErrors>
class Tick7VariantT {
 public:
  using Matrix7d = Eigen::Matrix<double, 7, 7>;
  using Vector7d = Eigen::Matrix<double, 7, 1>;

  explicit Tick7VariantT(const AugmentedTaskSolver& original)
      : chain_(MakePuma7ZAxisChain()), task_(original.task()), params_(original.params()) {
    J_WE_.setZero(6, 7);
    for (int i = 0; i < 7; ++i) {
      gain_[i] = params_.gain[static_cast<std::size_t>(i)];
      mask_[i] = task_.constraint_mask()[i];
    }
  }

  void Reset(const Eigen::Ref<const VectorQ>& q) {
    Eigen::Isometry3d X_WE;
    chain_.CalcPoseAndJacobian(q, &X_WE, &J_WE_);
    R_W0_ = X_WE.linear();
    q_W0_ = Eigen::Quaterniond(R_W0_);
    BuildJ();
    estimator_.Reset(J_);
  }

  TickStatus Tick(const Eigen::Ref<const VectorQ>& q, const ReferenceSample& ref,
                  TickResult* out) noexcept {
    if (!q.allFinite() || !ref.value.allFinite() || !ref.rate.allFinite()) {
      out->dq.setZero();
      out->status = TickStatus::kFailed;
      return out->status;
    }
    Eigen::Isometry3d X_WE;
    chain_.CalcPoseAndJacobian(q, &X_WE, &J_WE_);
    BuildJ();
    out->x_desired = ref.value;
    if constexpr (kQuaternionErrors) {
      CalcTaskValuesAndErrorsQuaternion(task_, X_WE, q_W0_, q, ref, &out->x_actual, &out->error);
    } else {
      CalcTaskValuesAndErrors(task_, X_WE, R_W0_, q, ref, &out->x_actual, &out->error);
    }
    const Vector7d dx =
        params_.period * (Vector7d(ref.rate) + gain_.cwiseProduct(Vector7d(out->error)));
    out->sigma_hat = estimator_.Update(J_);
    const Schedule schedule = CalcSchedule(out->sigma_hat, params_.schedule);
    out->lambda = schedule.lambda;
    out->w = schedule.w;
    Vector7d dq;
    if (!wdls_.Solve(J_, mask_, dx, schedule.lambda, schedule.w, &dq)) {
      out->dq.setZero();
      out->status = TickStatus::kFailed;
      return out->status;
    }
    out->dq = dq;
    out->status = schedule.lambda > 0.0 ? TickStatus::kDegraded : TickStatus::kOk;
    return out->status;
  }

 private:
  // J = [J_WE (x y z rx ry rz); e₃ᵀ (q3)], the puma7_artificial task.
  void BuildJ() {
    J_.topRows<6>() = J_WE_;
    J_.row(6).setZero();
    J_(6, 2) = 1.0;
  }

  ZAxisChain chain_;
  AugmentedTask task_;
  SolverParams params_;
  FixedSigmaEstimator<7, 7> estimator_;
  Wdls7 wdls_;
  Eigen::Matrix3d R_W0_ = Eigen::Matrix3d::Identity();
  Eigen::Quaterniond q_W0_ = Eigen::Quaterniond::Identity();
  Jacobian6 J_WE_;
  Matrix7d J_;
  Vector7d gain_;
  Vector7d mask_;
};

using Tick7Variant = Tick7VariantT<false>;
using Tick7QuaternionVariant = Tick7VariantT<true>;

void BM_FixedSigmaTrajectory(benchmark::State& state, const Trajectory* t) {
  std::vector<Eigen::Matrix<double, 7, 7>> Js(t->J.begin(), t->J.end());
  FixedSigmaEstimator<7, 7> estimator;
  estimator.Reset(Js[0]);
  PingPong index(static_cast<int>(Js.size()));
  for (auto _ : state) {
    benchmark::DoNotOptimize(estimator.Update(Js[static_cast<std::size_t>(index.Next())]));
  }
}

// Benchmarks of the experiments.

void BM_SinCos7(benchmark::State& state, TickCase* c) {
  std::array<double, 7> s{};
  std::array<double, 7> co{};
  for (auto _ : state) {
    benchmark::DoNotOptimize(c->q.data());
    for (int i = 0; i < 7; ++i) {
      s[static_cast<std::size_t>(i)] = std::sin(c->q[i]);
      co[static_cast<std::size_t>(i)] = std::cos(c->q[i]);
    }
    benchmark::DoNotOptimize(s.data());
    benchmark::DoNotOptimize(co.data());
    benchmark::ClobberMemory();
  }
}

void BM_ZAxisFkJacobian(benchmark::State& state, TickCase* c) {
  const ZAxisChain chain = MakePuma7ZAxisChain();
  const AugmentedTaskSolver& s = *c->solver;
  Eigen::Isometry3d X_WE;
  Jacobian6 J_WE = Jacobian6::Zero(6, 7);
  MatrixJ J = MatrixJ::Zero(s.num_rows(), 7);
  for (auto _ : state) {
    chain.CalcPoseAndJacobian(c->q, &X_WE, &J_WE);
    s.task().CalcJacobian(J_WE, &J);
    benchmark::DoNotOptimize(J.data());
    benchmark::DoNotOptimize(X_WE.data());
    benchmark::ClobberMemory();
  }
}

void BM_SigmaVariantTrajectory(benchmark::State& state, const Trajectory* t, bool lazy,
                               bool round_robin) {
  const std::vector<Eigen::MatrixXd>& Js = t->J;
  SigmaEstimatorVariant estimator(static_cast<int>(Js[0].rows()), static_cast<int>(Js[0].cols()),
                                  lazy, round_robin);
  estimator.Reset(Js[0]);
  PingPong index(static_cast<int>(Js.size()));
  for (auto _ : state) {
    benchmark::DoNotOptimize(estimator.Update(Js[static_cast<std::size_t>(index.Next())]));
  }
}

void BM_WdlsVariant(benchmark::State& state, TickCase* c) {
  const AugmentedTaskSolver& s = *c->solver;
  const MatrixJ J = s.jacobian();
  WdlsVariant wdls(s.num_rows(), s.num_joints());
  const VectorX dx = VectorX::Constant(s.num_rows(), 1e-4);
  const Schedule schedule = CalcSchedule(c->result.sigma_hat, s.params().schedule);
  VectorQ dq = VectorQ::Zero(s.num_joints());
  for (auto _ : state) {
    wdls.Solve(J, s.task().constraint_mask(), dx, schedule.lambda, schedule.w, &dq);
    benchmark::DoNotOptimize(dq.data());
    benchmark::ClobberMemory();
  }
}

void BM_Wdls7(benchmark::State& state, TickCase* c) {
  const AugmentedTaskSolver& s = *c->solver;
  const Wdls7::Matrix7d J = s.jacobian();
  const Wdls7::Vector7d mask = s.task().constraint_mask();
  const Wdls7::Vector7d dx = Wdls7::Vector7d::Constant(1e-4);
  const Schedule schedule = CalcSchedule(c->result.sigma_hat, s.params().schedule);
  Wdls7 wdls;
  Wdls7::Vector7d dq;
  for (auto _ : state) {
    wdls.Solve(J, mask, dx, schedule.lambda, schedule.w, &dq);
    benchmark::DoNotOptimize(dq.data());
    benchmark::ClobberMemory();
  }
}

void BM_TaskErrorQuaternion(benchmark::State& state, TickCase* c) {
  const AugmentedTaskSolver& s = *c->solver;
  Eigen::Isometry3d X_WE;
  s.chain().CalcPose(c->q, &X_WE);
  const Eigen::Quaterniond q_W0(c->R_W0);
  VectorX x = VectorX::Zero(s.num_rows());
  VectorX e = VectorX::Zero(s.num_rows());
  for (auto _ : state) {
    benchmark::DoNotOptimize(X_WE.data());
    CalcTaskValuesAndErrorsQuaternion(s.task(), X_WE, q_W0, c->q, c->sample, &x, &e);
    benchmark::DoNotOptimize(e.data());
    benchmark::ClobberMemory();
  }
}

// A tick variant at the case's static q and fixed sample, as BM_Tick.
template <class Variant>
void BM_VariantStatic(benchmark::State& state, TickCase* c) {
  Variant variant(*c->solver);
  variant.Reset(c->q);
  TickResult result = c->solver->MakeResult();
  for (auto _ : state) {
    variant.Tick(c->q, c->sample, &result);
    benchmark::DoNotOptimize(result.dq.data());
    benchmark::ClobberMemory();
  }
}

// A tick variant along the replayed run, as BM_TickTrajectory.
template <class Variant>
void BM_VariantTrajectory(benchmark::State& state, const Trajectory* t, TickCase* c) {
  Variant variant(*c->solver);
  variant.Reset(t->q[0]);
  TickResult result = c->solver->MakeResult();
  PingPong index(static_cast<int>(t->q.size()));
  for (auto _ : state) {
    const std::size_t k = static_cast<std::size_t>(index.Next());
    variant.Tick(t->q[k], t->sample[k], &result);
    benchmark::DoNotOptimize(result.dq.data());
    benchmark::ClobberMemory();
  }
}

// Checks of the experiments against the original code along the trajectory, for the summary.
struct ExperimentChecks {
  double fk_max_error = 0.0;          // ZAxisChain vs KinematicChain, pose and J (max abs)
  double sigma_orig_max_error = 0.0;  // max (σ̂ − σ) / max(σ, ε) of SigmaEstimator
  double sigma_rr_max_error = 0.0;    // the same for the lazy + round-robin variant
  double wdls_max_error = 0.0;        // WdlsVariant and Wdls7 vs WdlsSolver, max |Δδq| / |δq|
  double tick_max_error = 0.0;        // TickVariant vs AugmentedTaskSolver, max |Δδq| / max |δq|
  double sigma_fixed_max_error = 0.0;  // as sigma_rr_max_error for FixedSigmaEstimator<7, 7>
  double tick7_max_error = 0.0;        // as tick_max_error for Tick7Variant
  double tick7q_max_error = 0.0;       // as tick_max_error for Tick7QuaternionVariant
  double task_error_max_diff = 0.0;    // (h) vs the tick's task values and errors (max abs)
  double kdl_max_error = 0.0;          // KDL chain vs KinematicChain, pose and J_WE (max abs)
};

ExperimentChecks CheckExperiments(const Trajectory& t, const AugmentedTaskSolver& puma) {
  ExperimentChecks out;
  const ZAxisChain zchain = MakePuma7ZAxisChain();
  const double eps = puma.params().schedule.epsilon;
  SigmaEstimator original(puma.num_rows(), puma.num_joints(), 1);
  SigmaEstimatorVariant variant(puma.num_rows(), puma.num_joints(), true, true);
  original.Reset(t.J[0]);
  variant.Reset(t.J[0]);
  WdlsSolver wdls(puma.num_rows(), puma.num_joints());
  WdlsVariant wdls_lazy(puma.num_rows(), puma.num_joints());
  Wdls7 wdls7;
  AugmentedTaskSolver reference_solver = puma;
  TickVariant tick_variant(puma);
  Tick7Variant tick7_variant(puma);
  Tick7QuaternionVariant tick7q_variant(puma);
  FixedSigmaEstimator<7, 7> fixed_estimator;
  fixed_estimator.Reset(t.J[0]);
  VectorX x0;
  reference_solver.Reset(t.q[0], true, &x0);
  tick_variant.Reset(t.q[0]);
  tick7_variant.Reset(t.q[0]);
  tick7q_variant.Reset(t.q[0]);
  TickResult r_ref = reference_solver.MakeResult();
  TickResult r_var = reference_solver.MakeResult();
  TickResult r_var7 = reference_solver.MakeResult();
  TickResult r_var7q = reference_solver.MakeResult();
  double dq7q_diff = 0.0;
  double dq_scale = 0.0;
  double dq_diff = 0.0;
  double dq7_diff = 0.0;
  for (std::size_t k = 0; k < t.q.size(); ++k) {
    // FK and Jacobian.
    Eigen::Isometry3d X_a;
    Eigen::Isometry3d X_b;
    Jacobian6 J_a = Jacobian6::Zero(6, 7);
    Jacobian6 J_b = Jacobian6::Zero(6, 7);
    puma.chain().CalcPoseAndJacobian(t.q[k], &X_a, &J_a);
    zchain.CalcPoseAndJacobian(t.q[k], &X_b, &J_b);
    out.fk_max_error =
        std::max({out.fk_max_error, (X_a.matrix() - X_b.matrix()).cwiseAbs().maxCoeff(),
                  (J_a - J_b).cwiseAbs().maxCoeff()});
    // σ̂ against the exact σ_n.
    const double exact = CalcExactSigmaMin(t.J[k]);
    const double scale = std::max(exact, eps);
    out.sigma_orig_max_error =
        std::max(out.sigma_orig_max_error, std::abs(original.Update(t.J[k]) - exact) / scale);
    out.sigma_rr_max_error =
        std::max(out.sigma_rr_max_error, std::abs(variant.Update(t.J[k]) - exact) / scale);
    out.sigma_fixed_max_error =
        std::max(out.sigma_fixed_max_error,
                 std::abs(fixed_estimator.Update(Wdls7::Matrix7d(t.J[k])) - exact) / scale);
    // WDLS solves on the same input.
    const MatrixJ J = t.J[k];
    const VectorX dx = VectorX::Constant(7, 1e-3);
    const Schedule sch = CalcSchedule(exact, puma.params().schedule);
    VectorQ dq0;
    VectorQ dq1;
    Wdls7::Vector7d dq2;
    wdls.Solve(J, puma.task().constraint_mask(), dx, sch.lambda, sch.w, &dq0);
    wdls_lazy.Solve(J, puma.task().constraint_mask(), dx, sch.lambda, sch.w, &dq1);
    wdls7.Solve(Wdls7::Matrix7d(J), Wdls7::Vector7d(puma.task().constraint_mask()),
                Wdls7::Vector7d(dx), sch.lambda, sch.w, &dq2);
    const double norm0 = std::max(dq0.norm(), 1e-300);
    out.wdls_max_error =
        std::max({out.wdls_max_error, (dq1 - dq0).norm() / norm0, (dq2 - dq0).norm() / norm0});
    // Whole tick.
    reference_solver.Tick(t.q[k], t.sample[k], &r_ref);
    tick_variant.Tick(t.q[k], t.sample[k], &r_var);
    tick7_variant.Tick(t.q[k], t.sample[k], &r_var7);
    tick7q_variant.Tick(t.q[k], t.sample[k], &r_var7q);
    dq7q_diff = std::max(dq7q_diff, (r_ref.dq - r_var7q.dq).cwiseAbs().maxCoeff());
    out.task_error_max_diff =
        std::max({out.task_error_max_diff, (r_ref.error - r_var7q.error).cwiseAbs().maxCoeff(),
                  (r_ref.x_actual - r_var7q.x_actual).cwiseAbs().maxCoeff()});
    dq_scale = std::max(dq_scale, r_ref.dq.cwiseAbs().maxCoeff());
    dq_diff = std::max(dq_diff, (r_ref.dq - r_var.dq).cwiseAbs().maxCoeff());
    dq7_diff = std::max(dq7_diff, (r_ref.dq - r_var7.dq).cwiseAbs().maxCoeff());
  }
  out.tick_max_error = dq_diff / std::max(dq_scale, 1e-300);
  // The KDL baseline's chain (from the DH table) against the URDF chain.
  const KDL::Chain kdl_chain = MakePuma7KdlChain();
  KDL::ChainFkSolverPos_recursive kdl_fk(kdl_chain);
  KDL::ChainJntToJacSolver kdl_jac(kdl_chain);
  KDL::JntArray kdl_q(7);
  KDL::Jacobian kdl_J(7);
  for (std::size_t k = 0; k < t.q.size(); k += 10) {
    for (int i = 0; i < 7; ++i) kdl_q(i) = t.q[k][i];
    KDL::Frame F;
    kdl_fk.JntToCart(kdl_q, F);
    kdl_jac.JntToJac(kdl_q, kdl_J);
    Eigen::Isometry3d X;
    Jacobian6 J_WE = Jacobian6::Zero(6, 7);
    puma.chain().CalcPoseAndJacobian(t.q[k], &X, &J_WE);
    for (int r = 0; r < 3; ++r) {
      out.kdl_max_error = std::max(out.kdl_max_error, std::abs(F.p(r) - X.translation()[r]));
      for (int col = 0; col < 3; ++col) {
        out.kdl_max_error = std::max(out.kdl_max_error, std::abs(F.M(r, col) - X.linear()(r, col)));
      }
    }
    out.kdl_max_error = std::max(out.kdl_max_error, (kdl_J.data - J_WE).cwiseAbs().maxCoeff());
  }
  out.tick7_max_error = dq7_diff / std::max(dq_scale, 1e-300);
  out.tick7q_max_error = dq7q_diff / std::max(dq_scale, 1e-300);
  return out;
}

// ---------------------------------------------------------------------------------------------
// Reporting: the console output as usual, and the median real time of every benchmark kept for
// the summary (benchmark's own *_median aggregate when there are repetitions; with a single
// repetition, that run's time).

class MedianCollector : public benchmark::ConsoleReporter {
 public:
  explicit MedianCollector(bool color)
      : benchmark::ConsoleReporter(color ? OO_ColorTabular : OO_Tabular) {}

  void ReportRuns(const std::vector<Run>& reports) override {
    benchmark::ConsoleReporter::ReportRuns(reports);
    for (const Run& run : reports) {
      if (run.error_occurred) continue;
      const double ns =
          run.GetAdjustedRealTime() * 1e9 / benchmark::GetTimeUnitMultiplier(run.time_unit);
      const std::string& name = run.run_name.function_name;
      if (run.run_type == Run::RT_Aggregate) {
        if (run.aggregate_name == "median") median_ns_[name] = ns;
      } else {
        single_ns_[name].push_back(ns);
      }
    }
  }

  /// Median real time (ns) of benchmark `name`, or NaN if it did not run.
  double MedianNs(const std::string& name) const {
    const auto m = median_ns_.find(name);
    if (m != median_ns_.end()) return m->second;
    const auto s = single_ns_.find(name);
    if (s == single_ns_.end() || s->second.empty()) return std::nan("");
    std::vector<double> v = s->second;
    std::sort(v.begin(), v.end());
    const std::size_t h = v.size() / 2;
    return v.size() % 2 == 1 ? v[h] : 0.5 * (v[h - 1] + v[h]);
  }

 private:
  std::map<std::string, double> median_ns_;
  std::map<std::string, std::vector<double>> single_ns_;
};

// One line of the summary: value, target and verdict.
void PrintLine(const char* what, double value, const char* unit, const char* target,
               const char* verdict) {
  if (std::isnan(value)) {
    std::printf("   %-47s %10s %-4s %-11s %s\n", what, "n/a", "", target, "n/a (not run)");
  } else {
    std::printf("   %-47s %10.3f %-4s %-11s %s\n", what, value, unit, target, verdict);
  }
}

const char* Verdict(bool pass, double value) {
  if (std::isnan(value)) return "n/a";
  return pass ? "PASS" : "MISS";
}

int PrintSummary(const MedianCollector& r, int repetitions, const ExperimentChecks& checks) {
  const auto us = [&](const std::string& name) { return r.MedianNs(name) * 1e-3; };
  const double far = us("tick/puma7/far");
  const double near = us("tick/puma7/near");
  const double far_mov = us("tick/puma7/far_moving");
  const double near_mov = us("tick/puma7/near_moving");
  const double traj = us("tick/puma7/trajectory");
  const double kdl_far = us("kdl_pipeline/puma7/far");
  const double kdl_near = us("kdl_pipeline/puma7/near");
  const double eig_far = us("eigen_svd_ldlt/puma7/far");
  const double eig_near = us("eigen_svd_ldlt/puma7/near");
  const double p2_far = us("tick/planar2/far");
  const double p2_near = us("tick/planar2/near");
  const double p2_far_mov = us("tick/planar2/far_moving");
  const double p2_near_mov = us("tick/planar2/near_moving");

  std::printf("\naugtask tick_bench summary: medians of %d repetition(s), real time per call\n",
              repetitions);
  std::printf("  %-48s %10s %-4s %-11s %s\n", "what", "value", "", "target", "result");
  const auto tick_line = [&](const char* what, double v) {
    PrintLine(what, v, "us", "<= 1.0 us", Verdict(v <= 1.0, v));
  };
  const auto ratio_line = [&](const char* what, double v, double target) {
    char t[32];
    std::snprintf(t, sizeof t, "%s %.2f", target > 1.5 ? ">=" : "<=", target);
    PrintLine(what, v, "x", t, Verdict(target > 1.5 ? v >= target : v <= target, v));
  };
  std::printf(" puma7 tick (AugmentedTaskSolver::Tick)\n");
  tick_line("far, static q", far);
  tick_line("near, static q (damping on)", near);
  tick_line("far, moving q (slow sweep)", far_mov);
  tick_line("near, moving q (slow sweep, damping on)", near_mov);
  tick_line("puma7_artificial run replay (first 1 s)", traj);
  std::printf(" baselines, puma7, static q\n");
  PrintLine("KDL pipeline, far", kdl_far, "us", "", "");
  PrintLine("KDL pipeline, near", kdl_near, "us", "", "");
  PrintLine("Eigen JacobiSVD + LDLT, far", eig_far, "us", "", "");
  PrintLine("Eigen JacobiSVD + LDLT, near", eig_near, "us", "", "");
  std::printf("   (KDL chain vs URDF chain over the replay: pose and J max |diff| %.1e)\n",
              checks.kdl_max_error);
  std::printf(" ratios\n");
  ratio_line("speed-up vs KDL, far, static", kdl_far / far, 8.0);
  ratio_line("speed-up vs KDL, near, static", kdl_near / near, 8.0);
  ratio_line("speed-up vs KDL, far, tick moving", kdl_far / far_mov, 8.0);
  ratio_line("speed-up vs KDL, near, tick moving", kdl_near / near_mov, 8.0);
  PrintLine("speed-up vs Eigen SVD+LDLT, far / near, static", eig_far / far, "x", "", "");
  PrintLine("", eig_near / near, "x", "", "");
  ratio_line("near/far puma7 tick, static", near / far, 1.05);
  ratio_line("near/far puma7 tick, moving", near_mov / far_mov, 1.05);
  ratio_line("near/far planar2 tick, static", p2_near / p2_far, 1.05);
  ratio_line("near/far planar2 tick, moving", p2_near_mov / p2_far_mov, 1.05);
  PrintLine("near/far KDL pipeline (info)", kdl_near / kdl_far, "x", "", "");
  PrintLine("near/far Eigen SVD+LDLT (info)", eig_near / eig_far, "x", "", "");
  std::printf(" other ticks\n");
  PrintLine("planar2, far / near, static", p2_far, "us", "", "");
  PrintLine("", p2_near, "us", "", "");
  PrintLine("planar2, far / near, moving", p2_far_mov, "us", "", "");
  PrintLine("", p2_near_mov, "us", "", "");
  for (const char* n : {"2", "7", "14"}) {
    const std::string name = std::string("tick/random/n=") + n;
    const std::string what = std::string("random chain, n = ") + n + ", static / moving";
    PrintLine(what.c_str(), us(name), "us", "", "");
    PrintLine("", us(name + "/moving"), "us", "", "");
  }
  std::printf(" parts of the puma7 tick, each alone\n");
  PrintLine("FK + geometric + augmented Jacobian", us("part/fk_jacobian/puma7"), "us", "", "");
  PrintLine("task values and errors (quaternions, (h))", us("part/task_error/puma7"), "us", "", "");
  PrintLine("sigma estimator Update, static J", us("part/sigma_update/puma7/static"), "us", "", "");
  PrintLine("sigma estimator Update, run replay J", us("part/sigma_update/puma7/trajectory"), "us",
            "", "");
  PrintLine("WDLS Solve (eq. 12)", us("part/wdls_solve/puma7"), "us", "", "");
  PrintLine("CalcSchedule, far / near (eqs. 19-20)", us("part/schedule/far"), "us", "", "");
  PrintLine("", us("part/schedule/near"), "us", "", "");
  std::printf(" parts of the KDL pipeline, each alone\n");
  PrintLine("ChainFkSolverPos_recursive::JntToCart", us("kdl_part/fk"), "us", "", "");
  PrintLine("ChainJntToJacSolver::JntToJac", us("kdl_part/jacobian"), "us", "", "");
  PrintLine("Eigen::JacobiSVD of the 7x7 augmented J", us("kdl_part/svd7x7"), "us", "", "");
  PrintLine("ChainIkSolverVel_wdls::CartToJnt (6 rows)", us("kdl_part/wdls"), "us", "", "");
  message_auth_bench::PrintSummary(
      us, [](const char* what, double v) { PrintLine(what, v, "us", "", ""); });
  std::printf(" experiments (candidate optimisations, not the controller's code)\n");
  PrintLine("7 x (sin + cos)", us("experiment/sincos7"), "us", "", "");
  PrintLine("FK + Jacobians, z-axis chain", us("experiment/fk_jacobian_zaxis"), "us", "", "");
  PrintLine("sigma Update, lazy product, run replay", us("experiment/sigma_update_lazy/trajectory"),
            "us", "", "");
  PrintLine("sigma Update, lazy + round-robin, run replay",
            us("experiment/sigma_update_lazy_round_robin/trajectory"), "us", "", "");
  PrintLine("sigma Update, fixed 7x7 + round-robin, run replay",
            us("experiment/sigma_update_fixed7/trajectory"), "us", "", "");
  PrintLine("WDLS Solve, lazy product", us("experiment/wdls_lazy"), "us", "", "");
  PrintLine("WDLS Solve, fixed 7x7", us("experiment/wdls_fixed7"), "us", "", "");
  PrintLine("task values and errors, AngleAxis (the tick before)", us("experiment/task_error_angleaxis"),
            "us", "", "");
  std::printf("   tick (e) z-axis FK + lazy/round-robin sigma + lazy WDLS, bounded sizes:\n");
  tick_line("  far, static q", us("experiment/tick_variant/puma7/far"));
  tick_line("  near, static q", us("experiment/tick_variant/puma7/near"));
  tick_line("  run replay", us("experiment/tick_variant/puma7/trajectory"));
  std::printf("   tick (g) z-axis FK + fixed 7x7 sigma and WDLS:\n");
  tick_line("  far, static q", us("experiment/tick7_variant/puma7/far"));
  tick_line("  near, static q", us("experiment/tick7_variant/puma7/near"));
  tick_line("  run replay", us("experiment/tick7_variant/puma7/trajectory"));
  std::printf("   tick (g) + quaternion task errors (h):\n");
  tick_line("  far, static q", us("experiment/tick7q_variant/puma7/far"));
  tick_line("  near, static q", us("experiment/tick7q_variant/puma7/near"));
  tick_line("  run replay", us("experiment/tick7q_variant/puma7/trajectory"));
  std::printf(
      "   checks over the 1000 replayed ticks (variant vs original):\n"
      "     FK/J max |diff| %.1e\n"
      "     sigma max |sigma_hat - sigma| / max(sigma, eps): original %.1e,\n"
      "       bounded round-robin %.1e, fixed 7x7 %.1e\n"
      "     WDLS variants max |d dq|/|dq| %.1e\n"
      "     quaternion task values/errors max |diff| %.1e\n"
      "     tick variants max |d dq|/max|dq|: (e) %.1e, (g) %.1e, (g)+(h) %.1e\n",
      checks.fk_max_error, checks.sigma_orig_max_error, checks.sigma_rr_max_error,
      checks.sigma_fixed_max_error, checks.wdls_max_error, checks.task_error_max_diff,
      checks.tick_max_error, checks.tick7_max_error, checks.tick7q_max_error);
  return 0;
}

}  // namespace
}  // namespace augtask

int main(int argc, char** argv) {
  using namespace augtask;  // NOLINT(build/namespaces): a benchmark's main

  // Defaults unless the user chose: 5 repetitions, in random order (so that a slow spell of this
  // shared machine spreads over many benchmarks instead of spoiling every repetition of one),
  // each after 0.1 s of warm-up.
  std::vector<std::string> defaults = {"--benchmark_repetitions=5",
                                       "--benchmark_enable_random_interleaving=true",
                                       "--benchmark_min_warmup_time=0.1"};
  std::vector<char*> args(argv, argv + argc);
  for (std::string& flag : defaults) {
    const std::string key = flag.substr(0, flag.find('='));
    bool given = false;
    for (int i = 1; i < argc; ++i) {
      given = given || std::strncmp(argv[i], key.c_str(), key.size()) == 0;
    }
    if (!given) args.push_back(flag.data());
  }
  int repetitions = 1;
  for (char* arg : args) {
    if (std::strncmp(arg, "--benchmark_repetitions=", 24) == 0) {
      repetitions = std::max(1, std::atoi(arg + 24));
    }
  }
  int args_count = static_cast<int>(args.size());
  benchmark::Initialize(&args_count, args.data());
  if (benchmark::ReportUnrecognizedArguments(args_count, args.data())) return 1;

  // Set-up (throws on a broken scenario or URDF: report and stop).
  std::vector<std::unique_ptr<TickCase>> cases;
  std::unique_ptr<KdlCase> kdl_far;
  std::unique_ptr<KdlCase> kdl_near;
  std::vector<std::unique_ptr<EigenCase>> eigen_cases;
  Trajectory trajectory;
  // Benchmarks keep pointers to the sweeps: reserve so that they never move.
  std::vector<std::vector<VectorQ>> sweeps;
  sweeps.reserve(16);
  ExperimentChecks checks;
  try {
    const auto add = [&](std::unique_ptr<TickCase> c) {
      cases.push_back(std::move(c));
      return cases.back().get();
    };
    TickCase* puma_far = add(MakeScenarioCase("puma7_artificial.yaml", kPuma7Far));
    TickCase* puma_near = add(MakeScenarioCase("puma7_artificial.yaml", kPuma7Near));
    TickCase* planar_far = add(MakeScenarioCase("planar2_line.yaml", kPlanar2Far));
    TickCase* planar_near = add(MakeScenarioCase("planar2_line.yaml", kPlanar2Near));
    TickCase* puma_traj = add(MakeScenarioCase("puma7_artificial.yaml", kPuma7Near));
    TickCase* puma_far_moving = add(MakeScenarioCase("puma7_artificial.yaml", kPuma7Far));
    TickCase* puma_near_moving = add(MakeScenarioCase("puma7_artificial.yaml", kPuma7Near));
    TickCase* planar_far_moving = add(MakeScenarioCase("planar2_line.yaml", kPlanar2Far));
    TickCase* planar_near_moving = add(MakeScenarioCase("planar2_line.yaml", kPlanar2Near));
    sweeps.push_back(MakeSweep(ToVectorQ(kPuma7Far), 200, 5e-4));
    sweeps.push_back(MakeSweep(ToVectorQ(kPuma7Near), 200, 5e-4));
    sweeps.push_back(MakeSweep(ToVectorQ(kPlanar2Far), 200, 5e-4));
    sweeps.push_back(MakeSweep(ToVectorQ(kPlanar2Near), 200, 5e-4));
    // The first second of puma7_artificial: leaves the wrist singularity, follows the triangle.
    trajectory = MakeTrajectory("puma7_artificial.yaml", 1000);
    // Every case's result from one tick, so that the counters and parts below see real values.
    for (auto& c : cases) c->solver->Tick(c->q, c->sample, &c->result);

    benchmark::RegisterBenchmark("tick/puma7/far", BM_Tick, puma_far);
    benchmark::RegisterBenchmark("tick/puma7/near", BM_Tick, puma_near);
    benchmark::RegisterBenchmark("tick/puma7/trajectory", BM_TickTrajectory, &trajectory,
                                 puma_traj);
    benchmark::RegisterBenchmark("tick/puma7/far_moving", BM_TickMoving, &sweeps[0],
                                 puma_far_moving);
    benchmark::RegisterBenchmark("tick/puma7/near_moving", BM_TickMoving, &sweeps[1],
                                 puma_near_moving);
    benchmark::RegisterBenchmark("tick/planar2/far", BM_Tick, planar_far);
    benchmark::RegisterBenchmark("tick/planar2/near", BM_Tick, planar_near);
    benchmark::RegisterBenchmark("tick/planar2/far_moving", BM_TickMoving, &sweeps[2],
                                 planar_far_moving);
    benchmark::RegisterBenchmark("tick/planar2/near_moving", BM_TickMoving, &sweeps[3],
                                 planar_near_moving);
    for (int n : {2, 7, 14}) {
      const unsigned seed = 2024u + static_cast<unsigned>(n);
      TickCase* c = add(MakeRandomCase(n, seed));
      c->solver->Tick(c->q, c->sample, &c->result);
      benchmark::RegisterBenchmark(("tick/random/n=" + std::to_string(n)).c_str(), BM_Tick, c);
      TickCase* moving = add(MakeRandomCase(n, seed));
      sweeps.push_back(MakeSweep(moving->q, 200, 5e-4));
      benchmark::RegisterBenchmark(("tick/random/n=" + std::to_string(n) + "/moving").c_str(),
                                   BM_TickMoving, &sweeps.back(), moving);
    }

    const Scenario puma = LoadScenario(ScenarioPath("puma7_artificial.yaml"));
    kdl_far = std::make_unique<KdlCase>(kPuma7Far, puma);
    kdl_near = std::make_unique<KdlCase>(kPuma7Near, puma);
    benchmark::RegisterBenchmark("kdl_pipeline/puma7/far", BM_KdlPipeline, kdl_far.get());
    benchmark::RegisterBenchmark("kdl_pipeline/puma7/near", BM_KdlPipeline, kdl_near.get());
    eigen_cases.push_back(std::make_unique<EigenCase>(puma_far));
    benchmark::RegisterBenchmark("eigen_svd_ldlt/puma7/far", BM_EigenSvdLdlt,
                                 eigen_cases.back().get());
    eigen_cases.push_back(std::make_unique<EigenCase>(puma_near));
    benchmark::RegisterBenchmark("eigen_svd_ldlt/puma7/near", BM_EigenSvdLdlt,
                                 eigen_cases.back().get());

    benchmark::RegisterBenchmark("part/fk_jacobian/puma7", BM_FkJacobian, puma_far);
    benchmark::RegisterBenchmark("part/task_error/puma7", BM_TaskErrorQuaternion, puma_far);
    benchmark::RegisterBenchmark("part/sigma_update/puma7/static", BM_SigmaUpdateStatic, puma_far);
    benchmark::RegisterBenchmark("part/sigma_update/puma7/trajectory", BM_SigmaUpdateTrajectory,
                                 &trajectory);
    benchmark::RegisterBenchmark("part/wdls_solve/puma7", BM_WdlsSolve, puma_near);
    benchmark::RegisterBenchmark("part/schedule/far", BM_Schedule, puma_far->result.sigma_hat,
                                 puma_far->solver->params().schedule);
    benchmark::RegisterBenchmark("part/schedule/near", BM_Schedule, puma_near->result.sigma_hat,
                                 puma_near->solver->params().schedule);
    benchmark::RegisterBenchmark("kdl_part/fk", BM_KdlFk, kdl_far.get());
    benchmark::RegisterBenchmark("kdl_part/jacobian", BM_KdlJacobian, kdl_far.get());
    benchmark::RegisterBenchmark("kdl_part/svd7x7", BM_KdlAugmentedSvd, kdl_far.get());
    benchmark::RegisterBenchmark("kdl_part/wdls", BM_KdlWdls, kdl_far.get());
    message_auth_bench::Register();  // the tag on the 1 kHz messages

    // Experiments (candidate optimisations; see the section "Experiments").
    checks = CheckExperiments(trajectory, *puma_far->solver);
    benchmark::RegisterBenchmark("experiment/sincos7", BM_SinCos7, puma_far);
    benchmark::RegisterBenchmark("experiment/fk_jacobian_zaxis", BM_ZAxisFkJacobian, puma_far);
    benchmark::RegisterBenchmark("experiment/sigma_update_lazy/trajectory",
                                 BM_SigmaVariantTrajectory, &trajectory, true, false);
    benchmark::RegisterBenchmark("experiment/sigma_update_lazy_round_robin/trajectory",
                                 BM_SigmaVariantTrajectory, &trajectory, true, true);
    benchmark::RegisterBenchmark("experiment/wdls_lazy", BM_WdlsVariant, puma_near);
    benchmark::RegisterBenchmark("experiment/wdls_fixed7", BM_Wdls7, puma_near);
    benchmark::RegisterBenchmark("experiment/sigma_update_fixed7/trajectory",
                                 BM_FixedSigmaTrajectory, &trajectory);
    benchmark::RegisterBenchmark("experiment/tick_variant/puma7/trajectory",
                                 BM_VariantTrajectory<TickVariant>, &trajectory, puma_far);
    benchmark::RegisterBenchmark("experiment/tick7_variant/puma7/trajectory",
                                 BM_VariantTrajectory<Tick7Variant>, &trajectory, puma_far);
    benchmark::RegisterBenchmark("experiment/tick7q_variant/puma7/trajectory",
                                 BM_VariantTrajectory<Tick7QuaternionVariant>, &trajectory,
                                 puma_far);
    benchmark::RegisterBenchmark("experiment/tick7q_variant/puma7/far",
                                 BM_VariantStatic<Tick7QuaternionVariant>, puma_far);
    benchmark::RegisterBenchmark("experiment/tick7q_variant/puma7/near",
                                 BM_VariantStatic<Tick7QuaternionVariant>, puma_near);
    benchmark::RegisterBenchmark("experiment/task_error_angleaxis", BM_TaskError, puma_far);
    benchmark::RegisterBenchmark("experiment/tick_variant/puma7/far", BM_VariantStatic<TickVariant>,
                                 puma_far);
    benchmark::RegisterBenchmark("experiment/tick_variant/puma7/near",
                                 BM_VariantStatic<TickVariant>, puma_near);
    benchmark::RegisterBenchmark("experiment/tick7_variant/puma7/far",
                                 BM_VariantStatic<Tick7Variant>, puma_far);
    benchmark::RegisterBenchmark("experiment/tick7_variant/puma7/near",
                                 BM_VariantStatic<Tick7Variant>, puma_near);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tick_bench: set-up failed: %s\n", e.what());
    return 1;
  }

  MedianCollector reporter(isatty(fileno(stdout)) != 0);
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return PrintSummary(reporter, repetitions, checks);
}
