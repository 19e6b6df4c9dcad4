// Swapping the metric plugin changes what the planner does: the same problem, seed and planner
// with μ alone instead of μ·F·B gives different robot configurations.

#include <gtest/gtest.h>

#include "common/test_planning.hpp"
#include "m3plan/planning/object_motion_planner.hpp"

namespace m3plan::planning {
namespace {

PlanResult planWith(const std::string& metric) {
  const auto& registry = test::builtinPlugins();
  const auto problem = test::shippedPlanningScene("a").problem;
  const auto scene = plugin_host::createPlanningScene(registry, problem, {metric, ""});
  PlanParams params;
  params.timeLimit = 30.0;
  params.threads = 1;
  params.seed = 3;
  return ObjectMotionPlanner(scene, test::makeSampler("schf")).plan(params);
}

/// Mean formation factor F the plan reports over every waypoint and robot.
double meanFormation(const PlanResult& r) {
  double sum = 0.0;
  int n = 0;
  for (const auto& perWaypoint : r.metrics) {
    for (const auto& v : perWaypoint) {
      sum += v.formation;
      ++n;
    }
  }
  return n ? sum / n : 0.0;
}

TEST(MetricSwap, ManipulabilityAloneGivesOtherConfigurationsThanTheDefault) {
  const auto a = planWith("dexterity_formation_obstacle");
  const auto b = planWith("manipulability");
  ASSERT_TRUE(a.solved() && a.validation.valid) << a.message;
  ASSERT_TRUE(b.solved() && b.validation.valid) << b.message;
  // μ alone reports no formation factor (1 everywhere); the default does (below 1 somewhere).
  EXPECT_DOUBLE_EQ(meanFormation(b), 1.0);
  EXPECT_LT(meanFormation(a), 0.999);
  // The configurations differ: at the goal (same object pose in both) the bases stand elsewhere.
  double largest = 0.0;
  for (std::size_t i = 0; i < a.trajectories.size(); ++i) {
    const auto& qa = a.trajectories[i].positions.back();
    const auto& qb = b.trajectories[i].positions.back();
    largest = std::max(largest, (qa - qb).norm());
  }
  EXPECT_GT(largest, 0.05) << "the goal configurations are the same with both metrics";
}

}  // namespace
}  // namespace m3plan::planning
