// The bounded loader (core/bounded_file.h) with files this test makes: a FIFO, a sparse file
// above a bound, /dev/zero, a folder.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>

#include "core/bounded_file.h"
#include "tests/common/edited_file.h"

namespace augtask {
namespace {

const std::string kDir = ::testing::TempDir();

using test::ErrorOf;

std::string Write(const std::string& name, const std::string& text) {
  const std::string path = kDir + "bounded_file_test_" + name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

TEST(BoundedFile, ReadsARegularFileWhole) {
  const std::string path = Write("small", "hello\n");
  EXPECT_EQ(ReadBoundedFile(path, 100, "test file"), "hello\n");
  EXPECT_EQ(ReadBoundedFile(Write("empty", ""), 100, "test file"), "");
}

TEST(BoundedFile, AFifoIsRefusedAtOnceWithoutBlocking) {
  const std::string path = kDir + "bounded_file_test_fifo";
  ::unlink(path.c_str());
  ASSERT_EQ(::mkfifo(path.c_str(), 0600), 0);
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(ErrorOf([&] { ReadBoundedFile(path, kMaxUrdfBytes, "URDF"); }),
            path + ": is a FIFO (named pipe), not a regular file (URDF)");
  // (Functional: it returned at all; no writer ever opened the FIFO.)
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(5));
  ::unlink(path.c_str());
}

TEST(BoundedFile, DevicesAndFoldersAreRefused) {
  EXPECT_EQ(ErrorOf([] { ReadBoundedFile("/dev/zero", kMaxUrdfBytes, "URDF"); }),
            "/dev/zero: is a character device, not a regular file (URDF)");
  EXPECT_EQ(ErrorOf([] { ReadBoundedFile(kDir, kMaxScenarioBytes, "scenario"); }),
            kDir + ": is a directory, not a regular file (scenario)");
  EXPECT_EQ(ErrorOf([] { ReadBoundedFile(kDir + "bounded_file_test_absent", 10, "mesh"); }),
            kDir + "bounded_file_test_absent: cannot open the file: No such file or directory (mesh)");
}

TEST(BoundedFile, ASparseFileAboveTheBoundIsRefusedBeforeAnyRead) {
  // 4 GiB on paper, nothing on disk: refused by its size, nothing allocated.
  const std::string path = Write("sparse4g", "");
  ASSERT_EQ(::truncate(path.c_str(), std::int64_t{4} << 30), 0);
  EXPECT_EQ(ErrorOf([&] { ReadBoundedFile(path, kMaxMeshBytes, "mesh"); }),
            path + ": 4294967296 bytes, above the limit of 268435456 bytes (256 MiB) for this "
                   "kind of file (mesh)");
  // One byte over a bound.
  const std::string over = Write("over", std::string(101, 'x'));
  EXPECT_NE(ErrorOf([&] { ReadBoundedFile(over, 100, "test file"); }).find("101 bytes, above"),
            std::string::npos);
  EXPECT_EQ(ReadBoundedFile(Write("at", std::string(100, 'x')), 100, "test file").size(), 100u);
  ::unlink(path.c_str());
}

TEST(BoundedFile, TheLimitsAreWhatTheDocsSay) {
  EXPECT_EQ(DescribeBytes(kMaxUrdfBytes), "8388608 bytes (8 MiB)");
  EXPECT_EQ(DescribeBytes(kMaxMeshBytes), "268435456 bytes (256 MiB)");
  EXPECT_EQ(DescribeBytes(kMaxScenarioBytes), "1048576 bytes (1 MiB)");
  EXPECT_EQ(DescribeBytes(kMaxLogBytes), "274877906944 bytes (256 GiB)");
}

}  // namespace
}  // namespace augtask
