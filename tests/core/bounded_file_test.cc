// The bounded loader (core/bounded_file.h), the URDF pre-scan (core/urdf_shape.h) and the
// checked output file (core/output_file.h), with files this test makes: a FIFO, a sparse file
// above a bound, /dev/zero, a folder, deep and wide URDFs, /dev/full as an output.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <functional>
#include <stdexcept>
#include <string>

#include "core/bounded_file.h"
#include "core/kinematic_chain.h"
#include "core/output_file.h"
#include "core/urdf_shape.h"

namespace augtask {
namespace {

const std::string kDir = ::testing::TempDir();

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "(no error)";
}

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

std::string Robot(const std::string& inside) {
  return "<robot name='r'><link name='base_link'/>" + inside + "</robot>";
}

TEST(UrdfShape, DeepNestingIsRefusedBeforeAnyParser) {
  std::string deep;
  for (int i = 0; i < 100000; ++i) deep += "<a>";
  for (int i = 0; i < 100000; ++i) deep += "</a>";
  const std::string error = ErrorOf([&] { CheckUrdfShape(Robot(deep), "deep.urdf"); });
  EXPECT_EQ(error.rfind("deep.urdf: the URDF nests elements more than 64 deep (at byte ", 0), 0u)
      << error;
  // Through the chain loader too (urdfdom never sees it).
  EXPECT_EQ(ErrorOf([&] { KinematicChain::FromUrdfString(Robot(deep), "base_link", "x", "d"); })
                .rfind("d: the URDF nests elements more than 64 deep", 0),
            0u);
  // 64 levels pass the pre-scan.
  std::string ok;
  for (int i = 0; i < 62; ++i) ok += "<a>";
  for (int i = 0; i < 62; ++i) ok += "</a>";
  EXPECT_NO_THROW(CheckUrdfShape(Robot(ok), "ok.urdf"));
}

TEST(UrdfShape, TooManyLinksOrJointsAreRefused) {
  std::string links;
  for (int i = 0; i <= kMaxUrdfLinks; ++i) links += "<link name='x" + std::to_string(i) + "'/>";
  EXPECT_EQ(ErrorOf([&] { CheckUrdfShape(Robot(links), "w.urdf"); }),
            "w.urdf: the URDF has more than 4096 <link> elements");
  std::string joints;
  for (int i = 0; i <= kMaxUrdfJoints; ++i) joints += "<joint name='j'></joint>";
  EXPECT_EQ(ErrorOf([&] { CheckUrdfShape(Robot(joints), "j.urdf"); }),
            "j.urdf: the URDF has more than 4096 <joint> elements");
}

TEST(UrdfShape, CommentsQuotesAndDeclarationsAreNotTags) {
  std::string noise = "<?xml version='1.0'?><!DOCTYPE robot>";
  for (int i = 0; i < 200; ++i) {
    noise += "<!-- <a><a><link/> --><![CDATA[<a><a>]]><link name='l" + std::to_string(i) +
             "' note='<a> > <b>'/>";
  }
  EXPECT_NO_THROW(CheckUrdfShape(noise + Robot(""), "noise.urdf"));
  // The shipped models pass.
  for (const char* name : {"planar2", "puma7"}) {
    EXPECT_NO_THROW(ReadUrdfFile(std::string(AUGTASK_SOURCE_DIR) + "/models/" + name + ".urdf"));
  }
}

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
  const std::string path = Write("out.json", "old");
  WriteWholeFile(path, "new\n");
  EXPECT_EQ(ReadBoundedFile(path, 100, "test file"), "new\n");
  EXPECT_FALSE(WriteWholeFileOrSay("bounded_file_test", "/dev/full", "x"));
}

}  // namespace
}  // namespace augtask
