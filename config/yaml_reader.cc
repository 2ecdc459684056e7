#include "config/yaml_reader.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <regex>
#include <sstream>
#include <stdexcept>

namespace augtask {

MapReader::MapReader(const YAML::Node& node, std::string file, std::string path)
    : node_(node), file_(std::move(file)), path_(std::move(path)) {
  if (!node_.IsMap()) Fail(path_.empty() ? "(top level)" : path_, "must be a map", node_);
}

void MapReader::Fail(const std::string& key, const std::string& problem,
                     const YAML::Node& value) const {
  std::string text;
  if (value.IsDefined() && !value.IsNull()) {
    YAML::Emitter out;
    out << YAML::Flow << value;
    text = std::string(" (value '") + Shorten(out.c_str()) + "')";
  }
  throw std::runtime_error(file_ + ": key '" + key + "': " + problem + text);
}

void MapReader::Fail(const std::string& key, const std::string& problem) const {
  throw std::runtime_error(file_ + ": key '" + key + "': " + problem);
}

YAML::Node MapReader::Get(const std::string& key) {
  used_.insert(key);
  const YAML::Node value = node_[key];
  if (!value) Fail(Key(key), "missing");
  return value;
}

std::string MapReader::String(const std::string& key) {
  const YAML::Node value = Get(key);
  if (!value.IsScalar()) Fail(Key(key), "must be a string", value);
  return value.as<std::string>();
}

std::vector<double> MapReader::Numbers(const std::string& key) {
  const YAML::Node value = Get(key);
  if (!value.IsSequence()) Fail(Key(key), "must be a list of numbers", value);
  std::vector<double> out;
  for (std::size_t i = 0; i < value.size(); ++i) {
    out.push_back(ParseNumber(value[i], Key(key) + "[" + std::to_string(i) + "]"));
  }
  return out;
}

double MapReader::ParseNumber(const YAML::Node& value, const std::string& key) const {
  if (!value.IsScalar()) Fail(key, "must be a number", value);
  const std::string text = value.as<std::string>();
  double number = 0.0;
  if (!ParseDecimal(text, &number)) {
    static const std::regex kPi(
        R"(^\s*(-)?\s*(?:([^*/\s]+)\s*\*\s*)?pi\s*(?:/\s*([^*/\s]+))?\s*$)");
    std::smatch m;
    double a = 1.0, b = 1.0;
    // (The length bound keeps std::regex's recursion shallow: a 100000-character scalar
    // overflowed the stack.)
    if (text.size() > 64 || !std::regex_match(text, m, kPi) ||
        (m[2].matched && !ParseDecimal(m[2].str(), &a)) ||
        (m[3].matched && !ParseDecimal(m[3].str(), &b)) || b == 0.0) {
      Fail(key, "'" + Shorten(text) +
                    "' is not a number or a multiple of pi (must be a number such as " +
                    "0.25 or -3*pi/8)");
    }
    number = (m[1].matched ? -M_PI : M_PI) * a / b;
  }
  if (!std::isfinite(number)) Fail(key, "must be finite", value);
  return number;
}

std::string MapReader::Shorten(const std::string& text) {
  return text.size() <= 60
             ? text
             : text.substr(0, 50) + "... (" + std::to_string(text.size()) + " characters)";
}

bool MapReader::ParseDecimal(const std::string& text, double* number) {
  const char* begin = text.c_str();
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(begin, &end);
  if (end == begin || errno == ERANGE) return false;
  while (*end == ' ' || *end == '\t') ++end;
  if (*end != '\0' || !std::isfinite(v)) return false;
  *number = v;
  return true;
}

void MapReader::CheckNoUnknownKeys() const {
  for (const auto& entry : node_) {
    if (!entry.first.IsScalar()) {
      Fail(path_.empty() ? "(top level)" : path_,
           "has a key that is not a plain name (a complex YAML key)", entry.first);
    }
    const std::string key = entry.first.as<std::string>();
    if (!used_.count(key)) Fail(Key(key), "unknown key", entry.second);
  }
}

void Require(bool ok, MapReader& map, const std::string& key, const std::string& problem,
             double value) {
  if (!ok) {
    std::ostringstream text;
    text << value;
    map.Fail(map.Key(key), problem + " (value '" + text.str() + "')");
  }
}

std::vector<double> NumberOrList(MapReader& map, const std::string& key) {
  const YAML::Node value = map.Get(key);
  if (value.IsSequence()) return map.Numbers(key);
  return {map.ParseNumber(value, map.Key(key))};
}

std::string DirName(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? std::string(".") : path.substr(0, slash);
}

}  // namespace augtask
