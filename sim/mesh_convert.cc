#include "sim/mesh_convert.h"

#include "core/bounded_file.h"

#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <map>
#include <mutex>
#include <stdexcept>

namespace augtask {
namespace {

std::string Extension(const std::string& path) {
  const std::size_t dot = path.find_last_of('.');
  const std::size_t slash = path.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string ext = path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
  return ext;
}

void Append(std::string* out, const void* data, std::size_t size) {
  out->append(static_cast<const char*>(data), size);
}

// The scene's triangles as a binary STL; with `material` >= 0, only those of meshes with that
// material.
std::string ToBinaryStl(const aiScene& scene, int material = -1) {
  auto wanted = [&](const aiMesh& mesh) {
    return material < 0 || static_cast<int>(mesh.mMaterialIndex) == material;
  };
  std::uint32_t triangles = 0;
  for (unsigned m = 0; m < scene.mNumMeshes; ++m) {
    if (!wanted(*scene.mMeshes[m])) continue;
    for (unsigned f = 0; f < scene.mMeshes[m]->mNumFaces; ++f) {
      triangles += scene.mMeshes[m]->mFaces[f].mNumIndices == 3 ? 1 : 0;
    }
  }
  std::string out(80, '\0');  // header: must not start with "solid" (that is ASCII STL)
  std::memcpy(&out[0], "augtask: converted by assimp", 28);
  Append(&out, &triangles, 4);
  out.reserve(out.size() + 50u * triangles);
  for (unsigned m = 0; m < scene.mNumMeshes; ++m) {
    const aiMesh& mesh = *scene.mMeshes[m];
    if (!wanted(mesh)) continue;
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) continue;
      const aiVector3D& a = mesh.mVertices[face.mIndices[0]];
      const aiVector3D& b = mesh.mVertices[face.mIndices[1]];
      const aiVector3D& c = mesh.mVertices[face.mIndices[2]];
      aiVector3D n = (b - a) ^ (c - a);
      if (n.Length() > 0) n.Normalize();
      const float values[12] = {n.x, n.y, n.z, a.x, a.y, a.z, b.x, b.y, b.z, c.x, c.y, c.z};
      Append(&out, values, sizeof(values));
      const std::uint16_t attributes = 0;
      Append(&out, &attributes, 2);
    }
  }
  if (triangles == 0) out.clear();
  return out;
}

}  // namespace

bool MujocoReadsMesh(const std::string& path) {
  const std::string ext = Extension(path);
  return ext == "stl" || ext == "obj" || ext == "msh";
}

bool CanConvertMesh(const std::string& path) {
  const std::string ext = Extension(path);
  return !ext.empty() && Assimp::Importer().IsExtensionSupported("." + ext);
}

namespace {

// A converted file: all its triangles, and its parts by material.
struct Converted {
  std::string stl;
  std::vector<MeshPart> parts;
};

MeshPart PartOf(const aiScene& scene, unsigned material) {
  MeshPart part;
  part.stl = ToBinaryStl(scene, static_cast<int>(material));
  const aiMaterial* m = scene.mMaterials[material];
  aiColor4D diffuse;
  if (m != nullptr && m->Get(AI_MATKEY_COLOR_DIFFUSE, diffuse) == AI_SUCCESS) {
    float opacity = 1.0f;
    if (m->Get(AI_MATKEY_OPACITY, opacity) != AI_SUCCESS) opacity = 1.0f;
    const float values[4] = {diffuse.r, diffuse.g, diffuse.b, diffuse.a * opacity};
    for (int i = 0; i < 4; ++i) part.rgba[i] = std::clamp(values[i], 0.0f, 1.0f);
    part.has_color = true;
  }
  return part;
}

const Converted& Convert(const std::string& path) {
  static std::mutex mutex;
  static std::map<std::string, Converted> cache;
  std::lock_guard<std::mutex> lock(mutex);
  if (auto found = cache.find(path); found != cache.end()) return found->second;
  Assimp::Importer importer;
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  // Read through the bounded loader (a regular file of at most kMaxMeshBytes), then parsed
  // from memory: assimp never opens a FIFO or a device, nor reads past the bound.
  const std::string bytes = ReadBoundedFile(path, kMaxMeshBytes, "mesh");
  const std::string ext = path.substr(path.find_last_of('.') + 1);
  const aiScene* scene = importer.ReadFileFromMemory(
      bytes.data(), bytes.size(),
      aiProcess_Triangulate | aiProcess_PreTransformVertices | aiProcess_SortByPType, ext.c_str());
  if (scene == nullptr) {
    throw std::runtime_error(path + ": assimp cannot read the mesh: " + importer.GetErrorString());
  }
  Converted c;
  c.stl = ToBinaryStl(*scene);
  if (c.stl.empty()) throw std::runtime_error(path + ": the mesh holds no triangles");
  for (unsigned m = 0; m < scene->mNumMaterials; ++m) {
    MeshPart part = PartOf(*scene, m);
    if (!part.stl.empty()) c.parts.push_back(std::move(part));
  }
  return cache.emplace(path, std::move(c)).first->second;
}

}  // namespace

const std::string& ConvertMeshToStl(const std::string& path) { return Convert(path).stl; }

const std::vector<MeshPart>& ConvertMeshParts(const std::string& path) {
  return Convert(path).parts;
}

}  // namespace augtask
