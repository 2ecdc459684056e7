#pragma once

// The tests' helpers for hostile and edited inputs: a copy of a shipped file with a few edits,
// and the message an input's std::runtime_error carries.

#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <iterator>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace augtask {
namespace test {

/// The text of `source` with each edit's first `from` replaced by its `to` (a `from` not found
/// is a test failure), written as `name` in the test's temporary folder; returns that path.
inline std::string EditedCopy(const std::string& source, const std::string& name,
                              const std::vector<std::pair<std::string, std::string>>& edits) {
  std::ifstream in(source);
  EXPECT_TRUE(in) << source;
  std::string text((std::istreambuf_iterator<char>(in)), {});
  for (const auto& [from, to] : edits) {
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << source << ": no '" << from << "'";
    if (at != std::string::npos) text.replace(at, from.size(), to);
  }
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

/// The what() of the std::runtime_error `f` throws, or "(no error)".
inline std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace test
}  // namespace augtask
