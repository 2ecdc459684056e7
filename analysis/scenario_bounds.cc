#include "analysis/scenario_bounds.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace augtask {
namespace {

// "1.23e-05 UNIT at t = 1.234 s"
std::string AtTime(double value, const char* unit, double t) {
  char text[96];
  std::snprintf(text, sizeof text, "%.3g %s at t = %.3f s", value, unit, t);
  return text;
}

std::string AtMost(double bound, const char* unit) {
  char text[64];
  std::snprintf(text, sizeof text, "<= %g %s", bound, unit);
  return text;
}

}  // namespace

std::vector<ClaimResult> CheckScenarioBounds(const Scenario& s,
                                             const std::vector<RunRecord>& records) {
  std::vector<ClaimResult> out;
  const ScenarioBounds& b = s.bounds;
  if (!b.any()) return out;
  char from[48];
  std::snprintf(from, sizeof from, "t >= %g s", b.after);
  struct Worst {
    double value = 0.0;
    double t = 0.0;
    bool seen = false;
  } pos, rot, con, speed;
  auto take = [](Worst* w, double value, double t) {
    if (!w->seen || value > w->value || std::isnan(value)) *w = {value, t, true};
  };
  for (std::size_t k = 0; k < records.size(); ++k) {
    const RunRecord& r = records[k];
    if (r.t >= b.after - 1e-12) {
      const ErrorNorms e = CalcErrorNorms(s, r);
      take(&pos, e.position, r.t);
      take(&rot, e.orientation, r.t);
      take(&con, std::abs(e.constraint), r.t);
    }
    if (k + 1 < records.size()) {
      const double dt = records[k + 1].t - r.t;
      if (dt > 0.0) take(&speed, (records[k + 1].q - r.q).cwiseAbs().maxCoeff() / dt, r.t);
    }
  }
  auto add = [&](const char* claim, const char* what, const char* interval, double bound,
                 const Worst& w, const char* unit) {
    if (bound < 0.0) return;
    ClaimResult c;
    c.claim = claim;
    c.over = std::string(what) + ", " + interval;
    c.measured = w.seen ? AtTime(w.value, unit, w.t) : "no records";
    c.bound = AtMost(bound, unit);
    c.pass = w.seen && w.value <= bound;  // NaN fails
    out.push_back(c);
  };
  add("bounds.max_e_pos", "max |e_pos|", from, b.max_e_pos, pos, "m");
  add("bounds.max_e_rot", "max |e_rot|", from, b.max_e_rot, rot, "rad");
  add("bounds.max_e_constraint", "max |e_c|", from, b.max_e_constraint, con, "(row units)");
  add("bounds.max_joint_speed", "max joint speed", "whole run", b.max_joint_speed, speed, "rad/s");
  return out;
}

int BoundsExitCode(const char* who, const Scenario& scenario,
                   const std::vector<RunRecord>& records) {
  int code = 0;
  for (const ClaimResult& c : CheckScenarioBounds(scenario, records)) {
    if (c.pass) continue;
    std::fprintf(stderr, "%s: bound exceeded: %s: %s (bound %s)\n", who, c.claim.c_str(),
                 c.measured.c_str(), c.bound.c_str());
    code = 4;
  }
  return code;
}

}  // namespace augtask
