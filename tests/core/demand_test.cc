// AUGTASK_DEMAND (core/demand.h): a set-up check that throws std::invalid_argument naming the
// message, the condition and where; the message is built only when the check fails.
#include "core/demand.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace augtask {
namespace {

TEST(Demand, AFailedConditionThrowsItsMessageConditionAndPlace) {
  const int rows = 3;
  try {
    AUGTASK_DEMAND(rows == 7, "the task has " + std::to_string(rows) + " rows, 7 expected");
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("the task has 3 rows, 7 expected [rows == 7 failed at ", 0), 0u) << what;
    EXPECT_NE(what.find("demand_test.cc:"), std::string::npos) << what;
  }
}

TEST(Demand, AHeldConditionDoesNotBuildTheMessage) {
  int built = 0;
  auto message = [&] {
    ++built;
    return std::string("unused");
  };
  AUGTASK_DEMAND(1 + 1 == 2, message());
  EXPECT_EQ(built, 0);
}

}  // namespace
}  // namespace augtask
