#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <string>
#include <vector>

namespace augtask {

/// Frees an mjModel with mj_deleteModel.
struct MjModelDeleter {
  void operator()(mjModel* m) const noexcept { mj_deleteModel(m); }
};
/// Frees an mjData with mj_deleteData.
struct MjDataDeleter {
  void operator()(mjData* d) const noexcept { mj_deleteData(d); }
};

/// Owning pointers to MuJoCo's model and data.
using MjModelPtr = std::unique_ptr<mjModel, MjModelDeleter>;
using MjDataPtr = std::unique_ptr<mjData, MjDataDeleter>;

/// Installs process-wide MuJoCo message handlers (idempotent, thread-safe; later calls do
/// nothing). Errors (mju_error: a broken MuJoCo invariant, which must not return into MuJoCo and
/// cannot throw across its C frames) print "MuJoCo error: MSG" to stderr and std::abort().
/// Warnings print "MuJoCo warning: MSG" to stderr, at most 10 per second (the rest are counted
/// and the count is printed with the next warning that gets through).
/// LoadMujocoModel calls this itself.
void InstallMujocoMessageHandlers();

/// Loads a model with MuJoCo's mj_loadXML. A `.urdf` file is taken as published: it is first
/// made ready for MuJoCo in memory (PrepareUrdfForMujoco: fusestatic off so the fixed tip frame
/// survives, visuals kept, package:// meshes resolved through `package_path` and the
/// AUGTASK_PACKAGE_PATH / ROS_PACKAGE_PATH variables, missing meshes drawn as capsules with one
/// warning on stderr naming them). With `chain_joints` (the base-to-tip chain's joint names),
/// every other movable joint is made fixed: a branch off the chain (a gripper's fingers, a second
/// arm) is held in its zero position, one note on stderr naming it. Any other file (MJCF) is
/// loaded as it is.
/// @throws std::runtime_error "PATH: PROBLEM" if the file is missing or malformed, holds what
///   cannot be simulated (floating or mimic joints), or MuJoCo rejects it.
MjModelPtr LoadMujocoModel(const std::string& urdf_path,
                           const std::vector<std::string>& package_path = {},
                           const std::vector<std::string>& chain_joints = {});

/// Allocates an mjData for `m` (precondition: m != nullptr).
/// @throws std::runtime_error if MuJoCo cannot allocate it.
MjDataPtr MakeMujocoData(const mjModel* m);

/// qpos address (index into mjData::qpos) of each named joint, in the given order, from
/// mj_name2id(m, mjOBJ_JOINT, name) and m->jnt_qposadr. Only hinge and slide joints (one qpos
/// entry each) are accepted, as in the controller's chain.
/// @param source names the model in error messages (e.g. the URDF path).
/// @throws std::runtime_error "SOURCE: joint 'NAME' not found in the MuJoCo model (joints: ...)"
///   for a missing joint, or naming the joint if it is not a hinge or slide.
std::vector<int> JointQposAddresses(const mjModel* m, const std::vector<std::string>& joint_names,
                                    const std::string& source);

/// Id of the named body (mj_name2id, mjOBJ_BODY).
/// @throws std::runtime_error "SOURCE: body 'NAME' not found in the MuJoCo model" if missing
///   (e.g. a fixed end-effector link fused away because the URDF lacks fusestatic="false").
int BodyId(const mjModel* m, const std::string& body_name, const std::string& source);

}  // namespace augtask
