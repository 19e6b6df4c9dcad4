#pragma once
/// \file
/// \brief The conformance suite every metric (fRC) plugin must pass (Tesseract-style: one
/// scenario header, instantiated for each plugin):
///
/// \code
/// #include "m3plan/plugin/conformance/metric_conformance.hpp"
/// INSTANTIATE_TEST_SUITE_P(MyPlugin, MetricConformance,
///     ::testing::Values(m3plan::plugin::conformance::PluginUnderTest{"my_metric", "", dirs, scene}));
/// \endcode
///
/// Checked: the value and its factors are in [0, 1] and finite, deterministic, the same under
/// concurrent calls, defined on degenerate configurations (singular arm, base on an obstacle,
/// base far outside the map), and never above baseUpperBound.

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <thread>

#include "m3plan/kinematics/forward_kinematics.hpp"
#include "m3plan/plugin/conformance/conformance_scene.hpp"

namespace m3plan::plugin::conformance {

class MetricConformance : public ::testing::TestWithParam<PluginUnderTest> {
 protected:
  void SetUp() override {
    const auto& f = ConformanceFixture::of(GetParam());
    problem_ = f.problem;
    context_ = redundancy::MetricContext{f.problem, f.defaultScene.checker,
                                         redundancy::NominalFormation::fromConfiguration(
                                             *f.problem->team, f.problem->startObjectPose,
                                             f.problem->startConfigurations)};
    metric_ = f.registry.createMetric(GetParam().name, context_, GetParam().config);
  }

  struct Sample {
    int robot;
    JointVector q;
    Pose object;
  };

  /// Random arms, bases jittered around the start placement, object at the start.
  std::vector<Sample> randomSamples(int count, std::uint64_t seed) const {
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> jitter(0.0, 0.5);
    std::vector<Sample> out;
    const auto& team = *problem_->team;
    for (int n = 0; n < count; ++n) {
      const int i = n % team.size();
      const auto& robot = *team.members[static_cast<std::size_t>(i)].robot;
      JointVector q = problem_->startConfigurations[static_cast<std::size_t>(i)];
      robot.randomizeArm(q, rng);
      q.head<3>() += Eigen::Vector3d(jitter(rng), jitter(rng), jitter(rng));
      out.push_back({i, q, problem_->startObjectPose});
    }
    return out;
  }

  redundancy::MetricValue evaluate(const Sample& s) const {
    kinematics::KinematicsWorkspace ws(*problem_->team->members[static_cast<std::size_t>(s.robot)].robot);
    kinematics::computeFrames(*problem_->team->members[static_cast<std::size_t>(s.robot)].robot, s.q, ws);
    return metric_->evaluate({s.robot, s.q, ws, s.object});
  }

  static void expectWellFormed(const redundancy::MetricValue& v, const char* what, int robot) {
    EXPECT_TRUE(v.ok) << what << ", robot " << robot;
    for (const double x : {v.value, v.dexterity, v.formation, v.clearance}) {
      EXPECT_TRUE(std::isfinite(x)) << what << ", robot " << robot;
      EXPECT_GE(x, 0.0) << what << ", robot " << robot;
      EXPECT_LE(x, 1.0) << what << ", robot " << robot;
    }
  }

  std::shared_ptr<const world::Problem> problem_;
  redundancy::MetricContext context_;
  std::shared_ptr<const redundancy::RedundancyMetric> metric_;
};

TEST_P(MetricConformance, NameIsThePluginName) { EXPECT_EQ(metric_->name(), GetParam().name); }

TEST_P(MetricConformance, ValuesAreInRangeDeterministicAndBelowTheBaseBound) {
  for (const auto& s : randomSamples(300, 11)) {
    const auto a = evaluate(s), b = evaluate(s);
    expectWellFormed(a, "random configuration", s.robot);
    EXPECT_EQ(a.value, b.value);
    EXPECT_EQ(a.dexterity, b.dexterity);
    // Whatever the bar, a metric may stop refining early but never go below the true value.
    for (const double bar : {0.0, 0.4, 0.9}) {
      const double bound = metric_->baseUpperBound({s.robot, s.q.head<3>(), s.object, bar});
      EXPECT_GE(bound + 1e-12, a.value) << "baseUpperBound underestimates for robot " << s.robot << " (bar " << bar
                                        << ")";
    }
  }
}

TEST_P(MetricConformance, ConcurrentCallsAgreeWithSerialOnes) {
  const auto samples = randomSamples(120, 12);
  std::vector<double> serial;
  for (const auto& s : samples) serial.push_back(evaluate(s).value);
  std::vector<std::vector<double>> parallel(8);
  std::vector<std::thread> threads;
  for (std::size_t t = 0; t < parallel.size(); ++t) {
    threads.emplace_back([&, t] {
      for (const auto& s : samples) parallel[t].push_back(evaluate(s).value);
    });
  }
  for (auto& th : threads) th.join();
  for (const auto& values : parallel) EXPECT_EQ(values, serial);
}

TEST_P(MetricConformance, DegenerateConfigurationsGiveNoNaN) {
  const auto& team = *problem_->team;
  for (int i = 0; i < team.size(); ++i) {
    const auto& robot = *team.members[static_cast<std::size_t>(i)].robot;
    JointVector singular = problem_->startConfigurations[static_cast<std::size_t>(i)];
    singular.tail(robot.armDof()).setZero();  // stretched or folded: the Jacobian loses rank
    expectWellFormed(evaluate({i, singular, problem_->startObjectPose}), "singular arm", i);
    // Base on an obstacle: the first occupied ground cell of the map.
    JointVector onObstacle = problem_->startConfigurations[static_cast<std::size_t>(i)];
    const auto& env = *problem_->environment;
    bool found = false;
    for (double x = env.workspace().min().x(); x < env.workspace().max().x() && !found; x += 0.25) {
      for (double y = env.workspace().min().y(); y < env.workspace().max().y() && !found; y += 0.25) {
        if (env.isOccupied(Eigen::Vector3d(x, y, 0.1))) {
          onObstacle.head<2>() << x, y;
          found = true;
        }
      }
    }
    EXPECT_TRUE(found) << "the conformance scene needs an obstacle on the ground";
    expectWellFormed(evaluate({i, onObstacle, problem_->startObjectPose}), "base on an obstacle", i);
    JointVector faraway = problem_->startConfigurations[static_cast<std::size_t>(i)];
    faraway.head<2>() << 1.0e4, -1.0e4;
    expectWellFormed(evaluate({i, faraway, problem_->startObjectPose}), "base outside the map", i);
  }
}

}  // namespace m3plan::plugin::conformance
