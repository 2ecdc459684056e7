#pragma once

#include <string>
#include <vector>

namespace augtask {

/// A URDF made ready for MuJoCo 2.2's importer, in memory (see PrepareUrdfForMujoco).
struct MujocoUrdf {
  std::string xml;  ///< the URDF text to load
  /// Mesh files to put into MuJoCo's virtual file system: the name the XML uses (unique, no
  /// directory: MuJoCo's URDF importer keeps only a mesh's file name) and the file on disk.
  std::vector<std::pair<std::string, std::string>> meshes;
  std::vector<std::string> missing_meshes;  ///< mesh references that were not found or cannot
                                            ///< be read by MuJoCo 2.2 (drawn as capsules)
  std::vector<std::string> frozen_joints;   ///< movable joints off the chain, made fixed
};

/// Where `package://NAME/...` mesh references are looked for: the directories of `extra` (e.g.
/// the --package-path flag), then $AUGTASK_PACKAGE_PATH, then $ROS_PACKAGE_PATH (each a
/// ':'-separated list). A directory D serves package NAME if D/NAME exists, or if D itself is
/// named NAME.
std::vector<std::string> PackageSearchPath(const std::vector<std::string>& extra);

/// The processes' --package-path flag: puts `dirs` in front of $AUGTASK_PACKAGE_PATH for this
/// process, so that every later LoadMujocoModel looks there first. Call at set-up only.
void PrependPackagePath(const std::vector<std::string>& dirs);

/// Takes a URDF as published (no `<mujoco>` block, `package://` meshes, Gazebo and transmission
/// tags) and returns what MuJoCo needs to load it with the chain's frames intact:
///   - `<mujoco><compiler fusestatic="false" discardvisual="false" .../>`: fixed-joint links
///     (the tip frame) are kept and visuals are drawn; the URDF's own compiler attributes stay,
///     and massless links get MuJoCo's mass/inertia bounds (boundmass, boundinertia) unless set;
///   - every mesh resolved (package:// through `package_path`, file://, relative to the URDF);
///     a mesh that is missing, or in a format MuJoCo 2.2 does not read (it reads STL, OBJ, MSH),
///     is removed and its link drawn as capsules (a cylinder with a sphere at each end) from the
///     link's origin to each child joint's origin;
///   - with `chain_joints` non-empty, every revolute, continuous or prismatic joint not named
///     there (a branch off the base-to-tip chain) is made fixed: held at its zero position;
///   - what cannot be simulated is an error: a floating or planar joint, a mimic joint.
/// The plant drives the joints with qfrc_applied, so no actuators are added.
/// @throws std::runtime_error "PATH: PROBLEM" for an unreadable or malformed file, or the above.
MujocoUrdf PrepareUrdfForMujoco(const std::string& urdf_path,
                                const std::vector<std::string>& package_path,
                                const std::vector<std::string>& chain_joints = {});

}  // namespace augtask
