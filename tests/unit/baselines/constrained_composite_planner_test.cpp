// PJ / AT / TB (the paper's fully centralized baselines): each solves a small open problem with a
// path that passes the end-to-end validation; bad requests and impossible goals are statuses.

#include <algorithm>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/test_planning.hpp"
#include "m3plan/baselines/constrained_composite_planner.hpp"
#include "m3plan/plugin_host/planning_setup.hpp"

namespace m3plan::baselines {
namespace {

using ::testing::HasSubstr;
using planning::PlanStatus;

const planning::PlanningScene& openPair() { return test::planningScene(test::testDataPath("open_pair.yaml")); }

ConstrainedCompositePlanner plannerOf(ConstrainedMethod method, const planning::PlanningScene& scene = openPair(),
                                      double goalThreshold = 0.4, int goalSearches = 20) {
  ConstrainedParams params;
  params.method = method;
  params.goalSearches = goalSearches;
  planning::AsrParams asr;
  asr.threshold = goalThreshold;
  return ConstrainedCompositePlanner(scene, test::makeSampler("schf", asr), params);
}

class EveryBaseline : public ::testing::TestWithParam<std::tuple<ConstrainedMethod, const char*>> {};

TEST_P(EveryBaseline, SolvesTheOpenPairWithAValidatedPath) {
  const auto& [method, plannerName] = GetParam();
  planning::PlanParams params;
  params.planner = plannerName;
  params.timeLimit = 120.0;  // generous: a sanitizer build is several times slower
  params.threads = 1;
  params.seed = 3;
  const auto r = plannerOf(method).plan(params);
  ASSERT_EQ(r.status, PlanStatus::ExactSolution) << r.message;
  EXPECT_EQ(r.framework, frameworkName(method));
  EXPECT_TRUE(r.validation.valid) << r.validation.firstFailure;
  const auto& problem = *openPair().problem;
  EXPECT_TRUE(r.objectPath.front().isApprox(problem.startObjectPose, 1e-9));
  EXPECT_TRUE(r.objectPath.back().isApprox(problem.goalObjectPose, 1e-3));
  ASSERT_EQ(r.trajectories.size(), 2u);
  EXPECT_EQ(r.trajectories[0].positions.front(), problem.startConfigurations[0]);
  EXPECT_LE(r.validation.maxPositionResidual, params.closedChainTolerance);
  EXPECT_EQ(r.times.size(), r.objectPath.size());
  EXPECT_GT(r.times.back(), 0.0);
  EXPECT_EQ(r.metrics.size(), r.objectPath.size());
  EXPECT_GT(r.timing.validityChecks, 0);
  EXPECT_GE(r.quality.pathLength, 3.0 - 1e-3);  // the goal is 3 m from the start
}

// A run is repeated by its seed, in the same process (AT and TB sampled from OMPL's process-wide
// sequence before their sampler was seeded), and another seed samples otherwise.
TEST_P(EveryBaseline, TheSameSeedPlansTheSamePath) {
  const auto& [method, plannerName] = GetParam();
  planning::PlanParams params;
  params.planner = plannerName;
  params.timeLimit = 120.0;
  params.threads = 1;
  const auto planWith = [&](std::uint64_t seed) {
    params.seed = seed;
    auto r = plannerOf(method).plan(params);
    EXPECT_EQ(r.status, PlanStatus::ExactSolution) << r.message;
    return r;
  };
  const auto first = planWith(5), again = planWith(5), other = planWith(6);
  EXPECT_EQ(first.timing.validityChecks, again.timing.validityChecks);
  ASSERT_EQ(first.objectPath.size(), again.objectPath.size());
  for (std::size_t k = 0; k < first.objectPath.size(); ++k) {
    EXPECT_TRUE(first.objectPath[k].isApprox(again.objectPath[k], 0.0)) << "waypoint " << k;
  }
  const bool samePath = first.objectPath.size() == other.objectPath.size() &&
                        std::equal(first.objectPath.begin(), first.objectPath.end(), other.objectPath.begin(),
                                   [](const Pose& a, const Pose& b) { return a.isApprox(b, 0.0); });
  EXPECT_FALSE(samePath && first.timing.validityChecks == other.timing.validityChecks);
}

// PJ with RRTConnect cannot reach its projected samples along the manifold (the paper's 0/10);
// EST extends towards states near its tree, which it can.
INSTANTIATE_TEST_SUITE_P(OpenPair, EveryBaseline,
                         ::testing::Values(std::tuple{ConstrainedMethod::Projection, "EST"},
                                           std::tuple{ConstrainedMethod::Atlas, "RRTConnect"},
                                           std::tuple{ConstrainedMethod::TangentBundle, "RRTConnect"}),
                         [](const auto& p) {
                           return std::string(frameworkName(std::get<0>(p.param))) + "_" + std::get<1>(p.param);
                         });

TEST(ConstrainedFrameworks, NamesRoundTripAndOthersAreNotBaselines) {
  for (auto m : {ConstrainedMethod::Projection, ConstrainedMethod::Atlas, ConstrainedMethod::TangentBundle}) {
    EXPECT_EQ(constrainedMethodOf(frameworkName(m)), m);
  }
  EXPECT_FALSE(constrainedMethodOf("schf"));
  EXPECT_FALSE(constrainedMethodOf("PJ"));
  EXPECT_EQ(plugin_host::frameworkSampler("at"), plugin_host::kDefaultSampler);
  EXPECT_THAT(plugin_host::compositeFrameworks(), ::testing::ElementsAre("pj", "at", "tb"));
}

TEST(ConstrainedFrameworks, BadParametersAreRefused) {
  ConstrainedParams bad;
  bad.tolerance = 0.0;
  EXPECT_THAT(bad.validate(), HasSubstr("tolerance"));
  EXPECT_THROW(ConstrainedCompositePlanner(openPair(), test::makeSampler("schf"), bad), std::invalid_argument);
  // The decoupled sampler returns no configurations to make a goal of.
  EXPECT_THROW(ConstrainedCompositePlanner(openPair(), test::makeSampler("decoupled")), std::invalid_argument);
  planning::PlanParams params;
  params.planner = "NoSuchPlanner";
  const auto r = plannerOf(ConstrainedMethod::Atlas).plan(params);
  EXPECT_EQ(r.status, PlanStatus::InvalidParameters);
  EXPECT_THAT(r.message, HasSubstr("NoSuchPlanner"));
}

TEST(ConstrainedFrameworks, AGoalNoTeamCanHoldIsInvalidGoal) {
  planning::PlanParams params;
  params.timeLimit = 10.0;
  // f_RC never exceeds 1: no witness, whatever the samples.
  const auto r = plannerOf(ConstrainedMethod::Projection, openPair(), 1.0, 2).plan(params);
  EXPECT_EQ(r.status, PlanStatus::InvalidGoal);
  EXPECT_THAT(r.message, HasSubstr("no composite configuration found in 2 searches"));
  EXPECT_THAT(r.message, HasSubstr("robot 'r1'"));

  auto problem = std::make_shared<world::Problem>(*openPair().problem);
  problem->goalObjectPose.translation().z() = 2.5;  // above the bounds
  const auto scene = plugin_host::createPlanningScene(test::builtinPlugins(), problem);
  const auto out = plannerOf(ConstrainedMethod::Atlas, scene).plan(params);
  EXPECT_EQ(out.status, PlanStatus::InvalidGoal);
  EXPECT_THAT(out.message, HasSubstr("outside the bounds"));
}

TEST(ConstrainedFrameworks, ACancelledCallReturnsCancelled) {
  planning::PlanParams params;
  params.planner = "RRTConnect";
  params.timeLimit = 60.0;
  params.threads = 2;
  const std::atomic<bool> cancel{true};
  const auto r = plannerOf(ConstrainedMethod::Projection).plan(params, &cancel);
  EXPECT_EQ(r.status, PlanStatus::Cancelled) << r.message;
  EXPECT_LT(r.timing.totalSeconds, 10.0);
}

}  // namespace
}  // namespace m3plan::baselines
