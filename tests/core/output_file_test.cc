// The checked output file (core/output_file.h): /dev/full, a missing folder, a whole replace.
#include "core/output_file.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <string>

#include "core/bounded_file.h"
#include "tests/common/edited_file.h"

namespace augtask {
namespace {

const std::string kDir = ::testing::TempDir();
using test::ErrorOf;

TEST(OutputFile, AFailedWriteIsANamedErrorAndLeavesNothing) {
  // /dev/full: every write fails with ENOSPC; written in place (never renamed over the device).
  EXPECT_EQ(ErrorOf([] { WriteWholeFile("/dev/full", "{\"a\": 1}\n"); }),
            "/dev/full: error while writing: No space left on device");
  struct stat info {};
  ASSERT_EQ(::stat("/dev/full", &info), 0);
  EXPECT_TRUE(S_ISCHR(info.st_mode));
  // A folder that does not exist: named.
  EXPECT_EQ(ErrorOf([] { WriteWholeFile(kDir + "no_such_dir/x.json", "x"); }),
            kDir + "no_such_dir/x.json: cannot write: No such file or directory");
  // A good write replaces the file whole.
  const std::string path = kDir + "output_file_test_out.json";
  WriteWholeFile(path, "old");
  WriteWholeFile(path, "new\n");
  EXPECT_EQ(ReadBoundedFile(path, 100, "test file"), "new\n");
  EXPECT_FALSE(WriteWholeFileOrSay("bounded_file_test", "/dev/full", "x"));
}

}  // namespace
}  // namespace augtask
