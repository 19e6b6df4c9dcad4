#pragma once
/// \file
/// \brief A collision shape attached to a robot link: a primitive or a mesh.

#include <memory>

#include "m3plan/math/pose.hpp"
#include "m3plan/model/collision_mesh.hpp"

namespace m3plan::model {

/// \brief A URDF collision element.
struct CollisionShape {
  enum class Type { Box, Cylinder, Sphere, Mesh };

  /// \brief Which kind this is.
  Type type = Type::Box;
  /// \brief Box: full extents along x, y, z [m]. Cylinder: (radius, length, 0) with the axis along
  /// the shape's z. Sphere: (radius, 0, 0). Every used entry is > 0. Mesh: unused (zero).
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  /// \brief Mesh only: the geometry (shared by every link and model that names the same file at
  /// the same scale and representation).
  std::shared_ptr<const CollisionMesh> mesh;
  /// \brief Pose of the shape in its link's frame (URDF `<collision><origin>`).
  Pose origin = Pose::Identity();
};

}  // namespace m3plan::model
