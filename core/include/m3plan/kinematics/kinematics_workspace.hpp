#pragma once
/// \file
/// \brief Per-call scratch of the kinematics functions (the "Data" of Pinocchio's Model/Data).

#include <array>
#include <vector>

#include "m3plan/math/joint_vector.hpp"
#include "m3plan/math/pose.hpp"
#include "m3plan/model/robot_model.hpp"

namespace m3plan::kinematics {

/// \brief Frames and link poses of one robot for one configuration. Each thread owns its own; the
/// RobotModel it was made for is shared. Sized once at construction: no allocation afterwards.
struct KinematicsWorkspace {
  /// \brief Makes a workspace sized for `model`.
  explicit KinematicsWorkspace(const model::RobotModel& model);

  /// \brief Rotation of moving frame k in the world (k = 0 base, k = 1..n_a after arm joint k).
  std::array<Eigen::Matrix3d, kMaxArmJoints + 1> frameRotation;
  /// \brief Origin of moving frame k in the world; for k ≥ 1 it lies on joint k's axis.
  std::array<Eigen::Vector3d, kMaxArmJoints + 1> framePosition;
  /// \brief End-effector (tip link) pose in the world.
  Pose tip = Pose::Identity();
  /// \brief World pose of every model link (same order as RobotModel::links()).
  std::vector<Pose> linkPoses;
};

}  // namespace m3plan::kinematics
