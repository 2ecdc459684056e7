#pragma once

// Test helpers for the scenario loader's tests: a shipped scenario with edits, written to a
// temporary file, and what loading a file throws.

#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "config/scenario.h"

namespace augtask {
namespace testing_scenario {

/// `source` (a path from the source tree) with each edit (from → to, the first occurrence)
/// applied and its ../models/ paths made absolute, written to the test's temporary folder as
/// PREFIX_NAME.yaml; returns the path. A missing `from` is a test failure.
inline std::string Edited(const std::string& source, const std::string& prefix,
                          const std::string& name,
                          const std::vector<std::pair<std::string, std::string>>& edits) {
  const std::string root = AUGTASK_SOURCE_DIR;
  std::ifstream in(root + "/" + source);
  std::string text((std::istreambuf_iterator<char>(in)), {});
  for (const auto& [from, to] : edits) {
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
  }
  text = std::regex_replace(text, std::regex("\\.\\./models/"), root + "/models/");
  const std::string path = ::testing::TempDir() + prefix + "_" + name + ".yaml";
  std::ofstream(path) << text;
  return path;
}

/// What LoadScenario(path) throws, or "loaded".
inline std::string LoadError(const std::string& path) {
  try {
    LoadScenario(path);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "loaded";
}

}  // namespace testing_scenario
}  // namespace augtask
