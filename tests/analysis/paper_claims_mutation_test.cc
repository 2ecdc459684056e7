// Every claim of paper_claims can fail: for each claim a deliberately broken solver (weighting
// off, damping off, the wrong root of eq. 20, a frozen sigma-hat, no feedback, sigma of W J)
// fails it, while the paper's scheme passes it. Ideal kinematic runs, in-process, on a copy of
// the core compiled with its fault branches (AUGTASK_SOLVER_FAULTS, core/testing/solver_fault.h).
#include <gtest/gtest.h>

#ifndef AUGTASK_SOLVER_FAULTS
#error "build this test on the core with its fault branches (tests/CMakeLists.txt)"
#endif

#include <map>
#include <string>
#include <tuple>

#include "analysis/paper_claims.h"
#include "controller/ideal_run.h"
#include "core/testing/solver_fault.h"

namespace augtask {
namespace {

enum class Mutant {
  kNone,
  kNoWeighting,
  kNoDamping,
  kEq20WrongSign,
  kFrozenSigma,
  kNoFeedback,
  kSigmaOfWJ,
  kNoDampingNoLimits
};

const char* Name(Mutant m) {
  switch (m) {
    case Mutant::kNone:
      return "none";
    case Mutant::kNoWeighting:
      return "no_weighting";
    case Mutant::kNoDamping:
      return "no_damping";
    case Mutant::kEq20WrongSign:
      return "eq20_wrong_sign";
    case Mutant::kFrozenSigma:
      return "frozen_sigma";
    case Mutant::kNoFeedback:
      return "no_feedback";
    case Mutant::kSigmaOfWJ:
      return "sigma_of_WJ";
    case Mutant::kNoDampingNoLimits:
      return "no_damping_no_limits";
  }
  return "?";
}

Scenario Load(const std::string& name) {
  return LoadScenario(std::string(AUGTASK_SOURCE_DIR) + "/scenarios/" + name + ".yaml");
}

// Claims of the run with `mutant`, checked as the paper's scheme (the scenario unchanged) and
// against the scenario's plain-DLS run. Cached: each run is made once per binary.
const std::vector<ClaimResult>& ClaimsOf(const std::string& name, Mutant mutant) {
  static std::map<std::string, std::vector<RunRecord>> dls_runs;
  static std::map<std::pair<std::string, Mutant>, std::vector<ClaimResult>> cache;
  const auto key = std::make_pair(name, mutant);
  auto it = cache.find(key);
  if (it != cache.end()) return it->second;
  const Scenario s = Load(name);
  if (!dls_runs.count(name)) {
    Scenario plain = s;
    plain.solver.variant = SolverVariant::kDls;
    dls_runs[name] = RunIdeal(plain);
  }
  Scenario broken = s;
  SolverFault fault = SolverFault::kNone;
  switch (mutant) {
    case Mutant::kNone:
      break;
    case Mutant::kNoWeighting:
      fault = SolverFault::kNoWeighting;
      break;
    case Mutant::kNoDamping:
      fault = SolverFault::kNoDamping;
      break;
    case Mutant::kEq20WrongSign:
      fault = SolverFault::kEq20WrongSign;
      break;
    case Mutant::kFrozenSigma:
      fault = SolverFault::kFrozenSigma;
      break;
    case Mutant::kNoFeedback:
      fault = SolverFault::kNoFeedback;
      break;
    case Mutant::kNoDampingNoLimits:
      fault = SolverFault::kNoDampingNoLimits;
      break;
    case Mutant::kSigmaOfWJ:
      broken.solver.sigma_of = SigmaOf::kWeightedJ;
      break;
  }
  // The fault is active for this run only (this binary's core has the fault branches).
  const ScopedSolverFault scoped(fault);
  return cache[key] = CheckPaperClaims(s, RunIdeal(broken), &dls_runs[name]);
}

const ClaimResult* Find(const std::vector<ClaimResult>& claims, const std::string& prefix) {
  for (const ClaimResult& c : claims) {
    if (c.checked && c.claim.rfind(prefix, 0) == 0) return &c;
  }
  return nullptr;
}

// (scenario, claim text prefix, the mutant that must fail it)
using Case = std::tuple<std::string, std::string, Mutant>;
class ClaimCanFail : public ::testing::TestWithParam<Case> {};

TEST_P(ClaimCanFail, PaperSchemePassesAndTheBrokenSolverFails) {
  const auto& [name, prefix, mutant] = GetParam();
  const ClaimResult* good = Find(ClaimsOf(name, Mutant::kNone), prefix);
  ASSERT_NE(good, nullptr) << name << ": no claim '" << prefix << "'";
  EXPECT_TRUE(good->pass) << good->claim << ": " << good->measured << " (bound " << good->bound
                          << ")";
  const ClaimResult* bad = Find(ClaimsOf(name, mutant), prefix);
  if (bad == nullptr) return;  // the mutant broke an earlier precondition: the claim is not reached
  EXPECT_FALSE(bad->pass) << Name(mutant) << " passes '" << bad->claim << "': " << bad->measured
                          << " (bound " << bad->bound << ")";
  std::printf("  %s: [%s] %s: %s\n", name.c_str(), Name(mutant), bad->claim.c_str(),
              bad->measured.c_str());
}

// Every checked claim of every case has a row here (the test below makes sure).
const std::vector<Case>& Table() {
  static const std::vector<Case> table = {
      {"planar2_line", "the arm reaches", Mutant::kFrozenSigma},
      {"planar2_line", "both x_E and x_C", Mutant::kNoFeedback},
      // The joint limits keep every other mutant's arm stretched: the undamped, unlimited step
      // (eq. 4 through the singularity) is what folds it.
      {"planar2_line", "the arm then stays", Mutant::kNoDampingNoLimits},
      {"planar2_line", "the end-effector keeps", Mutant::kNoWeighting},
      {"planar2_line", "while damped", Mutant::kNoWeighting},
      {"planar2_line", "sigma-hat never undershoots", Mutant::kSigmaOfWJ},
      {"planar2_line", "sigma-hat does not lag", Mutant::kFrozenSigma},
      {"puma7_artificial", "end-effector position tracking is accurate, first",
       Mutant::kNoWeighting},
      {"puma7_artificial", "end-effector orientation", Mutant::kNoWeighting},
      {"puma7_artificial", "end-effector position tracking is accurate on", Mutant::kNoWeighting},
      {"puma7_artificial", "the constraint variable q3", Mutant::kNoWeighting},
      {"puma7_artificial", "q3 comes back", Mutant::kEq20WrongSign},
      {"puma7_artificial", "q3 then stays", Mutant::kNoFeedback},
      {"puma7_artificial", "the wrist angles", Mutant::kNoFeedback},
      {"puma7_artificial", "while damped", Mutant::kNoWeighting},
      {"puma7_artificial", "sigma-hat never undershoots", Mutant::kFrozenSigma},
      {"puma7_artificial", "sigma-hat does not lag", Mutant::kSigmaOfWJ},
      {"puma7_kinematic", "end-effector position", Mutant::kNoDamping},
      {"puma7_kinematic", "end-effector orientation", Mutant::kNoFeedback},
      {"puma7_kinematic", "q3 is kept close", Mutant::kNoFeedback},
      {"puma7_kinematic", "while damped", Mutant::kNoWeighting},
      {"puma7_kinematic", "sigma-hat never undershoots", Mutant::kFrozenSigma},
      {"puma7_kinematic", "sigma-hat does not lag", Mutant::kSigmaOfWJ},
  };
  return table;
}

INSTANTIATE_TEST_SUITE_P(Paper, ClaimCanFail, ::testing::ValuesIn(Table()),
                         [](const ::testing::TestParamInfo<Case>& param) {
                           std::string n = std::get<0>(param.param) + "_" +
                                           std::to_string(param.index) + "_" +
                                           Name(std::get<2>(param.param));
                           return n;
                         });

class EveryClaimHasAMutant : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryClaimHasAMutant, TheTableCoversEveryCheckedClaim) {
  for (const ClaimResult& c : ClaimsOf(GetParam(), Mutant::kNone)) {
    if (!c.checked) continue;
    bool covered = false;
    for (const auto& [name, prefix, mutant] : Table()) {
      covered = covered || (name == GetParam() && c.claim.rfind(prefix, 0) == 0);
    }
    EXPECT_TRUE(covered) << GetParam() << ": no mutant fails '" << c.claim << "'";
  }
}

INSTANTIATE_TEST_SUITE_P(Paper, EveryClaimHasAMutant,
                         ::testing::Values("planar2_line", "puma7_artificial", "puma7_kinematic"));

// Survey (printed, not asserted): every mutant against every claim.
TEST(ClaimMutationSurvey, PrintsWhichMutantFailsWhichClaim) {
  for (const std::string name : {"planar2_line", "puma7_artificial", "puma7_kinematic"}) {
    for (Mutant m : {Mutant::kNoWeighting, Mutant::kNoDamping, Mutant::kEq20WrongSign,
                     Mutant::kFrozenSigma, Mutant::kNoFeedback, Mutant::kSigmaOfWJ,
                     Mutant::kNoDampingNoLimits}) {
      for (const ClaimResult& c : ClaimsOf(name, m)) {
        if (c.checked && !c.pass) {
          std::printf("  %s [%s] FAILS %s: %s\n", name.c_str(), Name(m), c.claim.c_str(),
                      c.measured.c_str());
        }
      }
    }
  }
}

}  // namespace
}  // namespace augtask
