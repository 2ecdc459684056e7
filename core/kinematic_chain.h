#pragma once

#include <array>
#include <string>
#include <vector>

#include "notation.h"

namespace augtask {

/// Kind of a movable joint. URDF `continuous` joints are revolute without position limits.
enum class JointType { kRevolute, kPrismatic };

/// Limits of one joint from the URDF (SI units; unbounded joints have ±infinity).
struct JointLimits {
  double lower = 0.0;     ///< rad or m
  double upper = 0.0;     ///< rad or m
  double velocity = 0.0;  ///< rad/s or m/s; +infinity when the URDF gives none
};

/// Where a link of the chain sits: its frame moves with movable joint `joint` (0-based) and is
/// X_JL from that joint's child frame (links behind fixed joints). joint = -1: fixed to the base.
struct ChainLink {
  int joint = -1;
  Eigen::Isometry3d X_JL = Eigen::Isometry3d::Identity();
};

/// What one forward pass computes besides the tip pose: per movable joint i, its axis z_W[i]
/// and origin p_WJ[i] in W (before its motion) and its child frame X_WL[i] (after it). Fixed
/// size; filled by KinematicChain::CalcPoseAndJacobian.
struct ChainFrames {
  std::array<Eigen::Vector3d, kMaxJoints> z_W;
  std::array<Eigen::Vector3d, kMaxJoints> p_WJ;
  std::array<Eigen::Isometry3d, kMaxJoints> X_WL;
  Eigen::Isometry3d X_WE = Eigen::Isometry3d::Identity();  ///< the end effector (tool) pose
};

/// The serial chain between a base link and a tip link of a URDF, with forward kinematics and
/// the geometric Jacobian in the base (world) frame W.
///
/// Fixed joints are folded into the next movable joint's origin (or into the tip offset), so the
/// chain stores one segment per movable joint. All storage is fixed-size: after construction no
/// member function allocates, and the kinematics functions are `noexcept`.
class KinematicChain {
 public:
  /// Loads `urdf_path` with urdfdom and extracts the chain from `base_link` to `tip_link`.
  /// @throws std::runtime_error naming the file and the problem: the file is unreadable or
  ///   does not parse, a link is missing, the base is not an ancestor of the tip, a joint on
  ///   the path is neither revolute, continuous, prismatic nor fixed, or the chain has more
  ///   than kMaxJoints movable joints.
  static KinematicChain FromUrdfFile(const std::string& urdf_path, const std::string& base_link,
                                     const std::string& tip_link);

  /// As FromUrdfFile, from the XML text; `source_name` names it in error messages.
  static KinematicChain FromUrdfString(const std::string& urdf_xml, const std::string& base_link,
                                       const std::string& tip_link, const std::string& source_name);

  /// Number of movable joints n.
  int num_joints() const { return n_; }
  /// Names of the movable joints, base to tip (size n).
  const std::vector<std::string>& joint_names() const { return joint_names_; }
  /// Limits of movable joint i (0-based, base to tip).
  const JointLimits& limits(int i) const { return limits_[i]; }
  /// Type of movable joint i.
  JointType joint_type(int i) const { return segments_[i].type; }

  /// The tool frame: the end effector E sits at the fixed pose X_TE in the tip link's frame T
  /// (a tool centre point on a flange). Every later pose and Jacobian is E's. Identity (the
  /// default) makes E the tip link itself. Call at set-up (it replaces an earlier tool).
  void SetTool(const Eigen::Isometry3d& X_TE) { X_LE_ = X_LT_ * X_TE; }

  /// The link `name` on the base-to-tip path (the base itself and links before the first movable
  /// joint have joint = -1). @throws std::invalid_argument if the link is not on the path.
  ChainLink FindLink(const std::string& name) const;

  /// Forward kinematics: pose X_WE of the tip frame in the base frame.
  /// @param q  joint positions, size n (rad or m).
  void CalcPose(const Eigen::Ref<const VectorQ>& q, Eigen::Isometry3d* X_WE) const noexcept;

  /// Forward kinematics and the 6×n geometric Jacobian J_WE (linear rows first, in W).
  /// @param q     joint positions, size n.
  /// @param X_WE  output pose of the tip.
  /// @param J_WE  output, must already be 6×n (it is not resized here).
  void CalcPoseAndJacobian(const Eigen::Ref<const VectorQ>& q, Eigen::Isometry3d* X_WE,
                           Jacobian6* J_WE) const noexcept;
  /// The same, keeping the pass's joint frames (for points on other links: CalcPointJacobian).
  void CalcPoseAndJacobian(const Eigen::Ref<const VectorQ>& q, Eigen::Isometry3d* X_WE,
                           Jacobian6* J_WE, ChainFrames* frames) const noexcept;

  /// Row `axis` (0 x, 1 y, 2 z) of the position Jacobian of the point p_W that moves with
  /// movable joint k, from a pass's frames: column i ≤ k is z_i × (p_W − p_WJi) (revolute) or
  /// z_i (prismatic), columns after k are 0. `row` has n entries. No allocation.
  void CalcPointJacobianRow(
      const ChainFrames& frames, int k, const Eigen::Vector3d& p_W, int axis,
      Eigen::Ref<Eigen::RowVectorXd, 0, Eigen::InnerStride<>> row) const noexcept;

 private:
  struct Segment {
    Eigen::Isometry3d X_PJ = Eigen::Isometry3d::Identity();  // previous joint's child → this joint
    Eigen::Vector3d axis_J = Eigen::Vector3d::UnitZ();       // unit axis in the joint frame
    JointType type = JointType::kRevolute;
    bool about_z = false;  // axis is exactly +z: FK rotates two columns (DH-built chains)
  };

  // X_WL ← X_WL · (joint motion of segment s by q).
  static void ApplyJointMotion(const Segment& s, double q, Eigen::Isometry3d* X_WL) noexcept;

  KinematicChain() = default;

  int n_ = 0;
  std::array<Segment, kMaxJoints> segments_{};
  std::array<JointLimits, kMaxJoints> limits_{};
  Eigen::Isometry3d X_LT_ = Eigen::Isometry3d::Identity();  // last joint's child → tip link
  Eigen::Isometry3d X_LE_ = Eigen::Isometry3d::Identity();  // last joint's child → tool (E)
  std::vector<std::string> joint_names_;
  std::vector<std::pair<std::string, ChainLink>> links_;  // every link on the path, base first
};

}  // namespace augtask
