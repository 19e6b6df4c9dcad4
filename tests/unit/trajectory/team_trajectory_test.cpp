// The team's timing on a real plan: one time law for every robot (they arrive together), limits
// held by finite differences of the 100 Hz output, the closed chain between waypoints, and the
// smoothing and refinement that feed it.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "common/test_planning.hpp"
#include "m3plan/planning/object_motion_planner.hpp"
#include "m3plan/trajectory/team_trajectory.hpp"

namespace m3plan::trajectory {
namespace {

const planning::PlanResult& planOnA() {
  static const planning::PlanResult result = [] {
    planning::PlanParams params;
    params.threads = 1;
    params.controlPeriod = 0.01;
    return planning::ObjectMotionPlanner(test::shippedPlanningScene("a"), test::makeSampler("schf")).plan(params);
  }();
  return result;
}

/// configurations[k][i]: robot i at waypoint k of a plan.
std::vector<std::vector<JointVector>> configurationsOf(const planning::PlanResult& r) {
  std::vector<std::vector<JointVector>> configurations(r.objectPath.size());
  for (const auto& t : r.trajectories) {
    for (std::size_t k = 0; k < t.positions.size(); ++k) configurations[k].push_back(t.positions[k]);
  }
  return configurations;
}

TEST(TeamTiming, EveryRobotFollowsOneTimeLawAndArrivesTogether) {
  const auto& r = planOnA();
  ASSERT_TRUE(r.solved()) << r.message;
  ASSERT_EQ(r.times.size(), r.objectPath.size());
  for (const auto& t : r.trajectories) {
    ASSERT_EQ(t.velocities.size(), t.positions.size());
    ASSERT_EQ(t.accelerations.size(), t.positions.size());
    // Rest at both ends: the team starts and arrives together.
    EXPECT_LT(t.velocities.front().cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_LT(t.velocities.back().cwiseAbs().maxCoeff(), 1e-9);
  }
  ASSERT_TRUE(r.resampled.has_value());
  EXPECT_NEAR(r.resampled->times.back(), r.times.back(), 1e-9);
  EXPECT_NEAR(r.quality.executionSeconds, r.times.back(), 1e-12);
  // Accelerations cost time: more than the velocity-only timing, never less.
  EXPECT_GE(r.quality.executionSeconds, r.quality.velocityLimitedSeconds - 1e-6);
}

TEST(TeamTiming, FiniteDifferencesAtOneHundredHertzStayWithinTheLimits) {
  const auto& r = planOnA();
  ASSERT_TRUE(r.solved() && r.resampled) << r.message;
  const auto& s = *r.resampled;
  const auto& team = *test::shippedPlanningScene("a").problem->team;
  const double dt = s.period;
  double worstVelocity = 0.0, worstAcceleration = 0.0, worstBaseSpeed = 0.0, worstBaseAcceleration = 0.0;
  for (std::size_t k = 1; k + 1 < s.times.size(); ++k) {
    if (s.times[k + 1] - s.times[k] < 0.5 * dt) continue;  // the last sample may come early
    for (std::size_t i = 0; i < team.members.size(); ++i) {
      const auto& robot = *team.members[i].robot;
      const JointVector& a = s.positions[k - 1][i];
      const JointVector& b = s.positions[k][i];
      const JointVector& c = s.positions[k + 1][i];
      const auto step = [](double from, double to, bool angle) { return angle ? std::remainder(to - from, 2 * std::numbers::pi) : to - from; };
      for (int j = 0; j < robot.dof(); ++j) {
        const bool angle = j == 2 || (j >= kBaseDof && robot.armJoints()[static_cast<std::size_t>(j - kBaseDof)].continuous);
        const double v = step(a[j], b[j], angle) / dt;
        const double acc = (step(b[j], c[j], angle) - step(a[j], b[j], angle)) / (dt * dt);
        if (j < 2) continue;  // the base's x and y: by their norm, below
        const double vMax = j == 2 ? robot.maxAngularVelocity() : robot.armJoints()[static_cast<std::size_t>(j - kBaseDof)].maxVelocity;
        const double aMax = j == 2 ? robot.maxAngularAcceleration()
                                   : robot.armJoints()[static_cast<std::size_t>(j - kBaseDof)].maxAcceleration;
        worstVelocity = std::max(worstVelocity, std::abs(v) / vMax);
        worstAcceleration = std::max(worstAcceleration, std::abs(acc) / aMax);
      }
      const Eigen::Vector2d v = (b.head<2>() - a.head<2>()) / dt;
      const Eigen::Vector2d acc = (c.head<2>() - 2.0 * b.head<2>() + a.head<2>()) / (dt * dt);
      worstBaseSpeed = std::max(worstBaseSpeed, v.norm() / robot.maxLinearVelocity());
      worstBaseAcceleration = std::max(worstBaseAcceleration, acc.norm() / robot.maxLinearAcceleration());
    }
  }
  EXPECT_LE(worstVelocity, 1.01);
  EXPECT_LE(worstAcceleration, 1.01);
  EXPECT_LE(worstBaseSpeed, 1.01);
  EXPECT_LE(worstBaseAcceleration, 1.01);
  EXPECT_GT(std::max({worstVelocity, worstAcceleration, worstBaseSpeed, worstBaseAcceleration}), 0.9);  // time-optimal
}

TEST(TeamTiming, TheClosedChainHoldsBetweenWaypoints) {
  const auto& r = planOnA();
  ASSERT_TRUE(r.solved() && r.resampled) << r.message;
  // Measured on the 100 Hz samples against the interpolated object (docs/timing.md gives the
  // numbers per scene): within 1 mm, since every interval whose interpolation leaves the chain
  // by more than refinement.interpolationTolerance halfway got a waypoint there.
  EXPECT_LT(r.resampled->maxPositionResidual, 0.001);
  EXPECT_LT(r.resampled->maxOrientationResidual, 0.001);
  EXPECT_GT(r.resampled->maxPositionResidual, 0.0);
}

TEST(TeamTiming, PointsWithinIntervalsFollowTheTimedInterpolation) {
  const auto& r = planOnA();
  ASSERT_TRUE(r.solved()) << r.message;
  const auto configurations = configurationsOf(r);
  const auto& team = *test::shippedPlanningScene("a").problem->team;
  const auto timing = timeTeamPath(team, configurations);
  // At the ends of each interval the points are the waypoints; halfway, what the time law
  // passes when intervalAt says it is halfway.
  // One call for all three fractions: [0] the starts, [1] halfway, [2] the ends.
  constexpr double kFractions[] = {0.0, 0.5, 1.0};
  const auto points = teamPointsWithinIntervals(team, configurations, kFractions);
  ASSERT_EQ(points.size(), 3u);
  const auto& starts = points[0];
  const auto& halfway = points[1];
  const auto& ends = points[2];
  ASSERT_EQ(starts.size(), configurations.size() - 1);
  ASSERT_EQ(halfway.size(), starts.size());
  ASSERT_EQ(ends.size(), starts.size());
  for (std::size_t k = 0; k + 1 < configurations.size(); ++k) {
    for (std::size_t i = 0; i < team.members.size(); ++i) {
      EXPECT_LT((starts[k][i] - configurations[k][i]).cwiseAbs().maxCoeff(), 1e-9) << k;
      // Wrapped angles keep waypoint k's convention, so compare modulo 2π.
      const JointVector d = ends[k][i] - configurations[k + 1][i];
      for (Eigen::Index j = 0; j < d.size(); ++j) EXPECT_LT(std::abs(std::remainder(d[j], 2 * std::numbers::pi)), 1e-9) << k;
    }
  }
  Eigen::VectorXd q, qd, qdd;
  int compared = 0;
  for (double t = 0.0; t < timing.times.back(); t += 0.01) {
    const auto [k, f] = timing.path->intervalAt(t);
    if (std::abs(f - 0.5) > 1e-3) continue;
    timing.path->sample(t, q, qd, qdd);
    // Robot 0's base x and y (never wrapped): within what 1e-3 of the interval moves them.
    const double span = (configurations[k + 1][0].head<2>() - configurations[k][0].head<2>()).norm();
    EXPECT_LT((q.head<2>() - halfway[k][0].head<2>()).norm(), 2e-3 * span + 1e-9);
    ++compared;
  }
  EXPECT_GT(compared, 0);
}

TEST(TeamTiming, BadParametersAreRefused) {
  TeamTimingParams p;
  p.velocityScale = 0.0;
  EXPECT_THAT(p.validate(), ::testing::HasSubstr("velocity_scale"));
  p = {};
  p.accelerationScale = 1.5;
  EXPECT_THAT(p.validate(), ::testing::HasSubstr("acceleration_scale"));
  const auto& team = *test::shippedPlanningScene("a").problem->team;
  EXPECT_THROW(timeTeamPath(team, {}), std::invalid_argument);
  EXPECT_THROW(timeTeamPath(team, {{JointVector::Zero(3)}}), std::invalid_argument);
}

TEST(TeamTiming, SlowerLimitsTakeLonger) {
  const auto& r = planOnA();
  ASSERT_TRUE(r.solved()) << r.message;
  const auto configurations = configurationsOf(r);
  const auto& team = *test::shippedPlanningScene("a").problem->team;
  const auto full = timeTeamPath(team, configurations);
  TeamTimingParams half;
  half.velocityScale = 0.5;
  half.accelerationScale = 0.25;
  const auto slow = timeTeamPath(team, configurations, half);
  // Halving every velocity and quartering every acceleration stretches time exactly by 2.
  EXPECT_NEAR(slow.times.back(), 2.0 * full.times.back(), 1e-3 * full.times.back());
  // Resampling refuses what would not fit in memory, and needs one object pose per waypoint.
  EXPECT_THROW(resampleTeamPath(team, full, r.objectPath, 1e-5), std::invalid_argument);
  EXPECT_THROW(resampleTeamPath(team, full, {}, 0.01), std::invalid_argument);
  EXPECT_THROW(resampleTeamPath(team, full, r.objectPath, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace m3plan::trajectory
