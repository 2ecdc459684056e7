// Meshes as published: package:// found from where the URDF lies (the ROS share/NAME layout) and
// from the scenario's package_dirs, COLLADA converted by assimp, only the really missing meshes
// named, once per process. Fixtures: tests/data/share/augtask_fixture (shipped) and the published
// arms scripts/setup unpacks into .deps/robots/share/example-robot-data.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <iterator>
#include <set>
#include <string>

#include "core/kinematic_chain.h"
#include "sim/mesh_convert.h"
#include "sim/mujoco_model.h"
#include "sim/urdf_for_mujoco.h"

namespace augtask {
namespace {

const std::string kSource = AUGTASK_SOURCE_DIR;
const std::string kFixture = kSource + "/tests/data/share/augtask_fixture";
const std::string kRobots = kSource + "/.deps/robots/share/example-robot-data/robots";

struct Box {
  float lo[3] = {1e9f, 1e9f, 1e9f}, hi[3] = {-1e9f, -1e9f, -1e9f};
  unsigned triangles = 0;
};
Box BoxOfStl(const std::string& stl) {
  Box b;
  std::memcpy(&b.triangles, stl.data() + 80, 4);
  EXPECT_EQ(stl.size(), 84u + 50u * b.triangles) << "a binary STL";
  for (unsigned t = 0; t < b.triangles; ++t) {
    for (int v = 0; v < 3; ++v) {
      for (int k = 0; k < 3; ++k) {
        float x;
        std::memcpy(&x, stl.data() + 84 + 50 * t + 12 + 12 * v + 4 * k, 4);
        b.lo[k] = std::min(b.lo[k], x);
        b.hi[k] = std::max(b.hi[k], x);
      }
    }
  }
  return b;
}
std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  EXPECT_TRUE(in) << path << " missing (scripts/setup unpacks the published arms)";
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

TEST(MeshConvert, ColladaBecomesABinaryStlWithItsNodeTransformAndNoUpAxisTurn) {
  const Box b = BoxOfStl(ConvertMeshToStl(kFixture + "/meshes/tetra.dae"));
  EXPECT_EQ(b.triangles, 4u);
  EXPECT_NEAR(b.lo[2], 0.2f, 1e-6) << "the node's translate is applied";
  EXPECT_NEAR(b.hi[2], 0.3f, 1e-6);
  EXPECT_NEAR(b.hi[0], 0.1f, 1e-6) << "x stays x (Z_UP not turned to Y_UP)";
  EXPECT_TRUE(CanConvertMesh("a/b.DAE"));
  EXPECT_FALSE(MujocoReadsMesh("a/b.dae"));
  EXPECT_TRUE(MujocoReadsMesh("a/b.STL"));
  EXPECT_THROW(ConvertMeshToStl(kFixture + "/package.xml"), std::runtime_error);
}

// A visual in two materials: one part per material with its colour (in assimp's order) (COLLADA's transparency 0.5
// as the alpha), drawn as one geom each in that colour; the collision mesh stays whole.
TEST(MeshConvert, EachMaterialIsDrawnInItsOwnColour) {
  const std::string dae = kFixture + "/meshes/tetra_colored.dae";
  const std::vector<MeshPart>& parts = ConvertMeshParts(dae);
  ASSERT_EQ(parts.size(), 2u);
  EXPECT_EQ(BoxOfStl(parts[0].stl).triangles + BoxOfStl(parts[1].stl).triangles, 4u);
  const int r = parts[0].rgba[0] == 1 ? 0 : 1;  // assimp's material order is its own
  const float red[4] = {1, 0, 0, 1}, blue[4] = {0, 0, 1, 0.5f};
  for (int k = 0; k < 4; ++k) {
    EXPECT_NEAR(parts[r].rgba[k], red[k], 1e-6) << k;
    EXPECT_NEAR(parts[1 - r].rgba[k], blue[k], 1e-6) << k;
  }
  const std::string urdf = ::testing::TempDir() + "/colored.urdf";
  std::ofstream(urdf) << "<robot name='c'><link name='a'><inertial><mass value='1'/><inertia "
                         "ixx='0.1' iyy='0.1' izz='0.1' ixy='0' ixz='0' iyz='0'/></inertial>"
                         "<visual><geometry><mesh filename='" << dae << "'/></geometry>"
                         "<material name='grey'><color rgba='0.5 0.5 0.5 1'/></material></visual>"
                         "<collision><geometry><mesh filename='" << dae << "'/></geometry>"
                         "</collision></link></robot>";
  const MujocoUrdf p = PrepareUrdfForMujoco(urdf, {});
  ASSERT_EQ(p.meshes.size(), 3u) << "two visual parts, one whole collision mesh";
  EXPECT_EQ(p.meshes[0].part, 0);
  EXPECT_EQ(p.meshes[1].part, 1);
  EXPECT_EQ(p.meshes[2].part, -1);
  MjModelPtr m = LoadMujocoModel(urdf, {});
  ASSERT_EQ(m->ngeom, 3);
  int red_geoms = 0, blue_geoms = 0;  // the visuals (group 1; the renderer draws only those)
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_group[g] != 1) continue;
    const float* c = m->geom_rgba + 4 * g;
    red_geoms += c[0] == 1 && c[1] == 0 && c[2] == 0 && c[3] == 1;
    blue_geoms += c[0] == 0 && c[1] == 0 && c[2] == 1 && c[3] == 0.5f;
  }
  EXPECT_EQ(red_geoms, 1);
  EXPECT_EQ(blue_geoms, 1);
}

TEST(PackagePath, FoundFromTheUrdfsLocationAndOnlyTheMissingNamed) {
  const MujocoUrdf p =
      PrepareUrdfForMujoco(kFixture + "/urdf/arm.urdf", {}, {"joint1", "joint2"});
  ASSERT_EQ(p.meshes.size(), 1u);
  EXPECT_EQ(p.meshes[0].file, kFixture + "/meshes/tetra.dae");
  EXPECT_NE(p.meshes[0].name.find(".dae.stl"), std::string::npos) << p.meshes[0].name;
  ASSERT_EQ(p.missing_meshes.size(), 2u);
  EXPECT_EQ(p.missing_meshes[0], "package://augtask_fixture/meshes/not_shipped.stl");
  EXPECT_NE(p.missing_why[0].find("not in package 'augtask_fixture' at "), std::string::npos)
      << p.missing_why[0];
  EXPECT_NE(p.missing_why[1].find("package 'no_such_package' not found"), std::string::npos)
      << p.missing_why[1];
  EXPECT_EQ(p.frozen_joints, (std::vector<std::string>{"finger_joint1", "finger_joint2"}));
}

TEST(PackagePath, FoundInTheScenariosFoldersForAUrdfOutsideThePackage) {
  const std::string copy = ::testing::TempDir() + "/arm_outside.urdf";
  std::ofstream(copy) << ReadFile(kFixture + "/urdf/arm.urdf");
  const std::vector<std::string> chain = {"joint1", "joint2"};
  EXPECT_EQ(PrepareUrdfForMujoco(copy, {}, chain).meshes.size(), 0u);
  const MujocoUrdf p =
      PrepareUrdfForMujoco(copy, PackageSearchPath({kSource + "/tests/data/share"}), chain);
  ASSERT_EQ(p.meshes.size(), 1u);
  EXPECT_EQ(p.meshes[0].file, kSource + "/tests/data/share/augtask_fixture/meshes/tetra.dae");
}

TEST(PackagePath, TheWarningIsPrintedOncePerProcess) {
  ::testing::internal::CaptureStderr();
  for (int i = 0; i < 3; ++i) {
    MjModelPtr m = LoadMujocoModel(kFixture + "/urdf/arm.urdf", {}, {"joint1", "joint2"});
    EXPECT_EQ(m->nmesh, 1);
  }
  const std::string err = ::testing::internal::GetCapturedStderr();
  std::size_t warnings = 0;
  for (std::size_t at = err.find("mesh(es) missing"); at != std::string::npos;
       at = err.find("mesh(es) missing", at + 1)) {
    ++warnings;
  }
  EXPECT_EQ(warnings, 1u) << err;
  EXPECT_NE(err.find("2 mesh(es) missing or unreadable"), std::string::npos) << err;
}

// Each published arm: every mesh found and read, the COLLADA visuals where the collision meshes
// are (same bounding box within 6 mm: units and axes right), MuJoCo loads it.
void ExpectPublishedArmDrawnAsShipped(const std::string& urdf, const std::string& base,
                                      const std::string& tip, int converted) {
  const KinematicChain chain = KinematicChain::FromUrdfFile(urdf, base, tip);
  const MujocoUrdf p = PrepareUrdfForMujoco(urdf, {}, chain.joint_names());
  EXPECT_TRUE(p.missing_meshes.empty()) << urdf << ": " << p.missing_meshes.size() << " missing";
  std::set<std::string> dae;
  for (const auto& [name, file, part] : p.meshes) {
    if (MujocoReadsMesh(file) || !dae.insert(file).second) continue;
    std::string collision = file;
    collision.replace(collision.find("/visual/"), 8, "/collision/");
    collision.replace(collision.size() - 3, 3, "stl");
    const Box v = BoxOfStl(ConvertMeshToStl(file)), c = BoxOfStl(ReadFile(collision));
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(v.lo[k], c.lo[k], 0.006) << file << " axis " << k;
      EXPECT_NEAR(v.hi[k], c.hi[k], 0.006) << file << " axis " << k;
    }
  }
  EXPECT_EQ(static_cast<int>(dae.size()), converted) << urdf;
  MjModelPtr m = LoadMujocoModel(urdf, {}, chain.joint_names());
  EXPECT_EQ(m->nmesh, static_cast<int>(p.meshes.size()));
}

TEST(PublishedArms, PandaUr5AndXarm7AreDrawnWithTheirOwnMeshes) {
  ExpectPublishedArmDrawnAsShipped(kRobots + "/panda_description/urdf/panda.urdf", "panda_link0",
                                   "panda_hand_tcp", 10);
  ExpectPublishedArmDrawnAsShipped(kRobots + "/ur_description/urdf/ur5_robot.urdf", "base_link",
                                   "tool0", 7);
  ExpectPublishedArmDrawnAsShipped(kRobots + "/xarm_description/urdf/xarm7.urdf", "link_base",
                                   "link7", 0);
}

}  // namespace
}  // namespace augtask
