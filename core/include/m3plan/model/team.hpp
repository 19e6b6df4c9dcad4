#pragma once
/// \file
/// \brief Team: the robots holding the object and their constant grasps X_g,i^obj.

#include <memory>
#include <string>
#include <vector>

#include "m3plan/math/pose.hpp"
#include "m3plan/model/robot_model.hpp"

namespace m3plan::model {

/// \brief One robot of the team and where it holds the object.
struct TeamMember {
  /// \brief Instance name, unique in the team (e.g. "r1"); messages use it.
  std::string name;
  /// \brief The robot's model (shared with every other user of the same description).
  std::shared_ptr<const RobotModel> robot;
  /// \brief X_g,i^obj: the tip link's pose in the object frame (constant; Assumption 1).
  Pose grasp = Pose::Identity();
};

/// \brief The robots of an M³ system, in a fixed order (robot i of the paper).
struct Team {
  std::vector<TeamMember> members;

  /// \brief Number of robots n.
  int size() const { return static_cast<int>(members.size()); }
  /// \brief Grasp pose t_g,i^w = X_obj^w X_g,i^obj of robot i (Eq. (4), g(π(c))).
  Pose graspInWorld(int i, const Pose& objectPose) const {
    return objectPose * members[static_cast<std::size_t>(i)].grasp;
  }
};

}  // namespace m3plan::model
