#include "core/task.h"

#include <cmath>
#include <stdexcept>

#include "core/demand.h"

namespace augtask {
namespace {

bool IsOrientation(TaskComponent c) {
  return c == TaskComponent::kOrientationX || c == TaskComponent::kOrientationY ||
         c == TaskComponent::kOrientationZ;
}

// Rotation vector (axis × angle) of the unit quaternion q: log(q) = 2 atan2(|v|, w) v/|v|,
// taken with w ≥ 0 (the shorter way round). noexcept, no allocation.
Eigen::Vector3d LogRotation(Eigen::Quaterniond q) noexcept {
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();
  const double n = q.vec().norm();
  if (n < 1e-300) return 2.0 * q.vec();
  return (2.0 * std::atan2(n, q.w()) / n) * q.vec();
}

// Unit quaternion of rotation vector r.
Eigen::Quaterniond ExpRotation(const Eigen::Vector3d& r) noexcept {
  const double angle = r.norm();
  if (angle < 1e-300) return Eigen::Quaterniond::Identity();
  Eigen::Quaterniond q;
  q.w() = std::cos(0.5 * angle);
  q.vec() = (std::sin(0.5 * angle) / angle) * r;
  return q;
}

}  // namespace

TaskRow ParseTaskRow(const std::string& component, TaskPriority priority) {
  TaskRow row;
  row.priority = priority;
  row.name = component;
  if (component == "x") {
    row.component = TaskComponent::kPositionX;
  } else if (component == "y") {
    row.component = TaskComponent::kPositionY;
  } else if (component == "z") {
    row.component = TaskComponent::kPositionZ;
  } else if (component == "rx") {
    row.component = TaskComponent::kOrientationX;
  } else if (component == "ry") {
    row.component = TaskComponent::kOrientationY;
  } else if (component == "rz") {
    row.component = TaskComponent::kOrientationZ;
  } else if (component.size() >= 2 && component[0] == 'q' &&
             component.find_first_not_of("0123456789", 1) == std::string::npos &&
             component.size() <= 3) {
    row.component = TaskComponent::kJoint;
    row.joint = std::stoi(component.substr(1)) - 1;
    if (row.joint < 0 || row.joint >= kMaxJoints) {
      throw std::invalid_argument("task component '" + component + "': joint out of range 1.." +
                                  std::to_string(kMaxJoints));
    }
  } else {
    throw std::invalid_argument("unknown task component '" + component +
                                "' (expected x, y, z, rx, ry, rz or q1..q" +
                                std::to_string(kMaxJoints) + ")");
  }
  return row;
}

AugmentedTask::AugmentedTask(std::vector<TaskRow> rows, int num_joints)
    : rows_(std::move(rows)), num_joints_(num_joints) {
  AUGTASK_DEMAND(!rows_.empty() && static_cast<int>(rows_.size()) <= kMaxTaskRows,
                 "an augmented task needs 1.." + std::to_string(kMaxTaskRows) + " rows, got " +
                     std::to_string(rows_.size()));
  AUGTASK_DEMAND(num_joints >= 1 && num_joints <= kMaxJoints,
                 "an augmented task is for 1.." + std::to_string(kMaxJoints) + " joints, got " +
                     std::to_string(num_joints));
  constraint_mask_.setZero(num_rows());
  for (int i = 0; i < num_rows(); ++i) {
    const TaskRow& r = rows_[i];
    const bool joint_on_chain = r.joint >= 0 && r.joint < num_joints;
    AUGTASK_DEMAND(r.component != TaskComponent::kJoint || joint_on_chain,
                   "task row '" + r.name + "' names joint " + std::to_string(r.joint + 1) +
                       " but the chain has " + std::to_string(num_joints) + " joints");
    if (IsOrientation(r.component)) {
      AUGTASK_DEMAND(!has_orientation_ || r.tool_frame == orientation_in_tool_,
                     "task row '" + r.name + "': the orientation rows must all be in the tool "
                     "frame or all in the world frame");
      has_orientation_ = true;
      orientation_in_tool_ = r.tool_frame;
    }
    constraint_mask_[i] = r.priority == TaskPriority::kConstraint ? 1.0 : 0.0;
  }
}

void AugmentedTask::BindLinks(const KinematicChain& chain) {
  has_link_rows_ = false;
  for (TaskRow& r : rows_) {
    if (r.link.empty()) continue;
    if (r.component != TaskComponent::kPositionX && r.component != TaskComponent::kPositionY &&
        r.component != TaskComponent::kPositionZ) {
      throw std::invalid_argument("task row '" + r.name +
                                  "': a row on another link must be x, y or z (a position)");
    }
    r.link_frame = chain.FindLink(r.link);
    if (r.link_frame.joint < 0) {
      throw std::invalid_argument("task row '" + r.name + "': link '" + r.link +
                                  "' does not move with any joint of the chain");
    }
    has_link_rows_ = true;
  }
}

void AugmentedTask::CalcLinkRows(const KinematicChain& chain, const ChainFrames& frames, MatrixJ* J,
                                 VectorX* x) const noexcept {
  if (orientation_in_tool_) {
    // The tool's angular velocity in E: R_WEᵀ z_Wi per revolute joint, 0 per prismatic one.
    const Eigen::Matrix3d R_EW = frames.X_WE.linear().transpose();
    for (int i = 0; i < num_rows(); ++i) {
      if (!IsOrientation(rows_[i].component)) continue;
      const int axis = static_cast<int>(rows_[i].component) - 3;
      for (int j = 0; j < num_joints_; ++j) {
        (*J)(i, j) = chain.joint_type(j) == JointType::kRevolute
                         ? R_EW.row(axis).dot(frames.z_W[j])
                         : 0.0;
      }
    }
  }
  if (!has_link_rows_) return;
  for (int i = 0; i < num_rows(); ++i) {
    const TaskRow& r = rows_[i];
    if (r.link.empty()) continue;
    const Eigen::Vector3d p_W = frames.X_WL[r.link_frame.joint] * r.link_frame.X_JL.translation();
    const int axis = static_cast<int>(r.component);
    chain.CalcPointJacobianRow(frames, r.link_frame.joint, p_W, axis, J->row(i));
    (*x)[i] = p_W[axis];
  }
}

void AugmentedTask::CalcJacobian(const Jacobian6& J_WE, MatrixJ* J) const noexcept {
  for (int i = 0; i < num_rows(); ++i) {
    const TaskRow& r = rows_[i];
    if (r.component == TaskComponent::kJoint) {
      J->row(i).setZero();
      (*J)(i, r.joint) = 1.0;
    } else {
      J->row(i) = J_WE.row(static_cast<int>(r.component));
    }
  }
}

void AugmentedTask::CalcValues(const Eigen::Isometry3d& X_WE, const Eigen::Quaterniond& q_WE,
                               const Eigen::Quaterniond& q_W0, const Eigen::Ref<const VectorQ>& q,
                               VectorX* x) const noexcept {
  Eigen::Vector3d r_W0E = Eigen::Vector3d::Zero();
  if (has_orientation_) {
    r_W0E = orientation_in_tool_ ? LogRotation(q_W0.conjugate() * q_WE)
                                 : LogRotation(q_WE * q_W0.conjugate());
  }
  CalcValues(X_WE, r_W0E, q, x);
}

void AugmentedTask::CalcValues(const Eigen::Isometry3d& X_WE, const Eigen::Vector3d& r_W0E,
                               const Eigen::Ref<const VectorQ>& q, VectorX* x) const noexcept {
  for (int i = 0; i < num_rows(); ++i) {
    const TaskRow& row = rows_[i];
    const int c = static_cast<int>(row.component);
    if (row.component == TaskComponent::kJoint) {
      (*x)[i] = q[row.joint];
    } else if (c < 3) {
      (*x)[i] = X_WE.translation()[c];
    } else {
      (*x)[i] = r_W0E[c - 3];
    }
  }
}

void AugmentedTask::CalcErrors(const Eigen::Quaterniond& q_WE, const Eigen::Quaterniond& q_W0,
                               const Eigen::Ref<const VectorX>& x_desired,
                               const Eigen::Ref<const VectorX>& x, VectorX* e) const noexcept {
  *e = x_desired - x;
  if (!has_orientation_) return;
  Eigen::Vector3d r_d = Eigen::Vector3d::Zero();
  for (int i = 0; i < num_rows(); ++i) {
    if (IsOrientation(rows_[i].component))
      r_d[static_cast<int>(rows_[i].component) - 3] = x_desired[i];
  }
  const Eigen::Vector3d e_R =
      orientation_in_tool_ ? LogRotation(q_WE.conjugate() * q_W0 * ExpRotation(r_d))
                           : LogRotation(ExpRotation(r_d) * q_W0 * q_WE.conjugate());
  for (int i = 0; i < num_rows(); ++i) {
    if (IsOrientation(rows_[i].component)) (*e)[i] = e_R[static_cast<int>(rows_[i].component) - 3];
  }
}

}  // namespace augtask
