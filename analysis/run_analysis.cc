#include "analysis/run_analysis.h"

#include <Eigen/SVD>
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <stdexcept>

#include "core/augmented_task_solver.h"
#include "core/output_file.h"

namespace augtask {

std::vector<TickAnalysis> AnalyzeRun(const Scenario& s, const std::vector<RunRecord>& records) {
  AugmentedTaskSolver solver = MakeSolver(s.solver_setup());
  const int n = solver.num_joints();
  const int rows = solver.num_rows();
  const double dt = s.timing.period;
  const VectorX& mask = solver.task().constraint_mask();
  std::vector<TickAnalysis> out;
  if (records.empty()) return out;

  // The reference as the run sampled it: started at the task values of the first record.
  Reference reference(s.TrajectorySpecs());
  VectorX x0;
  solver.Reset(records.front().q, true, &x0);
  reference.SetInitialValues(x0);
  ReferenceSample sample;
  VectorX gain(rows);
  for (int i = 0; i < rows; ++i) gain[i] = s.solver.gain[static_cast<std::size_t>(i)];

  MatrixJ J(rows, n);
  out.reserve(records.size());
  for (std::size_t k = 0; k < records.size(); ++k) {
    const RunRecord& r = records[k];
    TickAnalysis a;
    a.t = r.t;
    a.damped = r.lambda > 0.0;
    solver.CalcTaskJacobian(r.q, &J);
    const Eigen::MatrixXd Jd = J;
    Eigen::JacobiSVD<Eigen::MatrixXd> svd_J(Jd, Eigen::ComputeThinU);
    double best = -1.0;
    for (int i = 0; i < svd_J.singularValues().size(); ++i) {
      a.sigma.push_back(svd_J.singularValues()[i]);
      double along_c = 0.0;
      for (int row = 0; row < rows; ++row) {
        if (mask[row] != 0.0) along_c += svd_J.matrixU()(row, i) * svd_J.matrixU()(row, i);
      }
      if (along_c > best) {
        best = along_c;
        a.sigma_constraint = svd_J.singularValues()[i];
      }
    }

    // δx = δt (ẋ_d + K e) and the weights W of this tick.
    reference.Sample(r.t, &sample);
    const Eigen::VectorXd dx = dt * (sample.rate + gain.cwiseProduct(r.error));
    Eigen::VectorXd weight(rows);
    for (int i = 0; i < rows; ++i) weight[i] = 1.0 + mask[i] * (r.w - 1.0);

    // Eq. (17) on J̃ = W J, δx̃ = W δx, back to unweighted coordinates.
    const Eigen::MatrixXd Jw = weight.asDiagonal() * Jd;
    const Eigen::VectorXd dxw = weight.cwiseProduct(dx);
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(Jw, Eigen::ComputeThinU);
    const Eigen::VectorXd sv = svd.singularValues();
    const Eigen::VectorXd l2 = Eigen::VectorXd::Constant(sv.size(), r.lambda * r.lambda);
    const Eigen::VectorXd pass = sv.cwiseProduct(sv).cwiseQuotient(sv.cwiseProduct(sv) + l2);
    const Eigen::VectorXd ew =
        dxw - svd.matrixU() * pass.cwiseProduct(svd.matrixU().transpose() * dxw);
    const Eigen::VectorXd e_pred = ew.cwiseQuotient(weight);

    // The realised residual δx − J δq, δq from the next record's joints.
    Eigen::VectorXd e_real = Eigen::VectorXd::Zero(rows);
    if (k + 1 < records.size()) {
      const Eigen::VectorXd dq = records[k + 1].q - r.q;
      e_real = dx - Jd * dq;
      a.joint_speed = dq.cwiseAbs().maxCoeff() / dt;
    }
    double pe = 0.0, pc = 0.0, re = 0.0, rc = 0.0;
    for (int i = 0; i < rows; ++i) {
      double& p = mask[i] != 0.0 ? pc : pe;
      double& q = mask[i] != 0.0 ? rc : re;
      p += e_pred[i] * e_pred[i];
      q += e_real[i] * e_real[i];
    }
    a.predicted_e_E = std::sqrt(pe);
    a.predicted_e_C = std::sqrt(pc);
    if (k + 1 < records.size()) {
      a.realised_e_E = std::sqrt(re);
      a.realised_e_C = std::sqrt(rc);
    }
    out.push_back(std::move(a));
  }
  return out;
}

DampingErrorSplit CalcDampingErrorSplit(const std::vector<TickAnalysis>& analysis) {
  DampingErrorSplit split;
  double pe = 0.0, pc = 0.0, re = 0.0, rc = 0.0;
  for (std::size_t k = 0; k + 1 < analysis.size(); ++k) {  // the last has no realised step
    const TickAnalysis& a = analysis[k];
    if (!a.damped) continue;
    ++split.damped_ticks;
    pe += a.predicted_e_E * a.predicted_e_E;
    pc += a.predicted_e_C * a.predicted_e_C;
    re += a.realised_e_E * a.realised_e_E;
    rc += a.realised_e_C * a.realised_e_C;
    split.max_predicted_e_E = std::max(split.max_predicted_e_E, a.predicted_e_E);
    split.max_realised_e_E = std::max(split.max_realised_e_E, a.realised_e_E);
  }
  split.predicted_share_C = pe + pc > 0.0 ? pc / (pe + pc) : 0.0;
  split.realised_share_C = re + rc > 0.0 ? rc / (re + rc) : 0.0;
  return split;
}

void WriteAnalysisCsv(const std::vector<TickAnalysis>& analysis, const std::string& path) {
  OutputFile file(path);  // temporary name, checked, renamed: never a partial CSV
  FILE* f = file.get();
  const std::size_t p = analysis.empty() ? 0 : analysis.front().sigma.size();
  std::fprintf(f, "t");
  for (std::size_t i = 0; i < p; ++i) std::fprintf(f, ",sigma%zu", i + 1);
  std::fprintf(f,
               ",sigma_constraint,predicted_e_E,predicted_e_C,realised_e_E,realised_e_C,"
               "joint_speed,damped\n");
  for (const TickAnalysis& a : analysis) {
    std::fprintf(f, "%.15g", a.t);
    for (double v : a.sigma) std::fprintf(f, ",%.15g", v);
    std::fprintf(f, ",%.15g", a.sigma_constraint);
    std::fprintf(f, ",%.15g,%.15g,%.15g,%.15g,%.15g,%d\n", a.predicted_e_E, a.predicted_e_C,
                 a.realised_e_E, a.realised_e_C, a.joint_speed, a.damped ? 1 : 0);
  }
  file.Commit();
}

}  // namespace augtask
