// Open experiments: candidate optimisations of the tick that the controller has not taken, each
// built on the production code it would change and checked against it. Adopted experiments are
// deleted (git keeps them; bench/README.md lists them).
//
// Round-robin order of the σ̂ sweep. SigmaEstimator runs one cyclic (row-order) sweep of the
// n(n−1)/2 Jacobi rotations per tick, by anti-diagonal: a chain of 2n − 3 = 11 dependent angles
// for n = 7, each three dot products, two square roots and a division. The round-robin
// ("parallel", Brent–Luk) order takes every pair once too, in n − 1 rounds (n even; n rounds
// for odd n) of ⌊n/2⌋ disjoint pairs: 7 dependent steps instead of 11. It is the same estimator
// otherwise (the solver's CalcJacobiRotation and RotateColumns, the same warm start and
// normalisation, compile-time 7×7 storage as the solver uses for puma7), but a different
// algorithm: each rotation sees different columns, so one warm-started sweep tracks σ_n less
// closely. The benchmark carries both accuracies over the replayed run as counters
// (max |σ̂ − σ| / max(σ, ε)), round-robin and the solver's cyclic order.

#include <Eigen/Core>
#include <Eigen/SVD>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "bench/tick_bench.h"
#include "core/sigma_estimator.h"

namespace augtask {
namespace bench {
namespace {

// SigmaEstimator's 7×7 update (Reset, warm start B = J V, one sweep of CalcJacobiRotation and
// RotateColumns, σ̂ = min ‖B_i‖/‖V_i‖, unit columns) with the sweep's pair order as the only
// change. kRow is the solver's order (its wavefront order computes the same, bit for bit: the
// check that this class is the solver's estimator); kRoundRobin is the circle method on
// 8 players, player 7 a bye: 7 rounds of 3 disjoint pairs.
enum class SweepOrder { kRow, kRoundRobin };

template <SweepOrder kOrder>
class OrderedSigmaEstimator7 {
 public:
  using Matrix7 = Eigen::Matrix<double, 7, 7>;
  static constexpr int kN = 7;
  static constexpr bool kRoundRobin = kOrder == SweepOrder::kRoundRobin;
  static constexpr int kPlayers = kN + kN % 2;
  static constexpr int kRounds = kRoundRobin ? kPlayers - 1 : kN * (kN - 1) / 2;
  static constexpr int kPairsPerRound = kRoundRobin ? kPlayers / 2 : 1;

  OrderedSigmaEstimator7() {
    V_.setIdentity();
    B_.setZero();
    if (!kRoundRobin) {
      int r = 0;
      for (int i = 0; i < kN - 1; ++i) {
        for (int j = i + 1; j < kN; ++j) {
          pairs_[static_cast<std::size_t>(r)][0] = {i, j};
          pairs_in_round_[static_cast<std::size_t>(r++)] = 1;
        }
      }
      return;
    }
    std::array<int, kPlayers> p{};
    for (int i = 0; i < kPlayers; ++i) p[static_cast<std::size_t>(i)] = i;
    for (int r = 0; r < kRounds; ++r) {
      int k_pair = 0;
      for (int k = 0; k < kPairsPerRound; ++k) {
        const int a = p[static_cast<std::size_t>(k)];
        const int b = p[static_cast<std::size_t>(kPlayers - 1 - k)];
        if (a < kN && b < kN) {
          pairs_[static_cast<std::size_t>(r)][static_cast<std::size_t>(k_pair++)] = {
              std::min(a, b), std::max(a, b)};
        }
      }
      pairs_in_round_[static_cast<std::size_t>(r)] = k_pair;
      std::rotate(p.begin() + 1, p.begin() + kPlayers - 1, p.begin() + kPlayers);
    }
  }

  /// Exact start, as SigmaEstimator::Reset (on the same bounded-dynamic types, then copied).
  void Reset(const MatrixJ& J) {
    Eigen::JacobiSVD<MatrixJ> svd(J, Eigen::ComputeFullV);
    const MatrixQ V = svd.matrixV();
    MatrixJ B;
    B.noalias() = J * V;
    V_ = V;
    B_ = B;
  }

  /// One warm-started sweep in this order; the estimate σ̂_n.
  double Update(const Matrix7& J) noexcept {
    B_.noalias() = J.lazyProduct(V_);
    for (int r = 0; r < kRounds; ++r) {
      const auto& pairs = pairs_[static_cast<std::size_t>(r)];
      const int count = pairs_in_round_[static_cast<std::size_t>(r)];
      std::array<double, kPairsPerRound> c{};
      std::array<double, kPairsPerRound> s{};
      for (int k = 0; k < count; ++k) {  // the round's angles are independent
        const auto [i, j] = pairs[static_cast<std::size_t>(k)];
        CalcJacobiRotation(B_.col(i).squaredNorm(), B_.col(j).squaredNorm(),
                           B_.col(i).dot(B_.col(j)), &c[static_cast<std::size_t>(k)],
                           &s[static_cast<std::size_t>(k)]);
      }
      for (int k = 0; k < count; ++k) {
        const auto [i, j] = pairs[static_cast<std::size_t>(k)];
        RotateColumns(B_, i, j, c[static_cast<std::size_t>(k)], s[static_cast<std::size_t>(k)]);
        RotateColumns(V_, i, j, c[static_cast<std::size_t>(k)], s[static_cast<std::size_t>(k)]);
      }
    }
    double sigma = std::numeric_limits<double>::infinity();
    for (int i = 0; i < kN; ++i) {
      const double ratio = B_.col(i).norm() / V_.col(i).norm();
      sigma = ratio < sigma ? ratio : sigma;
    }
    for (int i = 0; i < kN; ++i) {
      const double inv = 1.0 / V_.col(i).norm();
      V_.col(i) *= inv;
      B_.col(i) *= inv;
    }
    return sigma;
  }

 private:
  Matrix7 V_;
  Matrix7 B_;
  std::array<std::array<std::array<int, 2>, kPairsPerRound>, kRounds> pairs_{};
  std::array<int, kRounds> pairs_in_round_{};
};

using RoundRobinSigmaEstimator7 = OrderedSigmaEstimator7<SweepOrder::kRoundRobin>;
using RowOrderSigmaEstimator7 = OrderedSigmaEstimator7<SweepOrder::kRow>;

// Along the replay: max |σ̂ − σ| / max(σ, ε) of the round-robin and the solver's cyclic order,
// and max |σ̂ − σ̂_solver| of this class in the solver's order (0: it is the solver's estimator).
struct Accuracy {
  double round_robin = 0.0;
  double cyclic = 0.0;
  double row_order_vs_solver = 0.0;
};

Accuracy CheckAlongReplay(const Trajectory& t, double epsilon) {
  RoundRobinSigmaEstimator7 round_robin;
  RowOrderSigmaEstimator7 row_order;
  SigmaEstimator solver(7, 7, 1);
  round_robin.Reset(t.J[0]);
  row_order.Reset(t.J[0]);
  solver.Reset(t.J[0]);
  Accuracy a;
  for (const Eigen::MatrixXd& J : t.J) {
    const double exact = CalcExactSigmaMin(J);
    const double scale = std::max(exact, epsilon);
    const double sigma_solver = solver.Update(J);
    a.round_robin = std::max(a.round_robin, std::abs(round_robin.Update(J) - exact) / scale);
    a.cyclic = std::max(a.cyclic, std::abs(sigma_solver - exact) / scale);
    a.row_order_vs_solver =
        std::max(a.row_order_vs_solver, std::abs(row_order.Update(J) - sigma_solver));
  }
  return a;
}

void BM_RoundRobinSigmaTrajectory(benchmark::State& state, const Trajectory* t, Accuracy accuracy) {
  const std::vector<RoundRobinSigmaEstimator7::Matrix7> Js(t->J.begin(), t->J.end());
  RoundRobinSigmaEstimator7 estimator;
  estimator.Reset(t->J[0]);
  PingPong index(static_cast<int>(Js.size()));
  for (auto _ : state) {
    benchmark::DoNotOptimize(estimator.Update(Js[static_cast<std::size_t>(index.Next())]));
  }
  state.counters["max_rel_error"] = accuracy.round_robin;
  state.counters["max_rel_error_cyclic"] = accuracy.cyclic;
  state.counters["row_order_vs_solver"] = accuracy.row_order_vs_solver;
}

}  // namespace

void RegisterExperimentBenchmarks(Cases* cases) {
  const Cases& c = *cases;
  const Accuracy accuracy =
      CheckAlongReplay(c.trajectory, c.puma_far->solver->params().schedule.epsilon);
  benchmark::RegisterBenchmark("experiment/sigma_update_round_robin/trajectory",
                               BM_RoundRobinSigmaTrajectory, &c.trajectory, accuracy);
}

}  // namespace bench
}  // namespace augtask
