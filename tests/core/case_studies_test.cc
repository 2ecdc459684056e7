// The paper's case studies (§4) in the ideal kinematic run: every claim, and sigma-hat against
// the exact SVD at every tick.
#include <string>

#include <gtest/gtest.h>

#include "analysis/paper_claims.h"
#include "controller/ideal_run.h"

namespace augtask {
namespace {

class CaseStudy : public ::testing::TestWithParam<std::string> {};

TEST_P(CaseStudy, IdealRunMeetsEveryClaimOfThePaper) {
  const Scenario s =
      LoadScenario(std::string(AUGTASK_SOURCE_DIR) + "/scenarios/" + GetParam() + ".yaml");
  const std::vector<RunRecord> records = RunIdeal(s);
  ASSERT_EQ(static_cast<long>(records.size()), s.num_ticks());
  Scenario plain = s;
  plain.solver.variant = SolverVariant::kDls;
  const std::vector<RunRecord> dls = RunIdeal(plain);
  const std::vector<ClaimResult> claims = CheckPaperClaims(s, records, &dls);
  EXPECT_GE(claims.size(), 5u);
  for (const ClaimResult& c : claims) {
    if (!c.checked) {
      std::printf("  [finding] %s: %s\n", c.claim.c_str(), c.measured.c_str());
      continue;
    }
    EXPECT_TRUE(c.pass) << c.claim << ": " << c.measured << " (bound " << c.bound << ")";
    std::printf("  [%s] %s: %s (bound %s)\n", c.pass ? "pass" : "FAIL", c.claim.c_str(),
                c.measured.c_str(), c.bound.c_str());
  }
}

TEST_P(CaseStudy, IdealRunIsRepeatable) {
  const Scenario s =
      LoadScenario(std::string(AUGTASK_SOURCE_DIR) + "/scenarios/" + GetParam() + ".yaml");
  const std::vector<RunRecord> a = RunIdeal(s), b = RunIdeal(s);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    ASSERT_EQ(a[k].q, b[k].q) << k;
    ASSERT_EQ(a[k].sigma_hat, b[k].sigma_hat) << k;
  }
}

INSTANTIATE_TEST_SUITE_P(Paper, CaseStudy,
                         ::testing::Values("planar2_line", "puma7_artificial", "puma7_kinematic"));

}  // namespace
}  // namespace augtask
