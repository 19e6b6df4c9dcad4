// The bases' ground reachability of the goal: a wall across the hall or a door narrower than
// every base cuts the goal off, and the planner says so without searching; a door the bases fit
// through, and every shipped scene, keep it; the arm's reach bound holds.

#include "m3plan/planning/ground_reachability.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <sstream>

#include "common/temp_dir.hpp"
#include "common/test_planning.hpp"
#include "common/test_robots.hpp"
#include "m3plan/kinematics/forward_kinematics.hpp"
#include "m3plan/kinematics/kinematics_workspace.hpp"
#include "m3plan/planning/object_motion_planner.hpp"

namespace m3plan::planning {
namespace {

using ::testing::HasSubstr;

const double kTolerance = PlanParams{}.closedChainTolerance;

/// tests/data/open_pair.yaml (two UR5-class robots, 0.8 m × 0.6 m bases, carrying a panel from
/// x = 3 to x = 6) with a wall across the hall at x = 4.5, a door of `door` metres in it (none
/// at 0) centred on y = 5.
PlanningScene hallWithWall(const test::TempDir& dir, double door) {
  std::ifstream in(test::testDataPath("open_pair.yaml"));
  std::ostringstream read;
  read << in.rdbuf();
  std::string text = read.str();
  const std::string robots = "../../configs/robots/";
  for (auto at = text.find(robots); at != std::string::npos; at = text.find(robots)) {
    text.replace(at, robots.size(), (test::sourceDir() / "configs" / "robots").string() + "/");
  }
  const double side = 5.0 - 0.5 * door;  // each wall piece's length (y from 0 up, and down from 10)
  std::string walls = "  obstacles:\n";
  walls += "    - box: {center: [4.5, " + std::to_string(0.5 * side) + "], size: [0.3, " + std::to_string(side) + "], height: 2.5}\n";
  walls += "    - box: {center: [4.5, " + std::to_string(10.0 - 0.5 * side) + "], size: [0.3, " + std::to_string(side) + "], height: 2.5}\n";
  text.replace(text.find("  obstacles: []\n"), 16, walls);
  const std::string file = "hall-" + std::to_string(door) + ".yaml";
  dir.write(file, text);
  auto problem = std::make_shared<const world::Problem>(world::loadProblem(dir.path() / file));
  return plugin_host::createPlanningScene(test::builtinPlugins(), problem);
}

TEST(GroundReachability, AWallAcrossTheHallCutsTheGoalOff) {
  const test::TempDir dir("walled-hall");
  const auto scene = hallWithWall(dir, 0.0);
  const std::string why = groundReachabilityRefusal(scene, kTolerance);
  EXPECT_THAT(why, HasSubstr("robot 'r1': its base cannot get from its start to any place its arm could hold"));
  EXPECT_THAT(why, HasSubstr("0.80 m × 0.60 m"));
  // The planner refuses it before any search (it would search until the time limit).
  PlanParams params;
  params.timeLimit = 30.0;
  const auto r = ObjectMotionPlanner(scene, test::makeSampler("schf")).plan(params);
  EXPECT_EQ(r.status, PlanStatus::InvalidGoal);
  EXPECT_THAT(r.message, HasSubstr("goal unreachable: robot 'r1'"));
  EXPECT_EQ(r.timing.validityChecks, 0);
  EXPECT_EQ(r.timing.guidePathsFound, 0);
}

TEST(GroundReachability, AGoalAboveEveryArmsReachIsSaidToBeOutOfReachNotWalledOff) {
  // The hall with a wide door and the goal raised to 2.4 m: no wall cuts it off, no arm
  // reaches that high from any base place, and the refusal says so.
  const test::TempDir dir("high-goal");
  auto problem = std::make_shared<world::Problem>(*hallWithWall(dir, 8.0).problem);  // a door wider than the team
  problem->goalObjectPose.translation().z() = 2.4;
  problem->objectBounds.upper[2] = 2.6;
  const auto scene = plugin_host::createPlanningScene(test::builtinPlugins(), problem);
  const std::string why = groundReachabilityRefusal(scene, kTolerance);
  EXPECT_THAT(why, HasSubstr("robot 'r1': its arm cannot hold its goal grasp at ("));
  EXPECT_THAT(why, HasSubstr("2.40) from any base place"));
}

TEST(GroundReachability, ADoorNarrowerThanEveryBaseCutsTheGoalOff) {
  const test::TempDir dir("narrow-door");
  EXPECT_THAT(groundReachabilityRefusal(hallWithWall(dir, 0.3), kTolerance), HasSubstr("robot 'r1'"));
}

TEST(GroundReachability, ADoorTheBasesFitThroughKeepsTheGoal) {
  // 0.75 m for 0.6 m wide bases: 7.5 cm either side, above min_base_clearance (5 cm).
  const test::TempDir dir("door");
  EXPECT_EQ(groundReachabilityRefusal(hallWithWall(dir, 0.75), kTolerance), "");
}

TEST(GroundReachability, EveryShippedSceneIsReachable) {
  for (const char* name : {"a", "b", "c", "d", "e", "f"}) {
    EXPECT_EQ(groundReachabilityRefusal(test::shippedPlanningScene(name), kTolerance), "") << name;
  }
}

TEST(GroundReachability, NoConfigurationPutsTheTipBeyondTheReachBound) {
  std::mt19937_64 rng(5);
  for (const char* name : {"ur5_omni", "iiwa14_omni"}) {
    const auto robot = test::loadShippedRobot(name);
    const double bound = armReachBound(*robot);
    kinematics::KinematicsWorkspace ws(*robot);
    double furthest = 0.0;
    for (int k = 0; k < 2000; ++k) {
      const JointVector q = test::randomConfiguration(*robot, rng, 1.0, -2.0, 0.7);
      const Pose& tip = kinematics::endEffectorPose(*robot, q, ws);
      furthest = std::max(furthest, (tip.translation().head<2>() - Eigen::Vector2d(1.0, -2.0)).norm());
    }
    EXPECT_LE(furthest, bound) << name;
    EXPECT_GT(furthest, 0.5 * bound) << name;  // a bound, not a wild guess
  }
}

}  // namespace
}  // namespace m3plan::planning
