#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "kinematic_chain.h"
#include "notation.h"

namespace augtask {

/// What one row of the augmented task measures.
enum class TaskComponent {
  kPositionX,     ///< p_WE x (m)
  kPositionY,     ///< p_WE y (m)
  kPositionZ,     ///< p_WE z (m)
  kOrientationX,  ///< orientation about world x (rad), see AugmentedTask
  kOrientationY,  ///< orientation about world y (rad)
  kOrientationZ,  ///< orientation about world z (rad)
  kJoint,         ///< one joint coordinate q_j (rad or m)
};

/// Whether a row belongs to the end-effector (primary) task x_E or the constraint task x_C.
enum class TaskPriority { kEndEffector, kConstraint };

/// One row of the augmented task.
struct TaskRow {
  TaskComponent component = TaskComponent::kPositionX;
  TaskPriority priority = TaskPriority::kEndEffector;
  int joint = -1;    ///< joint index (0-based) for kJoint rows, else -1
  std::string name;  ///< "x", "y", "z", "rx", "ry", "rz" or "q<j+1>" (1-based, as the paper);
                     ///< "LINK.x" etc. for a point on another link
  /// Position rows only: the link of the chain whose frame origin is the point (e.g. the elbow's
  /// link, a classic constraint row of a seven-joint arm); empty: the tip. Bound to the chain
  /// by AugmentedTask::BindLinks.
  std::string link;
  ChainLink link_frame;  ///< where `link` sits on the chain (set by BindLinks)
  /// Orientation rows only: expressed in the tool frame E instead of the world frame W (see
  /// AugmentedTask); all orientation rows of a task agree.
  bool tool_frame = false;
};

/// Parses a component name: x y z rx ry rz, or q1..q16 (1-based joint, as in the paper).
/// @throws std::invalid_argument naming the text.
TaskRow ParseTaskRow(const std::string& component, TaskPriority priority);

/// The augmented task: rows in order, each an end-effector or constraint component, giving the
/// augmented Jacobian J = [rows of J_E; rows of J_C] of eq. (3) (rows keep the order given).
///
/// Orientation rows use the rotation vector (axis × angle) in W. The task coordinate of an
/// orientation row is a component of r = log(R_WE R_W0ᵀ), the rotation from a reference
/// orientation R_W0 (the end-effector orientation at start) to the current one, and the
/// orientation error is e_R = log(R_WD R_WEᵀ) with R_WD = exp(r_d) R_W0, whose rate is the
/// angular velocity: hence its Jacobian rows are the angular rows of J_WE.
///
/// Orientation rows in the tool frame (TaskRow::tool_frame): r = log(R_W0ᵀ R_WE), the rotation
/// from the start orientation expressed in the start tool frame, R_WD = R_W0 exp(r_d) (a
/// `rotation` reference turns about an axis fixed in the tool), e_R = log(R_WEᵀ R_WD) in E, and
/// the Jacobian rows are R_WEᵀ times the angular rows of J_WE (the tool's angular velocity in E;
/// filled by CalcLinkRows, from the forward pass's frames).
class AugmentedTask {
 public:
  /// @throws std::invalid_argument if rows is empty or longer than kMaxTaskRows, a joint row
  ///   names a joint ≥ num_joints, or orientation rows disagree on tool_frame.
  AugmentedTask(std::vector<TaskRow> rows, int num_joints);

  int num_rows() const { return static_cast<int>(rows_.size()); }
  int num_joints() const { return num_joints_; }
  const std::vector<TaskRow>& rows() const { return rows_; }
  const TaskRow& row(int i) const { return rows_[i]; }
  /// Per row: 1.0 for constraint rows, 0.0 for end-effector rows.
  const VectorX& constraint_mask() const { return constraint_mask_; }
  bool has_orientation_rows() const { return has_orientation_; }

  /// Resolves the rows on other links (TaskRow::link) against `chain`.
  /// @throws std::invalid_argument naming the row: the link is not on the chain, does not move
  ///   with any of its joints, or the row is not a position row (x, y, z).
  void BindLinks(const KinematicChain& chain);
  bool has_link_rows() const { return has_link_rows_; }
  /// Whether the orientation rows are in the tool frame (TaskRow::tool_frame).
  bool orientation_in_tool_frame() const { return orientation_in_tool_; }

  /// Augmented Jacobian rows×n from the geometric Jacobian J_WE (6×n). Rows on other links
  /// are left for CalcLinkRows. Allocates nothing.
  void CalcJacobian(const Jacobian6& J_WE, MatrixJ* J) const noexcept;

  /// The rows on other links (after BindLinks): their Jacobian rows into J and their values
  /// (the link point's position component) into x, from the forward pass's frames; and the
  /// Jacobian rows of tool-frame orientation rows. Allocates nothing; does nothing without such
  /// rows.
  void CalcLinkRows(const KinematicChain& chain, const ChainFrames& frames, MatrixJ* J,
                    VectorX* x) const noexcept;

  /// Task values x (size rows) at pose X_WE, whose rotation is the unit quaternion q_WE, and
  /// joints q: p_WE components, joint values, and for orientation rows r = log(R_WE R_W0ᵀ) with
  /// R_W0 the orientation origin q_W0. Allocates nothing.
  void CalcValues(const Eigen::Isometry3d& X_WE, const Eigen::Quaterniond& q_WE,
                  const Eigen::Quaterniond& q_W0, const Eigen::Ref<const VectorQ>& q,
                  VectorX* x) const noexcept;

  /// The same, given the orientation rows' coordinates r_W0E = log(R_WE R_W0ᵀ) directly.
  void CalcValues(const Eigen::Isometry3d& X_WE, const Eigen::Vector3d& r_W0E,
                  const Eigen::Ref<const VectorQ>& q, VectorX* x) const noexcept;

  /// Task errors e = x_d − x (size rows); orientation rows e_R = log(R_WD R_WEᵀ) with
  /// R_WD = exp(r_d) R_W0, r_d the orientation rows of x_d. Unit quaternions throughout.
  /// Allocates nothing.
  void CalcErrors(const Eigen::Quaterniond& q_WE, const Eigen::Quaterniond& q_W0,
                  const Eigen::Ref<const VectorX>& x_desired, const Eigen::Ref<const VectorX>& x,
                  VectorX* e) const noexcept;

 private:
  std::vector<TaskRow> rows_;
  int num_joints_;
  VectorX constraint_mask_;
  bool has_orientation_ = false;
  bool has_link_rows_ = false;
  bool orientation_in_tool_ = false;
};

}  // namespace augtask
