#pragma once

// tick_bench, one Google Benchmark binary from several files, one subject each:
//   tick_benchmarks.cc          the tick (AugmentedTaskSolver::Tick) and its parts alone
//   baseline_benchmarks.cc      the same pipeline with Orocos KDL and with plain dynamic Eigen
//   message_auth_benchmarks.cc  signing and verifying the 1 kHz messages
//   experiment_benchmarks.cc    open experiments: candidate optimisations not (yet) adopted
// This header holds what they share: the cases (a solver reset at a configuration, a replayed
// run, slow sweeps of q), built once by tick_bench_main.cc before any benchmark runs. The
// figures, targets and the PASS/MISS table come from the JSON output (bench/summary.py).

#include <benchmark/benchmark.h>

#include <memory>
#include <string>
#include <vector>

#include "core/augmented_task_solver.h"
#include "core/reference.h"

namespace augtask {
namespace bench {

/// Configurations of the issue (rad): near = inside the singular region (σ̂ < ε, damping
/// active; puma7 at q6 = 0), far = well-conditioned.
extern const std::vector<double> kPuma7Near;
extern const std::vector<double> kPuma7Far;
extern const std::vector<double> kPlanar2Near;
extern const std::vector<double> kPlanar2Far;

/// <source>/scenarios/<file>.
std::string ScenarioPath(const std::string& file);

/// One tick case: a solver after Reset(q), a fixed reference sample and the result of one tick.
struct TickCase {
  std::unique_ptr<AugmentedTaskSolver> solver;
  VectorQ q;
  ReferenceSample sample;
  TickResult result;
  /// Orientation origin R_W0 the Reset set (R_WE at q), for the parts timed alone.
  Eigen::Quaterniond q_W0 = Eigen::Quaterniond::Identity();
};

/// The joint limits of a case: the scenario's (puma7_artificial: 100 rad/s, they never bind),
/// none (StepLimitParams::enabled = false, the tick without its limit stage), or velocity
/// limits so tight (1e-4 rad/s) that they bind every tick.
enum class Limits { kScenario, kOff, kBinding };

/// Solver of a shipped scenario, reset at q; the reference is the scenario's, started at the
/// task values of q (as the ideal run does), sampled at t = 0.
/// @throws std::runtime_error if q does not fit the scenario's chain (and what LoadScenario throws)
/// `joint_centring` (1/s): the scenario's solver with the joint-centring objective at that gain.
std::unique_ptr<TickCase> MakeScenarioCase(const std::string& file, const std::vector<double>& q,
                                           Limits limits = Limits::kScenario,
                                           double joint_centring = 0.0);

/// A square task on a random chain of n = 2 or n ≥ 6 revolute joints (random origins within
/// 0.3 m, any rotation, random axes): n = 2: x (end effector), y (constraint); n ≥ 6: the full
/// pose and constraint rows q1..q(n−6). Reset at a random q; the reference is the task values
/// there plus 0.01 per row, at rest.
/// @throws std::invalid_argument for other n
std::unique_ptr<TickCase> MakeRandomCase(int n, unsigned seed);

/// q, reference sample and augmented J (rows × n) of every tick of the first `ticks` ticks of a
/// scenario's ideal run (q_{k+1} = q_k + δq_k).
struct Trajectory {
  std::vector<VectorQ> q;
  std::vector<ReferenceSample> sample;
  std::vector<Eigen::MatrixXd> J;
  double min_sigma = 0.0;  ///< smallest σ̂ along the way
  double max_sigma = 0.0;  ///< largest σ̂ along the way
};
Trajectory MakeTrajectory(const std::string& file, int ticks);

/// Configurations q0 + s·d, d = (1, …, 1)/√n, s from −amplitude to +amplitude (rad) in `steps`
/// steps: a slow motion that keeps q near q0 (in or out of the singular region) while J changes.
std::vector<VectorQ> MakeSweep(const VectorQ& base, int steps, double amplitude);

/// Index walking 0, 1, …, N−1, N−1, N−2, …, 0, 0, 1, … (a continuous replay, no jump).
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

/// Everything the benchmarks point at, built once; it must outlive the run.
struct Cases {
  // puma7_artificial and planar2_line, one case per benchmark (each keeps its solver's state).
  TickCase* puma_far = nullptr;
  TickCase* puma_near = nullptr;
  TickCase* puma_trajectory = nullptr;
  TickCase* puma_far_moving = nullptr;
  TickCase* puma_near_moving = nullptr;
  /// The same puma7 ticks without the limit stage (limits off) and with limits binding.
  TickCase* puma_far_off = nullptr;
  TickCase* puma_near_off = nullptr;
  TickCase* puma_far_moving_off = nullptr;
  TickCase* puma_near_moving_off = nullptr;
  TickCase* puma_far_moving_binding = nullptr;
  TickCase* puma_near_moving_binding = nullptr;
  /// puma7_artificial with solver.joint_centring 2/s (docs/design.md "Joint centring").
  TickCase* puma_far_centring = nullptr;
  TickCase* puma_near_centring = nullptr;
  TickCase* planar_far = nullptr;
  TickCase* planar_near = nullptr;
  TickCase* planar_far_moving = nullptr;
  TickCase* planar_near_moving = nullptr;
  /// Random chains n = 2, 7, 14: a static and a moving case each.
  std::vector<TickCase*> random_static;
  std::vector<TickCase*> random_moving;
  /// The first second of puma7_artificial's ideal run (leaves the wrist singularity, follows
  /// the triangle).
  Trajectory trajectory;
  /// Sweeps of ±0.5 mrad in 200 steps: puma7 far, near, planar2 far, near, then the random
  /// moving cases in order (never resized after set-up: the benchmarks keep pointers).
  std::vector<std::vector<VectorQ>> sweeps;
  std::vector<std::unique_ptr<TickCase>> owned;
};

/// Builds every case and ticks each once (so counters and parts see real values).
/// @throws what the scenario loader and the chain builder throw
std::unique_ptr<Cases> MakeCases();

/// One function per subject; each registers its benchmarks (names: see bench/README.md).
void RegisterTickBenchmarks(Cases* cases);
void RegisterBaselineBenchmarks(Cases* cases);
void RegisterMessageAuthBenchmarks();
void RegisterExperimentBenchmarks(Cases* cases);

}  // namespace bench
}  // namespace augtask
