// Pose utilities: roll-pitch-yaw (the paper's minimum representation), B(α), SO(3) log.

#include <gtest/gtest.h>

#include <numbers>
#include <random>

#include "m3plan/math/pose.hpp"

namespace m3plan {
namespace {

TEST(Pose, RpyRoundTrip) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> angle(-3.0, 3.0), pitch(-1.5, 1.5);
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d rpy(angle(rng), pitch(rng), angle(rng));
    EXPECT_TRUE(rpyFromRotation(rotationFromRpy(rpy[0], rpy[1], rpy[2])).isApprox(rpy, 1e-9)) << rpy.transpose();
  }
}

TEST(Pose, RpyIsZyxEuler) {
  // Yaw alone turns x towards y.
  const Eigen::Matrix3d r = rotationFromRpy(0, 0, std::numbers::pi / 2);
  EXPECT_TRUE((r * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d::UnitY(), 1e-12));
  // Pitch about y turns z towards x.
  EXPECT_TRUE((rotationFromRpy(0, std::numbers::pi / 2, 0) * Eigen::Vector3d::UnitZ()).isApprox(Eigen::Vector3d::UnitX(), 1e-12));
}

TEST(Pose, MinimalPoseRoundTrip) {
  MinimalPose t;
  t << 1.0, -2.0, 0.5, 0.3, -0.7, 2.9;
  EXPECT_TRUE(toMinimalPose(fromMinimalPose(t)).isApprox(t, 1e-12));
}

TEST(Pose, AngularVelocityMapMatchesFiniteDifferences) {
  // ω = B(α) α̇ (Eq. app_7): compare with ω from R(α + h α̇) R(α − h α̇)ᵀ.
  const Eigen::Vector3d rpy(0.4, -0.3, 1.2), rate(0.7, -1.1, 0.5);
  const double h = 1e-6;
  const Eigen::Vector3d ap = rpy + h * rate, am = rpy - h * rate;
  const Eigen::Matrix3d rp = rotationFromRpy(ap[0], ap[1], ap[2]);
  const Eigen::Matrix3d rm = rotationFromRpy(am[0], am[1], am[2]);
  const Eigen::Vector3d omega = rotationLog(rp * rm.transpose()) / (2 * h);
  EXPECT_LT((rpyRateToAngularVelocity(rpy) * rate - omega).norm(), 1e-8);
}

TEST(Pose, RotationLogSmallMediumAndNearPi) {
  for (const double angle : {1e-9, 1e-3, 0.5, 2.0, 3.1, std::numbers::pi - 1e-8, std::numbers::pi}) {
    const Eigen::Vector3d axis = Eigen::Vector3d(0.3, -0.5, 0.8).normalized();
    const Eigen::Matrix3d r = Eigen::AngleAxisd(angle, axis).toRotationMatrix();
    const Eigen::Vector3d w = rotationLog(r);
    EXPECT_NEAR(w.norm(), angle, 1e-7) << angle;
    EXPECT_TRUE(Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix().isApprox(r, 1e-7)) << angle;
  }
}

TEST(Pose, PoseErrorIsZeroAtTarget) {
  const Pose p = makePose(1, 2, 3, 0.1, 0.2, 0.3);
  EXPECT_LT(poseError(p, p).norm(), 1e-12);
  Pose q = p;
  q.translation().x() += 0.01;
  EXPECT_NEAR(poseError(p, q)[0], -0.01, 1e-12);
}

}  // namespace
}  // namespace m3plan
