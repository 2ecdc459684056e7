#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>
#include <stdexcept>

#include "bench/tick_bench.h"
#include "config/scenario.h"
#include "core/kinematic_chain.h"
#include "core/task.h"

namespace augtask {
namespace bench {
namespace {

constexpr double kPi = 3.14159265358979323846;

VectorQ ToVectorQ(const std::vector<double>& q) {
  return Eigen::Map<const Eigen::VectorXd>(q.data(), static_cast<Eigen::Index>(q.size()));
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

// The orientation origin a Reset at q sets: R_WE(q).
Eigen::Quaterniond OrientationAt(const AugmentedTaskSolver& solver, const VectorQ& q) {
  Eigen::Isometry3d X_WE;
  solver.chain().CalcPose(q, &X_WE);
  return Eigen::Quaterniond(X_WE.linear());
}

}  // namespace

const std::vector<double> kPuma7Near = {0.0, -kPi / 8, 0.0, -3 * kPi / 8, 0.0, 0.0, 0.0};
const std::vector<double> kPuma7Far = {0.3, -0.6, 0.2, -1.2, 0.5, 0.8, 0.1};
const std::vector<double> kPlanar2Near = {0.0, 0.001};
const std::vector<double> kPlanar2Far = {0.0, 1.5};

std::string ScenarioPath(const std::string& file) {
  return std::string(AUGTASK_SOURCE_DIR) + "/scenarios/" + file;
}

std::unique_ptr<TickCase> MakeScenarioCase(const std::string& file, const std::vector<double>& q,
                                           Limits limits, double joint_centring) {
  Scenario scenario = LoadScenario(ScenarioPath(file));
  scenario.solver.joint_centring = joint_centring;
  SolverSetup setup = scenario.solver_setup();
  setup.params.limits.enabled = limits != Limits::kOff;
  if (limits == Limits::kBinding) {
    setup.params.limits.velocity.assign(scenario.initial_q.size(), 1e-4);
  }
  auto c = std::make_unique<TickCase>();
  c->solver = std::make_unique<AugmentedTaskSolver>(MakeSolver(setup));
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
  c->q_W0 = OrientationAt(*c->solver, c->q);
  return c;
}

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
  params.estimator_sweeps = 1;
  auto c = std::make_unique<TickCase>();
  c->solver = std::make_unique<AugmentedTaskSolver>(std::move(chain),
                                                    AugmentedTask(std::move(rows), n), params,
                                                    /*period=*/0.001);
  std::mt19937 rng(seed + 1000u);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  c->q.resize(n);
  for (int i = 0; i < n; ++i) c->q[i] = uniform(rng);
  VectorX x0;
  c->solver->Reset(c->q, true, &x0);
  c->sample.value = x0.array() + 0.01;
  c->sample.rate.setZero(x0.size());
  c->result = c->solver->MakeResult();
  c->q_W0 = OrientationAt(*c->solver, c->q);
  return c;
}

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
    reference.Sample(k * scenario.timing.period, &sample);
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

std::vector<VectorQ> MakeSweep(const VectorQ& base, int steps, double amplitude) {
  const VectorQ d = VectorQ::Ones(base.size()) / std::sqrt(static_cast<double>(base.size()));
  std::vector<VectorQ> qs;
  for (int k = 0; k < steps; ++k) {
    const double s = amplitude * (2.0 * k / (steps - 1) - 1.0);
    qs.push_back(base + s * d);
  }
  return qs;
}

std::unique_ptr<Cases> MakeCases() {
  auto cases = std::make_unique<Cases>();
  Cases& c = *cases;
  const auto add = [&](std::unique_ptr<TickCase> tick_case) {
    c.owned.push_back(std::move(tick_case));
    return c.owned.back().get();
  };
  c.puma_far = add(MakeScenarioCase("puma7_artificial.yaml", kPuma7Far));
  c.puma_near = add(MakeScenarioCase("puma7_artificial.yaml", kPuma7Near));
  const std::string puma = "puma7_artificial.yaml";
  c.puma_far_off = add(MakeScenarioCase(puma, kPuma7Far, Limits::kOff));
  c.puma_near_off = add(MakeScenarioCase(puma, kPuma7Near, Limits::kOff));
  c.puma_far_moving_off = add(MakeScenarioCase(puma, kPuma7Far, Limits::kOff));
  c.puma_near_moving_off = add(MakeScenarioCase(puma, kPuma7Near, Limits::kOff));
  c.puma_far_moving_binding = add(MakeScenarioCase(puma, kPuma7Far, Limits::kBinding));
  c.puma_near_moving_binding = add(MakeScenarioCase(puma, kPuma7Near, Limits::kBinding));
  c.puma_far_centring = add(MakeScenarioCase(puma, kPuma7Far, Limits::kScenario, 2.0));
  c.puma_near_centring = add(MakeScenarioCase(puma, kPuma7Near, Limits::kScenario, 2.0));
  c.planar_far = add(MakeScenarioCase("planar2_line.yaml", kPlanar2Far));
  c.planar_near = add(MakeScenarioCase("planar2_line.yaml", kPlanar2Near));
  c.puma_trajectory = add(MakeScenarioCase("puma7_artificial.yaml", kPuma7Near));
  c.puma_far_moving = add(MakeScenarioCase("puma7_artificial.yaml", kPuma7Far));
  c.puma_near_moving = add(MakeScenarioCase("puma7_artificial.yaml", kPuma7Near));
  c.planar_far_moving = add(MakeScenarioCase("planar2_line.yaml", kPlanar2Far));
  c.planar_near_moving = add(MakeScenarioCase("planar2_line.yaml", kPlanar2Near));
  constexpr int kSweepSteps = 200;
  constexpr double kSweepAmplitude = 5e-4;  // rad
  c.sweeps.reserve(16);
  for (const std::vector<double>* q : {&kPuma7Far, &kPuma7Near, &kPlanar2Far, &kPlanar2Near}) {
    c.sweeps.push_back(MakeSweep(ToVectorQ(*q), kSweepSteps, kSweepAmplitude));
  }
  for (int n : {2, 7, 14}) {
    const unsigned seed = 2024u + static_cast<unsigned>(n);
    c.random_static.push_back(add(MakeRandomCase(n, seed)));
    c.random_moving.push_back(add(MakeRandomCase(n, seed)));
    c.sweeps.push_back(MakeSweep(c.random_moving.back()->q, kSweepSteps, kSweepAmplitude));
  }
  c.trajectory = MakeTrajectory("puma7_artificial.yaml", 1000);
  for (auto& tick_case : c.owned) {
    tick_case->solver->Tick(tick_case->q, tick_case->sample, &tick_case->result);
  }
  return cases;
}

}  // namespace bench
}  // namespace augtask
