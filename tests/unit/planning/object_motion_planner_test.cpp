// End-to-end planning: every listed planner on scenes (a) and (b), the decoupled framework
// failing where SCHF succeeds, thres = 1 failing, bad requests, and what a result carries.

#include <gmock/gmock.h>
#include <cmath>
#include <gtest/gtest.h>

#include "common/test_planning.hpp"
#include "m3plan/planning/object_motion_planner.hpp"

namespace m3plan::planning {
namespace {

using ::testing::HasSubstr;

PlanResult planOn(const PlanningScene& scene, const std::string& framework, PlanParams params, double threshold = 0.4) {
  AsrParams asr;
  asr.threshold = threshold;
  return ObjectMotionPlanner(scene, test::makeSampler(framework, asr)).plan(params);
}

/// Two plans of one request: the same search (validity checks) and the same object path, pose for pose.
void expectTheSamePlan(const PlanResult& a, const PlanResult& b) {
  EXPECT_EQ(a.timing.validityChecks, b.timing.validityChecks);
  ASSERT_EQ(a.objectPath.size(), b.objectPath.size());
  for (std::size_t k = 0; k < a.objectPath.size(); ++k) EXPECT_TRUE(a.objectPath[k].isApprox(b.objectPath[k], 0.0)) << "pose " << k;
}

class EveryListedPlanner : public ::testing::TestWithParam<std::tuple<const char*, const char*>> {};

TEST_P(EveryListedPlanner, SolvesWithGenerousTime) {
  const auto& [sceneName, planner] = GetParam();
  PlanParams params;
  params.planner = planner;
  params.timeLimit = 240.0;  // generous: EST took 30–40 s here before its near samples followed the guide (1–3 s now); a sanitizer build is several times slower
  params.threads = 2;
  const auto r = planOn(test::shippedPlanningScene(sceneName), "schf", params);
  ASSERT_EQ(r.status, PlanStatus::ExactSolution) << r.message;
  EXPECT_TRUE(r.validation.valid) << r.validation.firstFailure;
  EXPECT_TRUE(r.objectPath.front().isApprox(test::shippedPlanningScene(sceneName).problem->startObjectPose, 1e-9));
  EXPECT_TRUE(r.objectPath.back().isApprox(test::shippedPlanningScene(sceneName).problem->goalObjectPose, 1e-6));
}

INSTANTIATE_TEST_SUITE_P(ScenesAB, EveryListedPlanner,
                         ::testing::Combine(::testing::Values("a", "b"),
                                            ::testing::Values("RRT", "RRTConnect", "BKPIECE1", "EST", "STRIDE", "PRM")),
                         [](const auto& p) { return std::string(std::get<0>(p.param)) + "_" + std::get<1>(p.param); });

TEST(Planner, FourRobotsRacingOnTwoThreadsPlanAValidPath) {
  // Two racers, one finishing at a time; its crew follows two of the four robots in the edge
  // checks and times the path beside the validation (also run under ThreadSanitizer).
  const auto& scene = test::shippedPlanningScene("e");
  PlanParams params;
  params.threads = 2;
  params.timeLimit = 120.0;  // generous for a sanitizer build
  const auto r = planOn(scene, "schf", params);
  ASSERT_EQ(r.status, PlanStatus::ExactSolution) << r.message;
  EXPECT_TRUE(r.validation.valid) << r.validation.firstFailure;
  ASSERT_EQ(r.times.size(), r.objectPath.size());
  EXPECT_GT(r.times.back(), 0.0);
}

TEST(Planner, ResultCarriesTrajectoriesMetricsValidationAndTiming) {
  const auto& scene = test::shippedPlanningScene("a");
  PlanParams params;
  params.threads = 1;
  const auto r = planOn(scene, "schf", params);
  ASSERT_TRUE(r.solved()) << r.message;
  const auto n = r.objectPath.size();
  ASSERT_EQ(r.trajectories.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    const auto& robot = *scene.problem->team->members[i].robot;
    EXPECT_EQ(r.trajectories[i].robot, scene.problem->team->members[i].name);
    EXPECT_EQ(r.trajectories[i].jointNames, robot.coordinateNames());
    ASSERT_EQ(r.trajectories[i].positions.size(), n);
    EXPECT_EQ(r.trajectories[i].positions.front(), scene.problem->startConfigurations[i]);
  }
  ASSERT_EQ(r.times.size(), n);
  EXPECT_DOUBLE_EQ(r.times.front(), 0.0);
  for (std::size_t k = 1; k < n; ++k) EXPECT_GT(r.times[k], r.times[k - 1]);
  ASSERT_EQ(r.metrics.size(), n);
  for (const auto& waypoint : r.metrics) {
    for (const auto& m : waypoint) {
      EXPECT_NEAR(m.value, m.dexterity * m.formation * m.clearance, 1e-12);
      EXPECT_GE(m.value, r.quality.teamMetric.min - 1e-12);
    }
  }
  EXPECT_TRUE(r.validation.valid);
  EXPECT_EQ(r.validation.checks.size(), 6u);
  EXPECT_LE(r.validation.maxPositionResidual, params.closedChainTolerance);
  EXPECT_EQ(r.validation.limitViolations, 0);
  EXPECT_EQ(r.validation.collisions, 0);
  EXPECT_LE(r.validation.maxJointStep, params.resolver.tracking.maxJointStep + 1e-9);
  EXPECT_GT(r.validation.minBaseClearance, 0.0);
  EXPECT_GT(r.timing.centralizedSeconds, 0.0);
  EXPECT_GT(r.timing.decentralizedSeconds, 0.0);
  EXPECT_GT(r.timing.validityChecks, 0);
  EXPECT_GT(r.timing.asrSamples, 0);
  EXPECT_GT(r.timing.ikCalls, 0);
  EXPECT_GT(r.quality.pathLength, 15.0);  // from x = 3 to x = 22
}

TEST(Planner, CorridorGuidanceIsReportedAndCanBeSwitchedOff) {
  const auto& scene = test::shippedPlanningScene("a");
  PlanParams params;
  params.threads = 1;
  const auto guided = planOn(scene, "schf", params);
  ASSERT_TRUE(guided.solved()) << guided.message;
  EXPECT_EQ(guided.timing.guidePathsFound, 1);
  EXPECT_GT(guided.timing.guideSeconds, 0.0);
  params.guideBias = 0.0;
  const auto unguided = planOn(scene, "schf", params);
  ASSERT_TRUE(unguided.solved()) << unguided.message;
  EXPECT_EQ(unguided.timing.guidePathsFound, 0);
  EXPECT_EQ(unguided.timing.guideSeconds, 0.0);
  // The decoupled framework checks no robot: nothing to guide, as in the paper's Table IV.
  params.guideBias = 0.5;
  const auto decoupled = planOn(scene, "decoupled", params);
  EXPECT_EQ(decoupled.timing.guidePathsFound, 0);
}

TEST(Planner, AStuckSearchGetsNewGuidesAndStaysReproducible) {
  const auto& scene = test::shippedPlanningScene("b");
  PlanParams params;
  params.threads = 1;
  params.guideRefreshChecks = 50;  // (b) needs a few hundred checks
  const auto a = planOn(scene, "schf", params);
  ASSERT_TRUE(a.solved()) << a.message;
  EXPECT_GE(a.timing.guidePathsFound, 2);
  const auto b = planOn(scene, "schf", params);
  ASSERT_TRUE(b.solved()) << b.message;
  EXPECT_EQ(a.timing.guidePathsFound, b.timing.guidePathsFound);
  expectTheSamePlan(a, b);
}

TEST(Planner, AStrideRunIsReproducibleForItsSeed) {
  // STRIDE grows from states it finds by walking its GNAT, whose pivots were drawn from OMPL's
  // process-wide seed sequence: a second run with the same seed went another way.
  const auto& scene = test::shippedPlanningScene("a");
  PlanParams params;
  params.threads = 1;
  params.planner = "STRIDE";
  params.seed = 3;
  const auto a = planOn(scene, "schf", params);
  ASSERT_TRUE(a.solved()) << a.message;
  const auto b = planOn(scene, "schf", params);
  ASSERT_TRUE(b.solved()) << b.message;
  expectTheSamePlan(a, b);
}

TEST(Planner, AnAnytimeSearchGoesOnAfterAGuideRefresh) {
  // OMPL's RRT* latches the termination condition it returns with (terminate()): a search that
  // got a new guide before its first path, planning on with the same condition, returned at once
  // ever after and spun until the time limit.
  const auto& scene = test::shippedPlanningScene("b");
  PlanParams params;
  params.threads = 1;
  params.planner = "RRTstar";
  params.optimizeTime = 0.2;
  params.guideRefreshChecks = 50;  // a refresh before RRT*'s first path (hundreds of checks)
  params.timeLimit = 60.0;         // generous for a sanitizer build
  const auto r = planOn(scene, "schf", params);
  ASSERT_EQ(r.status, PlanStatus::ExactSolution) << r.message;
  EXPECT_GE(r.timing.guidePathsFound, 2);
  EXPECT_TRUE(r.validation.valid) << r.validation.firstFailure;
}

TEST(Planner, BadGuideParametersAreInvalid) {
  PlanParams params;
  params.guideBias = 1.5;
  EXPECT_THAT(params.validate(), HasSubstr("guide_bias"));
  params = {};
  params.guideSpread = 0.0;
  EXPECT_THAT(params.validate(), HasSubstr("guide_spread"));
  params = {};
  params.guideRotationSpread = -1.0;
  EXPECT_THAT(params.validate(), HasSubstr("guide_rotation_spread"));
  params = {};
  params.guideCandidates = 0;
  EXPECT_THAT(params.validate(), HasSubstr("guide_candidates"));
  params = {};
  params.guideCentringSmoothing = -1;
  EXPECT_THAT(params.validate(), HasSubstr("guide_centring_smoothing"));
  params = {};
  params.guideCentringYawStep = std::nan("");
  EXPECT_THAT(params.validate(), HasSubstr("guide_centring_yaw_step"));
  params = {};
  params.guideTime = std::nan("");
  EXPECT_THAT(params.validate(), HasSubstr("guide_time"));
  params.guideTime = 0.0;  // no time for a guide: plan unguided
  EXPECT_EQ(params.validate(), "");
  params.guideRefreshChecks = -1;
  EXPECT_THAT(params.validate(), HasSubstr("guide_refresh_checks"));
}

TEST(Planner, SameSeedSameResultOnOneThread) {
  const auto& scene = test::shippedPlanningScene("b");
  PlanParams params;
  params.threads = 1;
  params.seed = 42;
  const auto a = planOn(scene, "schf", params);
  const auto b = planOn(scene, "schf", params);
  ASSERT_TRUE(a.solved() && b.solved());
  ASSERT_EQ(a.objectPath.size(), b.objectPath.size());
  for (std::size_t k = 0; k < a.objectPath.size(); ++k) EXPECT_TRUE(a.objectPath[k].isApprox(b.objectPath[k], 0.0));
  EXPECT_EQ(a.trajectories[0].positions.back(), b.trajectories[0].positions.back());
}

TEST(Planner, DecoupledFailsWhereSchfSucceeds) {
  const auto& scene = test::planningScene(test::testDataPath("decoupled_trap.yaml"));
  PlanParams params;
  params.timeLimit = 60.0;
  const auto schf = planOn(scene, "schf", params);
  EXPECT_EQ(schf.status, PlanStatus::ExactSolution) << schf.message;
  params.timeLimit = 5.0;
  const auto decoupled = planOn(scene, "decoupled", params);
  EXPECT_EQ(decoupled.status, PlanStatus::NotFollowable) << decoupled.message;
  EXPECT_GT(decoupled.timing.objectPathsFound, 0);  // the object alone could always move
  EXPECT_THAT(decoupled.message, HasSubstr("cannot follow the object"));
}

TEST(Planner, TheSingleAttemptDecoupledFrameworkStopsAfterItsOnlyObjectPath) {
  const auto& scene = test::planningScene(test::testDataPath("decoupled_trap.yaml"));
  PlanParams params;
  params.timeLimit = 30.0;
  params.threads = 2;
  params.maxObjectPaths = 1;  // the paper's decoupled framework (Table IV)
  const auto r = planOn(scene, "decoupled", params);
  EXPECT_EQ(r.status, PlanStatus::NotFollowable) << r.message;
  EXPECT_EQ(r.timing.objectPathsFound, 1);
  EXPECT_THAT(r.message, HasSubstr("max_object_paths 1 reached"));
  EXPECT_LT(r.timing.totalSeconds, 15.0);  // it does not plan again until the time limit
  params.maxObjectPaths = -1;
  EXPECT_EQ(planOn(scene, "decoupled", params).status, PlanStatus::InvalidParameters);
}

TEST(Planner, ThresholdOneFailsAsThePaperSays) {
  PlanParams params;
  params.timeLimit = 5.0;
  const auto r = planOn(test::shippedPlanningScene("a"), "schf", params, 1.0);
  EXPECT_EQ(r.status, PlanStatus::InvalidGoal);
  EXPECT_THAT(r.message, HasSubstr("no configuration above the metric threshold"));
  EXPECT_THAT(r.message, HasSubstr("(5 searches)"));  // not one unlucky search
}

TEST(Planner, AnAsymptoticallyOptimalPlannerSearchesForTheOptimizeTime) {
  const auto& scene = test::shippedPlanningScene("a");
  for (const char* planner : {"RRTstar", "BITstar"}) {
    PlanParams params;
    params.planner = planner;
    params.threads = 1;
    params.timeLimit = 60.0;
    params.optimizeTime = 1.0;
    const auto r = planOn(scene, "schf", params);
    ASSERT_TRUE(r.solved()) << planner << ": " << r.message;
    EXPECT_TRUE(r.validation.valid) << r.validation.firstFailure;
    // It went on after its first solution (found in well under a second on this scene) ...
    EXPECT_GE(r.timing.centralizedSeconds, 0.95) << planner;
    // ... and stopped once the time was up, not at the time limit.
    EXPECT_LT(r.timing.totalSeconds, 30.0) << planner;
  }
}

TEST(Planner, UnknownPlannerIsAnInvalidParameterListingTheValidOnes) {
  PlanParams params;
  params.planner = "RRTSharpest";
  const auto r = planOn(test::shippedPlanningScene("a"), "schf", params);
  EXPECT_EQ(r.status, PlanStatus::InvalidParameters);
  EXPECT_THAT(r.message, HasSubstr("unknown planner 'RRTSharpest' (available: "));
  EXPECT_THAT(r.message, HasSubstr("RRTConnect"));
  EXPECT_GE(availablePlanners().size(), 6u);
}

TEST(Planner, InvalidStartNamesTheRobot) {
  auto problem = std::make_shared<world::Problem>(*test::shippedPlanningScene("a").problem);
  problem->startConfigurations[1][kBaseDof] += 0.3;
  const PlanningScene scene{problem, test::shippedPlanningScene("a").checker, test::shippedPlanningScene("a").metric};
  const auto r = planOn(scene, "schf", PlanParams{});
  EXPECT_EQ(r.status, PlanStatus::InvalidStart);
  EXPECT_THAT(r.message, HasSubstr("robot 'r2' (ur5_omni): closed chain broken"));
}

TEST(Planner, CancelStopsThePlanner) {
  const auto& scene = test::shippedPlanningScene("c");
  std::atomic<bool> cancel{true};
  PlanParams params;
  params.timeLimit = 60.0;
  const auto r = ObjectMotionPlanner(scene, test::makeSampler("schf")).plan(params, &cancel);
  EXPECT_EQ(r.status, PlanStatus::Cancelled);
  EXPECT_LT(r.timing.totalSeconds, 5.0);
}

TEST(PathValidation, CatchesACorruptedPath) {
  const auto& scene = test::shippedPlanningScene("a");
  PlanParams params;
  params.threads = 1;
  const auto r = planOn(scene, "schf", params);
  ASSERT_TRUE(r.solved()) << r.message;
  std::vector<std::vector<JointVector>> configurations(r.objectPath.size());
  for (std::size_t k = 0; k < r.objectPath.size(); ++k) {
    for (const auto& t : r.trajectories) configurations[k].push_back(t.positions[k]);
  }
  ASSERT_TRUE(validateCompositePath(scene, r.objectPath, configurations, 0.005, params.resolver.tracking).valid);

  auto broken = configurations;
  const std::size_t k = broken.size() / 2;
  broken[k][0][kBaseDof + 1] += 0.5;  // one arm joint of robot r1 at one waypoint
  const auto v = validateCompositePath(scene, r.objectPath, broken, 0.005, params.resolver.tracking);
  EXPECT_FALSE(v.valid);
  EXPECT_GT(v.maxPositionResidual, 0.005);
  EXPECT_GT(v.maxJointStep, params.resolver.tracking.maxJointStep);
  EXPECT_THAT(v.firstFailure, HasSubstr("waypoint " + std::to_string(k)));
  EXPECT_THAT(v.firstFailure, HasSubstr("robot 'r1'"));

  auto outOfLimits = configurations;
  outOfLimits[k][1][kBaseDof + 2] = 10.0;  // past the UR5 elbow limit
  const auto w = validateCompositePath(scene, r.objectPath, outOfLimits, 0.005, params.resolver.tracking);
  EXPECT_GE(w.limitViolations, 1);

  // On threads: the same report, the same first failure (the earliest waypoint's, not the first
  // thread's), whatever the split.
  auto twice = outOfLimits;
  twice[3 * k / 2][0][kBaseDof + 1] += 0.5;  // a later failure, on the second thread's half
  const auto one = validateCompositePath(scene, r.objectPath, twice, 0.005, params.resolver.tracking, 1);
  for (const int threads : {2, 3}) {
    const auto split = validateCompositePath(scene, r.objectPath, twice, 0.005, params.resolver.tracking, threads);
    EXPECT_EQ(split.firstFailure, one.firstFailure) << threads << " threads";
    EXPECT_EQ(split.limitViolations, one.limitViolations);
    EXPECT_EQ(split.collisions, one.collisions);
    EXPECT_EQ(split.maxPositionResidual, one.maxPositionResidual);
    EXPECT_EQ(split.minBaseClearance, one.minBaseClearance);
    EXPECT_EQ(split.maxJointStep, one.maxJointStep);
    ASSERT_EQ(split.checks.size(), one.checks.size());
    for (std::size_t c = 0; c < one.checks.size(); ++c) {
      EXPECT_EQ(split.checks[c].passed, one.checks[c].passed) << one.checks[c].name;
      EXPECT_EQ(split.checks[c].detail, one.checks[c].detail) << one.checks[c].name;
    }
  }
  EXPECT_THAT(one.firstFailure, HasSubstr("waypoint " + std::to_string(k)));
}

}  // namespace
}  // namespace m3plan::planning
