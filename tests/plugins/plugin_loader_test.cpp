// The plugin loader: every built-in loads; a wrong ABI, a library without the entry point and a
// duplicate name are refused with the file and the reason while the rest load; a failing factory
// is an error naming the plugin; a metric that throws, returns NaN or leaves [0, 1] at run time
// is contained (invalid samples, counted in the plan result); one that blocks past the budget
// delays the plan by about one call; instances keep their library.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <iostream>

#include "common/test_planning.hpp"
#include "m3plan/kinematics/forward_kinematics.hpp"
#include "m3plan/planning/base_candidate.hpp"
#include "m3plan/planning/object_motion_planner.hpp"
#include "m3plan/plugin/abi.h"

namespace m3plan::plugin_host {
namespace {

using ::testing::HasSubstr;

const std::filesystem::path kFaultyDir = M3PLAN_FAULTY_PLUGIN_DIR;

const PluginRegistry& builtinAndFaulty() {
  static const PluginRegistry registry = PluginRegistry::load({builtinPluginDirectory(), kFaultyDir});
  return registry;
}

std::string rejectionOf(const PluginRegistry& registry, const std::string& fileStem) {
  for (const auto& r : registry.rejections()) {
    if (r.file.stem() == fileStem) return r.reason;
  }
  return "not rejected";
}

redundancy::MetricContext contextOf(const planning::PlanningScene& s) {
  return {s.problem, s.checker,
          redundancy::NominalFormation::fromConfiguration(*s.problem->team, s.problem->startObjectPose,
                                                          s.problem->startConfigurations)};
}

TEST(PluginLoader, EveryBuiltinLoadsWithItsDescriptor) {
  const auto registry = PluginRegistry::load({builtinPluginDirectory()});
  EXPECT_TRUE(registry.rejections().empty());
  EXPECT_EQ(registry.names(PluginKind::Metric),
            (std::vector<std::string>{"dexterity_clearance", "dexterity_formation_obstacle", "manipulability"}));
  EXPECT_EQ(registry.names(PluginKind::Sampler),
            (std::vector<std::string>{"centralized", "decoupled", "semi_coupled", "virtual_structure"}));
  for (const auto& p : registry.plugins()) {
    EXPECT_EQ(p.version, "1.0.0") << p.name;
    EXPECT_THAT(p.buildId, HasSubstr("m3plan 0.1.0")) << p.name;
    EXPECT_EQ(p.file.parent_path(), builtinPluginDirectory()) << p.name;
    EXPECT_EQ(p.file.extension(), ".so");
  }
}

TEST(PluginLoader, BadLibrariesAreRefusedWithTheReasonAndTheRestLoad) {
  std::vector<std::string> log;
  const auto registry =
      PluginRegistry::load({builtinPluginDirectory(), kFaultyDir}, [&](const std::string& line) { log.push_back(line); });
  // The faulty plugin claims this host's version + 98.
  EXPECT_THAT(rejectionOf(registry, "m3plan_test_wrong_abi"),
              HasSubstr("ABI version " + std::to_string(M3PLAN_PLUGIN_ABI_VERSION + 98) + " (this host needs " +
                        std::to_string(M3PLAN_PLUGIN_ABI_VERSION) + ")"));
  EXPECT_THAT(rejectionOf(registry, "m3plan_test_no_entry"), HasSubstr("no entry point 'm3plan_plugin_entry'"));
  EXPECT_THAT(rejectionOf(registry, "m3plan_test_duplicate_name"),
              HasSubstr("duplicate metric 'manipulability' (already loaded from " +
                        (builtinPluginDirectory() / "m3plan_metric_manipulability.so").string()));
  EXPECT_EQ(registry.rejections().size(), 3u);
  // The good ones around them still load, and the built-in kept its name.
  EXPECT_NE(registry.find(PluginKind::Metric, "misbehaving"), nullptr);
  EXPECT_NE(registry.find(PluginKind::Metric, "failing_factory"), nullptr);
  EXPECT_EQ(registry.find(PluginKind::Metric, "manipulability")->version, "1.0.0");
  // Every rejection is logged with its file.
  int logged = 0;
  for (const auto& line : log) logged += line.starts_with("plugin rejected: " + kFaultyDir.string());
  EXPECT_EQ(logged, 3);
}

TEST(PluginLoader, MissingDirectoriesAndEnvironmentPathsAreHandled) {
  std::vector<std::string> log;
  const auto registry = PluginRegistry::load({"/nonexistent/m3plan"}, [&](const std::string& l) { log.push_back(l); });
  EXPECT_TRUE(registry.plugins().empty());
  ASSERT_EQ(log.size(), 1u);
  EXPECT_THAT(log[0], HasSubstr("/nonexistent/m3plan does not exist"));

  // A directory listed twice is read once (no "duplicate" refusals of its own plugins).
  const auto twice = PluginRegistry::load({builtinPluginDirectory(), builtinPluginDirectory() / "."});
  EXPECT_TRUE(twice.rejections().empty());
  EXPECT_EQ(twice.plugins().size(), 7u);

  ::setenv("M3PLAN_PLUGIN_PATH", ("/a/b::" + kFaultyDir.string()).c_str(), 1);
  const auto dirs = pluginSearchPath({"/from/config"});
  ::unsetenv("M3PLAN_PLUGIN_PATH");
  EXPECT_EQ(dirs, (std::vector<std::filesystem::path>{builtinPluginDirectory(), "/from/config", "/a/b", kFaultyDir}));
}

TEST(PluginLoader, UnknownNamesAndFailingFactoriesAreErrorsNamingThePlugin) {
  const auto& registry = builtinAndFaulty();
  const auto& scene = test::shippedPlanningScene("a");
  try {
    registry.createSampler("rrt_magic");
    FAIL();
  } catch (const PluginError& e) {
    EXPECT_EQ(e.code(), PluginError::Code::UnknownPlugin);
    EXPECT_STREQ(e.what(), "unknown sampler 'rrt_magic' (loaded: centralized, decoupled, semi_coupled, virtual_structure)");
  }
  try {
    registry.createMetric("failing_factory", contextOf(scene));
    FAIL();
  } catch (const PluginError& e) {
    EXPECT_EQ(e.code(), PluginError::Code::FactoryFailed);
    EXPECT_THAT(e.what(), HasSubstr("metric 'failing_factory'"));
    EXPECT_THAT(e.what(), HasSubstr("licence server unreachable (deliberate test failure)"));
  }
  try {
    registry.createSampler("semi_coupled", "threshold: 0.5\nmax_sample: 10");
    FAIL();
  } catch (const PluginError& e) {
    EXPECT_THAT(e.what(), HasSubstr("unknown parameter 'max_sample'"));
  }
}

class MisbehavingMetric : public ::testing::TestWithParam<const char*> {};

TEST_P(MisbehavingMetric, IsAnInvalidSampleNotACrash) {
  const auto& base = test::shippedPlanningScene("a");
  planning::PlanningScene scene = base;
  scene.metric = builtinAndFaulty().createMetric("misbehaving", contextOf(base), std::string("mode: ") + GetParam());
  // One evaluation through the host's safety net.
  const auto& robot = *scene.problem->team->members[0].robot;
  kinematics::KinematicsWorkspace ws(robot);
  kinematics::computeFrames(robot, scene.problem->startConfigurations[0], ws);
  const auto v = planning::safeMetric(scene, 0, scene.problem->startConfigurations[0], scene.problem->startObjectPose, ws);
  EXPECT_FALSE(v.ok);
  // A whole plan: every ASR sample fails, the plan reports it and why, nothing crashes.
  planning::PlanParams params;
  params.timeLimit = 2.0;
  params.threads = 1;
  const auto r = planning::ObjectMotionPlanner(scene, test::makeSampler("schf")).plan(params);
  EXPECT_FALSE(r.solved());
  EXPECT_GT(r.timing.metricFailures, 0);
  EXPECT_THAT(r.message, HasSubstr("metric failures)"));
  EXPECT_THAT(r.message, ::testing::Not(HasSubstr(" 0 metric failures")));
}

INSTANTIATE_TEST_SUITE_P(Modes, MisbehavingMetric, ::testing::Values("throw", "nan", "out_of_range"));

// A metric call that outlasts the plan's budget cannot be preempted (it runs in-process), but the
// planner reads its stop condition between calls: the plan ends one blocked call late, not never.
TEST(PluginFaults, AMetricThatBlocksPastTheBudgetDelaysThePlanByAboutOneCall) {
  const auto& base = test::shippedPlanningScene("a");
  planning::PlanningScene scene = base;
  constexpr double kSleep = 0.4;
  scene.metric = builtinAndFaulty().createMetric("misbehaving", contextOf(base), "{mode: sleep, sleep_s: 0.4}");
  planning::PlanParams params;
  params.timeLimit = 0.2;
  params.threads = 1;
  const auto started = std::chrono::steady_clock::now();
  const auto r = planning::ObjectMotionPlanner(scene, test::makeSampler("schf")).plan(params);
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  std::cout << "blocked-metric plan: " << elapsed << " s, status " << static_cast<int>(r.status) << ": " << r.message << "\n";
  EXPECT_FALSE(r.solved());
  EXPECT_LT(elapsed, params.timeLimit + 4 * kSleep + 2.0);
}

TEST(PluginLoader, InstancesKeepTheirLibraryLoaded) {
  std::shared_ptr<const planning::AsrSampler> sampler;
  {
    const auto registry = PluginRegistry::load({builtinPluginDirectory()});
    sampler = registry.createSampler("semi_coupled", "threshold: 0.3");
  }  // the registry (and its handles) are gone; the instance still holds its library
  EXPECT_EQ(sampler->name(), "semi_coupled");
  EXPECT_DOUBLE_EQ(sampler->threshold(), 0.3);
  const auto& scene = test::shippedPlanningScene("a");
  collision::TeamWorkspace ws(*scene.problem->team);
  const auto r = sampler->sample(
      scene, {0, scene.problem->team->graspInWorld(0, scene.problem->startObjectPose), scene.problem->startObjectPose, 1, {}},
      ws);
  EXPECT_TRUE(r.nonEmpty) << r.reason;
}

}  // namespace
}  // namespace m3plan::plugin_host
