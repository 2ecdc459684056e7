// The summaries' one-line JSON (transport/json_line.h): the separators scripts read, escaped
// names, null for non-finite numbers, and "%.*g" rounding with integers printed as integers.
#include "transport/json_line.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace augtask {
namespace {

TEST(DumpJsonLine, OneLineWithCommaSpaceAndColonSpace) {
  nlohmann::ordered_json j;
  j["key"] = 1;
  j["list"] = {1, 2};
  j["name"] = "x";
  j["nested"] = {{"a", true}};
  EXPECT_EQ(DumpJsonLine(j), R"({"key": 1, "list": [1, 2], "name": "x", "nested": {"a": true}})");
}

TEST(DumpJsonLine, NamesAreEscapedAndInvalidUtf8IsReplacedNotThrown) {
  nlohmann::ordered_json j;
  j["quote\"d"] = "line\nbreak";
  j["bad"] = std::string("\xff");
  std::string line;
  ASSERT_NO_THROW(line = DumpJsonLine(j));
  EXPECT_EQ(line.find('\n'), std::string::npos);
  EXPECT_NE(line.find(R"("quote\"d": "line\nbreak")"), std::string::npos) << line;
  EXPECT_NE(line.find("\"bad\": \"\xEF\xBF\xBD\""), std::string::npos) << line;  // U+FFFD
}

TEST(RoundSignificant, AsPrintfPrintsItAndNonFiniteUnchanged) {
  EXPECT_EQ(RoundSignificant(3.14159, 3), 3.14);
  EXPECT_EQ(RoundSignificant(123456.0, 2), 120000.0);
  EXPECT_EQ(RoundSignificant(-0.000123456, 2), -0.00012);
  EXPECT_TRUE(std::isnan(RoundSignificant(std::nan(""), 3)));
  EXPECT_EQ(RoundSignificant(std::numeric_limits<double>::infinity(), 3),
            std::numeric_limits<double>::infinity());
}

TEST(JsonNumber, IntegersBelowTenToTheDigitsPrintAsIntegersNonFiniteAsNull) {
  EXPECT_EQ(DumpJsonLine(JsonNumber(40.0, 3)), "40");
  EXPECT_EQ(DumpJsonLine(JsonNumber(0.0, 3)), "0");
  EXPECT_EQ(DumpJsonLine(JsonNumber(39.96, 3)), "40");
  EXPECT_EQ(DumpJsonLine(JsonNumber(1.25, 3)), "1.25");
  EXPECT_TRUE(JsonNumber(1234.0, 3).is_number_float());  // 1230 ≥ 10³: kept as a double
  EXPECT_TRUE(JsonNumber(std::nan(""), 3).is_null());
  EXPECT_TRUE(JsonNumber(-std::numeric_limits<double>::infinity(), 3).is_null());
}

}  // namespace
}  // namespace augtask
