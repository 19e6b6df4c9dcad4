// The default redundancy metric μ·F·B (Eq. (16), the dexterity_formation_obstacle plugin), its
// factors and the formation it measures against.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <random>

#include "common/test_planning.hpp"
#include "m3plan/kinematics/forward_kinematics.hpp"
#include "m3plan/redundancy/metric_factors.hpp"

namespace m3plan::redundancy {
namespace {

MetricValue evaluateAt(const planning::PlanningScene& s, int robot, const JointVector& q, const Pose& object) {
  kinematics::KinematicsWorkspace ws(*s.problem->team->members[static_cast<std::size_t>(robot)].robot);
  kinematics::computeFrames(*s.problem->team->members[static_cast<std::size_t>(robot)].robot, q, ws);
  return s.metric->evaluate({robot, q, ws, object});
}

TEST(NominalFormation, RelativeAndAbsoluteAreInverse) {
  const Pose grasp = makePose(3, 4, 1, 0, 1.5707963, 0.7);
  const Eigen::Vector3d offset(-0.8, 0.1, 0.2);
  const Eigen::Vector3d base = NominalFormation::absoluteBase(grasp, offset);
  EXPECT_TRUE(NominalFormation::relativeBase(grasp, base.x(), base.y(), base.z()).isApprox(offset, 1e-12));
  // The ground frame points along the approach (tip z), here turned by 0.7 rad about z.
  EXPECT_NEAR(NominalFormation::groundFrame(grasp).z(), 0.7, 1e-6);
}

TEST(DefaultMetric, StartFormationScoresFormationOneAndValuesStayInRange) {
  const auto& s = test::shippedPlanningScene("c");
  EXPECT_EQ(s.metric->name(), "dexterity_formation_obstacle");
  for (int i = 0; i < s.problem->team->size(); ++i) {
    const auto v = evaluateAt(s, i, s.problem->startConfigurations[static_cast<std::size_t>(i)], s.problem->startObjectPose);
    EXPECT_NEAR(v.formation, 1.0, 1e-9) << "robot " << i;  // the formation is the start's
    EXPECT_GT(v.dexterity, 0.05);
    EXPECT_LE(v.dexterity, 1.0);
    EXPECT_GT(v.clearance, 0.0);
    EXPECT_NEAR(v.value, v.dexterity * v.formation * v.clearance, 1e-12);
  }
}

TEST(DefaultMetric, FormationFallsAsTheBaseLeavesItsPlace) {
  const auto& s = test::shippedPlanningScene("a");
  JointVector q = s.problem->startConfigurations[1];
  const double f0 = evaluateAt(s, 1, q, s.problem->startObjectPose).formation;
  q[0] += 0.35;  // one sigma
  const double f1 = evaluateAt(s, 1, q, s.problem->startObjectPose).formation;
  q[0] += 0.35;
  const double f2 = evaluateAt(s, 1, q, s.problem->startObjectPose).formation;
  EXPECT_GT(f0, f1);
  EXPECT_GT(f1, f2);
  EXPECT_NEAR(f1, std::exp(-0.5), 1e-6);
}

TEST(DefaultMetric, ClearanceFallsNearObstaclesAndIsZeroOnThem) {
  const auto& s = test::shippedPlanningScene("a");
  JointVector q = s.problem->startConfigurations[0];
  const Pose object = s.problem->startObjectPose;
  // Scene (a) has a 1.5 m x 3 m block centred at (8, 3.5).
  q.head<3>() << 8.0, 1.5, 0.0;  // 0.5 m below its lower edge at y = 2: footprint edge 0.2 m away
  const double near = evaluateAt(s, 0, q, object).clearance;
  q.head<3>() << 8.0, 3.5, 0.0;  // on it
  const double on = evaluateAt(s, 0, q, object).clearance;
  q.head<3>() << 12.0, 12.0, 0.0;  // open floor
  const double open = evaluateAt(s, 0, q, object).clearance;
  EXPECT_NEAR(open, 1.0, 1e-9);
  EXPECT_GT(near, 0.0);
  EXPECT_LT(near, 0.6);
  EXPECT_DOUBLE_EQ(on, 0.0);
}

TEST(DefaultMetric, BaseUpperBoundNeverUnderestimates) {
  const auto& s = test::shippedPlanningScene("c");
  std::mt19937_64 rng(7);
  const auto& team = *s.problem->team;
  std::normal_distribution<double> jitter(0.0, 0.4);
  for (int n = 0; n < 500; ++n) {
    const int i = n % team.size();
    JointVector q = test::randomConfiguration(*team.members[static_cast<std::size_t>(i)].robot, rng);
    q.head<3>() = s.problem->startConfigurations[static_cast<std::size_t>(i)].head<3>() +
                  Eigen::Vector3d(jitter(rng), jitter(rng), jitter(rng));
    const auto v = evaluateAt(s, i, q, s.problem->startObjectPose);
    const double bound = s.metric->baseUpperBound({i, q.head<3>(), s.problem->startObjectPose});
    ASSERT_GE(bound + 1e-12, v.value);
    ASSERT_GE(v.value, 0.0);
    ASSERT_LE(v.value, 1.0);
  }
}

TEST(DexterityScale, ManipulabilityMaximumIsSharedByIdenticalRobots) {
  const auto& s = test::shippedPlanningScene("b");
  const DexterityScale scale(*s.problem->team, 2000);
  EXPECT_GT(scale.maxManipulability(0), 0.0);
  EXPECT_DOUBLE_EQ(scale.maxManipulability(0), scale.maxManipulability(1));
  EXPECT_DOUBLE_EQ(scale.maxManipulability(0), estimateMaxManipulability(*s.problem->team->members[0].robot, 2000));
}

TEST(DefaultMetric, InvalidParametersAreRefusedWithTheKey) {
  const auto& s = test::shippedPlanningScene("a");
  const MetricContext context{s.problem, s.checker,
                              NominalFormation::fromConfiguration(*s.problem->team, s.problem->startObjectPose,
                                                                  s.problem->startConfigurations)};
  const auto refusal = [&](const std::string& config) {
    try {
      test::builtinPlugins().createMetric("dexterity_formation_obstacle", context, config);
    } catch (const plugin_host::PluginError& e) {
      EXPECT_EQ(e.code(), plugin_host::PluginError::Code::FactoryFailed);
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_THAT(refusal("safe_clearance: 0"), ::testing::HasSubstr("safe_clearance: must be > 0"));
  EXPECT_THAT(refusal("safe_clerance: 0.3"), ::testing::HasSubstr("unknown parameter 'safe_clerance'"));
  EXPECT_THAT(refusal("formation_yaw_sigma: wide"), ::testing::HasSubstr("expected a finite number, got 'wide'"));
  EXPECT_THAT(refusal("[1, 2"), ::testing::HasSubstr("invalid configuration"));
  EXPECT_EQ(refusal("{\"safe_clearance\": 0.3}"), "accepted");  // JSON text works as well
}

}  // namespace
}  // namespace m3plan::redundancy
