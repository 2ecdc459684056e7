#pragma once

#include <string>
#include <vector>

namespace augtask {

/// Whether MuJoCo 2.2 reads the mesh file itself (by its extension: STL, OBJ, MSH).
bool MujocoReadsMesh(const std::string& path);

/// Whether ConvertMeshToStl can read the file (by its extension: COLLADA .dae, glTF, PLY, 3DS,
/// FBX, ... whatever the installed assimp imports).
bool CanConvertMesh(const std::string& path);

/// Reads a mesh file MuJoCo 2.2 cannot (COLLADA `.dae`, as most ROS descriptions' visuals are)
/// with assimp and returns it as a binary STL, in memory: every triangle of every mesh, the
/// file's node transforms and unit applied (so the mesh lies in the URDF link's frame as ROS
/// tools draw it; a COLLADA file's up axis is not applied, as in RViz and Gazebo). Points and
/// lines are dropped. Results are cached per file for the life of the process (the renderer's
/// workers load the same model); thread-safe.
/// @throws std::runtime_error "FILE: PROBLEM" when assimp cannot read it or it holds no triangles.
const std::string& ConvertMeshToStl(const std::string& path);

/// One material's part of a converted mesh: its triangles (binary STL, as ConvertMeshToStl) and
/// the material's diffuse colour and opacity, so that a visual is drawn in its maker's colours.
struct MeshPart {
  std::string stl;
  float rgba[4] = {0.5f, 0.5f, 0.5f, 1.0f};
  bool has_color = false;  ///< the file gave the material a diffuse colour
};

/// ConvertMeshToStl's triangles split by material (in assimp's material order, parts without
/// triangles left out). Cached and thread-safe as ConvertMeshToStl. @throws as ConvertMeshToStl.
const std::vector<MeshPart>& ConvertMeshParts(const std::string& path);

}  // namespace augtask
