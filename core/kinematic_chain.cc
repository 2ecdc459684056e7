#include "core/kinematic_chain.h"

#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "core/bounded_file.h"
#include "core/urdf_shape.h"

namespace augtask {
namespace {

[[noreturn]] void Fail(const std::string& source, const std::string& what) {
  throw std::runtime_error(source + ": " + what);
}

Eigen::Isometry3d ToIsometry(const urdf::Pose& pose) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  const Eigen::Quaterniond quat(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z);
  X.linear() = quat.normalized().toRotationMatrix();
  return X;
}

}  // namespace

KinematicChain KinematicChain::FromUrdfFile(const std::string& urdf_path,
                                            const std::string& base_link,
                                            const std::string& tip_link) {
  // Bounded, regular files only (core/bounded_file.h); the shape is checked in FromUrdfString.
  return FromUrdfString(ReadBoundedFile(urdf_path, kMaxUrdfBytes, "URDF"), base_link, tip_link,
                        urdf_path);
}

KinematicChain KinematicChain::FromUrdfString(const std::string& urdf_xml,
                                              const std::string& base_link,
                                              const std::string& tip_link,
                                              const std::string& source_name) {
  if (urdf_xml.empty()) Fail(source_name, "the URDF is empty");
  CheckUrdfShape(urdf_xml, source_name);  // depth and counts, before urdfdom's recursion
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(urdf_xml);
  if (!model) Fail(source_name, "urdfdom could not parse the URDF (malformed XML or model)");

  if (!model->getLink(base_link)) Fail(source_name, "base link '" + base_link + "' not found");
  urdf::LinkConstSharedPtr link = model->getLink(tip_link);
  if (!link) Fail(source_name, "tip link '" + tip_link + "' not found");

  // Walk from the tip up to the base, collecting the joints on the path (tip first).
  std::vector<urdf::JointConstSharedPtr> path;
  while (link->name != base_link) {
    const urdf::JointConstSharedPtr joint = link->parent_joint;
    if (!joint) {
      Fail(source_name, "no path from base link '" + base_link + "' to tip link '" + tip_link +
                            "': '" + base_link + "' is not an ancestor of '" + tip_link + "'");
    }
    path.push_back(joint);
    link = model->getLink(joint->parent_link_name);
    if (!link) Fail(source_name, "joint '" + joint->name + "' has a missing parent link");
  }

  KinematicChain chain;
  chain.links_.push_back({base_link, ChainLink{}});
  Eigen::Isometry3d X_pending = Eigen::Isometry3d::Identity();  // fixed offsets since last joint
  for (auto it = path.rbegin(); it != path.rend(); ++it) {
    const urdf::Joint& joint = **it;
    const Eigen::Isometry3d X_origin = ToIsometry(joint.parent_to_joint_origin_transform);
    if (joint.type == urdf::Joint::FIXED) {
      X_pending = X_pending * X_origin;
      chain.links_.push_back({joint.child_link_name, ChainLink{chain.n_ - 1, X_pending}});
      continue;
    }
    const bool revolute =
        joint.type == urdf::Joint::REVOLUTE || joint.type == urdf::Joint::CONTINUOUS;
    if (!revolute && joint.type != urdf::Joint::PRISMATIC) {
      Fail(source_name, "joint '" + joint.name +
                            "' has an unsupported type (only revolute, continuous, prismatic "
                            "and fixed joints can be in the chain)");
    }
    if (joint.mimic) {
      Fail(source_name, "joint '" + joint.name +
                            "' is a mimic joint on the base-to-tip chain: the controller "
                            "commands every chain joint itself, so a joint that follows another "
                            "is not supported");
    }
    if (chain.n_ == kMaxJoints) {
      Fail(source_name, "the chain from '" + base_link + "' to '" + tip_link + "' has more than " +
                            std::to_string(kMaxJoints) + " movable joints");
    }
    Segment& segment = chain.segments_[chain.n_];
    segment.X_PJ = X_pending * X_origin;
    segment.type = revolute ? JointType::kRevolute : JointType::kPrismatic;
    const Eigen::Vector3d axis(joint.axis.x, joint.axis.y, joint.axis.z);
    if (!(axis.norm() > 1e-9)) Fail(source_name, "joint '" + joint.name + "' has a zero axis");
    segment.axis_J = axis.normalized();
    segment.about_z = segment.axis_J == Eigen::Vector3d::UnitZ();

    JointLimits& limits = chain.limits_[chain.n_];
    constexpr double kInf = std::numeric_limits<double>::infinity();
    limits = {-kInf, kInf, kInf};
    if (joint.limits) {
      if (joint.type != urdf::Joint::CONTINUOUS) {
        limits.lower = joint.limits->lower;
        limits.upper = joint.limits->upper;
      }
      if (joint.limits->velocity > 0.0) limits.velocity = joint.limits->velocity;
    }
    chain.joint_names_.push_back(joint.name);
    X_pending = Eigen::Isometry3d::Identity();
    chain.links_.push_back({joint.child_link_name, ChainLink{chain.n_, X_pending}});
    ++chain.n_;
  }
  if (chain.n_ == 0)
    Fail(source_name,
         "the chain from '" + base_link + "' to '" + tip_link + "' has no movable joint");
  chain.X_LT_ = X_pending;
  chain.X_LE_ = X_pending;
  return chain;
}

void KinematicChain::ApplyJointMotion(const Segment& s, double q,
                                      Eigen::Isometry3d* X_WL) noexcept {
  if (s.type == JointType::kPrismatic) {
    X_WL->translation() += X_WL->linear() * (s.axis_J * q);
  } else if (s.about_z) {
    // R · Rz(q): rotate the first two columns.
    const double c = std::cos(q), sn = std::sin(q);
    const Eigen::Vector3d x = X_WL->linear().col(0), y = X_WL->linear().col(1);
    X_WL->linear().col(0) = c * x + sn * y;
    X_WL->linear().col(1) = c * y - sn * x;
  } else {
    X_WL->linear() = X_WL->linear() * Eigen::AngleAxisd(q, s.axis_J).toRotationMatrix();
  }
}

void KinematicChain::CalcPose(const Eigen::Ref<const VectorQ>& q,
                              Eigen::Isometry3d* X_WE) const noexcept {
  Eigen::Isometry3d X_WL = Eigen::Isometry3d::Identity();
  for (int i = 0; i < n_; ++i) {
    const Segment& s = segments_[i];
    X_WL = X_WL * s.X_PJ;
    ApplyJointMotion(s, q[i], &X_WL);
  }
  *X_WE = X_WL * X_LE_;
}

ChainLink KinematicChain::FindLink(const std::string& name) const {
  for (const auto& [link, where] : links_) {
    if (link == name) return where;
  }
  std::string names;
  for (const auto& entry : links_) names += (names.empty() ? "" : ", ") + entry.first;
  throw std::invalid_argument("link '" + name + "' is not on the chain (" + names + ")");
}

void KinematicChain::CalcPoseAndJacobian(const Eigen::Ref<const VectorQ>& q,
                                         Eigen::Isometry3d* X_WE, Jacobian6* J_WE) const noexcept {
  ChainFrames frames;
  CalcPoseAndJacobian(q, X_WE, J_WE, &frames);
}

void KinematicChain::CalcPointJacobianRow(
    const ChainFrames& f, int k, const Eigen::Vector3d& p_W, int axis,
    Eigen::Ref<Eigen::RowVectorXd, 0, Eigen::InnerStride<>> row) const noexcept {
  for (int i = 0; i < n_; ++i) {
    if (i > k) {
      row[i] = 0.0;
    } else if (segments_[i].type == JointType::kRevolute) {
      row[i] = f.z_W[i].cross(p_W - f.p_WJ[i])[axis];
    } else {
      row[i] = f.z_W[i][axis];
    }
  }
}

void KinematicChain::CalcPoseAndJacobian(const Eigen::Ref<const VectorQ>& q,
                                         Eigen::Isometry3d* X_WE, Jacobian6* J_WE,
                                         ChainFrames* frames) const noexcept {
  // Forward pass: joint axes z_Wi and joint origins p_WJi in W, child frames X_WLi.
  std::array<Eigen::Vector3d, kMaxJoints>& z_W = frames->z_W;
  std::array<Eigen::Vector3d, kMaxJoints>& p_WJ = frames->p_WJ;
  Eigen::Isometry3d X_WL = Eigen::Isometry3d::Identity();
  for (int i = 0; i < n_; ++i) {
    const Segment& s = segments_[i];
    X_WL = X_WL * s.X_PJ;
    z_W[i] = X_WL.linear() * s.axis_J;
    p_WJ[i] = X_WL.translation();
    ApplyJointMotion(s, q[i], &X_WL);
    frames->X_WL[i] = X_WL;
  }
  *X_WE = X_WL * X_LE_;
  frames->X_WE = *X_WE;

  // Columns: revolute [z × (p_WE − p_WJ); z], prismatic [z; 0].
  const Eigen::Vector3d p_WE = X_WE->translation();
  for (int i = 0; i < n_; ++i) {
    if (segments_[i].type == JointType::kRevolute) {
      J_WE->col(i).head<3>() = z_W[i].cross(p_WE - p_WJ[i]);
      J_WE->col(i).tail<3>() = z_W[i];
    } else {
      J_WE->col(i).head<3>() = z_W[i];
      J_WE->col(i).tail<3>().setZero();
    }
  }
}

}  // namespace augtask
