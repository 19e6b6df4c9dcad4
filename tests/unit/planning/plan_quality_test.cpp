// What a plan's quality report says (length, rotation, yaw excursion, f_RC along the path), and
// the guarantees that go with it: the bases' clearance and the strict threshold.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "common/test_planning.hpp"
#include "m3plan/planning/object_motion_planner.hpp"
#include "m3plan/planning/plan_quality.hpp"

namespace m3plan::planning {
namespace {

using ::testing::HasSubstr;

Pose poseAt(double x, double yaw) {
  Pose p = Pose::Identity();
  p.translation() = Eigen::Vector3d(x, 0.0, 1.0);
  p.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return p;
}

redundancy::MetricValue metric(double value) {
  redundancy::MetricValue m;
  m.ok = true;
  m.value = value;
  return m;
}

TEST(PlanQuality, StatisticsAreNearestRank) {
  std::vector<double> values;
  for (int k = 100; k >= 1; --k) values.push_back(0.01 * k);  // 0.01 … 1.00, unsorted
  const auto s = waypointStatistics(values);
  EXPECT_DOUBLE_EQ(s.min, 0.01);
  EXPECT_DOUBLE_EQ(s.p5, 0.05);
  EXPECT_DOUBLE_EQ(s.median, 0.50);
  const auto empty = waypointStatistics({});
  EXPECT_EQ(empty.min, 0.0);
  EXPECT_EQ(empty.median, 0.0);
}

TEST(PlanQuality, LengthRotationAndYawExcursionOfAKnownPath) {
  // 2 m straight, start and goal at the same heading, turning 0.5 rad away and back.
  const std::vector<Pose> path{poseAt(0, 0), poseAt(1, 0.5), poseAt(2, 0)};
  const std::vector<std::vector<redundancy::MetricValue>> metrics{
      {metric(0.9), metric(0.7)}, {metric(0.2), metric(0.6)}, {metric(0.8), metric(0.5)}};
  const auto q = measurePlanQuality(path, {0.0, 1.5, 4.0}, metrics);
  EXPECT_NEAR(q.pathLength, 2.0, 1e-12);
  EXPECT_NEAR(q.rotation, 1.0, 1e-9);
  EXPECT_NEAR(q.maxYawExcursion, 0.5, 1e-9);
  EXPECT_DOUBLE_EQ(q.executionSeconds, 4.0);
  EXPECT_DOUBLE_EQ(q.teamMetric.min, 0.2);     // min_i per waypoint: 0.7, 0.2, 0.5
  EXPECT_DOUBLE_EQ(q.teamMetric.median, 0.5);
  ASSERT_EQ(q.robotMetric.size(), 2u);
  EXPECT_DOUBLE_EQ(q.robotMetric[0].min, 0.2);
  EXPECT_DOUBLE_EQ(q.robotMetric[1].median, 0.6);
}

TEST(PlanQuality, TheCheckedStatesAreCountedAgainstTheThreshold) {
  const std::vector<Pose> path{poseAt(0, 0), poseAt(1, 0), poseAt(2, 0), poseAt(3, 0)};
  const std::vector<std::vector<redundancy::MetricValue>> metrics{
      {metric(0.9), metric(0.7)}, {metric(0.2), metric(0.6)}, {metric(0.8), metric(0.5)}, {metric(0.4), metric(0.9)}};
  // Waypoints 1 and 3 are checked states: min_i 0.2 and 0.4, neither above 0.4; 2 would be.
  const auto q = measurePlanQuality(path, {}, metrics, {1, 3, 7}, 0.4);  // 7: past the end, ignored
  EXPECT_EQ(q.checkedStates, 2);
  EXPECT_EQ(q.checkedStatesNotAboveThreshold, 2);
  EXPECT_DOUBLE_EQ(q.checkedStateMetric.min, 0.2);
  EXPECT_EQ(measurePlanQuality(path, {}, metrics, {2}, 0.4).checkedStatesNotAboveThreshold, 0);
}

TEST(PlanQuality, AWrappedTurnIsNotAnExcursion) {
  // From yaw 3.0 to −3.0 is a 0.28 rad turn through ±π, not 6 rad.
  const std::vector<Pose> path{poseAt(0, 3.0), poseAt(1, 3.1), poseAt(2, -3.0)};
  const auto q = measurePlanQuality(path, {}, {});
  EXPECT_LT(q.maxYawExcursion, 0.1);
  EXPECT_NEAR(q.rotation, 2.0 * 3.141592653589793 - 6.0, 1e-9);
}

/// One default plan on scene (a), shared by the tests that read it.
const PlanResult& defaultPlanOnA() {
  static const PlanResult result = [] {
    PlanParams params;
    params.threads = 1;
    return ObjectMotionPlanner(test::shippedPlanningScene("a"), test::makeSampler("schf")).plan(params);
  }();
  return result;
}

TEST(PlanQuality, APlanReportsItsQuality) {
  const PlanParams params;
  const auto& r = defaultPlanOnA();
  ASSERT_TRUE(r.solved()) << r.message;
  const auto& q = r.quality;
  EXPECT_GT(q.pathLength, 15.0);
  EXPECT_GT(q.rotation, 0.0);
  EXPECT_DOUBLE_EQ(q.executionSeconds, r.times.back());
  EXPECT_LE(q.teamMetric.min, q.teamMetric.p5);
  EXPECT_LE(q.teamMetric.p5, q.teamMetric.median);
  ASSERT_EQ(q.robotMetric.size(), 2u);
  for (const auto& robot : q.robotMetric) EXPECT_GE(robot.min, q.teamMetric.min);
  // Bases keep the default clearance, and the validation says it checked it.
  EXPECT_GE(r.validation.minBaseClearance, params.resolver.tracking.minBaseClearance);
  bool checked = false;
  for (const auto& c : r.validation.checks) checked = checked || (c.name == "base_clearance" && c.passed);
  EXPECT_TRUE(checked);
  // The checked states are waypoints in order, the goal (checked by validChecking) the last.
  ASSERT_FALSE(r.checkedWaypoints.empty());
  for (std::size_t j = 1; j < r.checkedWaypoints.size(); ++j) EXPECT_GT(r.checkedWaypoints[j], r.checkedWaypoints[j - 1]);
  EXPECT_EQ(r.checkedWaypoints.back(), r.objectPath.size() - 1);
  EXPECT_GT(r.checkedWaypoints.front(), 0u);  // not the start
  EXPECT_EQ(q.checkedStates, static_cast<int>(r.checkedWaypoints.size()));
  EXPECT_LE(q.checkedStatesNotAboveThreshold, q.checkedStates);
}

TEST(PlanQuality, ACheckedStateWhereRobotsRepositionedIsTheWaypointTheTeamLeavesItFrom) {
  // Scene (b), one thread: the first of seeds 1-4 whose plan repositions a robot at a checked
  // state (seed 1 at the time of writing). The state's pose is repeated while the robot moves; the
  // checked waypoint reported is the last of them, and the plan with repositioning leaves no more
  // checked states at or below thres than the same seed's without.
  const auto& scene = test::shippedPlanningScene("b");
  const ObjectMotionPlanner planner(scene, test::makeSampler("schf"));
  PlanParams params;
  params.threads = 1;
  for (params.seed = 1; params.seed <= 4; ++params.seed) {
    const auto r = planner.plan(params);
    ASSERT_TRUE(r.solved()) << r.message;
    if (r.repositions == 0) continue;
    EXPECT_TRUE(r.validation.valid) << r.validation.firstFailure;
    int repeated = 0;
    for (std::size_t k = 1; k < r.objectPath.size(); ++k) repeated += r.objectPath[k].isApprox(r.objectPath[k - 1], 1e-12);
    EXPECT_GT(repeated, 0);
    for (const std::size_t k : r.checkedWaypoints) {
      EXPECT_TRUE(k + 1 == r.objectPath.size() || !r.objectPath[k + 1].isApprox(r.objectPath[k], 1e-12)) << "waypoint " << k;
    }
    PlanParams without = params;
    without.resolver.repositionReach = 0.0;
    const auto before = planner.plan(without);
    ASSERT_TRUE(before.solved()) << before.message;
    EXPECT_EQ(before.repositions, 0);
    EXPECT_LT(r.quality.checkedStatesNotAboveThreshold, before.quality.checkedStatesNotAboveThreshold);
    return;
  }
  FAIL() << "no plan of seeds 1-4 repositioned a robot: this test checks nothing";
}

TEST(BaseClearance, TheValidationRefusesABaseCloserThanTheMinimum) {
  const auto& scene = test::shippedPlanningScene("a");
  const PlanParams params;
  const auto& r = defaultPlanOnA();
  ASSERT_TRUE(r.solved()) << r.message;
  std::vector<std::vector<JointVector>> configurations(r.objectPath.size());
  for (std::size_t k = 0; k < r.objectPath.size(); ++k) {
    for (const auto& t : r.trajectories) configurations[k].push_back(t.positions[k]);
  }
  auto limits = params.resolver.tracking;
  limits.minBaseClearance = r.validation.minBaseClearance + 0.01;
  const auto v = validateCompositePath(scene, r.objectPath, configurations, 0.005, limits);
  EXPECT_FALSE(v.valid);
  EXPECT_THAT(v.firstFailure, HasSubstr("from an obstacle or the workspace edge (minimum"));
  EXPECT_THAT(v.firstFailure, HasSubstr("robot '"));
}

TEST(BaseClearance, AStartCloserThanTheMinimumIsAnInvalidStart) {
  const auto& scene = test::shippedPlanningScene("a");
  const auto& q = scene.problem->startConfigurations[0];
  PlanParams params;
  params.resolver.tracking.minBaseClearance = scene.checker->baseClearance(0, q[0], q[1], q[2]) + 0.01;
  const auto r = ObjectMotionPlanner(scene, test::makeSampler("schf")).plan(params);
  EXPECT_EQ(r.status, PlanStatus::InvalidStart);
  EXPECT_THAT(r.message, HasSubstr("robot 'r1': the base is"));
  EXPECT_THAT(r.message, HasSubstr("closer than min_base_clearance"));
  params.resolver.tracking.minBaseClearance = 20.0;
  EXPECT_THAT(params.validate(), HasSubstr("min_base_clearance"));
}

TEST(StrictThreshold, EveryWaypointBeatsTheThreshold) {
  const auto& scene = test::shippedPlanningScene("a");
  PlanParams params;
  params.threads = 1;
  params.strictThreshold = true;
  const auto r = ObjectMotionPlanner(scene, test::makeSampler("schf")).plan(params);
  ASSERT_TRUE(r.solved()) << r.message;
  for (std::size_t k = 0; k < r.metrics.size(); ++k) {
    for (const auto& m : r.metrics[k]) EXPECT_GT(m.value, 0.4) << "waypoint " << k;
  }
  EXPECT_GT(r.quality.teamMetric.min, 0.4);
  EXPECT_EQ(r.quality.checkedStatesNotAboveThreshold, 0);
  EXPECT_TRUE(r.validation.valid);
  // The motion penalty is not used: the same plan without it.
  ASSERT_GT(params.resolver.motionPenalty, 0.0);
  params.resolver.motionPenalty = 0.0;
  const auto unpenalised = ObjectMotionPlanner(scene, test::makeSampler("schf")).plan(params);
  ASSERT_TRUE(unpenalised.solved()) << unpenalised.message;
  ASSERT_EQ(unpenalised.trajectories.size(), r.trajectories.size());
  for (std::size_t i = 0; i < r.trajectories.size(); ++i) EXPECT_EQ(unpenalised.trajectories[i].positions, r.trajectories[i].positions);
}

TEST(StrictThreshold, AStartBelowTheThresholdIsAnInvalidStart) {
  // Scene (e) with r4 where it first stood, its base 0.25 m from the first wall: f_RC 0.28 at the
  // start, fine for SCHF, impossible for the strict bound.
  auto problem = std::make_shared<world::Problem>(*test::shippedPlanningScene("e").problem);
  JointVector r4(problem->startConfigurations[3].size());
  r4 << 5.3, 7.5, 3.141593, -0.617046, 2.086629, -1.071090, 1.475366, -0.118054, 0.699664, -0.608142;
  problem->startConfigurations[3] = r4;
  const auto scene = plugin_host::createPlanningScene(test::builtinPlugins(), problem);  // its formation from this start
  PlanParams params;
  params.strictThreshold = true;
  const auto r = ObjectMotionPlanner(scene, test::makeSampler("schf")).plan(params);
  EXPECT_EQ(r.status, PlanStatus::InvalidStart);
  EXPECT_THAT(r.message, HasSubstr("robot 'r4': f_RC at the start is 0.28"));
  EXPECT_THAT(r.message, HasSubstr("strict_threshold"));
}

TEST(PlanQuality, ATurnTheLongWayRoundIsAtMostHalfATurnOff) {
  // From yaw 0 to π/2 clockwise through −3π/2: opposite the straight turn's heading halfway (at
  // x = 2: −3π/4 against π/4), at the goal's heading where it arrives.
  std::vector<Pose> path;
  for (int k = 0; k <= 4; ++k) path.push_back(poseAt(k, -0.375 * std::numbers::pi * k));
  const auto q = measurePlanQuality(path, {}, {});
  EXPECT_NEAR(q.maxYawExcursion, std::numbers::pi, 1e-9);
  EXPECT_NEAR(q.rotation, 1.5 * std::numbers::pi, 1e-9);
}

}  // namespace
}  // namespace m3plan::planning
