#include "controller/task.h"

#include <stdexcept>

namespace augtask {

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
  if (rows_.empty() || static_cast<int>(rows_.size()) > kMaxTaskRows) {
    throw std::invalid_argument("an augmented task needs 1.." + std::to_string(kMaxTaskRows) +
                                " rows, got " + std::to_string(rows_.size()));
  }
  constraint_mask_.setZero(num_rows());
  for (int i = 0; i < num_rows(); ++i) {
    const TaskRow& r = rows_[i];
    if (r.component == TaskComponent::kJoint && (r.joint < 0 || r.joint >= num_joints)) {
      throw std::invalid_argument("task row '" + r.name + "' names joint " +
                                  std::to_string(r.joint + 1) + " but the chain has " +
                                  std::to_string(num_joints) + " joints");
    }
    if (r.component >= TaskComponent::kOrientationX && r.component <= TaskComponent::kOrientationZ) {
      has_orientation_ = true;
    }
    constraint_mask_[i] = r.priority == TaskPriority::kConstraint ? 1.0 : 0.0;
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

}  // namespace augtask
