// Jacobians against central finite differences (≤ 1e-6), and manipulability.

#include <gtest/gtest.h>

#include <numbers>
#include <random>

#include "common/test_robots.hpp"
#include "m3plan/kinematics/forward_kinematics.hpp"
#include "m3plan/kinematics/jacobian.hpp"

namespace m3plan::kinematics {
namespace {

constexpr double kStep = 1e-6;

class JacobianTest : public ::testing::TestWithParam<const char*> {};

TEST_P(JacobianTest, GeometricMatchesCentralDifferences) {
  const auto m = test::loadShippedRobot(GetParam());
  KinematicsWorkspace ws(*m);
  std::mt19937_64 rng(7);
  RobotJacobian j;
  for (int sample = 0; sample < 50; ++sample) {
    const JointVector q = test::randomConfiguration(*m, rng, 0.7, -1.3, 0.4);
    geometricJacobian(*m, q, ws, j);
    ASSERT_EQ(j.cols(), m->dof());
    for (int c = 0; c < m->dof(); ++c) {
      JointVector qp = q, qm = q;
      qp[c] += kStep;
      qm[c] -= kStep;
      const Pose tp = endEffectorPose(*m, qp, ws);
      const Pose tm = endEffectorPose(*m, qm, ws);
      const Eigen::Vector3d v = (tp.translation() - tm.translation()) / (2 * kStep);
      const Eigen::Vector3d w = rotationLog(tp.linear() * tm.linear().transpose()) / (2 * kStep);
      EXPECT_LE((j.block<3, 1>(0, c) - v).cwiseAbs().maxCoeff(), 1e-6) << "linear, column " << c;
      EXPECT_LE((j.block<3, 1>(3, c) - w).cwiseAbs().maxCoeff(), 1e-6) << "angular, column " << c;
    }
  }
}

TEST_P(JacobianTest, AnalyticMatchesCentralDifferencesOfRollPitchYaw) {
  const auto m = test::loadShippedRobot(GetParam());
  KinematicsWorkspace ws(*m);
  std::mt19937_64 rng(8);
  RobotJacobian ja;
  int checked = 0;
  for (int sample = 0; sample < 80 && checked < 40; ++sample) {
    const JointVector q = test::randomConfiguration(*m, rng, -2.0, 0.5, 1.0);
    ASSERT_TRUE(analyticJacobian(*m, q, ws, ja));
    const MinimalPose t = toMinimalPose(endEffectorPose(*m, q, ws));
    if (std::abs(std::cos(t[4])) < 0.2) continue;  // stay clear of the RPY singularity
    ++checked;
    for (int c = 0; c < m->dof(); ++c) {
      JointVector qp = q, qm = q;
      qp[c] += kStep;
      qm[c] -= kStep;
      const MinimalPose tp = toMinimalPose(endEffectorPose(*m, qp, ws));
      const MinimalPose tm = toMinimalPose(endEffectorPose(*m, qm, ws));
      Vector6 d = tp - tm;
      for (int a = 3; a < 6; ++a) d[a] = std::remainder(d[a], 2 * std::numbers::pi);  // across ±π
      d /= 2 * kStep;
      EXPECT_LE((ja.col(c) - d).cwiseAbs().maxCoeff(), 1e-6) << "column " << c;
    }
  }
  EXPECT_GE(checked, 20);
}

INSTANTIATE_TEST_SUITE_P(ShippedRobots, JacobianTest, ::testing::Values("ur5_omni", "iiwa14_omni"));

TEST(Manipulability, Ur5IsAbsDetOfArmJacobianAndVanishesAtWristSingularity) {
  const auto m = test::loadShippedRobot("ur5_omni");
  KinematicsWorkspace ws(*m);
  JointVector q = m->neutralConfiguration();
  RobotJacobian j;
  geometricJacobian(*m, q, ws, j);
  const Eigen::Matrix<double, 6, 6> arm = j.rightCols(6);
  EXPECT_NEAR(manipulability(*m, q, ws), std::abs(arm.determinant()), 1e-12);
  EXPECT_GT(manipulability(*m, q, ws), 1e-3);
  q[kBaseDof + 4] = 0.0;  // wrist 2 at zero aligns wrist 1 and wrist 3
  EXPECT_LT(manipulability(*m, q, ws), 1e-9);
}

TEST(Manipulability, IndependentOfBasePose) {
  const auto m = test::loadShippedRobot("iiwa14_omni");
  KinematicsWorkspace ws(*m);
  const double mu0 = manipulability(*m, m->neutralConfiguration(), ws);
  EXPECT_GT(mu0, 1e-3);
  EXPECT_NEAR(manipulability(*m, m->neutralConfiguration(3.0, -4.0, 2.0), ws), mu0, 1e-12);
}

}  // namespace
}  // namespace m3plan::kinematics
