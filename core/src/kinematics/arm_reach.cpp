#include "m3plan/kinematics/arm_reach.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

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

/// Axes closer to parallel than this (sine of the angle) count as parallel; the error this
/// admits is added to the slack.
constexpr double kParallel = 1e-6;

/// Joint i+1's axis in joint i's frame is parallel to joint i's axis: ±1 (same or opposite
/// direction), 0 when not parallel. Configuration-independent: turning joint i keeps its axis.
int parallelSign(const std::vector<model::ArmJoint>& joints, std::size_t i) {
  const Eigen::Vector3d next = joints[i + 1].origin.linear() * joints[i + 1].axis;
  if (joints[i].axis.cross(next).norm() > kParallel) return 0;
  return joints[i].axis.dot(next) > 0.0 ? 1 : -1;
}

/// An upper bound of |P(n−2) − P(1)|, the distance the links between joint 1's origin and joint
/// n−2's can bridge: the sum of the offsets t_k = joints[k].origin.translation() (k = 2 … n−2),
/// except along a run of parallel joints (UR-type shoulder, elbow and wrist 1), whose offsets'
/// components along the common axis never turn — they add with their signs, only the components
/// across the axis can line up.
double bridgeLength(const std::vector<model::ArmJoint>& joints) {
  const std::size_t n = joints.size();
  double bridge = 0.0;
  for (std::size_t k = 2; k + 1 < n;) {
    // t_k turns with joint k−1; it joins the run that joint k−1 starts, or leads the one joint k
    // starts (then its axial part is fixed too: joint k's axis is constant in joint k−1's frame).
    std::size_t first;
    if (parallelSign(joints, k - 1) != 0) {
      first = k - 1;
    } else if (k + 1 < n && parallelSign(joints, k) != 0) {
      first = k;
    } else {
      bridge += joints[k].origin.translation().norm();
      ++k;
      continue;
    }
    std::size_t last = first;
    while (last + 1 < n && parallelSign(joints, last) != 0) ++last;
    double along = 0.0, across = 0.0;
    const std::size_t end = std::min(last + 1, n - 2);  // the last offset a run joint turns
    int sign = 1;                                        // joint i's axis vs the run's first axis
    for (std::size_t i = first; k <= end; ++k) {
      const Eigen::Vector3d& t = joints[k].origin.translation();
      double a;
      if (k == first) {
        a = (joints[k].origin.linear() * joints[k].axis).dot(t);  // leading offset
      } else {
        while (i + 1 < k) sign *= parallelSign(joints, i++);  // i = k − 1, the joint turning t_k
        a = sign * joints[i].axis.dot(t);
      }
      along += a;
      across += std::sqrt(std::max(0.0, t.squaredNorm() - a * a));
    }
    bridge += std::hypot(along, across);
  }
  return bridge;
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

  double links = 0.0;
  for (const auto& j : joints) links += j.origin.translation().norm();
  const double bridge = bridgeLength(joints);
  // A solution within tolerance moves the tip side's circle by at most tolerance · (1 + lever);
  // axes taken as parallel within kParallel shift axial parts by at most that sine per joint.
  const double slack = tolerance * (1.0 + model.tipOffset().translation().norm() + u.norm()) +
                       links * kParallel * static_cast<double>(n) + 1e-9;
  return circleDistanceLowerBound(fromBase, fromTip) <= bridge + slack;
}

}  // namespace m3plan::kinematics
