#pragma once

#include <cstdio>
#include <string>
#include <vector>

#include "config/scenario.h"

namespace augtask {

/// One tick of a run, as written to the run's CSV (one row per tick).
struct RunRecord {
  double t = 0.0;             ///< sim time of the state q (s)
  VectorQ q;                  ///< joint positions the tick started from
  VectorX x_desired;          ///< x_d per task row
  VectorX x_actual;           ///< x per task row
  VectorX error;              ///< e per task row
  double sigma_hat = 0.0;     ///< σ̂_n (estimator)
  double sigma_exact = 0.0;   ///< σ_n by exact SVD of J(q)
  double lambda = 0.0;        ///< λ
  double w = 1.0;             ///< w
  int status = 0;             ///< TickStatus as int
};

/// Column names of a run CSV for this scenario:
/// t, q1..qn, then per task row R: xd_R, x_R, e_R; then e_pos (norm of the end-effector
/// position-row errors, m), e_rot (norm of the end-effector orientation-row errors, rad),
/// e_c (norm of the constraint-row errors), sigma_hat, sigma, lambda, w, status.
std::vector<std::string> RunCsvColumns(const Scenario& scenario);

/// Norms of the end-effector position, orientation and constraint errors of one record.
struct ErrorNorms {
  double position = 0.0;     ///< m
  double orientation = 0.0;  ///< rad
  double constraint = 0.0;   ///< units of the constraint rows
};
ErrorNorms CalcErrorNorms(const Scenario& scenario, const RunRecord& record);

/// Writes records as CSV (header line, then one line per record, "%.15g" numbers).
/// @throws std::runtime_error naming the path if it cannot be written.
void WriteRunCsv(const Scenario& scenario, const std::vector<RunRecord>& records,
                 const std::string& path);

}  // namespace augtask
