// augtask-report: checks the paper's claims (§4) on a run CSV and prints them as a table.
#include <CLI/CLI.hpp>
#include <csignal>
#include <cstdio>
#include <exception>
#include <string>

#include "analysis/paper_claims.h"
#include "analysis/run_analysis.h"
#include "analysis/scenario_bounds.h"
#include "config/process_flags.h"

namespace {

// A Markdown table cell: a pipe inside it ("max |q2|") escaped, so the row keeps its columns.
std::string Cell(const std::string& text) {
  std::string out;
  for (char ch : text) {
    if (ch == '|') out += '\\';
    out += ch;
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "augtask-report: reads a run CSV (augtask-offline or augtask-log2csv) and checks every "
      "claim of the paper's case study named by the scenario's `claims` key, over the whole "
      "run, and the scenario's generic `bounds` (docs/scenario.md). Prints a Markdown table; "
      "exits 1 if a claim fails, 4 if a scenario bound is exceeded, 5 if both, 2 on an error "
      "(rows marked 'finding' are measurements, not pass/fail)."};
  std::string scenario_path, csv, dls_csv, analysis_csv;
  app.add_option("--scenario", scenario_path, "scenario YAML file of the run")->required();
  app.add_option("--csv", csv, "run CSV")->required();
  app.add_option("--dls-csv", dls_csv,
                 "run CSV of the same scenario with --solver-variant dls (plain damped least "
                 "squares, w = 1): the claims about the weighting are checked against it");
  app.add_option("--analysis-csv", analysis_csv,
                 "also write the per-tick analysis here: all singular values of J and the "
                 "damping error of eq. (17), predicted and realised, split into x_E and x_C");
  CLI11_PARSE(app, argc, argv);
  augtask::IgnoreSigpipe();  // a closed stdout (| head) must not kill us
  try {
    const augtask::Scenario s = augtask::LoadScenario(scenario_path);
    const auto records = augtask::ReadRunCsv(s, csv);
    std::vector<augtask::RunRecord> dls;
    if (!dls_csv.empty()) dls = augtask::ReadRunCsv(s, dls_csv);
    if (!analysis_csv.empty()) {
      augtask::WriteAnalysisCsv(augtask::AnalyzeRun(s, records), analysis_csv);
    }
    const auto claims = augtask::CheckPaperClaims(s, records, dls_csv.empty() ? nullptr : &dls);
    std::printf("| claim | over | measured | bound | result |\n| --- | --- | --- | --- | --- |\n");
    bool ok = true;
    for (const auto& c : claims) {
      std::printf("| %s | %s | %s | %s | %s |\n", Cell(c.claim).c_str(), Cell(c.over).c_str(),
                  Cell(c.measured).c_str(), Cell(c.bound).c_str(),
                  !c.checked ? "finding" : (c.pass ? "pass" : "FAIL"));
      ok = ok && (c.pass || !c.checked);
    }
    bool within_bounds = true;
    for (const auto& c : augtask::CheckScenarioBounds(s, records)) {
      std::printf("| %s | %s | %s | %s | %s |\n", Cell(c.claim).c_str(), Cell(c.over).c_str(),
                  Cell(c.measured).c_str(), Cell(c.bound).c_str(), c.pass ? "pass" : "FAIL (bound)");
      within_bounds = within_bounds && c.pass;
    }
    return (ok ? 0 : 1) | (within_bounds ? 0 : 4);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "augtask-report: error: %s\n", e.what());
    return 2;
  }
}
