// Baselines for the tick, puma7 at the static far and near configurations:
//   - Orocos KDL: ChainFkSolverPos_recursive, ChainJntToJacSolver, ChainIkSolverVel_wdls with
//     setLambda, plus Eigen::JacobiSVD of the augmented J for σ (KDL is linked into tick_bench
//     and nowhere else);
//   - plain dynamic-size Eigen: our FK/Jacobian and task errors, then JacobiSVD for σ_min and an
//     LDLT solve of eq. (12) on Eigen::MatrixXd.

#include <Eigen/Cholesky>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolvervel_wdls.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl/frames.hpp>
#include <kdl/jacobian.hpp>
#include <kdl/jntarray.hpp>
#include <memory>
#include <vector>

#include "bench/tick_bench.h"
#include "core/wdls.h"

namespace augtask {
namespace bench {
namespace {

constexpr double kPi = 3.14159265358979323846;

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
  KdlCase(const std::vector<double>& q_values, const SolverParams& solver_params,
          double solver_period)
      : chain(MakePuma7KdlChain()),
        fk(chain),
        jac_solver(chain),
        ik(chain, solver_params.schedule.epsilon),
        q(7),
        qdot(7),
        jac(7),
        J_aug(Eigen::MatrixXd::Zero(7, 7)),
        svd(7, 7),
        params(solver_params),
        period(solver_period) {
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
    const KDL::Twist dx = rate * period + e * (params.gain[0] * period);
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
  double period;  // δt (s)
};

// The KDL chain (from the DH table) against the URDF chain over the replay (every 10th tick):
// max |diff| of the pose and of J_WE. It shows the baseline computes the same kinematics.
double KdlChainMaxDiff(const Trajectory& t, const AugmentedTaskSolver& puma) {
  const KDL::Chain kdl_chain = MakePuma7KdlChain();
  KDL::ChainFkSolverPos_recursive kdl_fk(kdl_chain);
  KDL::ChainJntToJacSolver kdl_jac(kdl_chain);
  KDL::JntArray kdl_q(7);
  KDL::Jacobian kdl_J(7);
  double diff = 0.0;
  for (std::size_t k = 0; k < t.q.size(); k += 10) {
    for (int i = 0; i < 7; ++i) kdl_q(i) = t.q[k][i];
    KDL::Frame F;
    kdl_fk.JntToCart(kdl_q, F);
    kdl_jac.JntToJac(kdl_q, kdl_J);
    Eigen::Isometry3d X;
    Jacobian6 J_WE = Jacobian6::Zero(6, 7);
    puma.chain().CalcPoseAndJacobian(t.q[k], &X, &J_WE);
    for (int r = 0; r < 3; ++r) {
      diff = std::max(diff, std::abs(F.p(r) - X.translation()[r]));
      for (int col = 0; col < 3; ++col) {
        diff = std::max(diff, std::abs(F.M(r, col) - X.linear()(r, col)));
      }
    }
    diff = std::max(diff, (kdl_J.data - J_WE).cwiseAbs().maxCoeff());
  }
  return diff;
}

void BM_KdlPipeline(benchmark::State& state, KdlCase* k, double chain_max_diff) {
  double lambda = 0.0;
  for (auto _ : state) {
    lambda = k->Tick();
    benchmark::DoNotOptimize(k->qdot.data.data());
    benchmark::ClobberMemory();
  }
  state.counters["lambda"] = lambda;
  state.counters["sigma"] = k->svd.singularValues()(6);
  state.counters["chain_max_diff"] = chain_max_diff;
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

// Baseline 2: our FK/Jacobian and task errors (the solver's own calls), then dynamic-size Eigen:
// exact JacobiSVD for σ_min and an LDLT solve of eq. (12) on Eigen::MatrixXd (work buffers
// sized once, at set-up).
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
    // Task values and errors (ours) and δx = ẋ_d δt + K e δt (K per row, as the tick).
    const Eigen::Quaterniond q_WE(X_WE.linear());
    s.task().CalcValues(X_WE, q_WE, c->q_W0, c->q, &x);
    s.task().CalcErrors(q_WE, c->q_W0, c->sample.value, x, &e);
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
      dxw[r] = weight * s.period() * (c->sample.rate[r] + k * e[r]);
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

// The baselines' state, alive for the whole run (the benchmarks point at it).
struct Baselines {
  std::unique_ptr<KdlCase> kdl_far;
  std::unique_ptr<KdlCase> kdl_near;
  std::unique_ptr<EigenCase> eigen_far;
  std::unique_ptr<EigenCase> eigen_near;
};

}  // namespace

void RegisterBaselineBenchmarks(Cases* cases) {
  static Baselines b;
  const Cases& c = *cases;
  const SolverParams& params = c.puma_far->solver->params();
  const double period = c.puma_far->solver->period();
  b.kdl_far = std::make_unique<KdlCase>(kPuma7Far, params, period);
  b.kdl_near = std::make_unique<KdlCase>(kPuma7Near, params, period);
  b.eigen_far = std::make_unique<EigenCase>(c.puma_far);
  b.eigen_near = std::make_unique<EigenCase>(c.puma_near);
  const double chain_diff = KdlChainMaxDiff(c.trajectory, *c.puma_far->solver);
  benchmark::RegisterBenchmark("kdl_pipeline/puma7/far", BM_KdlPipeline, b.kdl_far.get(),
                               chain_diff);
  benchmark::RegisterBenchmark("kdl_pipeline/puma7/near", BM_KdlPipeline, b.kdl_near.get(),
                               chain_diff);
  benchmark::RegisterBenchmark("eigen_svd_ldlt/puma7/far", BM_EigenSvdLdlt, b.eigen_far.get());
  benchmark::RegisterBenchmark("eigen_svd_ldlt/puma7/near", BM_EigenSvdLdlt, b.eigen_near.get());
  benchmark::RegisterBenchmark("kdl_part/fk", BM_KdlFk, b.kdl_far.get());
  benchmark::RegisterBenchmark("kdl_part/jacobian", BM_KdlJacobian, b.kdl_far.get());
  benchmark::RegisterBenchmark("kdl_part/svd7x7", BM_KdlAugmentedSvd, b.kdl_far.get());
  benchmark::RegisterBenchmark("kdl_part/wdls", BM_KdlWdls, b.kdl_far.get());
}

}  // namespace bench
}  // namespace augtask
