#include "analysis/run_record.h"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <memory>
#include <stdexcept>

#include "core/output_file.h"

namespace augtask {

std::vector<std::string> RunCsvColumns(const Scenario& scenario) {
  std::vector<std::string> cols{"t"};
  for (std::size_t i = 0; i < scenario.initial_q.size(); ++i) {
    cols.push_back("q" + std::to_string(i + 1));
  }
  for (const ScenarioTask& task : scenario.tasks) {
    cols.push_back("xd_" + task.row.name);
    cols.push_back("x_" + task.row.name);
    cols.push_back("e_" + task.row.name);
  }
  for (const char* c : {"e_pos", "e_rot", "e_c", "sigma_hat", "sigma", "lambda", "w", "status"}) {
    cols.emplace_back(c);
  }
  return cols;
}

ErrorNorms CalcErrorNorms(const Scenario& scenario, const RunRecord& record) {
  ErrorNorms norms;
  for (std::size_t i = 0; i < scenario.tasks.size(); ++i) {
    const TaskRow& row = scenario.tasks[i].row;
    const double e2 = record.error[static_cast<int>(i)] * record.error[static_cast<int>(i)];
    if (row.priority == TaskPriority::kConstraint) {
      norms.constraint += e2;
    } else if (row.component <= TaskComponent::kPositionZ) {
      norms.position += e2;
    } else if (row.component <= TaskComponent::kOrientationZ) {
      norms.orientation += e2;
    } else {
      norms.constraint += e2;  // an end-effector-priority joint row counts with the constraint
    }
  }
  norms.position = std::sqrt(norms.position);
  norms.orientation = std::sqrt(norms.orientation);
  norms.constraint = std::sqrt(norms.constraint);
  return norms;
}

void WriteRunCsv(const Scenario& scenario, const std::vector<RunRecord>& records,
                 const std::string& path) {
  // Written under a temporary name and renamed when complete: never a partial CSV.
  OutputFile file(path);
  FILE* f = file.get();
  const std::vector<std::string> cols = RunCsvColumns(scenario);
  for (std::size_t i = 0; i < cols.size(); ++i) {
    std::fprintf(f, "%s%s", i ? "," : "", cols[i].c_str());
  }
  std::fprintf(f, "\n");
  for (const RunRecord& r : records) {
    std::fprintf(f, "%.15g", r.t);
    for (int i = 0; i < r.q.size(); ++i) std::fprintf(f, ",%.15g", r.q[i]);
    for (int i = 0; i < r.error.size(); ++i) {
      std::fprintf(f, ",%.15g,%.15g,%.15g", r.x_desired[i], r.x_actual[i], r.error[i]);
    }
    const ErrorNorms n = CalcErrorNorms(scenario, r);
    std::fprintf(f, ",%.15g,%.15g,%.15g,%.15g,%.15g,%.15g,%.15g,%d\n", n.position, n.orientation,
                 n.constraint, r.sigma_hat, r.sigma_exact, r.lambda, r.w, r.status);
  }
  file.Commit();
}

}  // namespace augtask
