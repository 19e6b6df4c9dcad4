#pragma once
/// \file
/// \brief Obstacles that move (a pedestrian, another vehicle): not in the octree, given per
/// request to the decentralized layer, which keeps every robot clear of them and counts them in B.

#include <Eigen/Core>
#include <limits>
#include <span>

#include "m3plan/model/robot_model.hpp"

namespace m3plan::collision {

/// \brief A sphere where the obstacle is now; radius 0 is a point.
struct DynamicObstacle {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  ///< [m]
  double radius = 0.0;                               ///< [m], ≥ 0
};

/// \brief Distance on the ground plane from robot's base footprint (the description's rectangle)
/// at base (x, y, yaw) to the obstacle's centre, less its radius [m]; ≤ 0 when it is over the
/// footprint.
double footprintDistance(const model::RobotModel& robot, const Eigen::Vector3d& base, const DynamicObstacle& obstacle);

/// \brief The smallest footprintDistance over `obstacles` (+∞ when there are none).
double footprintDistance(const model::RobotModel& robot, const Eigen::Vector3d& base,
                         std::span<const DynamicObstacle> obstacles);

}  // namespace m3plan::collision
