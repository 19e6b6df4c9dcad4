// The compatibility conditions (Alg. 2): witnesses satisfy the closed chain, are collision-free
// and beat the threshold; thres = 1 empties every region; the variants differ as the paper says.

#include <gtest/gtest.h>

#include "common/test_planning.hpp"
#include "m3plan/kinematics/forward_kinematics.hpp"
#include "m3plan/planning/mobile_base_region.hpp"
#include "m3plan/redundancy/grasp_tracking.hpp"

namespace m3plan::planning {
namespace {

class AsrTest : public ::testing::Test {
 protected:
  const PlanningScene& scene = test::shippedPlanningScene("c");
  AsrQuery queryFor(int robot, const Pose& object, std::uint64_t seed = 1) const {
    return {robot, scene.problem->team->graspInWorld(robot, object), object, seed, {}};
  }
  /// Random bases only and thres 0.2, at the start pose moved by (1.0, 0.5, 0.1) m: its
  /// witnesses lie away from the nominal placement.
  static auto randomBasesSampler() {
    AsrParams p;
    p.nominalFirst = false;
    p.threshold = 0.2;
    return test::makeSampler("semi_coupled", p);
  }
  Pose movedStart() const {
    Pose moved = scene.problem->startObjectPose;
    moved.translation() += Eigen::Vector3d(1.0, 0.5, 0.1);
    return moved;
  }
  void expectWitness(const AsrResult& r, int robot, const Pose& object, double threshold) {
    ASSERT_TRUE(r.nonEmpty) << r.reason;
    const auto& model = *scene.problem->team->members[static_cast<std::size_t>(robot)].robot;
    collision::TeamWorkspace ws(*scene.problem->team);
    EXPECT_TRUE(model.withinLimits(r.witness));
    const Pose tip = kinematics::endEffectorPose(model, r.witness, ws.robots[static_cast<std::size_t>(robot)]);
    const Vector6 e = poseError(scene.problem->team->graspInWorld(robot, object), tip);
    EXPECT_LE(e.head<3>().norm(), 0.005);
    EXPECT_LE(e.tail<3>().norm(), 0.005);
    EXPECT_TRUE(redundancy::robotFree(scene, robot, r.witness, object, ws));
    EXPECT_GT(r.metric.value, threshold);
  }
};

TEST_F(AsrTest, SemiCoupledFindsAWitnessForEveryRobotAtTheStart) {
  const auto sampler = test::makeSampler("semi_coupled");
  EXPECT_TRUE(sampler->checksRobots());
  collision::TeamWorkspace ws(*scene.problem->team);
  for (int i = 0; i < scene.problem->team->size(); ++i) {
    expectWitness(sampler->sample(scene, queryFor(i, scene.problem->startObjectPose), ws), i,
                  scene.problem->startObjectPose, 0.4);
  }
}

TEST_F(AsrTest, WitnessesAwayFromTheNominalPlacementAreValidToo) {
  const auto sampler = randomBasesSampler();
  collision::TeamWorkspace ws(*scene.problem->team);
  const Pose moved = movedStart();
  for (int i = 0; i < scene.problem->team->size(); ++i) {
    const auto r = sampler->sample(scene, queryFor(i, moved, 9), ws);
    expectWitness(r, i, moved, 0.2);
    EXPECT_GT(r.samples, 1);
  }
}

TEST_F(AsrTest, ThePreferredConfigurationIsTriedFirst) {
  // A witness found away from the nominal placement, offered back as the preferred
  // configuration: accepted at the first sample, before the nominal one and the random ones.
  const auto sampler = randomBasesSampler();
  collision::TeamWorkspace ws(*scene.problem->team);
  const Pose moved = movedStart();
  for (int i = 0; i < scene.problem->team->size(); ++i) {
    const auto first = sampler->sample(scene, queryFor(i, moved, 9), ws);
    ASSERT_TRUE(first.nonEmpty) << first.reason;
    ASSERT_GT(first.samples, 1);
    AsrQuery again = queryFor(i, moved, 10);
    again.preferred = first.witness;
    const auto r = sampler->sample(scene, again, ws);
    expectWitness(r, i, moved, 0.2);
    EXPECT_EQ(r.samples, 1);
    EXPECT_TRUE(r.witness.head<3>().isApprox(first.witness.head<3>()));
  }
}

TEST_F(AsrTest, ThresholdOneEmptiesTheRegion) {
  AsrParams p;
  p.threshold = 1.0;
  collision::TeamWorkspace ws(*scene.problem->team);
  const auto r = test::makeSampler("semi_coupled", p)->sample(scene, queryFor(0, scene.problem->startObjectPose), ws);
  EXPECT_FALSE(r.nonEmpty);
  EXPECT_EQ(r.samples, p.maxSamples);
  EXPECT_FALSE(r.reason.empty());
}

TEST_F(AsrTest, AnEmptyRegionNamesTheBestMetricFoundBelowTheThreshold) {
  // The best f_RC,i the argmax variant finds at the start, and a threshold just above it: the
  // region is empty and the reason says how far off its best IK solution was.
  collision::TeamWorkspace ws(*scene.problem->team);
  const auto best = test::makeSampler("centralized")->sample(scene, queryFor(1, scene.problem->startObjectPose), ws);
  ASSERT_TRUE(best.nonEmpty) << best.reason;
  AsrParams p;
  p.threshold = best.metric.value + 0.01;
  const auto r = test::makeSampler("semi_coupled", p)->sample(scene, queryFor(1, scene.problem->startObjectPose), ws);
  ASSERT_FALSE(r.nonEmpty);
  const auto at = r.reason.find("the best f_RC ");
  ASSERT_NE(at, std::string::npos) << r.reason;
  const double named = std::stod(r.reason.substr(at + 14));
  EXPECT_GT(named, 0.0) << r.reason;
  EXPECT_LE(named, p.threshold) << r.reason;
  EXPECT_GT(named, best.metric.value - 0.2) << r.reason;  // an IK solution near the best, not any
  EXPECT_NE(r.reason.find("against the threshold"), std::string::npos) << r.reason;
}

TEST_F(AsrTest, ObjectInsideAWallHasNoWitness) {
  Pose inWall = scene.problem->startObjectPose;
  inWall.translation().head<2>() << 7.0, 3.0;  // scene (c)'s first wall
  collision::TeamWorkspace ws(*scene.problem->team);
  EXPECT_FALSE(test::makeSampler("semi_coupled")->sample(scene, queryFor(0, inWall), ws).nonEmpty);
}

TEST_F(AsrTest, CentralizedKeepsTheBestWitness) {
  collision::TeamWorkspace ws(*scene.problem->team);
  const auto semi = test::makeSampler("semi_coupled")->sample(scene, queryFor(1, scene.problem->startObjectPose), ws);
  const auto best = test::makeSampler("centralized")->sample(scene, queryFor(1, scene.problem->startObjectPose), ws);
  expectWitness(best, 1, scene.problem->startObjectPose, 0.4);
  EXPECT_GE(best.metric.value, semi.metric.value);
  EXPECT_EQ(best.samples, AsrParams{}.maxSamples);  // argmax looks at every sample
  EXPECT_LT(semi.samples, best.samples);            // the first witness ends Alg. 2
}

TEST_F(AsrTest, DecoupledChecksNoRobot) {
  const auto sampler = test::makeSampler("decoupled");
  collision::TeamWorkspace ws(*scene.problem->team);
  const auto r = sampler->sample(scene, queryFor(0, scene.problem->startObjectPose), ws);
  EXPECT_FALSE(sampler->checksRobots());
  EXPECT_TRUE(r.nonEmpty);
  EXPECT_EQ(r.samples, 0);
}

TEST_F(AsrTest, SameSeedSameWitnessAndLowDiscrepancyWorks) {
  AsrParams p;
  p.nominalFirst = false;
  p.threshold = 0.2;
  collision::TeamWorkspace ws(*scene.problem->team);
  Pose moved = scene.problem->startObjectPose;
  moved.translation().x() += 0.7;
  const auto a = test::makeSampler("semi_coupled", p)->sample(scene, queryFor(0, moved, 5), ws);
  const auto b = test::makeSampler("semi_coupled", p)->sample(scene, queryFor(0, moved, 5), ws);
  EXPECT_EQ(a.witness, b.witness);
  p.lowDiscrepancy = true;
  expectWitness(test::makeSampler("semi_coupled", p)->sample(scene, queryFor(0, moved, 5), ws), 0, moved, 0.2);
}

TEST(MobileBaseRegion, SamplesLieInTheAnnulusBehindTheGraspFacingIt) {
  const auto robot = test::loadShippedRobot("ur5_omni");
  const Pose grasp = makePose(5, 5, 1, 0, 1.5707963, 0);  // approach along +x
  AsrParams p;
  const MobileBaseRegion region(*robot, grasp, p);
  for (int k = 0; k < 200; ++k) {
    const Eigen::Vector3d b = region.at(haltonPoint(static_cast<std::uint64_t>(k), Eigen::Vector3d::Zero()));
    const Eigen::Vector2d d = b.head<2>() - Eigen::Vector2d(5, 5);
    EXPECT_GE(d.norm(), p.minDistance - 1e-9);
    EXPECT_LE(d.norm(), 0.2 + 1.15 * robot->nominalReach() + 1e-9);
    EXPECT_LT(d.x(), 0.0);  // behind: the grasp approaches along +x
    const double facing = std::atan2(-d.y(), -d.x());
    EXPECT_LE(std::abs(std::remainder(b.z() - facing, 2 * 3.141592653589793)), p.headingRange + 1e-9);
  }
}

TEST(AsrParams, ValidationNamesTheField) {
  AsrParams p;
  p.maxSamples = 0;
  EXPECT_EQ(p.validate(), "asr.max_samples must be ≥ 1");
  try {
    test::makeSampler("semi_coupled", p);
    FAIL() << "max_samples 0 accepted";
  } catch (const plugin_host::PluginError& e) {
    EXPECT_EQ(e.code(), plugin_host::PluginError::Code::FactoryFailed);
    EXPECT_NE(std::string(e.what()).find("asr.max_samples must be ≥ 1"), std::string::npos) << e.what();
  }
  try {
    test::makeSampler("no_such_sampler");
    FAIL() << "unknown sampler accepted";
  } catch (const plugin_host::PluginError& e) {
    EXPECT_EQ(e.code(), plugin_host::PluginError::Code::UnknownPlugin);
    EXPECT_NE(std::string(e.what()).find("centralized, decoupled, semi_coupled"), std::string::npos) << e.what();
  }
}

TEST(AsrParams, ConfigurationTextRoundTrips) {
  AsrParams p;
  p.threshold = 0.123456789;
  p.maxSamples = 37;
  p.lowDiscrepancy = true;
  p.ik.tolerance = 0.002;
  p.nonRedundantIkAttempts = 2;
  p.ik.closedForm = false;
  auto map = config::ParameterMap::parse(formatAsrParams(p), "test");
  const AsrParams q = readAsrParams(map);
  EXPECT_NO_THROW(map.rejectUnused());
  EXPECT_DOUBLE_EQ(q.threshold, p.threshold);
  EXPECT_EQ(q.maxSamples, 37);
  EXPECT_TRUE(q.lowDiscrepancy);
  EXPECT_DOUBLE_EQ(q.ik.tolerance, 0.002);
  EXPECT_EQ(q.ik.maxAttempts, p.ik.maxAttempts);
  EXPECT_EQ(q.nonRedundantIkAttempts, 2);
  EXPECT_FALSE(q.ik.closedForm);
}

TEST(AsrParams, NonRedundantArmsGetTheirOwnIkAttempts) {
  AsrParams p;
  EXPECT_EQ(p.ikFor(6).maxAttempts, 1);
  EXPECT_EQ(p.ikFor(7).maxAttempts, 3);
  EXPECT_EQ(p.ikFor(6).maxIterations, p.ik.maxIterations);
  p.nonRedundantIkAttempts = 0;
  EXPECT_NE(p.validate().find("ik_max_attempts_non_redundant"), std::string::npos);
}

}  // namespace
}  // namespace m3plan::planning
