#include "analysis/paper_claims.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "analysis/run_analysis.h"
#include "core/bounded_file.h"

namespace augtask {
namespace {

std::string Fmt(const char* format, double value) {
  char buf[96];
  std::snprintf(buf, sizeof buf, format, value);
  return buf;
}

ClaimResult Claim(std::string claim, std::string over, std::string measured, std::string bound,
                  bool pass) {
  return ClaimResult{
      std::move(claim), std::move(over), std::move(measured), std::move(bound), pass, true};
}

// A measured figure shown beside the claims, not a pass/fail check.
ClaimResult Finding(std::string claim, std::string over, std::string measured) {
  return ClaimResult{std::move(claim), std::move(over), std::move(measured), "-", true, false};
}

std::string At(const char* format, double value, double t) {
  return Fmt(format, value) + Fmt(" at t = %.3f s", t);
}

// Index of the first record with σ̂ < ε, or -1.
long FirstSingular(const std::vector<RunRecord>& r, double epsilon) {
  for (std::size_t k = 0; k < r.size(); ++k) {
    if (r[k].sigma_hat < epsilon) return static_cast<long>(k);
  }
  return -1;
}

// Peak and RMS of the end-effector position and orientation errors over [k0, k1).
struct Tracking {
  double peak_p = 0.0, t_p = 0.0, peak_r = 0.0, t_r = 0.0, rms_p = 0.0, rms_r = 0.0;
  double peak_c = 0.0;
};
Tracking CalcTracking(const Scenario& s, const std::vector<RunRecord>& r, std::size_t k0 = 0,
                      std::size_t k1 = static_cast<std::size_t>(-1)) {
  Tracking out;
  k1 = std::min(k1, r.size());
  for (std::size_t k = k0; k < k1; ++k) {
    const ErrorNorms n = CalcErrorNorms(s, r[k]);
    if (n.position > out.peak_p) out.peak_p = n.position, out.t_p = r[k].t;
    if (n.orientation > out.peak_r) out.peak_r = n.orientation, out.t_r = r[k].t;
    out.peak_c = std::max(out.peak_c, n.constraint);
    out.rms_p += n.position * n.position;
    out.rms_r += n.orientation * n.orientation;
  }
  const double count = k1 > k0 ? static_cast<double>(k1 - k0) : 1.0;
  out.rms_p = std::sqrt(out.rms_p / count);
  out.rms_r = std::sqrt(out.rms_r / count);
  return out;
}

// Whole-run σ̂ against the exact σ_n of J (the records' sigma_exact).
void CheckEstimator(const Scenario& s, const std::vector<RunRecord>& r,
                    std::vector<ClaimResult>* out) {
  if (s.solver.sigma_of == SigmaOf::kWeightedJ) {
    out->push_back(Finding("sigma-hat estimates sigma_n of W J, not of J (solver.sigma_of: WJ)",
                           "whole run", "estimator claims not checked"));
    return;
  }
  double below = 0.0, above = 0.0;
  double t_below = 0.0, t_above = 0.0;
  for (const RunRecord& rec : r) {
    if (rec.sigma_exact - rec.sigma_hat > below)
      below = rec.sigma_exact - rec.sigma_hat, t_below = rec.t;
    if (rec.sigma_hat - rec.sigma_exact > above)
      above = rec.sigma_hat - rec.sigma_exact, t_above = rec.t;
  }
  // Bounds: rounding (1e-14, a few ulps of sigma_1 ~ 1); the largest lag measured is 1.2e-12
  // (puma7_artificial, one Jacobi sweep per tick), bound at ~3x. A frozen estimate lags 1e-2+.
  out->push_back(
      Claim("sigma-hat never undershoots the exact sigma_n (a lower estimate only "
            "by rounding)",
            "max (sigma_n - sigma-hat), every tick", At("%.2e", below, t_below), "<= 1e-14",
            below <= 1e-14));
  out->push_back(
      Claim("sigma-hat does not lag above the exact sigma_n (one warm-started sweep "
            "per tick suffices)",
            "max (sigma-hat - sigma_n), every tick", At("%.2e", above, t_above), "<= 4e-12",
            above <= 4e-12));
}

// The damping error of eq. (17), while damped: its share along the constraint rows (eq. 18),
// against plain DLS (w = 1): what the weighting buys.
void CheckDampingErrorSplit(const Scenario& s, const std::vector<RunRecord>& r,
                            const std::vector<RunRecord>* dls, std::vector<ClaimResult>* out) {
  const DampingErrorSplit wdls = CalcDampingErrorSplit(AnalyzeRun(s, r));
  const std::string over =
      "while damped (lambda > 0): sum ‖e_C‖^2 / sum ‖e‖^2 of the realised "
      "dx - J dq (eq. 17 predicts it)";
  const std::string measured = Fmt("%.4f", wdls.realised_share_C) +
                               Fmt(" (eq. 17: %.4f)", wdls.predicted_share_C) +
                               Fmt(", %.0f damped ticks", static_cast<double>(wdls.damped_ticks));
  if (dls == nullptr) {
    out->push_back(
        Claim("while damped, the error lies along the constraint rows (eq. 18), "
              "more than with plain DLS",
              over, measured, "no DLS run given (--dls-csv)", false));
    return;
  }
  const DampingErrorSplit plain = CalcDampingErrorSplit(AnalyzeRun(s, *dls));
  // What w buys: the end-effector part of the damping error (1 − share) against plain DLS's.
  // Measured 183× (puma7_artificial) to 2040× (planar2_line) smaller; bound at 60×.
  const double e_w = 1.0 - wdls.realised_share_C, e_d = 1.0 - plain.realised_share_C;
  out->push_back(
      Claim("while damped, the error lies along the constraint rows (eq. 18), far more than with "
            "plain DLS (w = 1)",
            over,
            measured + Fmt("; end-effector part %.2e", e_w) +
                (e_w > 0.0 ? Fmt(", %.0fx smaller than DLS's", e_d / e_w) : std::string()),
            Fmt("end-effector part <= DLS's / 60 = %.2e", e_d / 60.0) +
                Fmt(" (DLS share along x_C %.4f)", plain.realised_share_C),
            wdls.damped_ticks > 0 && e_w <= e_d / 60.0));
  out->push_back(Finding("eq. (17) predicts the realised split", "while damped, share along x_C",
                         Fmt("predicted %.6f, ", wdls.predicted_share_C) +
                             Fmt("realised %.6f", wdls.realised_share_C)));
}

void CheckPlanarLine(const Scenario& s, const std::vector<RunRecord>& r,
                     const std::vector<RunRecord>* dls, std::vector<ClaimResult>* out) {
  const double eps = s.solver.schedule.epsilon;
  const long k0 = FirstSingular(r, eps);
  out->push_back(Claim("the arm reaches the artificial singularity (sigma-hat < epsilon)",
                       "first tick with sigma-hat < epsilon, whole run",
                       k0 < 0 ? std::string("never") : Fmt("t = %.3f s", r[k0].t),
                       Fmt("exists (epsilon = %.3g)", eps), k0 >= 0));
  if (k0 < 0) return;
  double pre = 0.0, t_pre = 0.0, q2 = 0.0, t_q2 = 0.0;
  for (std::size_t k = 0; k < r.size(); ++k) {
    const ErrorNorms n = CalcErrorNorms(s, r[k]);
    if (static_cast<long>(k) < k0) {
      const double e = std::max(n.position, n.constraint);
      if (e > pre) pre = e, t_pre = r[k].t;
    } else if (std::abs(r[k].q[1]) > q2) {
      q2 = std::abs(r[k].q[1]), t_q2 = r[k].t;
    }
  }
  // Bounds: 1.3x the measured 2.4e-4 m (the peak is the last tick before the singular region;
  // the open loop, K = 0, gives 3.7e-4 m there), ~3x the measured 1.2e-2 rad and 5.4e-4 m.
  out->push_back(Claim("both x_E and x_C are tracked until the arm stretches",
                       Fmt("max(‖e_E‖, ‖e_C‖), t in [0, %.3f) s", r[k0].t),
                       At("%.2e m", pre, t_pre), "<= 3e-4 m", pre <= 3e-4));
  out->push_back(Claim("the arm then stays stretched out (q2 ~ 0)",
                       Fmt("max |q2|, t in [%.3f s, end]", r[k0].t), At("%.3g rad", q2, t_q2),
                       "<= 0.035 rad", q2 <= 0.035));
  const Tracking w = CalcTracking(s, r);
  std::string dls_bound = "; no DLS run given (--dls-csv)";
  bool beats = false;
  if (dls != nullptr) {
    const Tracking d = CalcTracking(s, *dls);
    dls_bound = Fmt(" and < plain DLS's %.2e m", d.peak_p);
    beats = w.peak_p < d.peak_p;
  }
  out->push_back(Claim("the end-effector keeps tracking x_E accurately", "max ‖e_E‖, whole run",
                       At("%.2e m", w.peak_p, w.t_p), "<= 1.6e-3 m" + dls_bound,
                       w.peak_p <= 1.6e-3 && beats));
  out->push_back(
      Finding("the error on the secondary task x_C grows (geometry: x_C leaves the "
              "reach)",
              "‖e_C‖ at the end", Fmt("%.3g m", CalcErrorNorms(s, r.back()).constraint)));
  CheckDampingErrorSplit(s, r, dls, out);
}

// Largest gap, in reference time, between consecutive dips of sigma-hat below epsilon.
void CheckRecurrence(const Scenario& s, const std::vector<RunRecord>& r,
                     std::vector<ClaimResult>* out) {
  // The triangle reference in y passes its start value (the singular configuration) twice
  // per period: a dip is due every half period.
  double period = 0.0;
  for (const ScenarioTask& t : s.tasks) {
    if (t.reference.type == TrajectoryType::kTriangle) period = t.reference.period;
  }
  const double half = period / 2.0;
  int windows = 0, missing = 0;
  if (half > 0.0) {
    windows = static_cast<int>(std::floor(s.duration / half + 1e-9));
    for (int p = 0; p < windows; ++p) {
      bool hit = false;
      for (const RunRecord& rec : r) {
        if (rec.t >= p * half && rec.t < (p + 1) * half &&
            rec.sigma_hat < s.solver.schedule.epsilon) {
          hit = true;
          break;
        }
      }
      if (!hit) ++missing;
    }
  }
  // A finding, not a claim that can fail: the reference passes the singular configuration
  // every half period whatever the solver does (every broken solver of the mutation tests
  // shows it too); Fig. 6 plots it.
  out->push_back(Finding("the artificial singularity recurs every time y passes it (Fig. 6)",
                         Fmt("%.2f s windows (half the reference period) without sigma-hat < "
                             "epsilon, whole run",
                             half),
                         Fmt("%.0f", missing) + Fmt(" of %.0f", windows)));
}

void CheckArtificial(const Scenario& s, const std::vector<RunRecord>& r,
                     const std::vector<RunRecord>* dls, std::vector<ClaimResult>* out) {
  // End-effector tracking over the whole run. The start is at the artificial singularity:
  // the first passage has a transient; its peak is bounded by plain DLS's (the ablation the
  // weighting is meant to beat), not cut out by a window.
  const Tracking w = CalcTracking(s, r);
  if (dls == nullptr) {
    out->push_back(Claim("end-effector tracking is accurate (peak below plain DLS's)",
                         "peak ‖e_p‖, whole run", At("%.2e m", w.peak_p, w.t_p),
                         "no DLS run given (--dls-csv)", false));
  } else {
    const Tracking d = CalcTracking(s, *dls);
    out->push_back(Claim("end-effector position tracking is accurate, first passage included",
                         "peak ‖e_p‖, whole run", At("%.2e m", w.peak_p, w.t_p),
                         At("< plain DLS's peak %.2e m", d.peak_p, d.t_p), w.peak_p < d.peak_p));
    out->push_back(Claim("end-effector orientation tracking is accurate, first passage included",
                         "peak ‖e_o‖, whole run", At("%.2e rad", w.peak_r, w.t_r),
                         At("< plain DLS's peak %.2e rad", d.peak_r, d.t_r), w.peak_r < d.peak_r));
    out->push_back(Claim("end-effector position tracking is accurate on average",
                         "RMS ‖e_p‖, whole run", Fmt("%.2e m", w.rms_p),
                         Fmt("< plain DLS's %.2e m", d.rms_p), w.rms_p < d.rms_p));
    const std::size_t k02 = static_cast<std::size_t>(std::lround(0.2 / s.timing.period));
    const Tracking wt = CalcTracking(s, r, k02), dt = CalcTracking(s, *dls, k02);
    out->push_back(Finding("after the first passage plain DLS tracks closer",
                           "peak ‖e_p‖, t in [0.2 s, end]",
                           Fmt("WDLS %.2e m, ", wt.peak_p) + Fmt("DLS %.2e m", dt.peak_p)));
  }
  // q3 (index 2) leaves 0, then returns, then stays.
  long left = -1, back = -1;
  double q3max = 0.0, t_q3 = 0.0;
  for (std::size_t k = 0; k < r.size(); ++k) {
    const double q3 = std::abs(r[k].q[2]);
    if (q3 > q3max) q3max = q3, t_q3 = r[k].t;
    if (left < 0 && q3 > 0.01) left = static_cast<long>(k);
    if (left >= 0 && back < 0 && q3 < 1e-3) back = static_cast<long>(k);
  }
  std::string dls_q3 = "";
  if (dls != nullptr) {
    double m = 0.0;
    for (const RunRecord& rec : *dls) m = std::max(m, std::abs(rec.q[2]));
    dls_q3 = Fmt(" (plain DLS: %.2e rad)", m);
  }
  out->push_back(Claim("the constraint variable q3 deviates at first (Fig. 5)",
                       "max |q3|, whole run", At("%.3g rad", q3max, t_q3) + dls_q3, "> 0.01 rad",
                       left >= 0));
  const double back_after = back >= 0 && left >= 0 ? r[back].t - r[left].t : INFINITY;
  out->push_back(Claim("q3 comes back to its reference x_C = 0",
                       "time from |q3| > 0.01 rad to |q3| < 1e-3 rad",
                       std::isfinite(back_after) ? Fmt("%.3f s", back_after) : std::string("never"),
                       "<= 0.5 s", back_after <= 0.5));
  if (back < 0) return;
  double after = 0.0, t_after = 0.0, d57 = 0.0, t57 = 0.0;
  bool opposite = true;
  for (std::size_t k = static_cast<std::size_t>(back); k < r.size(); ++k) {
    if (std::abs(r[k].q[2]) > after) after = std::abs(r[k].q[2]), t_after = r[k].t;
    const double q5 = r[k].q[4], q7 = r[k].q[6];
    const double d = std::max(std::abs(std::abs(q5) - M_PI / 2), std::abs(std::abs(q7) - M_PI / 2));
    if (d > d57) d57 = d, t57 = r[k].t;
    opposite = opposite && q5 * q7 < 0;
  }
  // Bounds at ~3x the measured (8.1e-4 rad) and ~1.5x (0.066 rad).
  out->push_back(Claim("q3 then stays close to x_C = 0",
                       Fmt("max |q3|, t in [%.3f s, end]", r[back].t),
                       At("%.2e rad", after, t_after), "<= 2.5e-3 rad", after <= 2.5e-3));
  out->push_back(Claim("the wrist angles q5 and q7 have rotated by +-pi/2, opposite signs",
                       Fmt("max ||q5|, |q7| - pi/2|, t in [%.3f s, end]", r[back].t),
                       At("%.3f rad", d57, t57) + (opposite ? ", signs opposite" : ", same sign"),
                       "<= 0.1 rad, opposite signs throughout", d57 <= 0.1 && opposite));
  CheckRecurrence(s, r, out);
  CheckDampingErrorSplit(s, r, dls, out);
}

void CheckKinematic(const Scenario& s, const std::vector<RunRecord>& r,
                    const std::vector<RunRecord>* dls, std::vector<ClaimResult>* out) {
  // No transient here: bounds at ~3x the measured 5.5e-6 m, 4.3e-6 rad and 2.6e-4 rad.
  const Tracking w = CalcTracking(s, r);
  out->push_back(Claim("end-effector position tracking is accurate", "max ‖e_p‖, whole run",
                       At("%.2e m", w.peak_p, w.t_p), "<= 1.6e-5 m", w.peak_p <= 1.6e-5));
  out->push_back(Claim("end-effector orientation tracking is accurate", "max ‖e_o‖, whole run",
                       At("%.2e rad", w.peak_r, w.t_r), "<= 1.3e-5 rad", w.peak_r <= 1.3e-5));
  double q3max = 0.0, t_q3 = 0.0;
  for (const RunRecord& rec : r) {
    if (std::abs(rec.q[2]) > q3max) q3max = std::abs(rec.q[2]), t_q3 = rec.t;
  }
  out->push_back(Claim("q3 is kept close to its reference throughout (Fig. 7)",
                       "max |q3|, whole run", At("%.2e rad", q3max, t_q3), "<= 8e-4 rad",
                       q3max <= 8e-4));
  double exit_t = INFINITY;
  for (const RunRecord& rec : r) {
    if (rec.sigma_exact > s.solver.schedule.epsilon) {
      exit_t = rec.t;
      break;
    }
  }
  out->push_back(
      Finding("the arm leaves the kinematic singularity (Fig. 8; the time is set by "
              "the reference speed)",
              "first t with sigma_7 > epsilon",
              std::isfinite(exit_t) ? Fmt("t = %.3f s", exit_t) : std::string("never")));
  // Fig. 8's text: the singular value associated with the constraint becomes the smallest.
  const std::vector<TickAnalysis> a = AnalyzeRun(s, r);
  double t_smallest = INFINITY, min_gap = INFINITY, t_gap = 0.0;
  bool smallest_at_start = false;
  for (std::size_t k = 0; k < a.size() && a[k].t <= 0.5; ++k) {
    const std::size_t p = a[k].sigma.size();
    const bool smallest = a[k].sigma_constraint == a[k].sigma[p - 1];
    if (k == 0) smallest_at_start = smallest;
    if (smallest && !smallest_at_start && !std::isfinite(t_smallest)) t_smallest = a[k].t;
    if (p >= 2 && a[k].sigma[p - 2] - a[k].sigma[p - 1] < min_gap) {
      min_gap = a[k].sigma[p - 2] - a[k].sigma[p - 1], t_gap = a[k].t;
    }
  }
  out->push_back(
      Finding("the singular value associated with x_C becomes the smallest (Fig. 8's text)",
              "sigma whose u lies most along x_C vs sigma_n, first 0.5 s",
              std::string(smallest_at_start
                              ? "it is the smallest from the start (t = 0)"
                              : (std::isfinite(t_smallest) ? Fmt("from t = %.3f s", t_smallest)
                                                           : std::string("never"))) +
                  At("; min (sigma_6 - sigma_7) = %.3g", min_gap, t_gap) +
                  (min_gap > 1e-3 ? " (no crossing)" : "")));
  CheckDampingErrorSplit(s, r, dls, out);
}

}  // namespace

std::vector<ClaimResult> CheckPaperClaims(const Scenario& scenario,
                                          const std::vector<RunRecord>& records,
                                          const std::vector<RunRecord>* dls) {
  std::vector<ClaimResult> out;
  if (records.empty()) {
    out.push_back(Claim("the run has records", "whole run", "0 records", ">= 1", false));
    return out;
  }
  if (scenario.claims == "planar_line") {
    CheckPlanarLine(scenario, records, dls, &out);
  } else if (scenario.claims == "artificial_singularity") {
    CheckArtificial(scenario, records, dls, &out);
  } else if (scenario.claims == "kinematic_singularity") {
    CheckKinematic(scenario, records, dls, &out);
  }
  CheckEstimator(scenario, records, &out);
  return out;
}

std::vector<RunRecord> ReadRunCsv(const Scenario& scenario, const std::string& path) {
  // A regular file of at most kMaxCsvBytes (core/bounded_file.h): not a FIFO or /dev/zero.
  ::close(OpenBoundedFile(path, kMaxCsvBytes, "run CSV"));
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
