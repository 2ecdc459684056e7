// augtask-report: checks the paper's claims (§4) on a run CSV and prints them as a table.
#include <csignal>
#include <cstdio>
#include <exception>
#include <string>

#include <CLI/CLI.hpp>

#include "common/paper_claims.h"

int main(int argc, char** argv) {
  CLI::App app{
      "augtask-report: reads a run CSV (augtask-offline or augtask-log2csv) and checks every "
      "claim of the paper's case study named by the scenario's `claims` key. Prints a Markdown "
      "table; exits 1 if any claim fails."};
  std::string scenario_path, csv;
  app.add_option("--scenario", scenario_path, "scenario YAML file of the run")->required();
  app.add_option("--csv", csv, "run CSV")->required();
  CLI11_PARSE(app, argc, argv);
  std::signal(SIGPIPE, SIG_IGN);  // a closed stdout (| head) must not kill us
  try {
    const augtask::Scenario s = augtask::LoadScenario(scenario_path);
    const auto claims = augtask::CheckPaperClaims(s, augtask::ReadRunCsv(s, csv));
    std::printf("| claim | measured | bound | result |\n| --- | --- | --- | --- |\n");
    bool ok = true;
    for (const auto& c : claims) {
      std::printf("| %s | %s | %s | %s |\n", c.claim.c_str(), c.measured.c_str(), c.bound.c_str(),
                  c.pass ? "pass" : "FAIL");
      ok = ok && c.pass;
    }
    return ok ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "augtask-report: error: %s\n", e.what());
    return 2;
  }
}
