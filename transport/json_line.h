#pragma once

/// The processes' summary JSON (plant, controller): built with nlohmann-json (names escaped,
/// non-finite numbers written as null), printed on one line in the form the summaries have always
/// had, which scripts and tests read: `{"key": 1, "list": [1, 2], "name": "x"}`.
/// Off the real-time path (allocates).

#include <nlohmann/json.hpp>
#include <string>

namespace augtask {

/// `value` on one line with ", " and ": " separators; scalars as nlohmann-json dumps them.
std::string DumpJsonLine(const nlohmann::ordered_json& value);

/// `x` rounded to `digits` significant digits, as printf's "%.*g" prints it (a figure whose
/// further digits are noise); non-finite values are returned as they are.
double RoundSignificant(double x, int digits);

/// `x` as the JSON number "%.*g" would print: rounded to `digits` significant digits, and an
/// integer (`40`, `0`, not `40.0`) when the rounded value is one below 10^digits; non-finite
/// values become null.
nlohmann::ordered_json JsonNumber(double x, int digits);

}  // namespace augtask
