// The virtual-structure baseline (sampler plugin "virtual_structure", the paper's Simulation 3):
// the team's footprint must clear every ground obstacle, so it refuses to carry the panel over
// scene (b)'s low bench, which SCHF crosses.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <numbers>

#include "common/test_planning.hpp"
#include "m3plan/planning/object_motion_planner.hpp"

namespace m3plan::planning {
namespace {

using ::testing::HasSubstr;

/// True when the object's centre passes within the low bench's footprint (scene (b): centre
/// (8, 7.5), 1 m × 2 m, 0.5 m high).
bool crossesTheBench(const std::vector<Pose>& path) {
  for (const auto& p : path) {
    if (std::abs(p.translation().x() - 8.0) < 0.5 && std::abs(p.translation().y() - 7.5) < 1.0) return true;
  }
  return false;
}

TEST(VirtualStructure, RefusesThePoseOverTheLowBenchThatSchfAccepts) {
  const auto& scene = test::shippedPlanningScene("b");
  const auto& team = *scene.problem->team;
  const Pose overBench = makePose(8.0, 7.5, 1.0, 0, 0, std::numbers::pi / 2);
  collision::TeamWorkspace ws(team);
  const auto schf = test::makeSampler("schf");
  const auto virtualStructure = test::builtinPlugins().createSampler("virtual_structure", "");
  EXPECT_EQ(virtualStructure->threshold(), 0.0);
  for (int i = 0; i < team.size(); ++i) {
    AsrQuery query;
    query.robot = i;
    query.objectPose = overBench;
    query.grasp = team.graspInWorld(i, overBench);
    query.seed = 11;
    EXPECT_TRUE(schf->sample(scene, query, ws).nonEmpty) << "robot " << i;
    const auto refused = virtualStructure->sample(scene, query, ws);
    EXPECT_FALSE(refused.nonEmpty);
    EXPECT_THAT(refused.reason, HasSubstr("footprint meets an obstacle"));
  }
  // The same condition holds along every edge: the planner asks for it at every step.
  EXPECT_THAT(virtualStructure->objectPoseRefusal(scene, overBench), HasSubstr("footprint"));
  EXPECT_EQ(virtualStructure->objectPoseRefusal(scene, scene.problem->startObjectPose), "");
  EXPECT_EQ(schf->objectPoseRefusal(scene, overBench), "");
  // Where the footprint is clear, the robots hold the panel from their start places.
  AsrQuery start;
  start.objectPose = scene.problem->startObjectPose;
  start.grasp = team.graspInWorld(0, start.objectPose);
  const auto atStart = virtualStructure->sample(scene, start, ws);
  ASSERT_TRUE(atStart.nonEmpty) << atStart.reason;
  EXPECT_LT((atStart.witness.head<2>() - scene.problem->startConfigurations[0].head<2>()).norm(), 0.05);
}

TEST(VirtualStructure, BypassesWhatSchfCrosses) {
  const auto& scene = test::shippedPlanningScene("b");
  PlanParams params;
  params.timeLimit = 120.0;
  params.threads = 2;
  params.seed = 2;
  const auto schf = ObjectMotionPlanner(scene, test::makeSampler("schf")).plan(params);
  ASSERT_TRUE(schf.solved()) << schf.message;
  const auto rigid = ObjectMotionPlanner(scene, test::builtinPlugins().createSampler("virtual_structure", "")).plan(params);
  ASSERT_TRUE(rigid.solved()) << rigid.message;
  EXPECT_TRUE(rigid.validation.valid);
  EXPECT_FALSE(crossesTheBench(rigid.objectPath));
  EXPECT_GT(rigid.quality.pathLength, schf.quality.pathLength);
}

}  // namespace
}  // namespace m3plan::planning
