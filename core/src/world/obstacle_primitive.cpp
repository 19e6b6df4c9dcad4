#include "m3plan/world/obstacle_primitive.hpp"

#include <cmath>

namespace m3plan::world {

bool ObstaclePrimitive::contains(const Eigen::Vector3d& p) const {
  if (p.z() < zMin || p.z() > zMin + height) return false;
  const Eigen::Vector2d d = p.head<2>() - center;
  if (type == Type::Cylinder) return d.squaredNorm() <= radius * radius;
  const double c = std::cos(yaw), s = std::sin(yaw);
  const Eigen::Vector2d local(c * d.x() + s * d.y(), -s * d.x() + c * d.y());
  return std::abs(local.x()) <= 0.5 * size.x() && std::abs(local.y()) <= 0.5 * size.y();
}

void ObstaclePrimitive::bounds(Eigen::Vector3d& min, Eigen::Vector3d& max) const {
  Eigen::Vector2d half;
  if (type == Type::Cylinder) {
    half = Eigen::Vector2d(radius, radius);
  } else {
    const double c = std::abs(std::cos(yaw)), s = std::abs(std::sin(yaw));
    half = Eigen::Vector2d(0.5 * (c * size.x() + s * size.y()), 0.5 * (s * size.x() + c * size.y()));
  }
  min << center - half, zMin;
  max << center + half, zMin + height;
}

}  // namespace m3plan::world
