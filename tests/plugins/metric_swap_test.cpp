// Swapping the metric plugin changes what the planner does: the same problem, seed and planner
// with μ alone instead of μ·F·B gives different robot configurations.

#include <gtest/gtest.h>

#include <algorithm>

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
  // The plans differ: the object takes another path, or where it is at the same pose in both the
  // robots stand elsewhere. (Not necessarily at the goal: a checked state's witness, which both
  // metrics may accept, is taken where it is one step away.)
  bool samePath = a.objectPath.size() == b.objectPath.size();
  double largest = 0.0;
  for (std::size_t k = 0; k < std::min(a.objectPath.size(), b.objectPath.size()); ++k) {
    if (!a.objectPath[k].isApprox(b.objectPath[k], 1e-9)) {
      samePath = false;
      continue;
    }
    for (std::size_t i = 0; i < a.trajectories.size(); ++i) {
      largest = std::max(largest, (a.trajectories[i].positions[k] - b.trajectories[i].positions[k]).norm());
    }
  }
  EXPECT_TRUE(!samePath || largest > 0.05) << "the same plan with both metrics (largest difference " << largest << ")";
}

}  // namespace
}  // namespace m3plan::planning
