// FK of the shipped robots against values computed by hand from the arms' published parameters.

#include <gtest/gtest.h>

#include <numbers>
#include <random>

#include "common/test_robots.hpp"
#include "m3plan/kinematics/forward_kinematics.hpp"

namespace m3plan::kinematics {
namespace {

constexpr double kPi = std::numbers::pi;

// UR5 standard Denavit–Hartenberg parameters (Universal Robots' published values).
constexpr double kD[6] = {0.089159, 0.0, 0.0, 0.10915, 0.09465, 0.0823};
constexpr double kA[6] = {0.0, -0.425, -0.39225, 0.0, 0.0, 0.0};
constexpr double kAlpha[6] = {kPi / 2, 0.0, 0.0, kPi / 2, -kPi / 2, 0.0};

// Flange pose in the DH base frame: Π Rz(θ) Tz(d) Tx(a) Rx(α), an implementation independent of
// the URDF and of the library.
Pose ur5FlangeByDh(const double* theta) {
  Pose t = Pose::Identity();
  for (int i = 0; i < 6; ++i) {
    t = t * Eigen::AngleAxisd(theta[i], Eigen::Vector3d::UnitZ()) * Eigen::Translation3d(0, 0, kD[i]) *
        Eigen::Translation3d(kA[i], 0, 0) * Eigen::AngleAxisd(kAlpha[i], Eigen::Vector3d::UnitX());
  }
  return t;
}

Pose linkPose(const model::RobotModel& m, const JointVector& q, KinematicsWorkspace& ws, const std::string& link) {
  const auto& poses = computeLinkPoses(m, q, ws);
  return poses[static_cast<std::size_t>(m.linkIndex(link))];
}

TEST(ForwardKinematics, Ur5AtZeroMatchesHandComputation) {
  const auto m = test::loadShippedRobot("ur5_omni");
  KinematicsWorkspace ws(*m);
  JointVector q = JointVector::Zero(m->dof());
  // Arm stretched along +x of its base: flange at (a2 + a3, d4 + d6, d1 − d5) in the URDF arm base
  // (the DH base turned by π about z), mounted at (0.20, 0, 0.45) on the base.
  const Pose tool0 = linkPose(*m, q, ws, "tool0");
  EXPECT_NEAR(tool0.translation().x(), 0.20 + 0.425 + 0.39225, 1e-9);
  EXPECT_NEAR(tool0.translation().y(), 0.10915 + 0.0823, 1e-9);
  EXPECT_NEAR(tool0.translation().z(), 0.45 + 0.089159 - 0.09465, 1e-9);
  // The grasp frame is 0.12 m along the flange's z.
  const Pose& tip = endEffectorPose(*m, q, ws);
  EXPECT_TRUE(tip.translation().isApprox(tool0.translation() + 0.12 * tool0.linear().col(2), 1e-12));
}

TEST(ForwardKinematics, Ur5MatchesDenavitHartenbergEverywhere) {
  const auto m = test::loadShippedRobot("ur5_omni");
  KinematicsWorkspace ws(*m);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> base(-5.0, 5.0), yaw(-kPi, kPi);
  for (int i = 0; i < 100; ++i) {
    const double bx = base(rng), by = base(rng), byaw = yaw(rng);
    const JointVector q = test::randomConfiguration(*m, rng, bx, by, byaw);
    double theta[6];
    for (int k = 0; k < 6; ++k) theta[k] = q[kBaseDof + k];
    const Pose expected = Eigen::Translation3d(bx, by, 0) * Eigen::AngleAxisd(byaw, Eigen::Vector3d::UnitZ()) *
                          Eigen::Translation3d(0.20, 0, 0.45) * Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitZ()) *
                          ur5FlangeByDh(theta);
    const Pose tool0 = linkPose(*m, q, ws, "tool0");
    EXPECT_TRUE(tool0.translation().isApprox(expected.translation(), 1e-9)) << "sample " << i;
    EXPECT_TRUE(tool0.linear().isApprox(expected.linear(), 1e-9)) << "sample " << i;
  }
}

TEST(ForwardKinematics, IiwaUprightAndBentByHand) {
  const auto m = test::loadShippedRobot("iiwa14_omni");
  KinematicsWorkspace ws(*m);
  JointVector q = JointVector::Zero(m->dof());
  // Upright: d1 + d3 + d5 + d7 = 0.36 + 0.42 + 0.40 + 0.126, plus the 0.12 m gripper, on a 0.70 m
  // deck at x = 0.35.
  Pose tip = endEffectorPose(*m, q, ws);
  EXPECT_TRUE(tip.translation().isApprox(Eigen::Vector3d(0.35, 0, 0.70 + 1.306 + 0.12), 1e-12));
  // Joint 2 at +90° about +y lays the arm along +x at shoulder height.
  q[kBaseDof + 1] = kPi / 2;
  tip = endEffectorPose(*m, q, ws);
  EXPECT_TRUE(tip.translation().isApprox(Eigen::Vector3d(0.35 + 0.946 + 0.12, 0, 0.70 + 0.36), 1e-12));
  // Joint 4 turns about −y: +90° folds the forearm back up from the laid-down upper arm.
  q[kBaseDof + 3] = kPi / 2;
  tip = endEffectorPose(*m, q, ws);
  EXPECT_TRUE(tip.translation().isApprox(Eigen::Vector3d(0.35 + 0.42, 0, 0.70 + 0.36 + 0.646), 1e-12));
  // Base motion moves everything rigidly.
  q[0] = 2.0;
  q[1] = -1.0;
  q[2] = kPi / 2;
  tip = endEffectorPose(*m, q, ws);
  EXPECT_TRUE(tip.translation().isApprox(Eigen::Vector3d(2.0, -1.0 + 0.77, 1.706), 1e-12));
}

TEST(ForwardKinematics, LinkPosesAgreeWithTip) {
  for (const char* name : {"ur5_omni", "iiwa14_omni"}) {
    const auto m = test::loadShippedRobot(name);
    KinematicsWorkspace ws(*m);
    std::mt19937_64 rng(5);
    const JointVector q = test::randomConfiguration(*m, rng, 1.0, 2.0, 0.5);
    const Pose tipFromLinks = linkPose(*m, q, ws, m->tipLinkName());
    const Pose& tip = endEffectorPose(*m, q, ws);
    EXPECT_TRUE(tipFromLinks.isApprox(tip, 1e-12)) << name;
    EXPECT_TRUE(linkPose(*m, q, ws, "base_link").translation().isApprox(Eigen::Vector3d(1.0, 2.0, 0.0), 1e-12));
  }
}

}  // namespace
}  // namespace m3plan::kinematics
