#include "sim/urdf_for_mujoco.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cstdlib>
#include <fstream>
#include <random>
#include <stdexcept>
#include <string>

#include "core/kinematic_chain.h"
#include "sim/mujoco_model.h"

namespace augtask {
namespace {

const std::string kData = std::string(AUGTASK_SOURCE_DIR) + "/tests/data/urdf/";

std::string LoadError(const std::string& path) {
  try {
    LoadMujocoModel(path);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "loaded";
}

// MuJoCo's pose of `body` against the chain's forward kinematics, at random q within limits.
void ExpectSameKinematics(const std::string& urdf, const std::string& base,
                          const std::string& tip) {
  const KinematicChain chain = KinematicChain::FromUrdfFile(urdf, base, tip);
  MjModelPtr m = LoadMujocoModel(urdf);
  MjDataPtr d = MakeMujocoData(m.get());
  const std::vector<int> qpos = JointQposAddresses(m.get(), chain.joint_names(), urdf);
  const int tip_id = BodyId(m.get(), tip, urdf);
  std::mt19937 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    VectorQ q(chain.num_joints());
    for (int i = 0; i < chain.num_joints(); ++i) {
      const JointLimits& lim = chain.limits(i);
      const double lo = std::isfinite(lim.lower) ? lim.lower : -3.0;
      const double hi = std::isfinite(lim.upper) ? lim.upper : 3.0;
      q[i] = std::uniform_real_distribution<double>(lo, hi)(rng);
      d->qpos[qpos[i]] = q[i];
    }
    mj_kinematics(m.get(), d.get());
    Eigen::Isometry3d X_WE;
    chain.CalcPose(q, &X_WE);
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(d->xpos[3 * tip_id + k], X_WE.translation()[k], 1e-9)
          << urdf << " trial " << trial;
      for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(d->xmat[9 * tip_id + 3 * k + c], X_WE.linear()(k, c), 1e-9);
      }
    }
  }
}

TEST(UrdfForMujoco, PublishedUrdfWithMissingPackageMeshesLoadsWithItsToolFrame) {
  const std::string urdf = std::string(AUGTASK_SOURCE_DIR) + "/examples/own_robot/arm7.urdf";
  const MujocoUrdf prepared = PrepareUrdfForMujoco(urdf, {});
  // 8 links x (a .dae visual MuJoCo 2.2 cannot read + a missing .stl collision mesh).
  EXPECT_EQ(prepared.missing_meshes.size(), 16u);
  EXPECT_EQ(prepared.missing_meshes[0],
            "package://fake_arm_description/meshes/visual/base_link.dae");
  EXPECT_TRUE(prepared.meshes.empty());
  EXPECT_NE(prepared.xml.find("fusestatic=\"false\""), std::string::npos);
  MjModelPtr m = LoadMujocoModel(urdf);
  EXPECT_GE(BodyId(m.get(), "tool0", urdf), 0) << "the fixed tool frame survives";
  for (const char* link :
       {"base_link", "link1", "link2", "link3", "link4", "link5", "link6", "link7"}) {
    EXPECT_GE(m->body_geomnum[BodyId(m.get(), link, urdf)], 1) << link << " is drawn";
  }
  EXPECT_EQ(m->nu, 0) << "no actuators: the plant applies joint torques itself";
  ExpectSameKinematics(urdf, "base_link", "tool0");
}

// A binary STL (MuJoCo 2.2 reads only binary STL) of a small tetrahedron.
void WriteTetrahedronStl(const std::string& path) {
  const float v[4][3] = {{0, 0, 0}, {0.1f, 0, 0}, {0, 0.1f, 0}, {0, 0, 0.1f}};
  const int faces[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  std::ofstream out(path, std::ios::binary);
  const char header[80] = "augtask test mesh";
  out.write(header, sizeof header);
  const uint32_t count = 4;
  out.write(reinterpret_cast<const char*>(&count), sizeof count);
  for (const auto& f : faces) {
    const float normal[3] = {0, 0, 0};
    out.write(reinterpret_cast<const char*>(normal), sizeof normal);
    for (int k = 0; k < 3; ++k) out.write(reinterpret_cast<const char*>(v[f[k]]), sizeof v[0]);
    const uint16_t attributes = 0;
    out.write(reinterpret_cast<const char*>(&attributes), sizeof attributes);
  }
}

TEST(UrdfForMujoco, PackageMeshesAreFoundThroughTheSearchPath) {
  char dir_template[] = "/tmp/augtask-pkg-XXXXXX";
  const std::string root = mkdtemp(dir_template);
  const std::string meshes = root + "/fake_arm_description/meshes/collision";
  ASSERT_EQ(std::system(("mkdir -p " + meshes).c_str()), 0);
  for (const char* name :
       {"base_link", "link1", "link2", "link3", "link4", "link5", "link6", "link7"}) {
    WriteTetrahedronStl(meshes + "/" + name + ".stl");
  }
  const std::string urdf = std::string(AUGTASK_SOURCE_DIR) + "/examples/own_robot/arm7.urdf";
  const MujocoUrdf prepared = PrepareUrdfForMujoco(urdf, PackageSearchPath({root}));
  EXPECT_EQ(prepared.meshes.size(), 8u) << "the collision meshes are found";
  EXPECT_EQ(prepared.missing_meshes.size(), 8u) << "the .dae visuals are still missing";
  setenv("AUGTASK_PACKAGE_PATH", root.c_str(), 1);
  MjModelPtr m = LoadMujocoModel(urdf);
  unsetenv("AUGTASK_PACKAGE_PATH");
  EXPECT_EQ(m->nmesh, 8);
  ASSERT_EQ(std::system(("rm -rf " + root).c_str()), 0);
}

TEST(UrdfForMujoco, PrismaticContinuousUnlimitedBranchingAndFixedTipAreHandled) {
  const std::string urdf = kData + "features.urdf";
  const KinematicChain chain = KinematicChain::FromUrdfFile(urdf, "world_base", "tip");
  EXPECT_EQ(chain.num_joints(), 3) << "slide, spin, elbow; the finger branch is not on the chain";
  EXPECT_EQ(chain.joint_type(0), JointType::kPrismatic);
  EXPECT_FALSE(std::isfinite(chain.limits(1).upper)) << "continuous: no position limits";
  MjModelPtr m = LoadMujocoModel(urdf);
  EXPECT_EQ(m->njnt, 4) << "without a chain, the finger joint is in the model";
  ExpectSameKinematics(urdf, "world_base", "tip");
  // With the chain (as the plant and the renderer load it), the branch is held fixed: its body
  // stays, its joint goes, the chain's joints are untouched.
  const MujocoUrdf prepared = PrepareUrdfForMujoco(urdf, {}, chain.joint_names());
  EXPECT_EQ(prepared.frozen_joints, std::vector<std::string>{"finger_joint"});
  MjModelPtr frozen = LoadMujocoModel(urdf, {}, chain.joint_names());
  EXPECT_EQ(frozen->njnt, 3);
  EXPECT_EQ(frozen->nbody, m->nbody);
  EXPECT_EQ(mj_name2id(frozen.get(), mjOBJ_JOINT, "finger_joint"), -1);
  EXPECT_GE(mj_name2id(frozen.get(), mjOBJ_BODY, "finger"), 0);
  for (const std::string& name : chain.joint_names()) {
    EXPECT_GE(mj_name2id(frozen.get(), mjOBJ_JOINT, name.c_str()), 0) << name;
  }
}

// A mimic joint off the chain (a gripper's second finger, as Franka's Panda ships it) is held
// fixed with its branch; one on the chain is a clear error naming it.
TEST(UrdfForMujoco, MimicJointOffTheChainIsFrozenOnTheChainIsAnError) {
  const std::string urdf = kData + "mimic.urdf";
  const KinematicChain chain = KinematicChain::FromUrdfFile(urdf, "world_base", "tip");
  const MujocoUrdf prepared = PrepareUrdfForMujoco(urdf, {}, chain.joint_names());
  EXPECT_EQ(prepared.frozen_joints, std::vector<std::string>{"finger_joint"});
  MjModelPtr frozen = LoadMujocoModel(urdf, {}, chain.joint_names());
  EXPECT_EQ(frozen->njnt, 3);
  EXPECT_EQ(mj_name2id(frozen.get(), mjOBJ_JOINT, "finger_joint"), -1);
  EXPECT_GE(mj_name2id(frozen.get(), mjOBJ_BODY, "finger"), 0);

  // The same arm with its finger on the chain (the tip is the finger): the chain, and so every
  // process and augtask-scenario, refuses it; the plant's loader too, given such a chain.
  const std::string on_chain =
      ": joint 'finger_joint' is a mimic joint on the base-to-tip chain: the controller commands "
      "every chain joint itself, so a joint that follows another is not supported";
  std::string error;
  try {
    KinematicChain::FromUrdfFile(urdf, "world_base", "finger");
  } catch (const std::runtime_error& e) {
    error = e.what();
  }
  EXPECT_EQ(error, urdf + on_chain);
  error.clear();
  try {
    LoadMujocoModel(urdf, {}, {"slide", "spin", "elbow", "finger_joint"});
  } catch (const std::runtime_error& e) {
    error = e.what();
  }
  EXPECT_EQ(error, urdf + on_chain);
}

TEST(UrdfForMujoco, WhatCannotBeSimulatedIsAClearLoadError) {
  EXPECT_EQ(LoadError(kData + "mimic.urdf"),
            kData +
                "mimic.urdf: joint 'finger_joint' is a mimic joint: mimic joints are supported "
                "only off the base-to-tip chain (where they are held fixed)");
  EXPECT_EQ(LoadError(kData + "floating.urdf"),
            kData +
                "floating.urdf: joint 'slide' is floating: only fixed, revolute, continuous "
                "and prismatic joints are supported (a floating base is not)");
  EXPECT_EQ(LoadError(kData), kData + ": is a directory, not a regular file (model file)");
  EXPECT_EQ(LoadError(kData + "absent.urdf"),
            kData + "absent.urdf: cannot open the file: No such file or directory (URDF)");
}

TEST(UrdfForMujoco, ShippedModelsLoadExactlyAsBefore) {
  for (const char* name : {"planar2", "puma7"}) {
    const std::string urdf = std::string(AUGTASK_SOURCE_DIR) + "/models/" + name + ".urdf";
    char error[1024] = "";
    MjModelPtr direct(mj_loadXML(urdf.c_str(), nullptr, error, sizeof error));
    ASSERT_TRUE(direct) << error;
    MjModelPtr prepared = LoadMujocoModel(urdf);
    ASSERT_EQ(direct->nbody, prepared->nbody) << name;
    ASSERT_EQ(direct->ngeom, prepared->ngeom) << name;
    ASSERT_EQ(direct->njnt, prepared->njnt) << name;
    for (int i = 0; i < direct->nbody; ++i) {
      EXPECT_EQ(direct->body_mass[i], prepared->body_mass[i]) << name << " body " << i;
      for (int k = 0; k < 3; ++k) {
        EXPECT_EQ(direct->body_inertia[3 * i + k], prepared->body_inertia[3 * i + k]);
        EXPECT_EQ(direct->body_pos[3 * i + k], prepared->body_pos[3 * i + k]);
      }
    }
    for (int g = 0; g < direct->ngeom; ++g) {
      for (int k = 0; k < 4; ++k)
        EXPECT_EQ(direct->geom_rgba[4 * g + k], prepared->geom_rgba[4 * g + k]);
    }
  }
}

}  // namespace
}  // namespace augtask
