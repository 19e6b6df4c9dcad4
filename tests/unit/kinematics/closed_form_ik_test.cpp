// solveIkClosedForm: recognises the UR-type arm only, solves every reached pose exactly on the
// seed's branch, loses no pose the iterative solver reaches (within tolerance too), and refuses
// far poses without iterating.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "common/test_robots.hpp"
#include "m3plan/kinematics/closed_form_ik.hpp"
#include "m3plan/kinematics/forward_kinematics.hpp"

namespace m3plan::kinematics {
namespace {

class ClosedFormIkTest : public ::testing::Test {
 protected:
  void SetUp() override { model = test::loadShippedRobot("ur5_omni"); }
  std::shared_ptr<const model::RobotModel> model;
};

TEST_F(ClosedFormIkTest, RecognisesTheUrTypeArmOnly) {
  EXPECT_TRUE(hasClosedFormIk(*model));
  const auto iiwa = test::loadShippedRobot("iiwa14_omni");
  EXPECT_FALSE(hasClosedFormIk(*iiwa));
  KinematicsWorkspace iiwaWs(*iiwa);
  EXPECT_FALSE(solveIkClosedForm(*iiwa, makePose(1, 0, 1, 0, 0, 0), iiwa->neutralConfiguration(), {}, iiwaWs));
}

TEST_F(ClosedFormIkTest, SolvesReachedPosesExactlyAndKeepsTheSeedsBranch) {
  KinematicsWorkspace ws(*model);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> coordinate(-3.0, 3.0);
  const IkParams params;
  int undetermined = 0;
  for (int i = 0; i < 2000; ++i) {
    const double x = coordinate(rng), y = coordinate(rng), yaw = coordinate(rng);
    const JointVector reached = test::randomConfiguration(*model, rng, x, y, yaw);
    const Pose target = endEffectorPose(*model, reached, ws);
    // From the configuration itself: that very solution (no other is nearer).
    const auto own = solveIkClosedForm(*model, target, reached, params, ws);
    if (!own) {
      ++undetermined;  // a singular pose, left to the iterative solver
      continue;
    }
    ASSERT_EQ(own->status, IkStatus::Solved) << "sample " << i;
    EXPECT_EQ(own->iterations, 0);
    EXPECT_LT((own->q - reached).cwiseAbs().maxCoeff(), 1e-6) << "sample " << i;
    // From the neutral arm: a solution, exact to rounding, within the limits.
    const JointVector neutral = model->neutralConfiguration(reached[0], reached[1], reached[2]);
    const auto fromNeutral = solveIkClosedForm(*model, target, neutral, params, ws);
    ASSERT_TRUE(fromNeutral);
    ASSERT_EQ(fromNeutral->status, IkStatus::Solved) << "sample " << i;
    const Vector6 e = poseError(target, endEffectorPose(*model, fromNeutral->q, ws));
    EXPECT_LT(e.norm(), 1e-9) << "sample " << i;
    JointVector limited = fromNeutral->q;
    model->enforceLimits(limited);
    EXPECT_EQ(limited, fromNeutral->q);
  }
  // Left to the iterative solver: poses whose axis 6 is within 4 tolerances (0.02 rad) of axes
  // 2–4, about 4 · 0.02 / 2π ≈ 1.3 % of random ones.
  EXPECT_LT(undetermined, 60);
}

// Grasps as Alg. 2 poses them (as in arm_reach_test): whatever the iterative solver reaches with
// its full budget, the closed form reaches too, including poses only within tolerance of the
// workspace, and each of its solutions checks out.
TEST_F(ClosedFormIkTest, LosesNoGraspTheIterativeSolverReaches) {
  KinematicsWorkspace ws(*model);
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> distance(0.3, 1.4), height(0.7, 1.4), bearing(-1.2, 1.2),
      heading(-0.6, 0.6), tilt(-0.25, 0.25);
  const IkParams thorough;  // 50 attempts of 100 iterations
  int iterativeOnly = 0, closedOnly = 0, both = 0, neither = 0, undetermined = 0;
  for (int i = 0; i < 1500; ++i) {
    const double d = distance(rng), b = bearing(rng);
    const Pose target = makePose(0.0, 0.0, height(rng), tilt(rng), 1.5707963, tilt(rng));
    const JointVector seed = model->neutralConfiguration(-d * std::cos(b), -d * std::sin(b), b + heading(rng));
    const auto closed = solveIkClosedForm(*model, target, seed, thorough, ws);
    if (!closed) {
      ++undetermined;
      continue;
    }
    const bool closedSolved = closed->status == IkStatus::Solved;
    if (closedSolved) {
      const Vector6 e = poseError(target, endEffectorPose(*model, closed->q, ws));
      EXPECT_LE(e.head<3>().norm(), thorough.tolerance);
      EXPECT_LE(e.tail<3>().norm(), thorough.tolerance);
      EXPECT_EQ(closed->q.head<3>(), seed.head<3>());
    }
    const bool iterativeSolved =
        solveIk(*model, target, seed, IkMode::BaseFixed, thorough, ws).status == IkStatus::Solved;
    iterativeOnly += iterativeSolved && !closedSolved;
    closedOnly += closedSolved && !iterativeSolved;
    both += closedSolved && iterativeSolved;
    neither += !closedSolved && !iterativeSolved;
  }
  EXPECT_EQ(iterativeOnly, 0) << both << " both, " << closedOnly << " closed form only, " << neither << " neither";
  EXPECT_GT(both, 200);     // the distribution has reachable grasps …
  EXPECT_GT(neither, 200);  // … and unreachable ones
  EXPECT_LT(undetermined, 75);  // near the wrist singularity: left to the iterative solver
}

TEST_F(ClosedFormIkTest, APoseJustBeyondTheStretchedArmIsSolvedWithinTolerance) {
  KinematicsWorkspace ws(*model);
  // Elbow straight: axis 4 at its farthest from axis 2. Moving the tip away from axis 2, across
  // the parallel axes, moves axis 4 as far beyond its reach.
  JointVector stretched = model->neutralConfiguration(0.3, -0.2, 0.4);
  stretched.tail(6) << 0.3, -0.6, 0.0, -0.4, 1.2, 0.5;
  const Pose reached = endEffectorPose(*model, stretched, ws);
  const Eigen::Vector3d n = ws.frameRotation[2] * model->armJoints()[1].axis;
  Eigen::Vector3d outward = ws.framePosition[4] - ws.framePosition[2];
  outward = (outward - n.dot(outward) * n).normalized();
  const IkParams params;
  Pose beyond = reached;
  beyond.translation() += 0.8 * params.tolerance * outward;
  const auto closed = solveIkClosedForm(*model, beyond, model->neutralConfiguration(0.3, -0.2, 0.4), params, ws);
  ASSERT_TRUE(closed);
  EXPECT_EQ(closed->status, IkStatus::Solved);
  Pose far = reached;
  far.translation() += 0.05 * outward;
  const auto refused = solveIkClosedForm(*model, far, model->neutralConfiguration(0.3, -0.2, 0.4), params, ws);
  ASSERT_TRUE(refused);
  EXPECT_EQ(refused->status, IkStatus::NotConverged);
}

TEST_F(ClosedFormIkTest, FarPosesFailWithoutIterating) {
  KinematicsWorkspace ws(*model);
  const JointVector seed = model->neutralConfiguration(0.0, 0.0, 0.0);
  const auto r = solveIkClosedForm(*model, makePose(3.0, 0.0, 1.0, 0, 0, 0), seed, {}, ws);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, IkStatus::NotConverged);
  EXPECT_EQ(r->iterations, 0);
  EXPECT_EQ(r->q, seed);
  EXPECT_GT(r->positionError, 2.0);
}

TEST_F(ClosedFormIkTest, BaseFixedIkTakesTheClosedFormWhereItAnswersAndTheIterativeSolverElsewhere) {
  KinematicsWorkspace ws(*model);
  std::mt19937_64 rng(13);
  const JointVector reached = test::randomConfiguration(*model, rng, 0.5, 0.2, 0.3);
  const Pose target = endEffectorPose(*model, reached, ws);
  const JointVector seed = model->neutralConfiguration(0.5, 0.2, 0.3);
  const IkResult ur = solveBaseFixedIk(*model, target, seed, {}, ws);
  const auto closed = solveIkClosedForm(*model, target, seed, {}, ws);
  ASSERT_TRUE(closed);
  EXPECT_EQ(ur.status, IkStatus::Solved);
  EXPECT_EQ(ur.q, closed->q);
  EXPECT_EQ(ur.iterations, 0);

  const auto iiwa = test::loadShippedRobot("iiwa14_omni");
  KinematicsWorkspace iiwaWs(*iiwa);
  const JointVector iiwaReached = test::randomConfiguration(*iiwa, rng, 0.5, 0.2, 0.3);
  const Pose iiwaTarget = endEffectorPose(*iiwa, iiwaReached, iiwaWs);
  const JointVector iiwaSeed = iiwa->neutralConfiguration(0.5, 0.2, 0.3);
  const IkResult viaBaseFixed = solveBaseFixedIk(*iiwa, iiwaTarget, iiwaSeed, {}, iiwaWs);
  const IkResult iterative = solveIk(*iiwa, iiwaTarget, iiwaSeed, IkMode::BaseFixed, {}, iiwaWs);
  EXPECT_EQ(viaBaseFixed.status, iterative.status);
  EXPECT_EQ(viaBaseFixed.q, iterative.q);
  EXPECT_EQ(viaBaseFixed.iterations, iterative.iterations);
}

TEST_F(ClosedFormIkTest, WithoutTheClosedFormBaseFixedIkIsTheIterativeSolver) {
  KinematicsWorkspace ws(*model);
  std::mt19937_64 rng(17);
  const JointVector reached = test::randomConfiguration(*model, rng, 0.5, 0.2, 0.3);
  const Pose target = endEffectorPose(*model, reached, ws);
  const JointVector seed = model->neutralConfiguration(0.5, 0.2, 0.3);
  IkParams iterativeOnly;
  iterativeOnly.closedForm = false;  // the paper's setting for the comparison with PJ / AT / TB
  const IkResult r = solveBaseFixedIk(*model, target, seed, iterativeOnly, ws);
  const IkResult iterative = solveIk(*model, target, seed, IkMode::BaseFixed, iterativeOnly, ws);
  EXPECT_EQ(r.q, iterative.q);
  EXPECT_EQ(r.iterations, iterative.iterations);
  EXPECT_GT(r.iterations, 0);  // the closed form takes none
}

}  // namespace
}  // namespace m3plan::kinematics
