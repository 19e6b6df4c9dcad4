#include "m3plan/math/pose.hpp"

#include <algorithm>
#include <cmath>

namespace m3plan {

Eigen::Matrix3d rotationFromRpy(double roll, double pitch, double yaw) {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Eigen::Vector3d rpyFromRotation(const Eigen::Matrix3d& r) {
  // R = Rz(θ)Ry(ψ)Rx(φ): r20 = −sin ψ, r21 = cos ψ sin φ, r22 = cos ψ cos φ, r10/r00 = tan θ.
  const double sinPitch = std::clamp(-r(2, 0), -1.0, 1.0);
  const double pitch = std::asin(sinPitch);
  if (std::abs(sinPitch) > 1.0 - 1e-12) {
    // Gimbal lock: only θ − φ (or θ + φ) is defined; put it all in yaw.
    const double yaw = std::atan2(-r(0, 1), r(1, 1));
    return {0.0, pitch, yaw};
  }
  return {std::atan2(r(2, 1), r(2, 2)), pitch, std::atan2(r(1, 0), r(0, 0))};
}

MinimalPose toMinimalPose(const Pose& pose) {
  MinimalPose t;
  t.head<3>() = pose.translation();
  t.tail<3>() = rpyFromRotation(pose.linear());
  return t;
}

Pose fromMinimalPose(const MinimalPose& t) {
  Pose pose = Pose::Identity();
  pose.linear() = rotationFromRpy(t[3], t[4], t[5]);
  pose.translation() = t.head<3>();
  return pose;
}

Pose makePose(double x, double y, double z, double roll, double pitch, double yaw) {
  MinimalPose t;
  t << x, y, z, roll, pitch, yaw;
  return fromMinimalPose(t);
}

Eigen::Matrix3d rpyRateToAngularVelocity(const Eigen::Vector3d& rpy) {
  const double cp = std::cos(rpy[1]), sp = std::sin(rpy[1]);
  const double cy = std::cos(rpy[2]), sy = std::sin(rpy[2]);
  Eigen::Matrix3d b;
  b << cp * cy, -sy, 0.0,  //
      cp * sy, cy, 0.0,    //
      -sp, 0.0, 1.0;
  return b;
}

Eigen::Vector3d rotationLog(const Eigen::Matrix3d& r) {
  const double cosAngle = std::clamp((r.trace() - 1.0) * 0.5, -1.0, 1.0);
  const Eigen::Vector3d skew(r(2, 1) - r(1, 2), r(0, 2) - r(2, 0), r(1, 0) - r(0, 1));
  if (cosAngle > 1.0 - 1e-10) {
    // Small angle: log(R) ≈ vee(R − Rᵀ)/2, exact to second order.
    return 0.5 * skew;
  }
  const double angle = std::acos(cosAngle);
  if (cosAngle < -1.0 + 1e-6) {
    // Near π the skew part vanishes; recover the axis from the symmetric part R + I = 2 a aᵀ
    // (for angle π), picking the best-conditioned column, then fix its sign from the skew part.
    const Eigen::Matrix3d sym = 0.5 * (r + Eigen::Matrix3d::Identity());
    int k = 0;
    sym.diagonal().maxCoeff(&k);
    Eigen::Vector3d axis = sym.col(k) / std::sqrt(std::max(sym(k, k), 1e-300));
    axis.normalize();
    if (axis.dot(skew) < 0.0) axis = -axis;
    return angle * axis;
  }
  return (angle / (2.0 * std::sin(angle))) * skew;
}

Vector6 poseError(const Pose& target, const Pose& current) {
  Vector6 e;
  e.head<3>() = target.translation() - current.translation();
  e.tail<3>() = rotationLog(target.linear() * current.linear().transpose());
  return e;
}

bool isFinite(const Pose& pose) { return pose.matrix().allFinite(); }

Pose interpolatePose(const Pose& a, const Pose& b, double f) {
  Pose p = Pose::Identity();
  p.translation() = (1.0 - f) * a.translation() + f * b.translation();
  p.linear() = Eigen::Quaterniond(a.linear()).slerp(f, Eigen::Quaterniond(b.linear())).toRotationMatrix();
  return p;
}

}  // namespace m3plan
