#include "common/mujoco_model.h"

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <stdexcept>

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

}  // namespace

void InstallMujocoMessageHandlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_error = MujocoError;
    mju_user_warning = MujocoWarning;
  });
}

MjModelPtr LoadMujocoModel(const std::string& urdf_path) {
  InstallMujocoMessageHandlers();
  // mj_loadXML reports problems (missing file, bad XML, rejected model) in the error buffer.
  char error[1024] = "";
  MjModelPtr m(mj_loadXML(urdf_path.c_str(), nullptr, error, sizeof(error)));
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
