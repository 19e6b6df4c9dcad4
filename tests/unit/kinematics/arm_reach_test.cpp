// armMayReach: never refuses a pose the arm reaches (nor one within the IK tolerance of it), and
// refuses a real share of the unreachable ones, each of which IK indeed cannot solve.

#include <gtest/gtest.h>

#include <random>
#include <string>

#include "common/test_robots.hpp"
#include "m3plan/kinematics/arm_reach.hpp"
#include "m3plan/kinematics/forward_kinematics.hpp"
#include "m3plan/kinematics/inverse_kinematics.hpp"

namespace m3plan::kinematics {
namespace {

class ArmReachTest : public ::testing::TestWithParam<const char*> {
 protected:
  void SetUp() override { model = test::loadShippedRobot(GetParam()); }
  std::shared_ptr<const model::RobotModel> model;
};

TEST_P(ArmReachTest, ReachedPosesAndPosesWithinToleranceOfThemPass) {
  KinematicsWorkspace ws(*model);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> coordinate(-3.0, 3.0), unit(-1.0, 1.0);
  constexpr double kTolerance = 0.005;
  for (int i = 0; i < 5000; ++i) {
    const Eigen::Vector3d base(coordinate(rng), coordinate(rng), coordinate(rng));
    const Pose reached = endEffectorPose(*model, test::randomConfiguration(*model, rng, base.x(), base.y(), base.z()), ws);
    ASSERT_TRUE(armMayReach(*model, base, reached, 0.0)) << "sample " << i;
    // A target the tip is within tolerance of, in position and in orientation.
    Pose near = reached;
    near.translation() += 0.999 * kTolerance * Eigen::Vector3d(unit(rng), unit(rng), unit(rng)).normalized();
    near.linear() = Eigen::AngleAxisd(0.999 * kTolerance, Eigen::Vector3d(unit(rng), unit(rng), unit(rng)).normalized())
                        .toRotationMatrix() *
                    near.linear();
    ASSERT_TRUE(armMayReach(*model, base, near, kTolerance)) << "sample " << i;
  }
}

TEST_P(ArmReachTest, RefusesFarPosesAndOnlyPosesIkCannotSolve) {
  KinematicsWorkspace ws(*model);
  std::mt19937_64 rng(6);
  std::uniform_real_distribution<double> offset(-1.6, 1.6), height(0.0, 2.0), angle(-3.1, 3.1);
  const Eigen::Vector3d base(0.4, -0.2, 0.7);
  EXPECT_FALSE(armMayReach(*model, base, makePose(base.x() + 3.0, base.y(), 1.0, 0, 0, 0), 0.005));
  IkParams thorough;  // the solver's defaults: 50 attempts
  int refused = 0;
  constexpr int kSamples = 400;
  for (int i = 0; i < kSamples; ++i) {
    const Pose target =
        makePose(base.x() + offset(rng), base.y() + offset(rng), height(rng), angle(rng), angle(rng), angle(rng));
    if (armMayReach(*model, base, target, thorough.tolerance)) continue;
    ++refused;
    const IkResult r = solveIk(*model, target, model->neutralConfiguration(base.x(), base.y(), base.z()),
                               IkMode::BaseFixed, thorough, ws);
    EXPECT_NE(r.status, IkStatus::Solved) << "refused a pose IK reaches, sample " << i;
  }
  // Targets up to 1.6 m away on each axis: a good share lies beyond any arm of ~1 m reach.
  EXPECT_GT(refused, kSamples / 5);
}

// Grasps as Alg. 2 poses them: approach horizontal, bases in the reach annulus behind. The share
// refused is what saves IK calls; the UR5's needs the parallel-axis bridge (with the plain sum
// of its link lengths only 93 of its 460 failures are refused).
TEST_P(ArmReachTest, RefusesManyOfTheAsrRegionsUnreachableGrasps) {
  KinematicsWorkspace ws(*model);
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> distance(0.3, 1.4), height(0.7, 1.4), bearing(-1.2, 1.2),
      heading(-0.6, 0.6), tilt(-0.25, 0.25);
  IkParams asr;  // the ASR samplers' budget
  asr.maxAttempts = 3;
  asr.maxIterations = 60;
  int unsolved = 0, refused = 0;
  for (int i = 0; i < 1000; ++i) {
    const double d = distance(rng), b = bearing(rng);
    const Pose target = makePose(0.0, 0.0, height(rng), tilt(rng), 1.5707963, tilt(rng));
    const Eigen::Vector3d base(-d * std::cos(b), -d * std::sin(b), b + heading(rng));
    const bool may = armMayReach(*model, base, target, asr.tolerance);
    const IkResult r =
        solveIk(*model, target, model->neutralConfiguration(base.x(), base.y(), base.z()), IkMode::BaseFixed, asr, ws);
    if (r.status == IkStatus::Solved) {
      EXPECT_TRUE(may) << "refused a grasp IK reaches, sample " << i;
    } else {
      ++unsolved;
      refused += may ? 0 : 1;
    }
  }
  const double minimumShare = std::string(GetParam()) == "ur5_omni" ? 0.35 : 0.10;  // measured 0.46, 0.14
  EXPECT_GT(refused, minimumShare * unsolved) << refused << " of " << unsolved;
}

INSTANTIATE_TEST_SUITE_P(ShippedRobots, ArmReachTest, ::testing::Values("ur5_omni", "iiwa14_omni"));

}  // namespace
}  // namespace m3plan::kinematics
