// Scenario hygiene (config/yaml_hygiene.h, issue 24): duplicate keys name both lines, the name
// is a safe file name, text is UTF-8, one value and the whole file are bounded. Each scenario
// is a copy of planar2_line.yaml with one line changed, written by this test.
#include "config/yaml_hygiene.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <stdexcept>
#include <string>

#include "config/scenario.h"

namespace augtask {
namespace {

const std::string kSource = AUGTASK_SOURCE_DIR;

// planar2_line.yaml with the line starting with `line` replaced by `to` (the URDF made absolute).
std::string WithLine(const std::string& name, const std::string& line, const std::string& to) {
  std::ifstream in(kSource + "/scenarios/planar2_line.yaml");
  std::string text(std::istreambuf_iterator<char>(in), {});
  const std::size_t at = text.find("\n" + line);
  EXPECT_NE(at, std::string::npos) << line;
  text.replace(at + 1, text.find('\n', at + 1) - at - 1, to);
  const std::string models = "../models/planar2.urdf";
  text.replace(text.find(models), models.size(), kSource + "/models/planar2.urdf");
  const std::string path = ::testing::TempDir() + "yaml_hygiene_test_" + name + ".yaml";
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

std::string LoadError(const std::string& path) {
  try {
    LoadScenario(path);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "(loaded)";
}

TEST(YamlHygiene, ADuplicateKeyNamesBothLines) {
  const std::string top = WithLine("dup_top", "duration:", "duration: 6\nduration: 86400");
  EXPECT_EQ(LoadError(top), top + ": key 'duration' is given twice: lines 34 and 35");
  const std::string nested = WithLine("dup_nested", "  epsilon:", "  epsilon: 0.03\n  epsilon: 1.0");
  EXPECT_EQ(LoadError(nested), nested + ": key 'solver.epsilon' is given twice: lines 28 and 29");
  const std::string flow = WithLine("dup_flow", "  camera:", "  camera: {distance: 4, distance: 5}");
  EXPECT_EQ(LoadError(flow), flow + ": key 'render.camera.distance' is given twice: lines 45 and 45");
}

TEST(YamlHygiene, TheNameMustBeASafeFileName) {
  for (const char* bad : {"'..'", "'.'", "a/b", "''", "'-rf'", "'.hidden'", "'a b'"}) {
    const std::string path = WithLine("name", "name:", std::string("name: ") + bad);
    const std::string error = LoadError(path);
    EXPECT_EQ(error.rfind(path + ": key 'name': must be a safe file name: 1 to 64 characters", 0),
              0u)
        << bad << ": " << error;
  }
  for (const char* good : {"planar2_line", "run-2.b", "A1", "x..y"}) {
    EXPECT_TRUE(IsSafeFileName(good)) << good;
  }
  EXPECT_FALSE(IsSafeFileName(".."));
  EXPECT_TRUE(IsSafeFileName(std::string(64, 'a')));
  EXPECT_FALSE(IsSafeFileName(std::string(65, 'a')));
  EXPECT_FALSE(IsSafeFileName("caf\xc3\xa9"));
}

TEST(YamlHygiene, TextThatIsNotUtf8NamesTheFileTheKeyAndTheLine) {
  const std::string name = WithLine("latin1_name", "name:", "name: caf\xe9");
  EXPECT_EQ(LoadError(name), name + ": key 'name' (line 9): not valid UTF-8 text (byte 0xE9 at "
                                    "offset 3; the scenario must be UTF-8)");
  const std::string description =
      WithLine("latin1_description", "description:", "description: \"na\xefve\"");
  EXPECT_EQ(LoadError(description).rfind(description + ": key 'description' (line 10): not valid "
                                                        "UTF-8 text (byte 0xEF at offset 2",
                                         0),
            0u)
      << LoadError(description);
  // Valid UTF-8 passes (the shipped puma7 scenario has a '§').
  EXPECT_NO_THROW(LoadScenario(kSource + "/scenarios/puma7_artificial.yaml"));
  EXPECT_EQ(FirstInvalidUtf8("a\xc3\xa9z"), std::string::npos);
  EXPECT_EQ(FirstInvalidUtf8("\xc0\xaf"), 0u);          // overlong '/'
  EXPECT_EQ(FirstInvalidUtf8("ab\xed\xa0\x80"), 2u);     // a surrogate
  EXPECT_EQ(FirstInvalidUtf8("\xf4\x90\x80\x80"), 0u);  // above U+10FFFF
  EXPECT_EQ(FirstInvalidUtf8("x\xe2\x82"), 1u);          // cut short
}

TEST(YamlHygiene, ValuesAndFilesAreBounded) {
  const std::string path = WithLine("long", "description:",
                                    "description: " + std::string(100000, 'x'));
  EXPECT_EQ(LoadError(path), path + ": key 'description' (line 10): a value of 100000 bytes, "
                                    "above the limit of 4096 bytes for one value");
  // A 200 MB scenario (sparse: nothing written) is refused by its size before it is read.
  const std::string big = WithLine("big", "description:", "description: x");
  ASSERT_EQ(::truncate(big.c_str(), 200 << 20), 0);
  EXPECT_EQ(LoadError(big), big + ": 209715200 bytes, above the limit of 1048576 bytes (1 MiB) "
                                  "for this kind of file (scenario)");
  // Aliases count where they are used: a billion laughs stops at the node budget.
  std::string laughs = "a: &a [x, x, x, x, x, x, x, x, x, x]\n";
  for (char c = 'b'; c <= 'k'; ++c) {
    const std::string prev(1, static_cast<char>(c - 1));
    laughs += std::string(1, c) + ": &" + c + " [*" + prev + ", *" + prev + ", *" + prev +
              ", *" + prev + ", *" + prev + ", *" + prev + ", *" + prev + ", *" + prev + "]\n";
  }
  const std::string lol = ::testing::TempDir() + "yaml_hygiene_test_laughs.yaml";
  std::ofstream(lol) << laughs;
  EXPECT_NE(LoadError(lol).find("more than 100000 values"), std::string::npos) << LoadError(lol);
}

}  // namespace
}  // namespace augtask
