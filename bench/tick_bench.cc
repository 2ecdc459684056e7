// tick_bench: cost of augtask's fixed-time tick (AugmentedTaskSolver::Tick), with two baselines
// measured in the same run:
//   - the same pipeline with Orocos KDL (ChainFkSolverPos_recursive, ChainJntToJacSolver,
//     ChainIkSolverVel_wdls with setLambda, plus Eigen::JacobiSVD of the augmented J for σ), and
//   - the same pipeline with plain dynamic-size Eigen (our FK/Jacobian, JacobiSVD for σ_min, LDLT
//     solve of eq. 12 on Eigen::MatrixXd).
// It also times the parts of the tick alone (FK + Jacobian, task errors, σ̂ update, WDLS solve),
// and the tick for random chains of n = 2, 7 and 14 joints to show how the cost grows.
//
// Usage: tick_bench [Google Benchmark flags]. Without --benchmark_repetitions it repeats every
// benchmark 5 times; the summary printed at the end uses the median of the repetitions (real
// time) and checks the targets of the issue: puma7 tick median ≤ 1.0 µs, ≥ 8× faster than the
// KDL pipeline, near/far cost ratio ≤ 1.05.
//
// "Near" is a configuration inside the singular region (σ̂ < ε, damping active), "far" a
// well-conditioned one. The static cases tick again and again at the same q with a fixed
// reference sample after one Reset; the "trajectory" cases replay the q sequence of the
// puma7_artificial ideal run (forth and back), so that the warm-started σ̂ estimator really
// rotates every tick, as it does in a run.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <memory>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/SVD>
#include <benchmark/benchmark.h>
#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolvervel_wdls.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl/frames.hpp>
#include <kdl/jacobian.hpp>
#include <kdl/jntarray.hpp>

#include "common/scenario.h"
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

// Task errors e per row (as AugmentedTaskSolver::Tick): position and joint rows x_d − x,
// orientation rows log(R_WD R_WEᵀ) with R_WD = exp(r_d) R_W0.
void CalcTaskError(const AugmentedTask& task, const Eigen::Isometry3d& X_WE,
                   const Eigen::Matrix3d& R_W0, const Eigen::Ref<const VectorQ>& q,
                   const ReferenceSample& ref, VectorX* e) {
  Eigen::Vector3d r_W0E = Eigen::Vector3d::Zero();
  if (task.has_orientation_rows()) r_W0E = LogRotation(X_WE.linear() * R_W0.transpose());
  for (int i = 0; i < task.num_rows(); ++i) {
    const TaskRow& row = task.row(i);
    const int c = static_cast<int>(row.component);
    double x = 0.0;
    if (row.component == TaskComponent::kJoint) {
      x = q[row.joint];
    } else if (c < 3) {
      x = X_WE.translation()[c];
    } else {
      x = r_W0E[c - 3];
    }
    (*e)[i] = ref.value[i] - x;
  }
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
  c->solver = std::make_unique<AugmentedTaskSolver>(MakeSolver(scenario));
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
      << 0.3 * uniform(rng) << "\" rpy=\"" << kPi * uniform(rng) << " " << kPi * uniform(rng)
      << " " << kPi * uniform(rng) << "\"/>\n";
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
  KinematicChain chain =
      KinematicChain::FromUrdfString(MakeRandomChainUrdf(n, seed), "base_link", "tip_link",
                                     "random chain n=" + std::to_string(n));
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
  AugmentedTaskSolver solver = MakeSolver(scenario);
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
  VectorX e = VectorX::Zero(s.num_rows());
  for (auto _ : state) {
    benchmark::DoNotOptimize(X_WE.data());
    CalcTaskError(s.task(), X_WE, c->R_W0, c->q, c->sample, &e);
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
    chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotZ),
                                  KDL::Frame::DH(0.0, alpha[i], d[i], 0.0)));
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
    CalcTaskError(s.task(), X_WE, c->R_W0, c->q, c->sample, &e);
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

// ---------------------------------------------------------------------------------------------
// Reporting: the console output as usual, and the median real time of every benchmark kept for
// the summary (benchmark's own *_median aggregate when there are repetitions; with a single
// repetition, that run's time).

class MedianCollector : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& reports) override {
    benchmark::ConsoleReporter::ReportRuns(reports);
    for (const Run& run : reports) {
      if (run.error_occurred) continue;
      const double ns = run.GetAdjustedRealTime() * 1e9 / benchmark::GetTimeUnitMultiplier(
                                                              run.time_unit);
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
    std::printf("  %-44s %10s %-4s %-12s %s\n", what, "n/a", "", target, "n/a (not run)");
  } else {
    std::printf("  %-44s %10.3f %-4s %-12s %s\n", what, value, unit, target, verdict);
  }
}

const char* Verdict(bool pass, double value) {
  if (std::isnan(value)) return "n/a";
  return pass ? "PASS" : "MISS";
}

int PrintSummary(const MedianCollector& r, int repetitions) {
  const auto us = [&](const std::string& name) { return r.MedianNs(name) * 1e-3; };
  const double tick_far = us("tick/puma7/far");
  const double tick_near = us("tick/puma7/near");
  const double tick_traj = us("tick/puma7/trajectory");
  const double kdl_far = us("kdl_pipeline/puma7/far");
  const double kdl_near = us("kdl_pipeline/puma7/near");
  const double eig_far = us("eigen_svd_ldlt/puma7/far");
  const double eig_near = us("eigen_svd_ldlt/puma7/near");
  const double p2_far = us("tick/planar2/far");
  const double p2_near = us("tick/planar2/near");
  const double speedup_far = kdl_far / tick_far;
  const double speedup_near = kdl_near / tick_near;
  const double speedup_traj = std::max(kdl_far, kdl_near) / tick_traj;
  const double ratio = tick_near / tick_far;
  const double ratio_p2 = p2_near / p2_far;
  const double ratio_kdl = kdl_near / kdl_far;

  std::printf("\naugtask tick_bench summary: medians of %d repetition(s), real time\n",
              repetitions);
  std::printf("  %-44s %10s %-4s %-12s %s\n", "what", "value", "", "target", "result");
  const auto tick_line = [&](const char* what, double v) {
    PrintLine(what, v, "us", "<= 1.0 us", Verdict(v <= 1.0, v));
  };
  tick_line("puma7 tick, far (static q)", tick_far);
  tick_line("puma7 tick, near (static q, damping on)", tick_near);
  tick_line("puma7 tick, trajectory (moving q)", tick_traj);
  PrintLine("KDL pipeline puma7, far", kdl_far, "us", "", "");
  PrintLine("KDL pipeline puma7, near", kdl_near, "us", "", "");
  PrintLine("Eigen JacobiSVD + LDLT puma7, far", eig_far, "us", "", "");
  PrintLine("Eigen JacobiSVD + LDLT puma7, near", eig_near, "us", "", "");
  PrintLine("speed-up vs KDL, far", speedup_far, "x", ">= 8x", Verdict(speedup_far >= 8.0,
                                                                        speedup_far));
  PrintLine("speed-up vs KDL, near", speedup_near, "x", ">= 8x", Verdict(speedup_near >= 8.0,
                                                                          speedup_near));
  PrintLine("speed-up vs KDL (slower KDL), trajectory", speedup_traj, "x", ">= 8x",
            Verdict(speedup_traj >= 8.0, speedup_traj));
  PrintLine("speed-up vs Eigen SVD+LDLT, far", eig_far / tick_far, "x", "", "");
  PrintLine("near/far ratio puma7 tick", ratio, "", "<= 1.05", Verdict(ratio <= 1.05, ratio));
  PrintLine("near/far ratio planar2 tick", ratio_p2, "", "<= 1.05",
            Verdict(ratio_p2 <= 1.05, ratio_p2));
  PrintLine("near/far ratio KDL pipeline (info)", ratio_kdl, "", "", "");
  PrintLine("planar2 tick, far", p2_far, "us", "", "");
  PrintLine("planar2 tick, near", p2_near, "us", "", "");
  PrintLine("random chain tick, n = 2", us("tick/random/n=2"), "us", "", "");
  PrintLine("random chain tick, n = 7", us("tick/random/n=7"), "us", "", "");
  PrintLine("random chain tick, n = 14", us("tick/random/n=14"), "us", "", "");
  std::printf("  parts of the puma7 tick (each alone):\n");
  PrintLine("  FK + geometric + augmented Jacobian", us("part/fk_jacobian/puma7"), "us", "", "");
  PrintLine("  task values and errors (copy of the code)", us("part/task_error/puma7"), "us",
            "", "");
  PrintLine("  sigma estimator Update, static J", us("part/sigma_update/puma7/static"), "us",
            "", "");
  PrintLine("  sigma estimator Update, trajectory J", us("part/sigma_update/puma7/trajectory"),
            "us", "", "");
  PrintLine("  WDLS Solve (eq. 12)", us("part/wdls_solve/puma7"), "us", "", "");
  std::printf("  parts of the KDL pipeline (each alone):\n");
  PrintLine("  ChainFkSolverPos_recursive::JntToCart", us("kdl_part/fk"), "us", "", "");
  PrintLine("  ChainJntToJacSolver::JntToJac", us("kdl_part/jacobian"), "us", "", "");
  PrintLine("  Eigen::JacobiSVD of the 7x7 augmented J", us("kdl_part/svd7x7"), "us", "", "");
  PrintLine("  ChainIkSolverVel_wdls::CartToJnt (6 rows)", us("kdl_part/wdls"), "us", "", "");
  const bool all = tick_far <= 1.0 && tick_near <= 1.0 && tick_traj <= 1.0 &&
                   speedup_far >= 8.0 && speedup_near >= 8.0 && ratio <= 1.05;
  std::printf("  overall: %s\n", all ? "all puma7 targets met" : "some target missed (see above)");
  return 0;
}

}  // namespace
}  // namespace augtask

int main(int argc, char** argv) {
  using namespace augtask;  // NOLINT(build/namespaces): a benchmark's main

  // Default to 5 repetitions unless the user chose.
  std::vector<char*> args(argv, argv + argc);
  std::string default_reps = "--benchmark_repetitions=5";
  bool has_reps = false;
  int repetitions = 1;
  for (int i = 1; i < argc; ++i) {
    if (std::strncmp(argv[i], "--benchmark_repetitions", 23) == 0) {
      has_reps = true;
      const char* eq = std::strchr(argv[i], '=');
      if (eq != nullptr) repetitions = std::max(1, std::atoi(eq + 1));
    }
  }
  if (!has_reps) {
    args.push_back(default_reps.data());
    repetitions = 5;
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
    // The first second of puma7_artificial: leaves the wrist singularity, follows the triangle.
    trajectory = MakeTrajectory("puma7_artificial.yaml", 1000);
    // Every case's result from one tick, so that the counters and parts below see real values.
    for (auto& c : cases) c->solver->Tick(c->q, c->sample, &c->result);

    benchmark::RegisterBenchmark("tick/puma7/far", BM_Tick, puma_far);
    benchmark::RegisterBenchmark("tick/puma7/near", BM_Tick, puma_near);
    benchmark::RegisterBenchmark("tick/puma7/trajectory", BM_TickTrajectory, &trajectory,
                                 puma_traj);
    benchmark::RegisterBenchmark("tick/planar2/far", BM_Tick, planar_far);
    benchmark::RegisterBenchmark("tick/planar2/near", BM_Tick, planar_near);
    for (int n : {2, 7, 14}) {
      TickCase* c = add(MakeRandomCase(n, 2024u + static_cast<unsigned>(n)));
      c->solver->Tick(c->q, c->sample, &c->result);
      benchmark::RegisterBenchmark(("tick/random/n=" + std::to_string(n)).c_str(), BM_Tick, c);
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
    benchmark::RegisterBenchmark("part/task_error/puma7", BM_TaskError, puma_far);
    benchmark::RegisterBenchmark("part/sigma_update/puma7/static", BM_SigmaUpdateStatic,
                                 puma_far);
    benchmark::RegisterBenchmark("part/sigma_update/puma7/trajectory", BM_SigmaUpdateTrajectory,
                                 &trajectory);
    benchmark::RegisterBenchmark("part/wdls_solve/puma7", BM_WdlsSolve, puma_near);
    benchmark::RegisterBenchmark("kdl_part/fk", BM_KdlFk, kdl_far.get());
    benchmark::RegisterBenchmark("kdl_part/jacobian", BM_KdlJacobian, kdl_far.get());
    benchmark::RegisterBenchmark("kdl_part/svd7x7", BM_KdlAugmentedSvd, kdl_far.get());
    benchmark::RegisterBenchmark("kdl_part/wdls", BM_KdlWdls, kdl_far.get());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tick_bench: set-up failed: %s\n", e.what());
    return 1;
  }

  MedianCollector reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return PrintSummary(reporter, repetitions);
}
