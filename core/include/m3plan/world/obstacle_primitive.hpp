#pragma once
/// \file
/// \brief Obstacles described as extruded primitives, rasterised into an octree.

#include <Eigen/Core>

namespace m3plan::world {

/// \brief A vertical box (rotated about z) or a vertical cylinder standing on z = zMin.
struct ObstaclePrimitive {
  enum class Type { Box, Cylinder };
  /// \brief Which primitive this is.
  Type type = Type::Box;
  /// \brief Centre of the footprint in the world [m].
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  /// \brief Box: footprint extents along its own x and y [m] (> 0).
  Eigen::Vector2d size = Eigen::Vector2d::Zero();
  /// \brief Box: rotation about the world z [rad].
  double yaw = 0.0;
  /// \brief Cylinder: radius [m] (> 0).
  double radius = 0.0;
  /// \brief Bottom of the obstacle [m]; > 0 for an overhang (a beam, a table top).
  double zMin = 0.0;
  /// \brief Height above zMin [m] (> 0).
  double height = 0.0;

  /// \brief True when the world point p lies inside the obstacle.
  bool contains(const Eigen::Vector3d& p) const;
  /// \brief Axis-aligned bounds of the obstacle in the world.
  void bounds(Eigen::Vector3d& min, Eigen::Vector3d& max) const;
};

}  // namespace m3plan::world
