#include "m3plan/collision/dynamic_obstacle.hpp"

#include <algorithm>
#include <cmath>

namespace m3plan::collision {

double footprintDistance(const model::RobotModel& robot, const Eigen::Vector3d& base, const DynamicObstacle& obstacle) {
  // The centre in the base frame, then its distance to the rectangle (0 inside).
  const double c = std::cos(base.z()), s = std::sin(base.z());
  const Eigen::Vector2d d(obstacle.centre.x() - base.x(), obstacle.centre.y() - base.y());
  const Eigen::Vector2d local(c * d.x() + s * d.y(), -s * d.x() + c * d.y());
  const Eigen::Vector2d half(0.5 * robot.footprintLength(), 0.5 * robot.footprintWidth());
  const Eigen::Vector2d outside = (local.cwiseAbs() - half).cwiseMax(0.0);
  return outside.norm() - obstacle.radius;
}

double footprintDistance(const model::RobotModel& robot, const Eigen::Vector3d& base,
                         std::span<const DynamicObstacle> obstacles) {
  double nearest = std::numeric_limits<double>::infinity();
  for (const auto& o : obstacles) nearest = std::min(nearest, footprintDistance(robot, base, o));
  return nearest;
}

}  // namespace m3plan::collision
