#include "m3plan/redundancy/nominal_formation.hpp"

#include <cmath>
#include <numbers>

namespace m3plan::redundancy {
namespace {

double wrap(double a) { return std::remainder(a, 2.0 * std::numbers::pi); }

}  // namespace

Eigen::Vector3d NominalFormation::groundFrame(const Pose& grasp) {
  Eigen::Vector2d heading = grasp.linear().col(2).head<2>();
  if (heading.norm() < 0.3) heading = grasp.linear().col(0).head<2>();
  return {grasp.translation().x(), grasp.translation().y(), std::atan2(heading.y(), heading.x())};
}

Eigen::Vector3d NominalFormation::relativeBase(const Pose& grasp, double x, double y, double yaw) {
  const Eigen::Vector3d g = groundFrame(grasp);
  const double c = std::cos(g.z()), s = std::sin(g.z());
  const double dx = x - g.x(), dy = y - g.y();
  return {c * dx + s * dy, -s * dx + c * dy, wrap(yaw - g.z())};
}

Eigen::Vector3d NominalFormation::absoluteBase(const Pose& grasp, const Eigen::Vector3d& offset) {
  const Eigen::Vector3d g = groundFrame(grasp);
  const double c = std::cos(g.z()), s = std::sin(g.z());
  return {g.x() + c * offset.x() - s * offset.y(), g.y() + s * offset.x() + c * offset.y(), wrap(g.z() + offset.z())};
}

Eigen::Vector3d NominalFormation::offsetOf(const model::Team& team, int robot, const Pose& objectPose,
                                           const JointVector& q) {
  return relativeBase(team.graspInWorld(robot, objectPose), q[0], q[1], q[2]);
}

NominalFormation NominalFormation::fromConfiguration(const model::Team& team, const Pose& objectPose,
                                                     const std::vector<JointVector>& configurations) {
  NominalFormation f;
  for (int i = 0; i < team.size(); ++i) f.offsets.push_back(offsetOf(team, i, objectPose, configurations[static_cast<std::size_t>(i)]));
  return f;
}

}  // namespace m3plan::redundancy
