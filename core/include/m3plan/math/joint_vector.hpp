#pragma once
/// \file
/// \brief Fixed-capacity vectors and matrices for robot configurations.
///
/// A mobile manipulator has q = (x, y, yaw, q_a) with n_a ≤ kMaxArmJoints arm joints (paper,
/// Table II: q_i = (q_b,i, q_a,i)). Capacities are fixed at compile time so that kinematics and IK
/// never touch the heap: Eigen stores these on the stack with a run-time size.

#include <Eigen/Core>

namespace m3plan {

/// \brief Largest arm the kinematics supports (a 7-DOF arm plus one spare).
inline constexpr int kMaxArmJoints = 8;
/// \brief Base coordinates of a holonomic base: x [m], y [m], yaw [rad].
inline constexpr int kBaseDof = 3;
/// \brief Largest whole-robot configuration: base + arm.
inline constexpr int kMaxRobotDof = kBaseDof + kMaxArmJoints;

/// \brief A robot configuration q = (x, y, yaw, q_a...) or an arm configuration q_a (no heap).
using JointVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxRobotDof, 1>;

/// \brief A 6×(3+n_a) Jacobian (rows: linear then angular) with stack storage.
using RobotJacobian = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMaxRobotDof>;

/// \brief A spatial vector (v, ω) or a pose error (Δp, Δθ).
using Vector6 = Eigen::Matrix<double, 6, 1>;

}  // namespace m3plan
