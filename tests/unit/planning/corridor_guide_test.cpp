// Corridor guidance: the guide path's length parameterisation, the relaxed team check, planning a
// guide through scene (c)'s walls, and the state sampler drawing its share of samples near it.

#include <gtest/gtest.h>

#include <random>

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "common/test_planning.hpp"
#include "m3plan/redundancy/nominal_formation.hpp"
#include "planning/corridor_guide.hpp"
#include "planning/ompl_object_space.hpp"

namespace m3plan::planning::detail {
namespace {

MinimalPose minimal(double x, double y, double z, double yaw) {
  MinimalPose m;
  m << x, y, z, 0.0, 0.0, yaw;
  return m;
}

/// Object bounds like scene (c)'s: 24 m × 14 m, tilt within ±0.25 rad, a full turn of yaw.
world::PoseBounds sceneCBounds() {
  world::PoseBounds b;
  b.lower << 0.5, 0.5, 0.7, -0.25, -0.25, -std::numbers::pi;
  b.upper << 24.5, 14.5, 1.4, 0.25, 0.25, std::numbers::pi;
  return b;
}

std::vector<Eigen::Vector3d> startFormation(const PlanningScene& scene) {
  const auto& p = *scene.problem;
  return redundancy::NominalFormation::fromConfiguration(*p.team, p.startObjectPose, p.startConfigurations).offsets;
}

TEST(GuidePath, PointsAreUniformInLengthWithRotationsWeighted) {
  // 2 m of translation, then a quarter turn counting 1.2 m per radian (1.885 m).
  const GuidePath path({minimal(0, 0, 1, 0), minimal(2, 0, 1, 0), minimal(2, 0, 1, 0.5 * std::numbers::pi)}, 1.2);
  const double total = 2.0 + 1.2 * 0.5 * std::numbers::pi;
  EXPECT_TRUE(path.pointAt(0.0).isApprox(minimal(0, 0, 1, 0)));
  EXPECT_TRUE(path.pointAt(1.0).isApprox(minimal(2, 0, 1, 0.5 * std::numbers::pi)));
  EXPECT_NEAR(path.pointAt(1.0 / total)[0], 1.0, 1e-12);  // 1 m along the translation
  const MinimalPose turning = path.pointAt((2.0 + 0.6) / total);
  EXPECT_NEAR(turning[0], 2.0, 1e-12);
  EXPECT_NEAR(turning[5], 0.5, 1e-12);  // 0.6 m of the turn = 0.5 rad
}

TEST(GuidePath, DrawsInProportionToLengthTimesDensity) {
  // Two 1 m stretches; the second's ends have densities 1 and 3, so it weighs 2 and the first 1.
  const GuidePath path({minimal(0, 0, 1, 0), minimal(1, 0, 1, 0), minimal(2, 0, 1, 0)}, 1.0, {1.0, 1.0, 3.0});
  EXPECT_NEAR(path.pointAt(1.0 / 3.0)[0], 1.0, 1e-12);
  EXPECT_NEAR(path.pointAt(2.0 / 3.0)[0], 1.5, 1e-12);
  EXPECT_THROW(GuidePath({minimal(0, 0, 1, 0), minimal(1, 0, 1, 0)}, 1.0, {1.0}), std::invalid_argument);
  EXPECT_THROW(GuidePath({minimal(0, 0, 1, 0), minimal(1, 0, 1, 0)}, 1.0, {1.0, 0.0}), std::invalid_argument);
  EXPECT_THROW(GuidePath({minimal(0, 0, 1, 0), minimal(1, 0, 1, 0)}, 1.0, {1.0, std::nan("")}), std::invalid_argument);
}

TEST(GuidePath, ArcLengthsIgnoreTheDensityAndFindTheNearestPoint) {
  const GuidePath path({minimal(0, 0, 1, 0), minimal(1, 0, 1, 0), minimal(2, 0, 1, 0), minimal(2, 0, 1, 1.0)}, 0.5,
                       {1.0, 1.0, 3.0, 3.0});
  EXPECT_NEAR(path.arcLength(), 2.5, 1e-12);  // 2 m + 1 rad at 0.5 m/rad
  EXPECT_NEAR(path.pointAtArcLength(1.5)[0], 1.5, 1e-12);
  EXPECT_NEAR(path.pointAtArcLength(2.25)[5], 0.5, 1e-12);
  EXPECT_TRUE(path.pointAtArcLength(-1.0).isApprox(minimal(0, 0, 1, 0)));
  EXPECT_TRUE(path.pointAtArcLength(9.0).isApprox(minimal(2, 0, 1, 1.0)));
  EXPECT_NEAR(path.nearest(minimal(0.7, 0.4, 1, 0)).arcLength, 0.7, 1e-12);
  EXPECT_NEAR(path.nearest(minimal(0.7, 0.4, 1, 0)).distance, 0.4, 1e-12);
  const GuidePath::Nearest turning = path.nearest(minimal(2.1, 0, 1, 0.9));
  EXPECT_NEAR(turning.arcLength, 2.45, 1e-12);  // 0.9 rad into the turn
  EXPECT_NEAR(turning.distance, 0.1, 1e-12);
}

TEST(GuidePath, NeedsAPoseAndASinglePoseIsEveryPoint) {
  EXPECT_THROW(GuidePath({}, 1.0), std::invalid_argument);
  const GuidePath one({minimal(1, 2, 1, 0.3)}, 1.0);
  EXPECT_TRUE(one.pointAt(0.7).isApprox(minimal(1, 2, 1, 0.3)));
}

TEST(GuidePath, InterpolatesTheYawAcrossTheWrap) {
  const GuidePath path({minimal(0, 0, 1, std::numbers::pi - 0.1), minimal(0, 0, 1, -std::numbers::pi + 0.1)}, 1.0);
  const double yaw = path.pointAt(0.5)[5];
  EXPECT_NEAR(std::abs(yaw), std::numbers::pi, 1e-9);  // through ±π, not through 0
}

TEST(RelaxedTeamCheck, RejectsObjectCollisionsAndBasesOnObstaclesAndKeepsTheStart) {
  const auto& scene = test::shippedPlanningScene("c");
  const RelaxedTeamCheck check(scene, startFormation(scene), 0.3);
  EXPECT_TRUE(check.valid(scene.problem->startObjectPose));
  EXPECT_TRUE(check.valid(scene.problem->goalObjectPose));
  // The panel inside the first wall (x = 7).
  EXPECT_FALSE(check.valid(fromMinimalPose(minimal(7.0, 2.0, 1.0, 0.5 * std::numbers::pi))));
  // The object clears the wall's end (y ≤ 5.5) but robot r1's base, 2.2 m along the panel, is in it.
  const Pose straddling = fromMinimalPose(minimal(7.0, 7.5, 1.0, 0.5 * std::numbers::pi));
  EXPECT_FALSE(scene.checker->objectCollides(straddling));
  EXPECT_FALSE(check.valid(straddling));
  // The base radius matters: in the open with a huge radius nothing fits.
  EXPECT_FALSE(RelaxedTeamCheck(scene, startFormation(scene), 5.0).valid(scene.problem->startObjectPose));
}

TEST(RelaxedTeamCheck, AlongAnEdgeTheProvenFreePosesVouchForTheirNeighboursWithTheSameAnswers) {
  // Random 2 m edges over scene (c), 5 cm steps: the edge form (which skips object checks near a
  // pose the field proved free) answers as the plain check does at every step.
  const auto& scene = test::shippedPlanningScene("c");
  const RelaxedTeamCheck check(scene, startFormation(scene), 0.3);
  std::mt19937_64 rng(18);
  std::uniform_real_distribution<double> x(1.0, 24.0), y(1.0, 14.0), yaw(-3.1, 3.1), unit(-1.0, 1.0);
  int vouchedSteps = 0, refused = 0;
  for (int edge = 0; edge < 300; ++edge) {
    const MinimalPose from = minimal(x(rng), y(rng), 1.0, yaw(rng));
    const MinimalPose to = from + 2.0 * MinimalPose(unit(rng), unit(rng), 0.0, 0.0, 0.0, 0.3 * unit(rng));
    Pose poses[2];
    const Pose* proven = nullptr;
    double margin = 0.0;
    for (int k = 0; k <= 40; ++k) {
      Pose& pose = poses[proven == &poses[0] ? 1 : 0];
      pose = fromMinimalPose(from + (to - from) * (k / 40.0));
      const bool wasProven = proven != nullptr;
      const bool plain = check.valid(pose);
      ASSERT_EQ(check.valid(pose, proven, margin), plain) << "edge " << edge << " step " << k;
      vouchedSteps += wasProven && proven != &pose && proven != nullptr;
      refused += !plain;
    }
  }
  EXPECT_GT(vouchedSteps, 1000);
  EXPECT_GT(refused, 100);
}

TEST(CorridorGuide, PlansThroughSceneCsWallsAndEveryPosePassesTheRelaxation) {
  const auto& scene = test::shippedPlanningScene("c");
  const auto formation = startFormation(scene);
  const GuideParams params;
  const auto guide =
      planGuidePath(scene, formation, 2.2, params, 7, ompl::base::timedPlannerTerminationCondition(20.0));
  ASSERT_TRUE(guide);
  const auto& poses = guide->poses();
  ASSERT_GE(poses.size(), 2u);
  EXPECT_TRUE(fromMinimalPose(poses.front()).isApprox(scene.problem->startObjectPose, 1e-9));
  EXPECT_TRUE(fromMinimalPose(poses.back()).isApprox(scene.problem->goalObjectPose, 1e-9));
  const RelaxedTeamCheck check(scene, formation, params.baseRadius);
  // Densified at edgeResolution, then each pose centred by at most centringMoves steps per axis.
  const double maxGap = params.edgeResolution + 2.0 * std::sqrt(2.0) * params.centringMoves * params.centringStep;
  bool pastSecondWall = false;
  for (std::size_t k = 0; k < poses.size(); ++k) {
    EXPECT_TRUE(check.valid(fromMinimalPose(poses[k]))) << "pose " << k;
    if (k > 0) {
      EXPECT_LE((poses[k].head<2>() - poses[k - 1].head<2>()).norm(), maxGap + 1e-9) << "pose " << k;
    }
    pastSecondWall = pastSecondWall || poses[k][0] > 14.0;
  }
  EXPECT_TRUE(pastSecondWall);
}

/// A pose in scene (c)'s second wall gap (x = 13) that passes the relaxation with the least room:
/// shifted sideways from the gap's middle.
MinimalPose tightPoseInTheGap(const RelaxedTeamCheck& check, double* room) {
  MinimalPose tight = MinimalPose::Zero();
  *room = std::numeric_limits<double>::infinity();
  for (double y = 4.0; y <= 7.0; y += 0.02) {
    const MinimalPose m = minimal(13.0, y, 1.0, 0.0);
    const Pose p = fromMinimalPose(m);
    if (check.valid(p) && check.room(p) < *room) {
      *room = check.room(p);
      tight = m;
    }
  }
  return tight;
}

TEST(CorridorGuide, CentringMovesATightPoseTowardsRoomAndKeepsTheEnds) {
  const auto& scene = test::shippedPlanningScene("c");
  const auto formation = startFormation(scene);
  GuideParams params;
  params.centringSmoothing = 0;  // this pose's own climb
  params.centringYawStep = 0.05;  // turns in fixed steps [rad]
  const RelaxedTeamCheck check(scene, formation, params.baseRadius);
  double tight = 0.0;
  std::vector<MinimalPose> poses{minimal(3, 7.5, 1, 0), tightPoseInTheGap(check, &tight), minimal(20, 7.5, 1, 0)};
  ASSERT_LT(tight, params.centringRoom) << "no tight pose in the gap";
  const auto before = poses;
  const double teamRadius = 2.2;
  centreGuidePoses(poses, check, scene.problem->objectBounds, params, teamRadius);
  EXPECT_TRUE(poses.front().isApprox(before.front()));
  EXPECT_TRUE(poses.back().isApprox(before.back()));
  const Pose centred = fromMinimalPose(poses[1]);
  EXPECT_TRUE(check.valid(centred));
  EXPECT_GT(check.room(centred), tight + 0.05);
  EXPECT_LE((poses[1] - before[1]).head<2>().cwiseAbs().maxCoeff(), params.centringMoves * params.centringStep + 1e-9);
  EXPECT_LE(std::abs(poses[1][5] - before[1][5]), params.centringMoves * params.centringYawStep + 1e-9);
  // Turns scaled to the team: a step moves the farthest base by centringStep.
  GuideParams scaled = params;
  scaled.centringYawStep = 0.0;
  auto turned = before;
  centreGuidePoses(turned, check, scene.problem->objectBounds, scaled, teamRadius);
  EXPECT_GT(check.room(fromMinimalPose(turned[1])), tight);
  EXPECT_LE(std::abs(turned[1][5] - before[1][5]), scaled.centringMoves * scaled.centringStep / teamRadius + 1e-9);
  // Off: nothing moves.
  GuideParams off = params;
  off.centringRoom = 0.0;
  auto same = before;
  centreGuidePoses(same, check, scene.problem->objectBounds, off, teamRadius);
  EXPECT_TRUE(same[1].isApprox(before[1]));
}

TEST(CorridorGuide, CentringMovesNeighboursAlike) {
  // A run of poses through the gap, alternately tight on either side: each climbs its own way,
  // averaged the moves of neighbours agree far more.
  const auto& scene = test::shippedPlanningScene("c");
  const auto formation = startFormation(scene);
  const RelaxedTeamCheck check(scene, formation, GuideParams{}.baseRadius);
  double tight = 0.0;
  const MinimalPose pose = tightPoseInTheGap(check, &tight);
  std::vector<MinimalPose> poses{minimal(3, 7.5, 1, 0)};
  for (int k = 0; k < 21; ++k) {
    MinimalPose m = pose;
    m[0] += 0.02 * (k - 10);
    m[5] = (k % 2 == 0 ? 0.03 : -0.03);
    if (check.valid(fromMinimalPose(m))) poses.push_back(m);
  }
  poses.push_back(minimal(20, 7.5, 1, 0));
  ASSERT_GE(poses.size(), 12u) << "too few valid poses in the gap";
  // How much neighbouring poses' moves differ (sideways and in yaw).
  const auto wobble = [&poses](const std::vector<MinimalPose>& moved) {
    double w = 0.0;
    for (std::size_t k = 2; k + 1 < moved.size(); ++k) {
      const MinimalPose d = (moved[k] - poses[k]) - (moved[k - 1] - poses[k - 1]);
      w += std::abs(d[1]) + std::abs(d[5]);
    }
    return w;
  };
  GuideParams own;
  own.centringSmoothing = 0;
  GuideParams smoothed;
  smoothed.centringSmoothing = 10;
  auto alone = poses, averaged = poses;
  centreGuidePoses(alone, check, scene.problem->objectBounds, own, 2.2);
  centreGuidePoses(averaged, check, scene.problem->objectBounds, smoothed, 2.2);
  for (std::size_t k = 1; k + 1 < averaged.size(); ++k) EXPECT_TRUE(check.valid(fromMinimalPose(averaged[k]))) << "pose " << k;
  EXPECT_LT(wobble(averaged), 0.5 * wobble(alone));
  // The averaged poses still moved towards room.
  double roomBefore = 0.0, roomAfter = 0.0;
  for (std::size_t k = 1; k + 1 < poses.size(); ++k) {
    roomBefore += check.room(fromMinimalPose(poses[k]));
    roomAfter += check.room(fromMinimalPose(averaged[k]));
  }
  EXPECT_GT(roomAfter, roomBefore);
}

TEST(CorridorGuide, TheGuideIsTheShortestOfItsCandidates) {
  // The first candidate has the single-candidate guide's seed: the best of three is never longer
  // (rotations at the team's radius), and over a few seeds it is shorter at least once.
  const auto& scene = test::shippedPlanningScene("a");
  const auto formation = startFormation(scene);
  const double teamRadius = 2.2;
  GuideParams one;
  one.centringRoom = 0.0;  // the planned path itself, densified
  one.candidates = 1;
  one.headingBand = 0.0;  // the uniform candidates alone (the band: AWindingRouteGetsACalmTwin…)
  GuideParams three = one;
  three.candidates = 3;
  const auto cost = [&](const GuidePath& g) {
    double c = 0.0;
    for (std::size_t k = 1; k < g.poses().size(); ++k) {
      const MinimalPose d = g.poses()[k] - g.poses()[k - 1];
      c += d.head<3>().norm() + teamRadius * (std::hypot(d[3], d[4]) + std::abs(std::remainder(d[5], 2.0 * std::numbers::pi)));
    }
    return c;
  };
  int shorter = 0;
  for (std::uint32_t seed = 1; seed <= 4; ++seed) {
    const auto a = planGuidePath(scene, formation, teamRadius, one, seed, ompl::base::timedPlannerTerminationCondition(20.0));
    const auto b = planGuidePath(scene, formation, teamRadius, three, seed, ompl::base::timedPlannerTerminationCondition(20.0));
    ASSERT_TRUE(a && b) << "seed " << seed;
    EXPECT_LE(cost(*b), cost(*a) + 1e-6) << "seed " << seed;
    if (cost(*b) < cost(*a) - 1e-3) ++shorter;
  }
  EXPECT_GE(shorter, 1);
}

TEST(CorridorGuide, TheSpareRoutesAreTheOtherCandidatesWithinTheirCostOfTheShortest) {
  const auto& scene = test::shippedPlanningScene("a");
  const auto formation = startFormation(scene);
  const double teamRadius = 2.2;
  GuideParams every;
  every.centringRoom = 0.0;  // guideFromRoute keeps the route's poses
  every.spareRouteCost = 1e9;
  every.headingBand = 0.0;  // three candidates, no fourth
  GuideParams close = every;
  close.spareRouteCost = 1.15;
  const auto cost = [&](const std::vector<MinimalPose>& route) {
    double c = 0.0;
    for (std::size_t k = 1; k < route.size(); ++k) {
      const MinimalPose d = route[k] - route[k - 1];
      c += d.head<3>().norm() + every.candidateRotationCost * teamRadius *
                                    (std::hypot(d[3], d[4]) + std::abs(std::remainder(d[5], 2.0 * std::numbers::pi)));
    }
    return c;
  };
  int dropped = 0;
  for (std::uint32_t seed = 1; seed <= 4; ++seed) {
    const auto all = planGuideRoutes(scene, formation, teamRadius, every, seed, ompl::base::timedPlannerTerminationCondition(20.0));
    ASSERT_EQ(all.size(), 3u) << "seed " << seed;
    for (std::size_t r = 1; r < all.size(); ++r) EXPECT_LE(cost(all[r - 1]), cost(all[r]) + 1e-6) << "seed " << seed;
    // The first is the guide planGuidePath makes.
    const auto guide = planGuidePath(scene, formation, teamRadius, every, seed, ompl::base::timedPlannerTerminationCondition(20.0));
    ASSERT_TRUE(guide);
    ASSERT_EQ(guide->poses().size(), all.front().size());
    for (std::size_t k = 0; k < all.front().size(); ++k) EXPECT_TRUE(guide->poses()[k].isApprox(all.front()[k], 1e-12));
    // The same candidates (same seed), cut at 1.15 times the shortest.
    const auto near = planGuideRoutes(scene, formation, teamRadius, close, seed, ompl::base::timedPlannerTerminationCondition(20.0));
    ASSERT_FALSE(near.empty());
    std::size_t within = 0;
    while (within < all.size() && cost(all[within]) <= 1.15 * cost(all.front()) + 1e-6) ++within;
    EXPECT_EQ(near.size(), within) << "seed " << seed;
    dropped += static_cast<int>(all.size() - near.size());
  }
  EXPECT_GE(dropped, 1);  // scene (a)'s candidates differ: some turn by π/2 through the gap, some do not
  EXPECT_FALSE(guideFromRoute(scene, formation, teamRadius, every, {}));
}

TEST(CorridorGuide, AWindingRouteGetsACalmTwinWhereOneExists) {
  // Scene (e): the uniform candidates wind (0.6–6.3 rad where the straight heading needs none),
  // and a calm route exists along the straight heading. The band's candidate joins the pick: the
  // guide never costs more, and over a few seeds it turns less at least once.
  const auto& scene = test::shippedPlanningScene("e");
  const auto formation = startFormation(scene);
  const double teamRadius = 2.2;
  GuideParams uniform;
  uniform.centringRoom = 0.0;
  uniform.headingBand = 0.0;
  GuideParams band = uniform;
  band.headingBand = 0.5;
  band.headingBandWinding = -1.0;  // searched for every guide here
  const auto rotation = [](const GuidePath& g) {
    double r = 0.0;
    for (std::size_t k = 1; k < g.poses().size(); ++k) {
      const MinimalPose d = g.poses()[k] - g.poses()[k - 1];
      r += std::hypot(d[3], d[4]) + std::abs(std::remainder(d[5], 2.0 * std::numbers::pi));
    }
    return r;
  };
  const auto cost = [&](const GuidePath& g) {
    double c = 0.0;
    for (std::size_t k = 1; k < g.poses().size(); ++k) c += (g.poses()[k].head<3>() - g.poses()[k - 1].head<3>()).norm();
    return c + uniform.candidateRotationCost * teamRadius * rotation(g);
  };
  int calmer = 0;
  for (std::uint32_t seed = 1; seed <= 4; ++seed) {
    const auto a = planGuidePath(scene, formation, teamRadius, uniform, seed, ompl::base::timedPlannerTerminationCondition(20.0));
    const auto b = planGuidePath(scene, formation, teamRadius, band, seed, ompl::base::timedPlannerTerminationCondition(20.0));
    ASSERT_TRUE(a && b) << "seed " << seed;
    EXPECT_LE(cost(*b), cost(*a) + 1e-6) << "seed " << seed;
    if (rotation(*b) < rotation(*a) - 0.5) ++calmer;  // half a radian less turning
  }
  EXPECT_GE(calmer, 1);
}

TEST(CorridorGuide, DensityIsHigherWhereTheTeamHasLessRoom) {
  const auto& scene = test::shippedPlanningScene("c");
  const GuideParams params;
  const RelaxedTeamCheck check(scene, startFormation(scene), params.baseRadius);
  // The start, in the open, and the middle of the second wall's 3 m gap (y 4–7).
  const std::vector<MinimalPose> poses{toMinimalPose(scene.problem->startObjectPose), minimal(13.0, 5.5, 1.0, 0.0)};
  const auto density = guideDensity(poses, check, params);
  ASSERT_EQ(density.size(), 2u);
  const double roomStart = check.room(fromMinimalPose(poses[0])), roomGap = check.room(fromMinimalPose(poses[1]));
  ASSERT_LT(roomGap, roomStart);
  EXPECT_NEAR(density[0], 1.0 / (params.densityOffset + roomStart), 1e-12);
  EXPECT_GT(density[1], density[0]);
  GuideParams uniform = params;
  uniform.densityOffset = 0.0;
  EXPECT_TRUE(guideDensity(poses, check, uniform).empty());
}

TEST(CorridorGuide, NoGuideWhenTheStartFailsTheRelaxation) {
  const auto& scene = test::shippedPlanningScene("c");
  GuideParams params;
  params.baseRadius = 5.0;
  EXPECT_FALSE(planGuidePath(scene, startFormation(scene), 2.2, params, 7,
                             ompl::base::timedPlannerTerminationCondition(1.0)));
}

TEST(ObjectStateSamplerGuide, DrawsItsShareOfUniformSamplesNearTheGuide) {
  const world::PoseBounds b = sceneCBounds();
  auto space = makeObjectStateSpace(b, 1.2);
  ObjectStateSampler sampler(space.get(), 3);
  // A straight guide along y = 7 at x ∈ [5, 15].
  auto slot = std::make_shared<GuideSlot>();
  sampler.setGuide(slot, 0.5, 0.3, 0.12);  // angles within 0.12 / 1.2 = 0.1 rad
  ob::State* s = space->allocState();
  for (int k = 0; k < 100; ++k) {  // an empty slot: uniform samples
    sampler.sampleUniform(s);
    ASSERT_TRUE(b.contains(stateToMinimal(s)));
  }
  slot->path = std::make_shared<const GuidePath>(std::vector<MinimalPose>{minimal(5, 7, 1, 0), minimal(15, 7, 1, 0)}, 1.2);
  int near = 0;
  const int n = 4000;
  for (int k = 0; k < n; ++k) {
    sampler.sampleUniform(s);
    const MinimalPose m = stateToMinimal(s);
    ASSERT_TRUE(b.contains(m));
    if (m[0] >= 4.7 && m[0] <= 15.3 && std::abs(m[1] - 7.0) <= 0.3 && std::abs(m[5]) <= 0.1 + 1e-12) ++near;
  }
  space->freeState(s);
  // Half the samples from the guide, plus the few uniform ones that land in its box by chance
  // (box: 10.6 m × 0.6 m × 0.2 rad of 24 m × 14 m × 2π: 0.06 %).
  EXPECT_NEAR(static_cast<double>(near) / n, 0.5, 0.04);
}

TEST(ObjectStateSamplerGuide, NearSamplesStepAlongTheGuideOrBackTowardsIt) {
  const world::PoseBounds b = sceneCBounds();
  auto space = makeObjectStateSpace(b, 1.2);
  ObjectStateSampler sampler(space.get(), 5);
  auto slot = std::make_shared<GuideSlot>();
  slot->path = std::make_shared<const GuidePath>(std::vector<MinimalPose>{minimal(5, 7, 1, 0), minimal(15, 7, 1, 0)}, 1.2);
  sampler.setGuide(slot, 1.0, 0.3, 0.12);
  ob::State* near = space->allocState();
  ob::State* s = space->allocState();
  // On the guide: samples within the distance, in the guide's band, ahead and behind.
  poseToState(fromMinimalPose(minimal(10, 7, 1, 0)), near);
  int ahead = 0, behind = 0;
  for (int k = 0; k < 2000; ++k) {
    sampler.sampleUniformNear(s, near, 2.0);
    const MinimalPose m = stateToMinimal(s);
    ASSERT_LE(space->distance(near, s), 2.0 + 1e-9);
    ASSERT_LE(std::abs(m[1] - 7.0), 0.3 + 1e-9);
    ASSERT_LE(std::abs(m[5]), 0.1 + 1e-9);
    ahead += m[0] > 11.0;
    behind += m[0] < 9.0;
  }
  EXPECT_GT(ahead, 400);
  EXPECT_GT(behind, 400);
  // 3 m off the guide: every sample moves towards it (unguided, y would spread over 10 ± 2).
  poseToState(fromMinimalPose(minimal(10, 10, 1, 0)), near);
  double meanY = 0.0;
  for (int k = 0; k < 2000; ++k) {
    sampler.sampleUniformNear(s, near, 2.0);
    ASSERT_LE(space->distance(near, s), 2.0 + 1e-9);
    const double y = stateToMinimal(s)[1];
    ASSERT_LT(y, 10.0);
    meanY += y / 2000;
  }
  EXPECT_LT(meanY, 8.8);
  // A new guide along y = 2 (a refresh): a state near it follows it, one near the old guide the
  // old one; uniform samples come from the new one only.
  slot->replace(std::make_shared<const GuidePath>(std::vector<MinimalPose>{minimal(5, 2, 1, 0), minimal(15, 2, 1, 0)}, 1.2));
  ASSERT_EQ(slot->earlier.size(), 1U);
  for (const double y : {2.4, 6.6}) {
    poseToState(fromMinimalPose(minimal(10, y, 1, 0)), near);
    const double guideY = y < 4.5 ? 2.0 : 7.0;
    for (int k = 0; k < 500; ++k) {
      sampler.sampleUniformNear(s, near, 2.0);
      ASSERT_LE(std::abs(stateToMinimal(s)[1] - guideY), 0.3 + 1e-9) << "from y = " << y;
    }
  }
  for (int k = 0; k < 500; ++k) {
    sampler.sampleUniform(s);
    ASSERT_LE(std::abs(stateToMinimal(s)[1] - 2.0), 0.3 + 1e-9);
  }
  for (std::size_t k = 0; k < 2 * GuideSlot::kept; ++k) slot->replace(slot->path);
  EXPECT_EQ(slot->earlier.size(), GuideSlot::kept);
  space->freeState(s);
  space->freeState(near);
}

}  // namespace
}  // namespace m3plan::planning::detail
