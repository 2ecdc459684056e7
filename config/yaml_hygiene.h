#pragma once

// Checks of a scenario's whole YAML tree before any key is read (internal to config/): yaml-cpp
// keeps the first of two equal keys silently and passes any bytes through, so these are ours.

#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <string>

namespace augtask {

inline constexpr std::size_t kMaxScalarBytes = 4096;   // one value (the longest shipped: ~100)
inline constexpr std::size_t kMaxYamlNodes = 100000;   // aliases counted where they are used
inline constexpr int kMaxYamlDepth = 64;
inline constexpr const char* kSafeFileNameRule =
    "must be a safe file name: 1 to 64 characters of A-Z a-z 0-9 _ . -, starting with a letter "
    "or a digit (it names the run's output folder)";

/// Throws std::runtime_error naming `file`, the key path and the line (1-based) when
/// - a map has a key twice: "FILE: key 'solver.epsilon' is given twice: lines 30 and 31",
/// - a key or a value is not valid UTF-8: "FILE: key 'name' (line 9): not valid UTF-8 text
///   (byte 0xE9 at offset 3)",
/// - a value is longer than kMaxScalarBytes, the tree has more than kMaxYamlNodes nodes or
///   nests deeper than kMaxYamlDepth.
void CheckYamlHygiene(const YAML::Node& root, const std::string& file);

/// 1..64 characters of [A-Za-z0-9_.-], the first a letter or a digit: no '/', no "..", no
/// hidden or flag-like name (kSafeFileNameRule).
bool IsSafeFileName(const std::string& name);

/// The offset of the first byte that breaks UTF-8 (overlong forms, surrogates and code points
/// above U+10FFFF included), or std::string::npos if `text` is valid.
std::size_t FirstInvalidUtf8(const std::string& text);

}  // namespace augtask
