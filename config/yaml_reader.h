#pragma once

// The scenario loader's YAML reading (internal to config/): a map that knows its file and key
// path for error messages, parses numbers and multiples of pi, and makes unknown keys errors.

#include <yaml-cpp/yaml.h>

#include <set>
#include <string>
#include <vector>

namespace augtask {

/// A YAML map being read: knows its file and key path for error messages, and which keys were
/// used so that unknown ones are errors. Every failure throws std::runtime_error
/// "FILE: key 'K': PROBLEM (value 'V')".
class MapReader {
 public:
  /// @throws std::runtime_error if `node` is not a map.
  MapReader(const YAML::Node& node, std::string file, std::string path);

  [[noreturn]] void Fail(const std::string& key, const std::string& problem,
                         const YAML::Node& value) const;
  [[noreturn]] void Fail(const std::string& key, const std::string& problem) const;

  /// The full key path of `key` in this map ("solver.w_min").
  std::string Key(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

  bool Has(const std::string& key) const { return static_cast<bool>(node_[key]); }

  /// The value of `key`, marked as used; fails if it is missing.
  YAML::Node Get(const std::string& key);

  MapReader Map(const std::string& key) { return MapReader(Get(key), file_, Key(key)); }

  double Number(const std::string& key) { return ParseNumber(Get(key), Key(key)); }
  double Number(const std::string& key, double fallback) {
    return Has(key) ? Number(key) : (used_.insert(key), fallback);
  }

  std::string String(const std::string& key);
  std::string String(const std::string& key, const std::string& fallback) {
    return Has(key) ? String(key) : (used_.insert(key), fallback);
  }

  std::vector<double> Numbers(const std::string& key);

  /// A number, or an expression "[-][A*]pi[/B]" such as -3*pi/8, for angles; finite.
  double ParseNumber(const YAML::Node& value, const std::string& key) const;

  /// A value for a message: a long one is cut to 50 characters and its length.
  static std::string Shorten(const std::string& text);

  /// A whole decimal number ("1e-3", " 2.5"); false for anything else ("", ".", "1x", "nan").
  static bool ParseDecimal(const std::string& text, double* number);

  /// Every key present must have been read.
  void CheckNoUnknownKeys() const;

  const std::string& file() const { return file_; }

 private:
  YAML::Node node_;
  std::string file_;
  std::string path_;
  std::set<std::string> used_;
};

/// Fails "key 'K': PROBLEM (value 'V')" on `map` unless `ok`.
void Require(bool ok, MapReader& map, const std::string& key, const std::string& problem,
             double value);

/// `key` as one number or a list of numbers.
std::vector<double> NumberOrList(MapReader& map, const std::string& key);

/// The folder of `path` ("." if it has none).
std::string DirName(const std::string& path);

}  // namespace augtask
