// Smoothing and refinement of resolved joint paths: straighter and denser, closed chain exact,
// limits and clearance kept.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "common/test_planning.hpp"
#include "m3plan/kinematics/forward_kinematics.hpp"
#include "m3plan/redundancy/path_refinement.hpp"
#include "m3plan/redundancy/path_smoothing.hpp"
#include "m3plan/redundancy/redundancy_resolver.hpp"
#include "m3plan/trajectory/team_trajectory.hpp"

namespace m3plan::redundancy {
namespace {

/// A resolved path on scene (a): 1.2 m forward while turning 0.3 rad, smoothing and refinements off.
PathResolution rawPath(const planning::PlanningScene& s) {
  std::vector<Pose> path;
  for (int k = 0; k <= 30; ++k) {
    Pose p = s.problem->startObjectPose;
    p.translation().x() += 0.04 * k;
    p.linear() = Eigen::AngleAxisd(0.01 * k, Eigen::Vector3d::UnitZ()).toRotationMatrix() * p.linear();
    path.push_back(p);
  }
  ResolverParams params;
  params.smoothing.passes = 0;
  params.refinement.maxAngleStep = 0.0;
  params.refinement.interpolationTolerance = 0.0;
  params.optimizeOnlyWhenDegraded = false;  // Eq. (13) at every waypoint: the zigzag smoothing removes
  auto r = resolvePath(s, path, s.problem->startConfigurations, params);
  r.objectPath = path;
  return r;
}

double bending(const std::vector<std::vector<JointVector>>& q, std::size_t robot) {
  double sum = 0.0;
  for (std::size_t k = 1; k + 1 < q.size(); ++k) {
    JointVector d = q[k - 1][robot] + q[k + 1][robot] - 2.0 * q[k][robot];
    d[2] = std::remainder(d[2], 2.0 * std::numbers::pi);
    sum += d.squaredNorm();
  }
  return sum;
}

double worstResidual(const planning::PlanningScene& s, const std::vector<Pose>& path, const std::vector<std::vector<JointVector>>& q) {
  double worst = 0.0;
  for (std::size_t k = 0; k < path.size(); ++k) {
    for (int i = 0; i < s.problem->team->size(); ++i) {
      const auto& robot = *s.problem->team->members[static_cast<std::size_t>(i)].robot;
      kinematics::KinematicsWorkspace ws(robot);
      const Pose& tip = kinematics::endEffectorPose(robot, q[k][static_cast<std::size_t>(i)], ws);
      worst = std::max(worst, poseError(s.problem->team->graspInWorld(i, path[k]), tip).head<3>().norm());
    }
  }
  return worst;
}

TEST(PathSmoothing, StraightensTheJointPathsAndKeepsTheChainClosed) {
  const auto& s = test::shippedPlanningScene("a");
  auto r = rawPath(s);
  ASSERT_TRUE(r.ok) << r.failure;
  const auto before = r.configurations;
  const auto metricsBefore = r.metrics;
  SmoothingParams params;
  params.passes = 5;
  const TrackingParams tracking;
  const long kept = smoothJointPaths(s, r.objectPath, r.configurations, r.metrics, tracking, params);
  EXPECT_GT(kept, 0);
  for (std::size_t i = 0; i < 2; ++i) EXPECT_LE(bending(r.configurations, i), bending(before, i));
  EXPECT_LT(worstResidual(s, r.objectPath, r.configurations), 1e-3);
  EXPECT_EQ(r.configurations.front(), before.front());  // the ends stay
  EXPECT_EQ(r.configurations.back(), before.back());
  for (std::size_t k = 1; k < r.configurations.size(); ++k) {
    for (std::size_t i = 0; i < 2; ++i) {
      EXPECT_TRUE(withinStepLimits(r.configurations[k - 1][i], r.configurations[k][i], tracking));
      const JointVector& q = r.configurations[k][i];
      EXPECT_GE(s.checker->baseClearance(static_cast<int>(i), q[0], q[1], q[2]), tracking.minBaseClearance);
      EXPECT_GE(r.metrics[k][i].value, std::min(metricsBefore[k][i].value, params.metricFloor) - 1e-12);
    }
  }
}

TEST(PathRefinement, BoundsTheJointStepsWithExactWaypoints) {
  const auto& s = test::shippedPlanningScene("a");
  auto r = rawPath(s);
  ASSERT_TRUE(r.ok) << r.failure;
  const std::size_t before = r.configurations.size();
  RefinementParams params;
  params.maxAngleStep = 0.01;
  const long inserted = refineCompositePath(s, r.objectPath, r.configurations, r.metrics, TrackingParams{}, params);
  EXPECT_GT(inserted, 0);
  EXPECT_EQ(r.configurations.size(), before + static_cast<std::size_t>(inserted));
  EXPECT_EQ(r.objectPath.size(), r.configurations.size());
  EXPECT_EQ(r.metrics.size(), r.configurations.size());
  EXPECT_LT(worstResidual(s, r.objectPath, r.configurations), 1e-3);
  // The intermediate arms come from IK, not from interpolation: their steps are even to within
  // the arm's curvature.
  double longest = 0.0;
  for (std::size_t k = 1; k < r.configurations.size(); ++k) {
    for (std::size_t i = 0; i < 2; ++i) {
      const JointVector d = r.configurations[k][i] - r.configurations[k - 1][i];
      longest = std::max(longest, d.tail(d.size() - kBaseDof).cwiseAbs().maxCoeff());
    }
  }
  EXPECT_LE(longest, 2.0 * params.maxAngleStep);
  RefinementParams bad;
  bad.maxInserted = 0;
  EXPECT_FALSE(bad.validate().empty());
}

/// The worst tip-to-grasp distance halfway along the timed interpolation of each interval.
double worstHalfwayResidual(const planning::PlanningScene& s, const std::vector<Pose>& path,
                            const std::vector<std::vector<JointVector>>& q) {
  const auto& team = *s.problem->team;
  constexpr double kHalfway[] = {0.5};
  const auto halfway = trajectory::teamPointsWithinIntervals(team, q, kHalfway).front();
  std::vector<Pose> objects;
  for (std::size_t k = 0; k + 1 < path.size(); ++k) objects.push_back(interpolatePose(path[k], path[k + 1], 0.5));
  return worstResidual(s, objects, halfway);
}

TEST(PathRefinement, WaypointsWhereTheInterpolationLeavesTheClosedChain) {
  const auto& s = test::shippedPlanningScene("a");
  auto r = rawPath(s);
  ASSERT_TRUE(r.ok) << r.failure;
  RefinementParams params;
  params.interpolationTolerance = 2e-4;
  const double before = worstHalfwayResidual(s, r.objectPath, r.configurations);
  ASSERT_GT(before, params.interpolationTolerance);  // else this test proves nothing
  const std::size_t count = r.configurations.size();
  const long inserted = refineInterpolation(s, r.objectPath, r.configurations, r.metrics, TrackingParams{}, params);
  EXPECT_GT(inserted, 0);
  EXPECT_EQ(r.configurations.size(), count + static_cast<std::size_t>(inserted));
  EXPECT_EQ(r.objectPath.size(), r.configurations.size());
  EXPECT_EQ(r.metrics.size(), r.configurations.size());
  EXPECT_LT(worstResidual(s, r.objectPath, r.configurations), 1e-3);  // new waypoints hold the grasp (IK)
  EXPECT_LE(worstHalfwayResidual(s, r.objectPath, r.configurations), params.interpolationTolerance);
  // Off: nothing changes.
  params.interpolationTolerance = 0.0;
  EXPECT_EQ(refineInterpolation(s, r.objectPath, r.configurations, r.metrics, TrackingParams{}, params), 0);
  RefinementParams bad;
  bad.interpolationRounds = -1;
  EXPECT_FALSE(bad.validate().empty());
}

TEST(PathRefinement, AnyThreadCountGivesTheSameRefinedPath) {
  const auto& s = test::shippedPlanningScene("a");
  const auto raw = rawPath(s);
  ASSERT_TRUE(raw.ok) << raw.failure;
  RefinementParams params;
  params.maxAngleStep = 0.01;
  params.interpolationTolerance = 2e-4;
  const auto refined = [&](int threads) {
    auto r = raw;
    const long steps = refineCompositePath(s, r.objectPath, r.configurations, r.metrics, TrackingParams{}, params, threads);
    const long interpolation = refineInterpolation(s, r.objectPath, r.configurations, r.metrics, TrackingParams{}, params, threads);
    EXPECT_GT(steps, 0);
    EXPECT_GT(interpolation, 0);
    return r;
  };
  const auto one = refined(1);
  for (const int threads : {2, 3}) {
    const auto many = refined(threads);
    ASSERT_EQ(many.configurations.size(), one.configurations.size()) << threads << " threads";
    for (std::size_t k = 0; k < one.configurations.size(); ++k) {
      EXPECT_EQ(many.objectPath[k].matrix(), one.objectPath[k].matrix()) << "waypoint " << k;
      EXPECT_EQ(many.configurations[k], one.configurations[k]) << "waypoint " << k;
      for (std::size_t i = 0; i < one.metrics[k].size(); ++i) EXPECT_EQ(many.metrics[k][i].value, one.metrics[k][i].value);
    }
  }
}

}  // namespace
}  // namespace m3plan::redundancy
