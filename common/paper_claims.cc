#include "common/paper_claims.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace augtask {
namespace {

std::string Fmt(const char* format, double value) {
  char buf[96];
  std::snprintf(buf, sizeof buf, format, value);
  return buf;
}

ClaimResult Claim(std::string claim, std::string measured, std::string bound, bool pass) {
  return ClaimResult{std::move(claim), std::move(measured), std::move(bound), pass};
}

// Index of the first record with σ̂ < ε, or -1.
long FirstSingular(const std::vector<RunRecord>& r, double epsilon) {
  for (std::size_t k = 0; k < r.size(); ++k) {
    if (r[k].sigma_hat < epsilon) return static_cast<long>(k);
  }
  return -1;
}

void CheckEstimator(const std::vector<RunRecord>& r, std::vector<ClaimResult>* out) {
  double below = 0.0, above = 0.0;
  for (const RunRecord& rec : r) {
    below = std::max(below, rec.sigma_exact - rec.sigma_hat);
    above = std::max(above, rec.sigma_hat - rec.sigma_exact);
  }
  out->push_back(Claim("sigma-hat never undershoots the exact sigma_n (every tick)",
                       Fmt("max (sigma - sigma-hat) = %.2e", below), "<= 1e-12", below <= 1e-12));
  out->push_back(Claim("sigma-hat never lags above the exact sigma_n (every tick)",
                       Fmt("max (sigma-hat - sigma) = %.2e", above), "<= 1e-8", above <= 1e-8));
}

void CheckPlanarLine(const Scenario& s, const std::vector<RunRecord>& r,
                     std::vector<ClaimResult>* out) {
  const double eps = s.solver.schedule.epsilon;
  const long k0 = FirstSingular(r, eps);
  out->push_back(Claim("the arm reaches the artificial singularity (sigma-hat < epsilon)",
                       k0 < 0 ? std::string("never") : Fmt("first at t = %.3f s", r[k0].t),
                       Fmt("sigma-hat < %.3g", eps), k0 >= 0));
  if (k0 < 0) return;
  double pre = 0.0, q2 = 0.0, e_e = 0.0, e_c = 0.0;
  long lambda_bad = 0;
  for (std::size_t k = 0; k < r.size(); ++k) {
    const ErrorNorms n = CalcErrorNorms(s, r[k]);
    if (static_cast<long>(k) < k0) {
      pre = std::max({pre, n.position, n.constraint});
    } else {
      q2 = std::max(q2, std::abs(r[k].q[1]));
      e_e = std::max(e_e, n.position);
    }
    e_c = std::max(e_c, n.constraint);
    if ((r[k].lambda > 0.0) != (r[k].sigma_hat < eps)) ++lambda_bad;
  }
  const double e_c_at_k0 = CalcErrorNorms(s, r[k0]).constraint;
  const double e_c_end = CalcErrorNorms(s, r.back()).constraint;
  out->push_back(Claim("both x_E and x_C are tracked until the arm stretches",
                       Fmt("max(‖e_E‖, ‖e_C‖) = %.2e m", pre), "< 1e-3 m", pre < 1e-3));
  out->push_back(Claim("the arm then stays stretched out (q2 ~ 0)",
                       Fmt("max ‖q2‖ = %.3g rad", q2), "<= 0.05 rad", q2 <= 0.05));
  out->push_back(Claim("the error on the secondary task x_C grows",
                       Fmt("‖e_C‖ end = %.3g m", e_c_end),
                       Fmt(">= 10 ‖e_C‖ at singularity = %.2e m", 10 * e_c_at_k0),
                       e_c_end >= 10 * e_c_at_k0 && e_c_end > 1e-2));
  out->push_back(Claim("the end-effector keeps tracking x_E accurately",
                       Fmt("max ‖e_E‖ = %.2e m", e_e),
                       Fmt("<= 0.02 max ‖e_C‖ = %.2e m", 0.02 * e_c), e_e <= 0.02 * e_c));
  out->push_back(Claim("damping is active exactly while sigma-hat < epsilon (Fig. 3)",
                       Fmt("%.0f ticks disagree", static_cast<double>(lambda_bad)), "0",
                       lambda_bad == 0));
}

double TrianglePeriod(const Scenario& s) {
  for (const ScenarioTask& t : s.tasks) {
    if (t.reference.type == TrajectoryType::kTriangle) return t.reference.period;
  }
  return 0.0;
}

void CheckPumaTracking(const Scenario& s, const std::vector<RunRecord>& r, double after,
                       std::vector<ClaimResult>* out) {
  double e_p = 0.0, e_r = 0.0;
  for (const RunRecord& rec : r) {
    if (rec.t < after) continue;
    const ErrorNorms n = CalcErrorNorms(s, rec);
    e_p = std::max(e_p, n.position);
    e_r = std::max(e_r, n.orientation);
  }
  const std::string when = after > 0.0 ? Fmt(" after t = %.1f s", after) : " throughout";
  out->push_back(Claim("end-effector position tracking is accurate" + when,
                       Fmt("max ‖e_p‖ = %.2e m", e_p), "<= 1e-3 m", e_p <= 1e-3));
  out->push_back(Claim("end-effector orientation tracking is accurate" + when,
                       Fmt("max ‖e_o‖ = %.2e rad", e_r), "<= 1e-3 rad", e_r <= 1e-3));
}

void CheckArtificial(const Scenario& s, const std::vector<RunRecord>& r,
                     std::vector<ClaimResult>* out) {
  CheckPumaTracking(s, r, 0.2, out);
  // q3 (index 2) leaves 0, then returns.
  long left = -1, back = -1;
  double q3max = 0.0;
  for (std::size_t k = 0; k < r.size(); ++k) {
    const double q3 = std::abs(r[k].q[2]);
    q3max = std::max(q3max, q3);
    if (left < 0 && q3 > 0.01) left = static_cast<long>(k);
    if (left >= 0 && back < 0 && q3 < 1e-3) back = static_cast<long>(k);
  }
  out->push_back(Claim("the constraint variable q3 deviates at first (Fig. 5)",
                       Fmt("max ‖q3‖ = %.3g rad", q3max), "> 0.01 rad", left >= 0));
  const double back_after = back >= 0 && left >= 0 ? r[back].t - r[left].t : INFINITY;
  out->push_back(Claim("q3 comes back to its reference x_C = 0",
                       std::isfinite(back_after) ? Fmt("‖q3‖ < 1e-3 rad %.3f s after leaving",
                                                       back_after)
                                                 : std::string("never"),
                       "within 0.5 s", back_after <= 0.5));
  const double q5 = r.back().q[4], q7 = r.back().q[6];
  const double d5 = std::abs(std::abs(q5) - M_PI / 2), d7 = std::abs(std::abs(q7) - M_PI / 2);
  out->push_back(Claim("the wrist angles q5 and q7 rotate by +-pi/2, opposite signs",
                       Fmt("q5 = %.3f rad, ", q5) + Fmt("q7 = %.3f rad", q7),
                       "each within 0.1 rad of +-pi/2, opposite signs",
                       d5 <= 0.1 && d7 <= 0.1 && q5 * q7 < 0));
  // Periodic artificial singularity: sigma-hat < eps in every full period of the reference.
  const double period = TrianglePeriod(s);
  int periods = 0, missing = 0;
  if (period > 0.0) {
    periods = static_cast<int>(std::floor(s.duration / period + 1e-9));
    for (int p = 0; p < periods; ++p) {
      bool hit = false;
      for (const RunRecord& rec : r) {
        if (rec.t >= p * period && rec.t < (p + 1) * period &&
            rec.sigma_hat < s.solver.schedule.epsilon) {
          hit = true;
          break;
        }
      }
      if (!hit) ++missing;
    }
  }
  out->push_back(Claim("the artificial singularity recurs in every period (Fig. 6)",
                       Fmt("%.0f periods without sigma-hat < epsilon", missing) +
                           Fmt(" of %.0f", periods),
                       "0, with >= 1 period", periods > 0 && missing == 0));
}

void CheckKinematic(const Scenario& s, const std::vector<RunRecord>& r,
                    std::vector<ClaimResult>* out) {
  CheckPumaTracking(s, r, 0.0, out);
  double exit_t = INFINITY;
  for (const RunRecord& rec : r) {
    if (rec.sigma_exact > s.solver.schedule.epsilon) {
      exit_t = rec.t;
      break;
    }
  }
  out->push_back(Claim("the arm leaves the kinematic singularity fast (Fig. 8)",
                       std::isfinite(exit_t) ? Fmt("sigma_7 > epsilon at t = %.3f s", exit_t)
                                             : std::string("never"),
                       "within 0.2 s", exit_t <= 0.2));
  double q3max = 0.0;
  for (const RunRecord& rec : r) q3max = std::max(q3max, std::abs(rec.q[2]));
  out->push_back(Claim("q3 is kept close to its reference throughout (Fig. 7)",
                       Fmt("max ‖q3‖ = %.2e rad", q3max), "<= 1e-3 rad", q3max <= 1e-3));
}

}  // namespace

std::vector<ClaimResult> CheckPaperClaims(const Scenario& scenario,
                                          const std::vector<RunRecord>& records) {
  std::vector<ClaimResult> out;
  if (records.empty()) {
    out.push_back(Claim("the run has records", "0 records", ">= 1", false));
    return out;
  }
  if (scenario.claims == "planar_line") {
    CheckPlanarLine(scenario, records, &out);
  } else if (scenario.claims == "artificial_singularity") {
    CheckArtificial(scenario, records, &out);
  } else if (scenario.claims == "kinematic_singularity") {
    CheckKinematic(scenario, records, &out);
  }
  CheckEstimator(records, &out);
  return out;
}

std::vector<RunRecord> ReadRunCsv(const Scenario& scenario, const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open the run CSV");
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error(path + ": empty CSV");
  const std::vector<std::string> expected = RunCsvColumns(scenario);
  std::vector<std::string> header;
  {
    std::stringstream ss(line);
    std::string col;
    while (std::getline(ss, col, ',')) header.push_back(col);
  }
  if (header != expected) {
    throw std::runtime_error(path + ": the columns do not match scenario " + scenario.name);
  }
  const int n = static_cast<int>(scenario.initial_q.size());
  const int rows = static_cast<int>(scenario.tasks.size());
  std::vector<RunRecord> records;
  long line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    std::vector<double> v;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) v.push_back(std::strtod(cell.c_str(), nullptr));
    if (v.size() != expected.size()) {
      throw std::runtime_error(path + ": line " + std::to_string(line_no) + " has " +
                               std::to_string(v.size()) + " fields, expected " +
                               std::to_string(expected.size()));
    }
    RunRecord r;
    std::size_t c = 0;
    r.t = v[c++];
    r.q.resize(n);
    for (int i = 0; i < n; ++i) r.q[i] = v[c++];
    r.x_desired.resize(rows);
    r.x_actual.resize(rows);
    r.error.resize(rows);
    for (int i = 0; i < rows; ++i) {
      r.x_desired[i] = v[c++];
      r.x_actual[i] = v[c++];
      r.error[i] = v[c++];
    }
    c += 3;  // e_pos, e_rot, e_c are derived
    r.sigma_hat = v[c++];
    r.sigma_exact = v[c++];
    r.lambda = v[c++];
    r.w = v[c++];
    r.status = static_cast<int>(v[c++]);
    records.push_back(r);
  }
  return records;
}

}  // namespace augtask
