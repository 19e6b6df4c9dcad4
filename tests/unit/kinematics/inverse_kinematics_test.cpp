// IK: FK(IK(p)) within tolerance, joint limits respected, warm start, failures reported.

#include <gtest/gtest.h>

#include <random>

#include "common/test_robots.hpp"
#include "m3plan/kinematics/forward_kinematics.hpp"
#include "m3plan/kinematics/inverse_kinematics.hpp"

namespace m3plan::kinematics {
namespace {

class IkTest : public ::testing::TestWithParam<const char*> {
 protected:
  void SetUp() override { model = test::loadShippedRobot(GetParam()); }
  std::shared_ptr<const model::RobotModel> model;
};

void expectReaches(const model::RobotModel& m, const Pose& target, const IkResult& r, double tolerance,
                   KinematicsWorkspace& ws) {
  ASSERT_EQ(r.status, IkStatus::Solved);
  EXPECT_TRUE(m.withinLimits(r.q));
  const Vector6 e = poseError(target, endEffectorPose(m, r.q, ws));
  EXPECT_LE(e.head<3>().norm(), tolerance);
  EXPECT_LE(e.tail<3>().norm(), tolerance);
  EXPECT_NEAR(e.head<3>().norm(), r.positionError, 1e-12);
}

TEST_P(IkTest, BaseFixedReachesRandomReachablePosesWithinLimits) {
  KinematicsWorkspace ws(*model);
  std::mt19937_64 rng(21);
  const IkParams params;
  const JointVector seed = model->neutralConfiguration(0.5, -0.5, 0.3);
  int solved = 0;
  constexpr int kSamples = 300;
  for (int i = 0; i < kSamples; ++i) {
    const Pose target = endEffectorPose(*model, test::randomConfiguration(*model, rng, 0.5, -0.5, 0.3), ws);
    const IkResult r = solveIk(*model, target, seed, IkMode::BaseFixed, params, ws);
    EXPECT_TRUE(model->withinLimits(r.q));  // also when not solved
    EXPECT_EQ(r.q.head<3>(), seed.head<3>()) << "the base must not move";
    if (r.status == IkStatus::Solved) {
      ++solved;
      expectReaches(*model, target, r, params.tolerance, ws);
    }
  }
  EXPECT_GE(solved, kSamples * 98 / 100);
}

TEST_P(IkTest, WholeBodyMovesTheBaseToReachAFarPose) {
  KinematicsWorkspace ws(*model);
  std::mt19937_64 rng(22);
  for (int i = 0; i < 30; ++i) {
    const Pose target = endEffectorPose(*model, test::randomConfiguration(*model, rng, 1.2, -0.8, 2.0), ws);
    const IkResult r = solveIk(*model, target, model->neutralConfiguration(), IkMode::WholeBody, IkParams{}, ws);
    expectReaches(*model, target, r, IkParams{}.tolerance, ws);
  }
}

TEST_P(IkTest, WarmStartConvergesInFewIterations) {
  KinematicsWorkspace ws(*model);
  std::mt19937_64 rng(23);
  for (int i = 0; i < 50; ++i) {
    JointVector q = test::randomConfiguration(*model, rng);
    model->enforceLimits(q);
    const Pose target = endEffectorPose(*model, q, ws);
    JointVector seed = q;
    for (int k = kBaseDof; k < model->dof(); ++k) seed[k] += 0.02 * ((k % 2) ? 1 : -1);
    model->enforceLimits(seed);
    const IkResult r = solveIk(*model, target, seed, IkMode::BaseFixed, IkParams{}, ws);
    expectReaches(*model, target, r, IkParams{}.tolerance, ws);
    EXPECT_EQ(r.attempts, 1);
    EXPECT_LE(r.iterations, 8);
  }
}

// As along an edge where a joint of the 7-joint arm runs into its limit: the target is where the
// arm would be with that joint 0.1 rad beyond the limit, the seed holds it at the limit. Steps
// that push it further out are clamped back, and the other joints, which can reach the target
// through the redundancy, must not wait for that joint.
TEST(IkLimits, WarmStartAgainstAJointLimitUsesTheOtherJoints) {
  const auto model = test::loadShippedRobot("iiwa14_omni");
  KinematicsWorkspace ws(*model);
  std::mt19937_64 rng(29);
  IkParams tracking;  // the grasp tracking's budget
  tracking.maxAttempts = 1;
  tracking.maxIterations = 40;
  long iterations = 0;
  int solved = 0;
  constexpr int kSamples = 300;
  for (int i = 0; i < kSamples; ++i) {
    JointVector beyond = test::randomConfiguration(*model, rng);
    const int k = static_cast<int>(rng() % static_cast<unsigned>(model->armDof()));
    const auto& joint = model->armJoints()[static_cast<std::size_t>(k)];
    const bool upper = rng() % 2;
    beyond[kBaseDof + k] = upper ? joint.upper + 0.1 : joint.lower - 0.1;
    const Pose target = endEffectorPose(*model, beyond, ws);
    JointVector seed = beyond;
    model->enforceLimits(seed);
    const IkResult r = solveIk(*model, target, seed, IkMode::BaseFixed, tracking, ws);
    solved += r.status == IkStatus::Solved;
    iterations += r.iterations;
  }
  // Measured 213 of 300 solved, 9.5 iterations on average; clamping alone: 120, 17.1.
  EXPECT_GE(solved, 180);
  EXPECT_LE(static_cast<double>(iterations) / kSamples, 12.0);
}

TEST_P(IkTest, TighterToleranceIsHonoured) {
  KinematicsWorkspace ws(*model);
  std::mt19937_64 rng(24);
  IkParams params;
  params.tolerance = 1e-8;
  for (int i = 0; i < 30; ++i) {
    const Pose target = endEffectorPose(*model, test::randomConfiguration(*model, rng), ws);
    const IkResult r = solveIk(*model, target, model->neutralConfiguration(), IkMode::BaseFixed, params, ws);
    if (r.status == IkStatus::Solved) expectReaches(*model, target, r, 1e-8, ws);
  }
}

TEST_P(IkTest, UnreachablePoseIsReportedNotConverged) {
  KinematicsWorkspace ws(*model);
  IkParams params;
  params.maxAttempts = 5;
  const Pose target = makePose(6.0, 0.0, 1.0, 0, 0, 0);
  const IkResult r = solveIk(*model, target, model->neutralConfiguration(), IkMode::BaseFixed, params, ws);
  EXPECT_EQ(r.status, IkStatus::NotConverged);
  EXPECT_EQ(r.attempts, 5);
  EXPECT_TRUE(model->withinLimits(r.q));
  EXPECT_GT(r.positionError, 4.0);
}

TEST_P(IkTest, InvalidInputsAreReported) {
  KinematicsWorkspace ws(*model);
  Pose nanTarget = makePose(0.5, 0, 1, 0, 0, 0);
  nanTarget.translation().x() = std::nan("");
  EXPECT_EQ(solveIk(*model, nanTarget, model->neutralConfiguration(), IkMode::BaseFixed, IkParams{}, ws).status,
            IkStatus::InvalidInput);
  const Pose target = makePose(0.5, 0, 1, 0, 0, 0);
  EXPECT_EQ(solveIk(*model, target, JointVector::Zero(2), IkMode::BaseFixed, IkParams{}, ws).status,
            IkStatus::InvalidInput);
  JointVector nanSeed = model->neutralConfiguration();
  nanSeed[kBaseDof] = std::nan("");
  EXPECT_EQ(solveIk(*model, target, nanSeed, IkMode::BaseFixed, IkParams{}, ws).status, IkStatus::InvalidInput);
  IkParams bad;
  bad.tolerance = -1.0;
  EXPECT_EQ(bad.validate(), "ik.tolerance must be > 0");
  EXPECT_EQ(solveIk(*model, target, model->neutralConfiguration(), IkMode::BaseFixed, bad, ws).status,
            IkStatus::InvalidInput);
}

TEST_P(IkTest, SameSeedSameResult) {
  KinematicsWorkspace ws(*model);
  std::mt19937_64 rng(25);
  const Pose target = endEffectorPose(*model, test::randomConfiguration(*model, rng), ws);
  const IkResult a = solveIk(*model, target, model->neutralConfiguration(), IkMode::BaseFixed, IkParams{}, ws);
  const IkResult b = solveIk(*model, target, model->neutralConfiguration(), IkMode::BaseFixed, IkParams{}, ws);
  EXPECT_EQ(a.q, b.q);
  EXPECT_EQ(a.iterations, b.iterations);
}

INSTANTIATE_TEST_SUITE_P(ShippedRobots, IkTest, ::testing::Values("ur5_omni", "iiwa14_omni"));

}  // namespace
}  // namespace m3plan::kinematics
