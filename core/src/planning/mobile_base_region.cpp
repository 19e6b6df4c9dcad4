#include "m3plan/planning/mobile_base_region.hpp"

#include <cmath>
#include <numbers>

#include "m3plan/redundancy/nominal_formation.hpp"

namespace m3plan::planning {

MobileBaseRegion::MobileBaseRegion(const model::RobotModel& robot, const Pose& grasp, const AsrParams& params)
    : minDistance_(params.minDistance), bearingRange_(params.bearingRange), headingRange_(params.headingRange) {
  const Eigen::Vector3d g = redundancy::NominalFormation::groundFrame(grasp);
  centre_ = g.head<2>();
  behind_ = g.z() + std::numbers::pi;
  const double mount = robot.armJoints().front().origin.translation().head<2>().norm();
  maxDistance_ = params.maxDistance > 0.0 ? params.maxDistance : mount + 1.15 * robot.nominalReach();
  maxDistance_ = std::max(maxDistance_, minDistance_ + 1e-3);
}

Eigen::Vector3d MobileBaseRegion::at(const Eigen::Vector3d& u) const {
  // Area-uniform radius in the annulus.
  const double r2 = minDistance_ * minDistance_ + u.x() * (maxDistance_ * maxDistance_ - minDistance_ * minDistance_);
  const double r = std::sqrt(r2);
  const double bearing = behind_ + (2.0 * u.y() - 1.0) * bearingRange_;
  const Eigen::Vector2d p = centre_ + r * Eigen::Vector2d(std::cos(bearing), std::sin(bearing));
  const double facing = std::atan2(centre_.y() - p.y(), centre_.x() - p.x());
  return {p.x(), p.y(), facing + (2.0 * u.z() - 1.0) * headingRange_};
}

Eigen::Vector3d haltonPoint(std::uint64_t k, const Eigen::Vector3d& offset) {
  auto radicalInverse = [](std::uint64_t i, std::uint64_t base) {
    double f = 1.0, r = 0.0;
    while (i > 0) {
      f /= static_cast<double>(base);
      r += f * static_cast<double>(i % base);
      i /= base;
    }
    return r;
  };
  Eigen::Vector3d p(radicalInverse(k + 1, 2), radicalInverse(k + 1, 3), radicalInverse(k + 1, 5));
  p += offset;
  return p.array() - p.array().floor();
}

}  // namespace m3plan::planning
