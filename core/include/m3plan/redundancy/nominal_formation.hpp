#pragma once
/// \file
/// \brief The team's formation: where each base sits relative to its grasp.

#include <vector>

#include "m3plan/model/team.hpp"

namespace m3plan::redundancy {

/// \brief Each robot's base pose in its grasp's ground frame (origin under the grasp, x along the
/// approach direction projected on the ground). The formation is taken from the start
/// configuration: the team keeps the formation it started in, so bases neither drift under the
/// object nor stretch the arms, and the robots' spacing stays as designed.
struct NominalFormation {
  /// \brief Base offset (forward, left, yaw) of robot i in its grasp ground frame [m, m, rad].
  std::vector<Eigen::Vector3d> offsets;

  /// \brief Robot i's offset when it stands at q while the object is at `objectPose`.
  static Eigen::Vector3d offsetOf(const model::Team& team, int robot, const Pose& objectPose, const JointVector& q);
  /// \brief The formation of a start configuration.
  static NominalFormation fromConfiguration(const model::Team& team, const Pose& objectPose,
                                            const std::vector<JointVector>& configurations);
  /// \brief The ground frame (x, y, heading) of a grasp pose: heading from the approach (tip z)
  /// axis, or the tip x axis when the approach is nearly vertical.
  static Eigen::Vector3d groundFrame(const Pose& grasp);
  /// \brief Base (x, y, yaw) of robot i expressed in the ground frame of `grasp`.
  static Eigen::Vector3d relativeBase(const Pose& grasp, double x, double y, double yaw);
  /// \brief World base pose (x, y, yaw) of an offset in the ground frame of `grasp`.
  static Eigen::Vector3d absoluteBase(const Pose& grasp, const Eigen::Vector3d& offset);
};

}  // namespace m3plan::redundancy
