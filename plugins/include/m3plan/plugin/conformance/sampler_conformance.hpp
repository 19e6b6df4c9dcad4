#pragma once
/// \file
/// \brief The conformance suite every sampler (fCC) plugin must pass:
///
/// \code
/// #include "m3plan/plugin/conformance/sampler_conformance.hpp"
/// INSTANTIATE_TEST_SUITE_P(MyPlugin, SamplerConformance,
///     ::testing::Values(m3plan::plugin::conformance::PluginUnderTest{"my_sampler", "", dirs, scene}));
/// \endcode
///
/// Checked on the problem's start (default metric): a robot-checking sampler finds a witness for
/// every robot that satisfies the closed chain (≤ 0.005 m / rad), respects the joint limits, is
/// collision-free and beats the sampler's threshold; results are deterministic for a seed and the
/// same under concurrent calls; an object pose inside an obstacle gives an empty region with a
/// reason (or, for a sampler that does not check robots, no witness).

#include <gtest/gtest.h>

#include <thread>

#include "m3plan/kinematics/forward_kinematics.hpp"
#include "m3plan/plugin/conformance/conformance_scene.hpp"
#include "m3plan/redundancy/grasp_tracking.hpp"

namespace m3plan::plugin::conformance {

class SamplerConformance : public ::testing::TestWithParam<PluginUnderTest> {
 protected:
  void SetUp() override {
    const auto& f = ConformanceFixture::of(GetParam());
    scene_ = &f.defaultScene;
    sampler_ = f.registry.createSampler(GetParam().name, GetParam().config);
  }

  planning::AsrQuery queryFor(int robot, const Pose& object, std::uint64_t seed) const {
    return {robot, scene_->problem->team->graspInWorld(robot, object), object, seed, {}};
  }

  const planning::PlanningScene* scene_ = nullptr;
  std::shared_ptr<const planning::AsrSampler> sampler_;
};

TEST_P(SamplerConformance, NameIsThePluginName) { EXPECT_EQ(sampler_->name(), GetParam().name); }

TEST_P(SamplerConformance, WitnessesCloseTheChainAndAreCollisionFree) {
  const auto& problem = *scene_->problem;
  collision::TeamWorkspace ws(*problem.team);
  for (int i = 0; i < problem.team->size(); ++i) {
    const auto r = sampler_->sample(*scene_, queryFor(i, problem.startObjectPose, 3), ws);
    ASSERT_TRUE(r.nonEmpty) << "robot " << i << ": " << r.reason;
    if (!sampler_->checksRobots()) continue;
    const auto& model = *problem.team->members[static_cast<std::size_t>(i)].robot;
    ASSERT_EQ(r.witness.size(), model.dof());
    EXPECT_TRUE(model.withinLimits(r.witness));
    collision::TeamWorkspace check(*problem.team);
    const Pose tip = kinematics::endEffectorPose(model, r.witness, check.robots[static_cast<std::size_t>(i)]);
    const Vector6 e = poseError(problem.team->graspInWorld(i, problem.startObjectPose), tip);
    EXPECT_LE(e.head<3>().norm(), 0.005) << "robot " << i;
    EXPECT_LE(e.tail<3>().norm(), 0.005) << "robot " << i;
    EXPECT_TRUE(redundancy::robotFree(*scene_, i, r.witness, problem.startObjectPose, check)) << "robot " << i;
    EXPECT_GT(r.metric.value, sampler_->threshold()) << "robot " << i;
  }
}

TEST_P(SamplerConformance, DeterministicForASeedAndUnderConcurrentCalls) {
  const auto& problem = *scene_->problem;
  Pose moved = problem.startObjectPose;
  moved.translation() += Eigen::Vector3d(0.4, 0.3, 0.05);
  auto run = [&] {
    collision::TeamWorkspace ws(*problem.team);
    std::vector<planning::AsrResult> out;
    for (int i = 0; i < problem.team->size(); ++i) out.push_back(sampler_->sample(*scene_, queryFor(i, moved, 17), ws));
    return out;
  };
  const auto serial = run();
  std::vector<std::vector<planning::AsrResult>> parallel(4);
  std::vector<std::thread> threads;
  for (std::size_t t = 0; t < parallel.size(); ++t) threads.emplace_back([&, t] { parallel[t] = run(); });
  for (auto& th : threads) th.join();
  for (const auto& results : parallel) {
    for (std::size_t i = 0; i < serial.size(); ++i) {
      EXPECT_EQ(results[i].nonEmpty, serial[i].nonEmpty);
      EXPECT_EQ(results[i].samples, serial[i].samples);
      EXPECT_TRUE(results[i].witness.isApprox(serial[i].witness, 0.0) ||
                  (results[i].witness.size() == 0 && serial[i].witness.size() == 0));
    }
  }
}

TEST_P(SamplerConformance, AnObjectInsideAnObstacleHasNoWitness) {
  const auto& problem = *scene_->problem;
  const auto& env = *problem.environment;
  Pose inside = problem.startObjectPose;
  bool found = false;
  for (double x = env.workspace().min().x(); x < env.workspace().max().x() && !found; x += 0.25) {
    for (double y = env.workspace().min().y(); y < env.workspace().max().y() && !found; y += 0.25) {
      if (env.isOccupied(Eigen::Vector3d(x, y, 0.1))) {
        inside.translation() << x, y, 0.1;
        found = true;
      }
    }
  }
  ASSERT_TRUE(found) << "the conformance scene needs an obstacle on the ground";
  collision::TeamWorkspace ws(*problem.team);
  const auto r = sampler_->sample(*scene_, queryFor(0, inside, 5), ws);
  if (sampler_->checksRobots()) {
    EXPECT_FALSE(r.nonEmpty);
    EXPECT_FALSE(r.reason.empty());
  } else {
    EXPECT_EQ(r.witness.size(), 0);
  }
}

}  // namespace m3plan::plugin::conformance
