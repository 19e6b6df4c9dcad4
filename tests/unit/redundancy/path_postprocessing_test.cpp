// Smoothing and refinement of resolved joint paths: straighter and denser, closed chain exact,
// limits and clearance kept.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <span>

#include "common/test_planning.hpp"
#include "m3plan/kinematics/forward_kinematics.hpp"
#include "m3plan/kinematics/inverse_kinematics.hpp"
#include "m3plan/redundancy/path_refinement.hpp"
#include "m3plan/redundancy/path_smoothing.hpp"
#include "m3plan/redundancy/redundancy_resolver.hpp"
#include "m3plan/trajectory/team_trajectory.hpp"

namespace m3plan::redundancy {
namespace {

/// A resolved path on scene (a): 1.2 m forward while turning 0.3 rad, smoothing and refinements off.
PathResolution rawPath(const planning::PlanningScene& s) {
  std::vector<Pose> path;
  for (int k = 0; k <= 30; ++k) {
    Pose p = s.problem->startObjectPose;
    p.translation().x() += 0.04 * k;
    p.linear() = Eigen::AngleAxisd(0.01 * k, Eigen::Vector3d::UnitZ()).toRotationMatrix() * p.linear();
    path.push_back(p);
  }
  ResolverParams params;
  params.smoothing.passes = 0;
  params.refinement.maxAngleStep = 0.0;
  params.refinement.interpolationTolerance = 0.0;
  params.optimizeOnlyWhenDegraded = false;  // Eq. (13) at every waypoint: the zigzag smoothing removes
  params.motionPenalty = 0.0;               // (the paper's, unpenalised: the motion penalty zigzags less)
  params.optimizationStride = 1;            // and at every waypoint, not every other
  auto r = resolvePath(s, path, s.problem->startConfigurations, params);
  r.objectPath = path;
  return r;
}

double bending(const std::vector<std::vector<JointVector>>& q, std::size_t robot) {
  double sum = 0.0;
  for (std::size_t k = 1; k + 1 < q.size(); ++k) {
    JointVector d = q[k - 1][robot] + q[k + 1][robot] - 2.0 * q[k][robot];
    d[2] = std::remainder(d[2], 2.0 * std::numbers::pi);
    sum += d.squaredNorm();
  }
  return sum;
}

double worstResidual(const planning::PlanningScene& s, const std::vector<Pose>& path, const std::vector<std::vector<JointVector>>& q) {
  double worst = 0.0;
  for (std::size_t k = 0; k < path.size(); ++k) {
    for (int i = 0; i < s.problem->team->size(); ++i) {
      const auto& robot = *s.problem->team->members[static_cast<std::size_t>(i)].robot;
      kinematics::KinematicsWorkspace ws(robot);
      const Pose& tip = kinematics::endEffectorPose(robot, q[k][static_cast<std::size_t>(i)], ws);
      worst = std::max(worst, poseError(s.problem->team->graspInWorld(i, path[k]), tip).head<3>().norm());
    }
  }
  return worst;
}

TEST(PathSmoothing, StraightensTheJointPathsAndKeepsTheChainClosed) {
  const auto& s = test::shippedPlanningScene("a");
  auto r = rawPath(s);
  ASSERT_TRUE(r.ok) << r.failure;
  const auto before = r.configurations;
  const auto metricsBefore = r.metrics;
  SmoothingParams params;
  params.passes = 5;
  const TrackingParams tracking;
  const long kept = smoothJointPaths(s, r.objectPath, r.configurations, r.metrics, tracking, params);
  EXPECT_GT(kept, 0);
  for (std::size_t i = 0; i < 2; ++i) EXPECT_LE(bending(r.configurations, i), bending(before, i));
  EXPECT_LT(worstResidual(s, r.objectPath, r.configurations), 1e-3);
  EXPECT_EQ(r.configurations.front(), before.front());  // the ends stay
  EXPECT_EQ(r.configurations.back(), before.back());
  for (std::size_t k = 1; k < r.configurations.size(); ++k) {
    for (std::size_t i = 0; i < 2; ++i) {
      EXPECT_TRUE(withinStepLimits(r.configurations[k - 1][i], r.configurations[k][i], tracking));
      const JointVector& q = r.configurations[k][i];
      EXPECT_GE(s.checker->baseClearance(static_cast<int>(i), q[0], q[1], q[2]), tracking.minBaseClearance);
      EXPECT_GE(r.metrics[k][i].value, std::min(metricsBefore[k][i].value, params.metricFloor) - 1e-12);
    }
  }
}

TEST(PathSmoothing, ThreadsGiveTheOneThreadResult) {
  // Robots on threads of their own, and more robots than threads: the same changes in the same
  // order as one thread makes them.
  for (const char* scene : {"a", "e"}) {
    const auto& s = test::shippedPlanningScene(scene);
    const auto r = rawPath(s);
    ASSERT_TRUE(r.ok) << scene << ": " << r.failure;
    SmoothingParams params;
    params.passes = 4;
    const TrackingParams tracking;
    auto sequential = r;
    const long keptSequential = smoothJointPaths(s, r.objectPath, sequential.configurations, sequential.metrics, tracking, params, 1);
    EXPECT_GT(keptSequential, 0) << scene;
    for (const int threads : {2, 3}) {
      auto parallel = r;
      const long kept = smoothJointPaths(s, r.objectPath, parallel.configurations, parallel.metrics, tracking, params, threads);
      EXPECT_EQ(kept, keptSequential) << scene << ", " << threads << " threads";
      EXPECT_EQ(parallel.configurations, sequential.configurations) << scene << ", " << threads << " threads";
      for (std::size_t k = 0; k < parallel.metrics.size(); ++k) {
        for (std::size_t i = 0; i < parallel.metrics[k].size(); ++i) {
          ASSERT_EQ(parallel.metrics[k][i].value, sequential.metrics[k][i].value) << scene << " waypoint " << k << " robot " << i;
        }
      }
    }
  }
}

TEST(PathSmoothing, ACancelStopsEveryThread) {
  const auto& s = test::shippedPlanningScene("e");
  auto r = rawPath(s);
  ASSERT_TRUE(r.ok) << r.failure;
  const auto before = r.configurations;
  const std::atomic<bool> cancel{true};
  EXPECT_EQ(smoothJointPaths(s, r.objectPath, r.configurations, r.metrics, TrackingParams{}, SmoothingParams{}, 3, &cancel), 0);
  EXPECT_EQ(r.configurations, before);
}

TEST(PathRefinement, BoundsTheJointStepsWithExactWaypoints) {
  const auto& s = test::shippedPlanningScene("a");
  auto r = rawPath(s);
  ASSERT_TRUE(r.ok) << r.failure;
  const std::size_t before = r.configurations.size();
  RefinementParams params;
  params.maxAngleStep = 0.01;
  const long inserted = refineCompositePath(s, r.objectPath, r.configurations, r.metrics, TrackingParams{}, params);
  EXPECT_GT(inserted, 0);
  EXPECT_EQ(r.configurations.size(), before + static_cast<std::size_t>(inserted));
  EXPECT_EQ(r.objectPath.size(), r.configurations.size());
  EXPECT_EQ(r.metrics.size(), r.configurations.size());
  EXPECT_LT(worstResidual(s, r.objectPath, r.configurations), 1e-3);
  // The intermediate arms come from IK, not from interpolation: their steps are even to within
  // the arm's curvature.
  double longest = 0.0;
  for (std::size_t k = 1; k < r.configurations.size(); ++k) {
    for (std::size_t i = 0; i < 2; ++i) {
      const JointVector d = r.configurations[k][i] - r.configurations[k - 1][i];
      longest = std::max(longest, d.tail(d.size() - kBaseDof).cwiseAbs().maxCoeff());
    }
  }
  EXPECT_LE(longest, 2.0 * params.maxAngleStep);
  RefinementParams bad;
  bad.maxInserted = 0;
  EXPECT_FALSE(bad.validate().empty());
}

/// Inserted waypoints whose f_RC,i falls below both neighbouring original waypoints' and `floor`
/// (the originals are the waypoints whose object poses the path had before).
int insertedDips(const std::vector<Pose>& original, const std::vector<Pose>& refined,
                 const std::vector<std::vector<MetricValue>>& metrics, double floor) {
  int dips = 0;
  std::size_t previous = 0;  // index in `refined` of the last original waypoint passed
  for (std::size_t k = 1, next = 1; k < refined.size(); ++k) {
    if (next < original.size() && refined[k].isApprox(original[next], 0.0)) {
      previous = k;
      ++next;
      continue;
    }
    // k lies between original waypoints next − 1 (at `previous`) and next, which comes later.
    std::size_t after = k + 1;
    while (after < refined.size() && !refined[after].isApprox(original[next], 0.0)) ++after;
    for (std::size_t i = 0; i < metrics[k].size(); ++i) {
      const double bound = std::min({metrics[previous][i].value, metrics[after][i].value, floor});
      if (metrics[k][i].value < bound) ++dips;
    }
  }
  return dips;
}

TEST(PathRefinement, AMetricFloorKeepsInsertedWaypointsAboveTheirNeighboursOrTheFloor) {
  const auto& s = test::shippedPlanningScene("a");
  const auto raw = rawPath(s);
  ASSERT_TRUE(raw.ok) << raw.failure;
  RefinementParams params;
  params.maxAngleStep = 0.01;
  auto free = raw;
  const long freeInserted = refineCompositePath(s, free.objectPath, free.configurations, free.metrics, TrackingParams{}, params);
  ASSERT_GT(freeInserted, 0);
  params.metricFloor = 1.0;  // at least the lower neighbour's f_RC,i
  auto floored = raw;
  EXPECT_GT(refineCompositePath(s, floored.objectPath, floored.configurations, floored.metrics, TrackingParams{}, params), 0);
  EXPECT_EQ(insertedDips(raw.objectPath, floored.objectPath, floored.metrics, params.metricFloor), 0);
  // Neighbours recorded at f_RC 1 (none real reaches it): the floor alone bounds what is inserted.
  auto high = raw;
  for (auto& m : high.metrics) {
    for (auto& v : m) v.value = 1.0;
  }
  auto refused = high;
  EXPECT_EQ(refineCompositePath(s, refused.objectPath, refused.configurations, refused.metrics, TrackingParams{}, params), 0);
  // A floor at the median over the refined waypoints of their lowest f_RC,i: some insertions go.
  std::vector<double> lowest;
  for (const auto& m : free.metrics) {
    lowest.push_back(std::min_element(m.begin(), m.end(), [](const auto& x, const auto& y) { return x.value < y.value; })->value);
  }
  std::nth_element(lowest.begin(), lowest.begin() + static_cast<std::ptrdiff_t>(lowest.size() / 2), lowest.end());
  params.metricFloor = lowest[lowest.size() / 2];
  auto halfway = high;
  const long kept = refineCompositePath(s, halfway.objectPath, halfway.configurations, halfway.metrics, TrackingParams{}, params);
  EXPECT_GT(kept, 0);
  EXPECT_LT(kept, freeInserted);
  EXPECT_EQ(insertedDips(raw.objectPath, halfway.objectPath, halfway.metrics, params.metricFloor), 0);
  RefinementParams bad;
  bad.metricFloor = 1.5;
  EXPECT_EQ(bad.validate(), "refinement.metric_floor must be in [0, 1]");
}

/// The worst tip-to-grasp distance at these fractions along the timed interpolation of each
/// interval.
double worstInterpolatedResidual(const planning::PlanningScene& s, const std::vector<Pose>& path,
                                 const std::vector<std::vector<JointVector>>& q, std::span<const double> fractions) {
  const auto& team = *s.problem->team;
  const auto along = trajectory::teamPointsWithinIntervals(team, q, fractions);
  double worst = 0.0;
  for (std::size_t f = 0; f < fractions.size(); ++f) {
    std::vector<Pose> objects;
    for (std::size_t k = 0; k + 1 < path.size(); ++k) objects.push_back(interpolatePose(path[k], path[k + 1], fractions[f]));
    worst = std::max(worst, worstResidual(s, objects, along[f]));
  }
  return worst;
}

double worstHalfwayResidual(const planning::PlanningScene& s, const std::vector<Pose>& path,
                            const std::vector<std::vector<JointVector>>& q) {
  constexpr double kHalfway[] = {0.5};
  return worstInterpolatedResidual(s, path, q, kHalfway);
}

TEST(PathRefinement, WaypointsWhereTheInterpolationLeavesTheClosedChain) {
  const auto& s = test::shippedPlanningScene("a");
  auto r = rawPath(s);
  ASSERT_TRUE(r.ok) << r.failure;
  RefinementParams params;
  params.interpolationTolerance = 2e-4;
  const double before = worstHalfwayResidual(s, r.objectPath, r.configurations);
  ASSERT_GT(before, params.interpolationTolerance);  // else this test proves nothing
  const std::size_t count = r.configurations.size();
  const long inserted = refineInterpolation(s, r.objectPath, r.configurations, r.metrics, TrackingParams{}, params);
  EXPECT_GT(inserted, 0);
  EXPECT_EQ(r.configurations.size(), count + static_cast<std::size_t>(inserted));
  EXPECT_EQ(r.objectPath.size(), r.configurations.size());
  EXPECT_EQ(r.metrics.size(), r.configurations.size());
  EXPECT_LT(worstResidual(s, r.objectPath, r.configurations), 1e-3);  // new waypoints hold the grasp (IK)
  EXPECT_LE(worstHalfwayResidual(s, r.objectPath, r.configurations), params.interpolationTolerance);
  // Off: nothing changes.
  params.interpolationTolerance = 0.0;
  EXPECT_EQ(refineInterpolation(s, r.objectPath, r.configurations, r.metrics, TrackingParams{}, params), 0);
  RefinementParams bad;
  bad.interpolationRounds = -1;
  EXPECT_FALSE(bad.validate().empty());
}

Pose poseOf(double x, double y, double z, double qw, double qx, double qy, double qz) {
  Pose p = Pose::Identity();
  p.translation() = Eigen::Vector3d(x, y, z);
  p.linear() = Eigen::Quaterniond(qw, qx, qy, qz).normalized().toRotationMatrix();
  return p;
}

JointVector joints(std::initializer_list<double> values) {
  JointVector q(static_cast<Eigen::Index>(values.size()));
  Eigen::Index j = 0;
  for (const double v : values) q[j++] = v;
  return q;
}

// One interval of a scene-(d) plan (seed 1, one thread), both ends exact: r3's shoulder pan sits
// at its +2π limit at both, so between them its arm cannot hold the grasp from the interpolated
// base; with the base free a few millimetres it can.
TEST(PathRefinement, AnArmAtItsLimitBetweenWaypointsGetsItsBaseMoved) {
  const auto& s = test::shippedPlanningScene("d");
  std::vector<Pose> path = {poseOf(19.194472574746069, 7.8425865948394708, 1.0191744880494098, 0.99597161565295989,
                                   -0.036942940678046716, 0.0084569542672958565, 0.081266474466485689),
                            poseOf(19.21799467381085, 7.8349304837581091, 1.0180795061133892, 0.99582215070167091,
                                   -0.037453721498012231, 0.0084314109313650618, 0.082851519162623261),
                            poseOf(19.234294711855057, 7.8325381231598374, 1.017950366784008, 0.99540465423487268,
                                   -0.037227613078163191, 0.0081858458555846333, 0.087844584805693557)};
  std::vector<std::vector<JointVector>> q = {
      {joints({17.073217078430297, 7.5912099839268476, -0.014906463962199497, -0.13685046648367866, -1.2525118412137248,
               1.2173870680953791, -3.0824323810170724, -1.2571190995377042, 1.4910841225413378}),
       joints({21.522648740739605, 8.3246326806701063, -3.0742311756544849, -0.38214199751416539, 1.5052333560894557,
               -1.8333757884696218, 1.4968463577303512, -0.099332070710824255, 1.0278949293038122, -1.1834147120117695}),
       joints({18.486033837822418, 9.1141222382974156, -0.80202661453901825, 6.1467341935602704, 6.2831999999999999,
               -1.0238269134913289, -2.1987515822320818, -2.0381381280190141, -3.2010499526145502})},
      {joints({17.094610715930717, 7.5709361396567774, -0.0016114260132492897, -0.13892898661750366, -1.2447787270868524,
               1.2093522039879903, -3.0820303133939104, -1.2651628939659987, 1.4902497854061065}),
       joints({21.54436722235069, 8.3252938700914019, -3.0693775553735692, -0.38306496808163404, 1.5074149472570517,
               -1.8342115172293851, 1.4966444965805448, -0.10182712771813493, 1.0291242342888633, -1.181397657950245}),
       joints({18.50314001935563, 9.1058171447222058, -0.79897804048472776, 6.1483948131029829, 6.2831999999999999,
               -1.0149208785395429, -2.2088286270746988, -2.0396002978266541, -3.2018351220371835})},
      {joints({17.111974574432928, 7.5425610942222825, 0.016351006445064792, -0.1405940676284384, -1.2395898066858784,
               1.203148133614087, -3.0812487347591544, -1.2714208628679158, 1.4909877177822153}),
       joints({21.555403238276799, 8.3457062267014308, -3.0608878735124261, -0.38153779490176154, 1.5071112369309194,
               -1.834250087718539, 1.4970806143903859, -0.10135037716374357, 1.0294082315926021, -1.1820308339643029}),
       joints({18.506779660908492, 9.0961563282650744, -0.78896185934829288, 6.1484004620967472, 6.2827424404366443,
               -1.0146479411611127, -2.2080583621183205, -2.0396254557013886, -3.201405332204752})}};
  std::vector<std::vector<MetricValue>> metrics(3, std::vector<MetricValue>(3));
  ASSERT_LT(worstResidual(s, path, q), 1e-3);  // the ends hold the grasp
  const RefinementParams params;
  const double before = worstHalfwayResidual(s, path, q);
  ASSERT_GT(before, params.interpolationTolerance);  // else this test proves nothing
  // Where the timed interpolation of r3 leaves the chain, its arm alone cannot hold the grasp from
  // the interpolated base (the point of the test).
  const auto& team = *s.problem->team;
  const auto& r3 = *team.members[2].robot;
  kinematics::KinematicsWorkspace ws(r3);
  kinematics::IkParams ik;
  ik.tolerance = 0.5 * params.interpolationTolerance;
  ik.maxIterations = 200;
  const TrackingParams tracking;
  constexpr double kFractions[] = {0.25, 0.5, 0.75};
  const auto along = trajectory::teamPointsWithinIntervals(team, q, kFractions);
  int armOnlyFails = 0;
  for (std::size_t f = 0; f < std::size(kFractions); ++f) {
    for (std::size_t k = 0; k + 1 < q.size(); ++k) {
      const Pose grasp = team.graspInWorld(2, interpolatePose(path[k], path[k + 1], kFractions[f]));
      if (poseError(grasp, kinematics::endEffectorPose(r3, along[f][k][2], ws)).head<3>().norm() <= params.interpolationTolerance) continue;
      const auto armOnly = kinematics::solveIk(r3, grasp, along[f][k][2], kinematics::IkMode::BaseFixed, ik, ws);
      if (!(armOnly.status == kinematics::IkStatus::Solved && withinStepLimits(q[k][2], armOnly.q, tracking) &&
            withinStepLimits(armOnly.q, q[k + 1][2], tracking))) {
        ++armOnlyFails;
      }
    }
  }
  ASSERT_GT(armOnlyFails, 0);
  const long inserted = refineInterpolation(s, path, q, metrics, tracking, params);
  EXPECT_GT(inserted, 0);
  EXPECT_LT(worstResidual(s, path, q), 1e-3);
  EXPECT_LE(worstHalfwayResidual(s, path, q), params.interpolationTolerance);
  for (std::size_t k = 1; k < q.size(); ++k) EXPECT_TRUE(withinStepLimits(q[k - 1][2], q[k][2], tracking));
}

// A waypoint resolved a little elsewhere in its self-motion than its neighbours (seen on scene
// (d): an iiwa's joints 0.005 rad off their line over 2 cm of object motion) leaves the timed
// interpolation off on both sides of it. Waypoints inserted beside it only move the kink — the
// spline's tangents come from the neighbours — and on the whole (d) plan ten rounds of them left
// 2.3 mm; solved again from its neighbours' interpolation, it lies in line with them.
TEST(PathRefinement, AWaypointOutOfLineWithItsNeighboursIsSolvedAgainNotSurrounded) {
  const auto& s = test::shippedPlanningScene("a");
  auto r = rawPath(s);
  ASSERT_TRUE(r.ok) << r.failure;
  const RefinementParams params;
  refineInterpolation(s, r.objectPath, r.configurations, r.metrics, TrackingParams{}, params);
  constexpr double kQuarters[] = {0.25, 0.5, 0.75};
  ASSERT_LE(worstInterpolatedResidual(s, r.objectPath, r.configurations, kQuarters), params.interpolationTolerance);
  // The iiwa (r1, seven joints) at the middle waypoint: the same grasp from its base 2 cm aside
  // and its elbow turned away.
  const std::size_t j = r.configurations.size() / 2;
  const auto& iiwa = *s.problem->team->members[0].robot;
  ASSERT_EQ(iiwa.armDof(), 7);
  kinematics::KinematicsWorkspace ws(iiwa);
  JointVector seed = r.configurations[j][0];
  seed[1] += 0.02;
  seed[kBaseDof + 2] += 0.05;
  kinematics::IkParams ik;
  ik.tolerance = 1e-5;
  ik.maxIterations = 200;
  const Pose grasp = s.problem->team->graspInWorld(0, r.objectPath[j]);
  const auto moved = kinematics::solveIk(iiwa, grasp, seed, kinematics::IkMode::BaseFixed, ik, ws);
  ASSERT_EQ(moved.status, kinematics::IkStatus::Solved);
  r.configurations[j][0] = moved.q;
  const auto before = r.configurations;
  ASSERT_GT(worstInterpolatedResidual(s, r.objectPath, r.configurations, kQuarters), 2.0 * params.interpolationTolerance);
  const long inserted = refineInterpolation(s, r.objectPath, r.configurations, r.metrics, TrackingParams{}, params);
  EXPECT_EQ(inserted, 0);  // put back in line, not surrounded
  EXPECT_LE(worstInterpolatedResidual(s, r.objectPath, r.configurations, kQuarters), params.interpolationTolerance);
  EXPECT_LT(worstResidual(s, r.objectPath, r.configurations), 1e-3);
  ASSERT_EQ(r.configurations.size(), before.size());
  EXPECT_GT((r.configurations[j][0] - before[j][0]).norm(), 0.01);
}

// Four waypoints of a strict scene-(d) plan (seed 9, one thread), all exact, each robot's f_RC
// recorded (r3's 0.37–0.39: the floor is theirs); between the middle two the interpolation is off
// by 1.5 mm. The configuration solved there from the interpolated one dips below the floor
// min(both neighbours', thres); solved from a neighbour's own configuration, nearer to where f_RC
// is high, it does not. Without that, strict plans kept 1.5–3.4 mm between such waypoints at
// 100 Hz.
TEST(PathRefinement, AWaypointBelowTheFloorFromTheInterpolationIsSolvedFromANeighbour) {
  const auto& s = test::shippedPlanningScene("d");
  std::vector<Pose> path = {
      poseOf(15.927652686013097, 8.9540721965152876, 0.81207964420402345, 0.97913684877214435, -0.023944416298854885,
             -0.029811591614678758, -0.19957195521931861),
      poseOf(15.951346834045202, 8.9579239707919491, 0.81029518846819948, 0.97875027127912728, -0.024138552866737856,
             -0.029810621224972644, -0.20143625194764664),
      poseOf(15.969843889385483, 8.9423174995754593, 0.81513130912663345, 0.97845647867054408, -0.024286175316490452,
             -0.029726913235873297, -0.2028531776078519),
      poseOf(15.988340944725763, 8.9267110283589695, 0.81996742978506731, 0.97816060900253365, -0.024433746211748295,
             -0.029643142142725138, -0.20426967265298732)};
  std::vector<std::vector<JointVector>> q = {
      {joints({13.904732185363413, 9.8116087780898358, -0.40094747937707004, -0.18350160380458175, -0.84825775727409902,
               1.4924853902465922, -3.8549669749550035, -1.3877232156645647, 1.5483255101914528}),
       joints({18.135617954040583, 8.0224837738775836, 2.7389263552642871, -0.62864947888714307, 1.5406039797056699,
               -1.9991678336722249, 1.4194504659287033, -0.22279893856484673, 0.81227081796725575, -1.0167556539182157}),
       joints({16.528820632818224, 10.533887906691206, -1.9756247742501558, 6.231541102053332, 6.2831999999999999,
               -0.40292003401238657, -2.7737360301939495, -1.5176890546611055, -3.0717007586879097})},
      {joints({13.931661237860528, 9.8231568115721259, -0.40474707997323611, -0.18350101175935696, -0.84543869871537258,
               1.4934580049858743, -3.8589034713872046, -1.3877255780759135, 1.548099739018751}),
       joints({18.155749881520624, 8.0177103665621843, 2.7352230033901423, -0.62873515233709953, 1.5434463284465154,
               -1.99989386457575, 1.4179030109257513, -0.22616205198076067, 0.81208809525080494, -1.015037759450105}),
       joints({16.568707908366246, 10.532797021413355, -1.9831357865338177, 6.2230595504943214, 6.2831999999999999,
               -0.39744531451364179, -2.7794868044676666, -1.505525474232533, -3.0711134558018074})},
      {joints({13.952679735294243, 9.813377128278141, -0.40763662555619762, -0.18350135012827778, -0.85231409710776607,
               1.4908619457770014, -3.8493786488342865, -1.3877245686633581, 1.5478652601152545}),
       joints({18.17147076892315, 7.995551771652563, 2.7324146188910627, -0.6303929262491399, 1.5350626899125142,
               -1.9975208229014279, 1.4219691819599722, -0.21675060614578118, 0.81058657468285533, -1.0189973512190171}),
       joints({16.584095105959523, 10.516068302986197, -1.9809127757974234, 6.2257553552945186, 6.2831999999999999,
               -0.41036590624738256, -2.7667730923108373, -1.5133421665137001, -3.0714299449190676})},
      {joints({13.973698232727958, 9.8035974449841543, -0.41052617113915907, -0.18350168849719861, -0.85918949550015955,
               1.4882658865681286, -3.8398538262813684, -1.3877235592508028, 1.5476307812117582}),
       joints({18.187191656325677, 7.9733931767429418, 2.7296062343919831, -0.63205070016118015, 1.5266790513785131,
               -1.9951477812271057, 1.4260353529941929, -0.20733916031080166, 0.80908505411490561, -1.0229569429879295}),
       joints({16.599408879103247, 10.499113707531674, -1.9786867001678488, 6.2284496800344158, 6.2831999999999999,
               -0.42353448179799741, -2.7538155169160778, -1.5211625145846137, -3.0717490061539614})}};
  const std::vector<std::vector<double>> recorded = {
      {0.82722817957530992, 0.64924928849803532, 0.37288448216821157},
      {0.82727504981278532, 0.6490141652022019, 0.36920535225904916},
      {0.82716247986120284, 0.64889192646986205, 0.37982117750552685},
      {0.82698599196015243, 0.6487098132928476, 0.39041779511871344}};
  std::vector<std::vector<MetricValue>> metrics(recorded.size());
  for (std::size_t k = 0; k < recorded.size(); ++k) {
    for (const double v : recorded[k]) metrics[k].push_back(MetricValue{.value = v});
  }
  ASSERT_LT(worstResidual(s, path, q), 1e-3);  // the waypoints hold the grasp
  RefinementParams params;
  params.metricFloor = 0.4;  // strict_threshold's thres
  constexpr double kQuarters[] = {0.25, 0.5, 0.75};
  // Else this test proves nothing.
  ASSERT_GT(worstInterpolatedResidual(s, path, q, kQuarters), 2.0 * params.interpolationTolerance);
  const std::vector<Pose> original = path;
  EXPECT_GT(refineInterpolation(s, path, q, metrics, TrackingParams{}, params), 0);
  EXPECT_EQ(insertedDips(original, path, metrics, params.metricFloor), 0);
  EXPECT_LE(worstInterpolatedResidual(s, path, q, kQuarters), params.interpolationTolerance);
  EXPECT_LT(worstResidual(s, path, q), 1e-3);
}

TEST(PathRefinement, AnyThreadCountGivesTheSameRefinedPath) {
  const auto& s = test::shippedPlanningScene("a");
  const auto raw = rawPath(s);
  ASSERT_TRUE(raw.ok) << raw.failure;
  RefinementParams params;
  params.maxAngleStep = 0.01;
  params.interpolationTolerance = 2e-4;
  const auto refined = [&](int threads) {
    auto r = raw;
    const long steps = refineCompositePath(s, r.objectPath, r.configurations, r.metrics, TrackingParams{}, params, threads);
    EXPECT_GT(steps, 0);
    const auto stepped = r.configurations;
    refineInterpolation(s, r.objectPath, r.configurations, r.metrics, TrackingParams{}, params, threads);
    EXPECT_FALSE(r.configurations == stepped);  // waypoints inserted or solved again
    return r;
  };
  const auto one = refined(1);
  for (const int threads : {2, 3}) {
    const auto many = refined(threads);
    ASSERT_EQ(many.configurations.size(), one.configurations.size()) << threads << " threads";
    for (std::size_t k = 0; k < one.configurations.size(); ++k) {
      EXPECT_EQ(many.objectPath[k].matrix(), one.objectPath[k].matrix()) << "waypoint " << k;
      EXPECT_EQ(many.configurations[k], one.configurations[k]) << "waypoint " << k;
      for (std::size_t i = 0; i < one.metrics[k].size(); ++i) EXPECT_EQ(many.metrics[k][i].value, one.metrics[k][i].value);
    }
  }
}

}  // namespace
}  // namespace m3plan::redundancy
