#pragma once
/// \file
/// \brief A primitive collision shape attached to a robot link.

#include "m3plan/math/pose.hpp"

namespace m3plan::model {

/// \brief A URDF collision primitive. Meshes are refused at load time.
struct CollisionShape {
  enum class Type { Box, Cylinder, Sphere };

  /// \brief Which primitive this is.
  Type type = Type::Box;
  /// \brief Box: full extents along x, y, z [m]. Cylinder: (radius, length, 0) with the axis along
  /// the shape's z. Sphere: (radius, 0, 0). Every used entry is > 0.
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  /// \brief Pose of the shape in its link's frame (URDF `<collision><origin>`).
  Pose origin = Pose::Identity();
};

}  // namespace m3plan::model
