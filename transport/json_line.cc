#include "transport/json_line.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

namespace augtask {

std::string DumpJsonLine(const nlohmann::ordered_json& value) {
  if (value.is_object()) {
    std::string out = "{";
    bool first = true;
    for (const auto& [key, item] : value.items()) {
      if (!first) out += ", ";
      first = false;
      out += nlohmann::ordered_json(key).dump(-1, ' ', false,
                                              nlohmann::ordered_json::error_handler_t::replace);
      out += ": ";
      out += DumpJsonLine(item);
    }
    return out + "}";
  }
  if (value.is_array()) {
    std::string out = "[";
    for (std::size_t i = 0; i < value.size(); ++i) {
      if (i > 0) out += ", ";
      out += DumpJsonLine(value[i]);
    }
    return out + "]";
  }
  // Invalid UTF-8 in a name (a hostile scenario file) is replaced, never thrown on.
  return value.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
}

double RoundSignificant(double x, int digits) {
  if (!std::isfinite(x)) return x;
  char text[64];
  std::snprintf(text, sizeof text, "%.*g", digits, x);
  return std::strtod(text, nullptr);
}

nlohmann::ordered_json JsonNumber(double x, int digits) {
  if (!std::isfinite(x)) return nullptr;
  const double rounded = RoundSignificant(x, digits);
  if (rounded == std::floor(rounded) && std::abs(rounded) < std::pow(10.0, digits)) {
    return static_cast<int64_t>(rounded);
  }
  return rounded;
}

}  // namespace augtask
