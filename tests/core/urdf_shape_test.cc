// The URDF pre-scan (core/urdf_shape.h): deep and wide URDFs refused before any parser sees
// them; comments, quotes and declarations are not tags.
#include "core/urdf_shape.h"

#include <gtest/gtest.h>

#include <string>

#include "core/bounded_file.h"
#include "core/kinematic_chain.h"
#include "tests/common/edited_file.h"

namespace augtask {
namespace {

using test::ErrorOf;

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

}  // namespace
}  // namespace augtask
