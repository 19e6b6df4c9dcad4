#pragma once
/// \file
/// \brief Rigid poses and the paper's minimum representation t = (p, α) with α roll-pitch-yaw.

#include <Eigen/Geometry>

#include "m3plan/math/joint_vector.hpp"

namespace m3plan {

/// \brief A rigid transform in SE(3) (X_i^j in the paper's Table II).
using Pose = Eigen::Isometry3d;

/// \brief Minimum representation t = (x, y, z, roll φ, pitch ψ, yaw θ) of a pose, with
/// R = Rz(θ) Ry(ψ) Rx(φ) (the paper's roll-pitch-yaw convention, Appendix B).
using MinimalPose = Vector6;

/// \brief Builds R = Rz(yaw) Ry(pitch) Rx(roll).
Eigen::Matrix3d rotationFromRpy(double roll, double pitch, double yaw);

/// \brief Roll, pitch, yaw of R (pitch in [-π/2, π/2]); at gimbal lock roll is set to 0.
Eigen::Vector3d rpyFromRotation(const Eigen::Matrix3d& rotation);

/// \brief t = (p, α) of a pose.
MinimalPose toMinimalPose(const Pose& pose);

/// \brief The pose of t = (p, α).
Pose fromMinimalPose(const MinimalPose& t);

/// \brief Builds a pose from a translation and roll-pitch-yaw angles.
Pose makePose(double x, double y, double z, double roll, double pitch, double yaw);

/// \brief B(α) of Eq. (app_7): ω = B(α) α̇ for roll-pitch-yaw angles α = (φ, ψ, θ).
Eigen::Matrix3d rpyRateToAngularVelocity(const Eigen::Vector3d& rpy);

/// \brief The rotation vector (axis · angle, angle in [0, π]) of R: the SO(3) logarithm.
Eigen::Vector3d rotationLog(const Eigen::Matrix3d& rotation);

/// \brief Pose error of `current` towards `target` in the world frame: (p_t − p_c, log(R_t R_cᵀ)).
/// This is the error the geometric Jacobian maps joint steps to, to first order.
Vector6 poseError(const Pose& target, const Pose& current);

/// \brief The pose a fraction f ∈ [0, 1] of the way from a to b: translation linear, rotation
/// by slerp (the shorter way).
Pose interpolatePose(const Pose& a, const Pose& b, double f);

/// \brief True when every entry of the transform is finite.
bool isFinite(const Pose& pose);

}  // namespace m3plan
