#pragma once
/// \file
/// \brief One revolute joint of a manipulator's kinematic chain.

#include <string>

#include "m3plan/math/pose.hpp"

namespace m3plan::model {

/// \brief Which axis a joint rotates about, in its own frame: principal axes take a faster path.
enum class JointAxis { X, Y, Z, General };

/// \brief A revolute (or continuous) arm joint, with the fixed transforms before it folded in.
struct ArmJoint {
  /// \brief URDF joint name.
  std::string name;
  /// \brief Transform from the previous moving frame (the base frame for the first joint) to this
  /// joint's frame at q = 0; every fixed joint in between is composed into it.
  Pose origin = Pose::Identity();
  /// \brief Unit rotation axis in the joint frame.
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  /// \brief `axis` classified; for X/Y/Z, `axisSign` is ±1 and axis = axisSign · e_{X,Y,Z}.
  JointAxis axisKind = JointAxis::Z;
  /// \brief ±1 for a principal axis (see axisKind).
  double axisSign = 1.0;
  /// \brief Position limits [rad]; for a continuous joint −π and π (it wraps).
  double lower = 0.0;
  /// \brief See lower.
  double upper = 0.0;
  /// \brief Velocity limit [rad/s] from the URDF, > 0.
  double maxVelocity = 0.0;
  /// \brief Acceleration limit [rad/s²] from the robot description (default 2.0), > 0.
  double maxAcceleration = 2.0;
  /// \brief True for URDF `continuous` joints: positions wrap to [−π, π).
  bool continuous = false;
};

}  // namespace m3plan::model
