#include "m3plan/kinematics/arm_reach.hpp"

#include <algorithm>
#include <cmath>

namespace m3plan::kinematics {
namespace {

/// A circle in space: the points centre + radius · (unit vector ⟂ axis).
struct Circle {
  Eigen::Vector3d centre;
  Eigen::Vector3d axis;  // unit
  double radius;
};

/// The circle traced by `offset` (in the frame rotating about the unit `axis`) as the joint
/// turns, for a frame at `origin` with rotation `rotation` at joint angle 0.
Circle sweep(const Eigen::Vector3d& origin, const Eigen::Matrix3d& rotation, const Eigen::Vector3d& axis,
             const Eigen::Vector3d& offset) {
  const double along = axis.dot(offset);
  return {origin + rotation * (along * axis), rotation * axis, (offset - along * axis).norm()};
}

double distanceToCircle(const Eigen::Vector3d& p, const Circle& c) {
  const Eigen::Vector3d d = p - c.centre;
  const double along = d.dot(c.axis);
  const double across = (d - along * c.axis).norm();
  return std::hypot(along, across - c.radius);
}

/// A lower bound of the distance between two circles (triangle inequality through each centre).
double circleDistanceLowerBound(const Circle& a, const Circle& b) {
  return std::max({0.0, distanceToCircle(a.centre, b) - a.radius, distanceToCircle(b.centre, a) - b.radius});
}

}  // namespace

bool armMayReach(const model::RobotModel& model, const Eigen::Vector3d& base, const Pose& target, double tolerance) {
  const auto& joints = model.armJoints();
  const std::size_t n = joints.size();
  if (n < 3) return true;
  // Frame 0 exactly as computeFrames builds it.
  const double cy = std::cos(base.z()), sy = std::sin(base.z());
  Eigen::Matrix3d r0;
  r0 << cy, -sy, 0.0, sy, cy, 0.0, 0.0, 0.0, 1.0;
  const Eigen::Vector3d p0 = model.baseOffset().translation() + Eigen::Vector3d(base.x(), base.y(), 0.0);

  // Origin of joint 1's frame: about joint 0's axis.
  const Eigen::Matrix3d r1 = r0 * joints[0].origin.linear();
  const Circle fromBase = sweep(p0 + r0 * joints[0].origin.translation(), r1, joints[0].axis, joints[1].origin.translation());

  // Origin of joint n−2's frame: about joint n−1's axis, whose frame the target fixes.
  const Eigen::Matrix3d rn = target.linear() * model.tipOffset().linear().transpose();
  const Eigen::Vector3d pLast = target.translation() - rn * model.tipOffset().translation();
  const auto& last = joints[n - 1];
  const Eigen::Vector3d u = -(last.origin.linear().transpose() * last.origin.translation());
  const Circle fromTip = sweep(pLast, rn, last.axis, u);

  double bridge = 0.0;
  for (std::size_t k = 2; k + 1 < n; ++k) bridge += joints[k].origin.translation().norm();
  // A solution within tolerance moves the tip side's circle by at most this much.
  const double slack =
      tolerance * (1.0 + model.tipOffset().translation().norm() + u.norm()) + 1e-9;
  return circleDistanceLowerBound(fromBase, fromTip) <= bridge + slack;
}

}  // namespace m3plan::kinematics
