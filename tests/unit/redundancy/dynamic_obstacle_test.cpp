// Dynamic obstacles in the decentralized layer: the footprint distance, link contact, and the
// resolver keeping a robot clear of a pedestrian while B counts it.

#include <gtest/gtest.h>

#include "common/test_planning.hpp"
#include "m3plan/collision/dynamic_obstacle.hpp"
#include "m3plan/kinematics/forward_kinematics.hpp"
#include "m3plan/redundancy/redundancy_resolver.hpp"

namespace m3plan::redundancy {
namespace {

using collision::DynamicObstacle;

TEST(DynamicObstacle, FootprintDistanceIsMeasuredFromTheRotatedRectangle) {
  const auto& robot = *test::shippedPlanningScene("b").problem->team->members[0].robot;
  const double halfLength = 0.5 * robot.footprintLength(), halfWidth = 0.5 * robot.footprintWidth();
  const Eigen::Vector3d base(2.0, 3.0, 0.0);
  // In front along the base's x, beside along y, diagonal off a corner, over the footprint.
  EXPECT_NEAR(collision::footprintDistance(robot, base, {{2.0 + halfLength + 1.0, 3.0, 0.5}, 0.3}), 0.7, 1e-12);
  EXPECT_NEAR(collision::footprintDistance(robot, base, {{2.0, 3.0 + halfWidth + 0.5, 0.5}, 0.0}), 0.5, 1e-12);
  EXPECT_NEAR(collision::footprintDistance(robot, base, {{2.0 + halfLength + 0.3, 3.0 + halfWidth + 0.4, 1.0}, 0.0}), 0.5,
              1e-12);
  EXPECT_LT(collision::footprintDistance(robot, base, {{2.0, 3.0, 0.5}, 0.3}), 0.0);
  // Turned by 90°: the length now runs along the world's y.
  const Eigen::Vector3d turned(2.0, 3.0, M_PI / 2);
  EXPECT_NEAR(collision::footprintDistance(robot, turned, {{2.0, 3.0 + halfLength + 1.0, 0.0}, 0.0}), 1.0, 1e-9);
  const std::vector<DynamicObstacle> two{{{10, 10, 0}, 0.0}, {{2.0 + halfLength + 0.2, 3.0, 0}, 0.0}};
  EXPECT_NEAR(collision::footprintDistance(robot, base, two), 0.2, 1e-12);
  EXPECT_TRUE(std::isinf(collision::footprintDistance(robot, base, std::span<const DynamicObstacle>{})));
}

TEST(DynamicObstacle, ASphereOnALinkIsAContact) {
  const auto& s = test::shippedPlanningScene("b");
  const auto& robot = *s.problem->team->members[0].robot;
  const JointVector& q = s.problem->startConfigurations[0];
  kinematics::KinematicsWorkspace ws(robot);
  const auto& links = kinematics::computeLinkPoses(robot, q, ws);
  const Eigen::Vector3d tip = kinematics::endEffectorPose(robot, q, ws).translation();
  EXPECT_TRUE(s.checker->robotSphereContact(0, links, tip, 0.05));
  EXPECT_TRUE(s.checker->robotSphereContact(0, links, Eigen::Vector3d(q[0], q[1], 0.2), 0.0));  // a point in the base
  EXPECT_FALSE(s.checker->robotSphereContact(0, links, Eigen::Vector3d(q[0] + 5, q[1] + 5, 0.5), 0.3));
}

TEST(DynamicObstacle, TheResolverStepsAwayAndCountsItInB) {
  const auto& s = test::shippedPlanningScene("b");
  collision::TeamWorkspace ws(*s.problem->team);
  const Pose object = s.problem->startObjectPose;
  const JointVector& q0 = s.problem->startConfigurations[0];
  ResolverParams params;
  params.maxEvaluations = 80;
  params.optimizeOnlyWhenDegraded = false;
  const auto free = resolveRedundancy(s, 0, q0, object, object, params, ws);
  ASSERT_TRUE(free.ok) << free.reason;
  // A pedestrian 0.4 m behind the base's footprint (the arm reaches forwards).
  const auto& robot = *s.problem->team->members[0].robot;
  const double c = std::cos(q0[2]), sn = std::sin(q0[2]);
  const double behind = 0.5 * robot.footprintLength() + 0.4 + 0.3;
  const std::vector<DynamicObstacle> pedestrian{{{q0[0] - c * behind, q0[1] - sn * behind, 0.9}, 0.3}};
  const double before = collision::footprintDistance(robot, q0.head<3>(), pedestrian);
  ASSERT_NEAR(before, 0.4, 1e-9);
  const auto crowded = resolveRedundancy(s, 0, q0, object, object, params, ws, pedestrian);
  ASSERT_TRUE(crowded.ok) << crowded.reason;
  EXPECT_LT(crowded.metric.clearance, free.metric.clearance);
  EXPECT_LT(crowded.metric.value, free.metric.value);
  // The optimum moved the base away (B grows with the distance), keeping the grasp.
  EXPECT_GT(collision::footprintDistance(robot, crowded.q.head<3>(), pedestrian), before);
  kinematics::KinematicsWorkspace kws(robot);
  const Pose tip = kinematics::endEffectorPose(robot, crowded.q, kws);
  EXPECT_LT(poseError(s.problem->team->graspInWorld(0, object), tip).norm(), 1e-3);
  // The reported factor is what the distance gives: B = B_static · clamp(d / 1 m, 0, 1).
  const double d = collision::footprintDistance(robot, crowded.q.head<3>(), pedestrian);
  const auto staticAt = resolveRedundancy(s, 0, crowded.q, object, object, [] {
    ResolverParams p;
    p.maxEvaluations = 0;
    return p;
  }(), ws);
  ASSERT_TRUE(staticAt.ok);
  EXPECT_NEAR(crowded.metric.clearance, staticAt.metric.clearance * std::clamp(d / params.dynamicSafeDistance, 0.0, 1.0),
              1e-9);
}

TEST(DynamicObstacle, AnObstacleOnTheArmLeavesNoConfiguration) {
  const auto& s = test::shippedPlanningScene("b");
  collision::TeamWorkspace ws(*s.problem->team);
  const Pose object = s.problem->startObjectPose;
  const JointVector& q0 = s.problem->startConfigurations[0];
  const auto& robot = *s.problem->team->members[0].robot;
  kinematics::KinematicsWorkspace kws(robot);
  kinematics::computeFrames(robot, q0, kws);
  // A large sphere around the elbow: no configuration near q0 holds the grasp clear of it.
  const std::vector<DynamicObstacle> onTheArm{{kws.framePosition[3], 0.4}};
  ResolverParams params;
  ASSERT_TRUE(resolveRedundancy(s, 0, q0, object, object, params, ws).ok);
  const auto r = resolveRedundancy(s, 0, q0, object, object, params, ws, onTheArm);
  EXPECT_FALSE(r.ok);
  // Every attempt that held the grasp within a step hit the sphere: that is what is reported, not
  // the last attempt's own reason.
  EXPECT_EQ(r.reason, "collision with a dynamic obstacle");
}

}  // namespace
}  // namespace m3plan::redundancy
