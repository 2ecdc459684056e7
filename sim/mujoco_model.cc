#include "sim/mujoco_model.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <set>
#include <stdexcept>

#include "core/bounded_file.h"
#include "sim/mesh_convert.h"
#include "sim/urdf_for_mujoco.h"

namespace augtask {
namespace {

// Broken MuJoCo invariant: report and abort (never return into MuJoCo, never throw across C).
void MujocoError(const char* msg) {
  std::fprintf(stderr, "MuJoCo error: %s\n", msg);
  std::fflush(stderr);
  std::abort();
}

// Warnings: print at most kMaxWarningsPerSecond per second, count the rest.
void MujocoWarning(const char* msg) {
  constexpr int kMaxWarningsPerSecond = 10;
  static std::mutex mutex;
  static std::chrono::steady_clock::time_point window_start;
  static int in_window = 0;
  static long suppressed = 0;
  std::lock_guard<std::mutex> lock(mutex);
  const auto now = std::chrono::steady_clock::now();
  if (now - window_start >= std::chrono::seconds(1)) {
    window_start = now;
    in_window = 0;
  }
  if (in_window >= kMaxWarningsPerSecond) {
    ++suppressed;
    return;
  }
  ++in_window;
  if (suppressed > 0) {
    std::fprintf(stderr, "MuJoCo warning: %s (%ld earlier warnings suppressed)\n", msg, suppressed);
    suppressed = 0;
  } else {
    std::fprintf(stderr, "MuJoCo warning: %s\n", msg);
  }
}

// The notes on a URDF (joints held fixed, meshes missing), each printed once per process: the
// renderer's workers and its model check load the same model.
void NoteOnce(const std::string& urdf_path, const MujocoUrdf& prepared) {
  static std::mutex mutex;
  static std::set<std::string> printed;
  std::string text;
  if (!prepared.frozen_joints.empty()) {
    std::string names;
    for (const std::string& j : prepared.frozen_joints) names += (names.empty() ? "" : ", ") + j;
    text += "augtask: note: " + urdf_path + ": " + std::to_string(prepared.frozen_joints.size()) +
            " joint(s) off the base-to-tip chain held fixed: " + names + "\n";
  }
  if (!prepared.missing_meshes.empty()) {
    // One warning naming the first few, each with why (a published arm has two meshes per link).
    std::string names;
    const std::size_t shown = std::min<std::size_t>(prepared.missing_meshes.size(), 4);
    for (std::size_t i = 0; i < shown; ++i) {
      names += (i ? "; " : "") + prepared.missing_meshes[i] + " (" + prepared.missing_why[i] + ")";
    }
    if (shown < prepared.missing_meshes.size()) {
      names += " and " + std::to_string(prepared.missing_meshes.size() - shown) + " more";
    }
    text += "augtask: warning: " + urdf_path + ": " +
            std::to_string(prepared.missing_meshes.size()) +
            " mesh(es) missing or unreadable, drawn as capsules between the joint frames: " +
            names + "\n";
  }
  std::lock_guard<std::mutex> lock(mutex);
  if (text.empty() || !printed.insert(text).second) return;
  std::fputs(text.c_str(), stderr);
}

}  // namespace

void InstallMujocoMessageHandlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_error = MujocoError;
    mju_user_warning = MujocoWarning;
  });
}

MjModelPtr LoadMujocoModel(const std::string& urdf_path,
                           const std::vector<std::string>& package_path,
                           const std::vector<std::string>& chain_joints) {
  InstallMujocoMessageHandlers();
  char error[1024] = "";
  const bool urdf =
      urdf_path.size() >= 5 && urdf_path.compare(urdf_path.size() - 5, 5, ".urdf") == 0;
  if (!urdf) {
    // MuJoCo opens it itself: first the same checks as for a URDF (a regular file, bounded).
    ::close(OpenBoundedFile(urdf_path, kMaxUrdfBytes, "model file"));
    // MJCF (or anything else MuJoCo reads) as it is; problems land in the error buffer.
    MjModelPtr m(mj_loadXML(urdf_path.c_str(), nullptr, error, sizeof(error)));
    if (!m) {
      throw std::runtime_error(
          urdf_path + ": MuJoCo could not load the model: " +
          (error[0] != '\0' ? std::string(error) : std::string("unknown error")));
    }
    return m;
  }
  // A URDF as published: made ready for MuJoCo in memory (urdf_for_mujoco.h) and loaded from a
  // virtual file system holding it and its meshes.
  const MujocoUrdf prepared =
      PrepareUrdfForMujoco(urdf_path, PackageSearchPath(package_path), chain_joints);
  NoteOnce(urdf_path, prepared);
  struct VfsDeleter {
    void operator()(mjVFS* v) const noexcept {
      mj_deleteVFS(v);
      delete v;
    }
  };
  std::unique_ptr<mjVFS, VfsDeleter> vfs(new mjVFS);
  mj_defaultVFS(vfs.get());
  // Every file is bounded (kMaxUrdfBytes, kMaxMeshBytes) well below MuJoCo's int sizes.
  static_assert(kMaxMeshBytes < INT_MAX && kMaxUrdfBytes < kMaxMeshBytes);
  auto add = [&](const std::string& name, const std::string& text, const std::string& file) {
    if (text.empty() || text.size() > kMaxMeshBytes) {
      throw std::runtime_error(urdf_path + ": " + file + " is " + std::to_string(text.size()) +
                               " bytes: MuJoCo's virtual file system takes 1 to " +
                               DescribeBytes(kMaxMeshBytes) + " per file");
    }
    if (mj_makeEmptyFileVFS(vfs.get(), name.c_str(), static_cast<int>(text.size())) != 0) {
      throw std::runtime_error(urdf_path + ": MuJoCo's virtual file system is full (" + name + ")");
    }
    const int i = mj_findFileVFS(vfs.get(), name.c_str());
    std::memcpy(vfs->filedata[i], text.data(), text.size());
  };
  add("model.urdf", prepared.xml, "the prepared URDF");
  for (const auto& [name, file, part] : prepared.meshes) {
    if (!MujocoReadsMesh(file)) {  // converted by PrepareUrdfForMujoco (bounded there), cached
      add(name, part < 0 ? ConvertMeshToStl(file) : ConvertMeshParts(file)[part].stl,
          "mesh " + file);
      continue;
    }
    std::string bytes;
    try {
      bytes = ReadBoundedFile(file, kMaxMeshBytes, "mesh");
    } catch (const std::runtime_error& e) {
      throw std::runtime_error(urdf_path + ": mesh " + e.what());
    }
    add(name, bytes, "mesh " + file);
  }
  MjModelPtr m(mj_loadXML("model.urdf", vfs.get(), error, sizeof(error)));
  if (!m) {
    throw std::runtime_error(
        urdf_path + ": MuJoCo could not load the model: " +
        (error[0] != '\0' ? std::string(error) : std::string("unknown error")));
  }
  return m;
}

MjDataPtr MakeMujocoData(const mjModel* m) {
  MjDataPtr d(mj_makeData(m));
  if (!d) throw std::runtime_error("MuJoCo could not allocate mjData");
  return d;
}

std::vector<int> JointQposAddresses(const mjModel* m, const std::vector<std::string>& joint_names,
                                    const std::string& source) {
  std::vector<int> addresses;
  addresses.reserve(joint_names.size());
  for (const std::string& name : joint_names) {
    const int id = mj_name2id(m, mjOBJ_JOINT, name.c_str());
    if (id < 0) {
      // List the model's joints so that a renamed or fused joint is easy to spot.
      std::string known;
      for (int j = 0; j < m->njnt; ++j) {
        const char* jn = mj_id2name(m, mjOBJ_JOINT, j);
        known += (j > 0 ? ", " : "") + std::string(jn != nullptr ? jn : "?");
      }
      throw std::runtime_error(source + ": joint '" + name +
                               "' not found in the MuJoCo model (joints: " + known + ")");
    }
    if (m->jnt_type[id] != mjJNT_HINGE && m->jnt_type[id] != mjJNT_SLIDE) {
      throw std::runtime_error(source + ": joint '" + name +
                               "' is not a hinge or slide joint in the MuJoCo model");
    }
    addresses.push_back(m->jnt_qposadr[id]);
  }
  return addresses;
}

int BodyId(const mjModel* m, const std::string& body_name, const std::string& source) {
  const int id = mj_name2id(m, mjOBJ_BODY, body_name.c_str());
  if (id < 0) {
    throw std::runtime_error(source + ": body '" + body_name +
                             "' not found in the MuJoCo model (fused away? the URDF needs "
                             "<mujoco><compiler fusestatic=\"false\"/></mujoco>)");
  }
  return id;
}

}  // namespace augtask
