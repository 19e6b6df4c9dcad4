#pragma once
/// \file
/// \brief A rigid body of a robot and where it sits in the kinematic chain.

#include <string>
#include <vector>

#include "m3plan/model/collision_shape.hpp"

namespace m3plan::model {

/// \brief A URDF link with collision geometry, attached rigidly to one moving frame.
struct RobotLink {
  /// \brief URDF link name.
  std::string name;
  /// \brief Moving frame the link is fixed to: 0 is the base frame, k ≥ 1 the frame after arm
  /// joint k (so frame n_a carries the last arm link and everything fixed to it).
  int frame = 0;
  /// \brief Pose of the link in its moving frame.
  Pose offset = Pose::Identity();
  /// \brief Collision primitives in the link frame (may be empty for a link with no geometry).
  std::vector<CollisionShape> shapes;
};

}  // namespace m3plan::model
