#pragma once

#include <string>
#include <vector>

#include "sim/package_path.h"

namespace augtask {

/// A URDF made ready for MuJoCo 2.2's importer, in memory (see PrepareUrdfForMujoco).
struct MujocoUrdf {
  std::string xml;  ///< the URDF text to load
  /// A mesh file to put into MuJoCo's virtual file system: the name the XML uses (unique, no
  /// directory: MuJoCo's URDF importer keeps only a mesh's file name) and the file on disk. A
  /// file MuJoCo 2.2 cannot read (COLLADA .dae, ...) has a name ending in ".stl": its content
  /// is ConvertMeshToStl(file), or with `part` >= 0 ConvertMeshParts(file)[part]'s (a visual
  /// drawn one geom per material, in the material's colour; sim/mesh_convert.h).
  struct Mesh {
    std::string name, file;
    int part = -1;
  };
  std::vector<Mesh> meshes;
  std::vector<std::string> missing_meshes;  ///< mesh references not found or not readable
                                            ///< (drawn as capsules), each once
  std::vector<std::string> missing_why;     ///< for each missing mesh: why (the package, ...)
  std::vector<std::string> frozen_joints;   ///< movable joints off the chain, made fixed
};

/// Takes a URDF as published (no `<mujoco>` block, `package://` meshes, Gazebo and transmission
/// tags) and returns what MuJoCo needs to load it with the chain's frames intact:
///   - `<mujoco><compiler fusestatic="false" discardvisual="false" .../>`: fixed-joint links
///     (the tip frame) are kept and visuals are drawn; the URDF's own compiler attributes stay,
///     and massless links get MuJoCo's mass/inertia bounds (boundmass, boundinertia) unless set;
///   - every mesh resolved (ResolveMesh, sim/package_path.h: package:// through `package_path`
///     and from where the URDF lies, file://, relative to the URDF); one MuJoCo 2.2 does not read
///     (it reads STL, OBJ, MSH) is converted by assimp (COLLADA .dae and the other formats it
///     reads); a mesh that is missing or cannot be converted is removed and its link drawn as
///     capsules (a cylinder with a sphere at each end) from the link's origin to each child
///     joint's origin;
///   - with `chain_joints` non-empty, every revolute, continuous or prismatic joint not named
///     there (a branch off the base-to-tip chain) is made fixed: held at its zero position;
///   - what cannot be simulated is an error: a floating or planar joint, a mimic joint.
/// The plant drives the joints with qfrc_applied, so no actuators are added.
/// @throws std::runtime_error "PATH: PROBLEM" for an unreadable or malformed file, or the above.
MujocoUrdf PrepareUrdfForMujoco(const std::string& urdf_path,
                                const std::vector<std::string>& package_path,
                                const std::vector<std::string>& chain_joints = {});

}  // namespace augtask
