#pragma once

/// @file
/// Notation and bounded sizes used throughout augtask.
///
/// Frames and names follow Drake's monogram notation:
///   - W  world frame (the chain's base link frame), E end-effector (tip link) frame,
///     J_i the frame of joint i (its child link frame at q_i = 0), P a parent frame.
///   - X_WE  pose of E in W (Eigen::Isometry3d); R_WE its rotation; p_WE its position in W.
///   - J_WE  6×n geometric Jacobian of E in W: a twist V_WE = J_WE q̇.
///
/// Six-vectors (twists, Jacobian rows) are ordered LINEAR FIRST: (vx, vy, vz, wx, wy, wz),
/// as in Pinocchio. Rows 0–2 of J_WE are the translational velocity of the origin of E,
/// rows 3–5 the angular velocity of E, all expressed in W.
///
/// Units are SI (m, rad, s) unless a name says otherwise (`utime` µs, `period_ns`).
///
/// All sizes are bounded at compile time so that nothing on the real-time path allocates:
/// at most kMaxJoints joints and kMaxTaskRows rows in an augmented task.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace augtask {

/// Largest number of movable joints a chain may have.
inline constexpr int kMaxJoints = 16;
/// Largest number of rows (end-effector plus constraint) an augmented task may have.
inline constexpr int kMaxTaskRows = 16;

/// Joint-space vector, n ≤ kMaxJoints.
using VectorQ = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxJoints, 1>;
/// Task-space vector, one entry per task row.
using VectorX = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxTaskRows, 1>;
/// 6×n geometric Jacobian (linear rows first).
using Jacobian6 = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMaxJoints>;
/// rows×n task Jacobian (augmented J = [J_E; J_C]).
using MatrixJ = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxTaskRows, kMaxJoints>;
/// n×n joint-space matrix (normal matrix, right singular vectors).
using MatrixQ = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxJoints, kMaxJoints>;

}  // namespace augtask
