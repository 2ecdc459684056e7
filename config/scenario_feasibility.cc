// The feasibility checks at load (docs/scenario.md "Feasibility at load"): what would make the
// solver run fully damped, or fail, from its first tick, found before the first tick. Errors
// throw "FILE: key 'K': PROBLEM"; warnings go into Scenario::warnings in the same form.
#include <Eigen/SVD>

#include <cmath>
#include <sstream>
#include <string>

#include "config/scenario_sections.h"
#include "core/task.h"

namespace augtask {
namespace {

std::string Number(double v) {
  std::ostringstream text;
  text << v;
  return text.str();
}

// The smallest of the task Jacobian's min(rows, n) singular values at q, and the rows its left
// singular vector is made of (|u_r| ≥ 0.3), to name them.
double SmallestSigma(const KinematicChain& chain, const AugmentedTask& task,
                     const std::vector<double>& q0, std::string* rows) {
  const int n = chain.num_joints();
  VectorQ q(n);
  for (int i = 0; i < n; ++i) q[i] = q0[static_cast<std::size_t>(i)];
  Eigen::Isometry3d X_WE;
  Jacobian6 J_WE(6, n);
  ChainFrames frames;
  chain.CalcPoseAndJacobian(q, &X_WE, &J_WE, &frames);
  MatrixJ J(task.num_rows(), n);
  task.CalcJacobian(J_WE, &J);
  VectorX x(task.num_rows());
  task.CalcLinkRows(chain, frames, &J, &x);
  const Eigen::MatrixXd Jd = J;
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(Jd, Eigen::ComputeThinU);
  const Eigen::Index last = svd.singularValues().size() - 1;
  const Eigen::VectorXd u = svd.matrixU().col(last);
  for (int r = 0; r < task.num_rows(); ++r) {
    if (std::abs(u[r]) >= 0.3) *rows += std::string(rows->empty() ? "" : ", ") + task.row(r).name;
  }
  return svd.singularValues()[last];
}

}  // namespace

void CheckFeasibility(MapReader& top, const KinematicChain& chain, Scenario* s) {
  const int n = chain.num_joints();
  const int rows = static_cast<int>(s->tasks.size());
  const std::string& file = top.file();
  auto warn = [&](const std::string& key, const std::string& text) {
    s->warnings.push_back(file + ": key '" + key + "': " + text);
  };
  const std::string counts = std::to_string(rows) + " task rows on " + std::to_string(n) + " joints";
  if (rows > n) {
    top.Fail("tasks", counts + ": the augmented task has at most one row per joint (the paper's: m "
                      "end-effector rows and n - m constraint rows); remove rows");
  }
  if (rows < n) {
    if (s->solver.schedule.lambda_max == 0.0) {
      top.Fail("solver.lambda_max", "0 with " + counts + ": the normal matrix of eq. (12) is "
                                    "singular without damping; every tick would fail");
    }
    warn("tasks", counts + ": sigma_hat estimates the n-th singular value, 0 with fewer rows "
                  "than joints, so every tick is damped (lambda = lambda_max, w = w_min); the "
                  "paper's task is square (n - m constraint rows)");
  }
  AugmentedTask task(s->TaskRows(), n);
  task.BindLinks(chain);
  std::string named;
  const double sigma = SmallestSigma(chain, task, s->initial_q, &named);
  // The paper's singularity studies (claims) start at their singularity on purpose (§4).
  const bool studied = s->claims == "artificial_singularity" || s->claims == "kinematic_singularity";
  if (sigma < kSingularStart && !studied) {
    warn("initial_q", "the start is singular for the task: the smallest singular value of J is " +
                          Number(sigma) + " (below " + Number(kSingularStart) +
                          "), along the rows " + named +
                          "; the first ticks are fully damped (lambda = lambda_max, w = w_min) "
                          "and those rows move only as the arm leaves the singularity");
  }
  const double margin = s->solver.limits.position_margin;
  for (int i = 0; i < n; ++i) {
    const JointLimits& lim = chain.limits(i);
    const double q = s->initial_q[static_cast<std::size_t>(i)];
    const double below = q - (lim.lower + margin), above = (lim.upper - margin) - q;
    if (below < 0.0 || above < 0.0) {
      warn("initial_q[" + std::to_string(i) + "]",
           Number(q) + " is inside solver.position_margin " + Number(margin) + " of the " +
               (below < 0.0 ? "lower limit " + Number(lim.lower) : "upper limit " +
                Number(lim.upper)) + " of " + chain.joint_names()[static_cast<std::size_t>(i)] +
               ": the solver lets it stay there, never deeper, until the task moves it out");
    }
  }
}

}  // namespace augtask
