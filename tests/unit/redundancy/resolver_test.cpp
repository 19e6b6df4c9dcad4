// Grasp tracking and the decentralized layer (Eq. (13)): continuity, closed chain, improvement.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "common/test_planning.hpp"
#include "m3plan/kinematics/forward_kinematics.hpp"
#include "m3plan/kinematics/inverse_kinematics.hpp"
#include "m3plan/planning/base_candidate.hpp"
#include "m3plan/redundancy/nominal_formation.hpp"
#include "m3plan/redundancy/redundancy_resolver.hpp"

namespace m3plan::redundancy {
namespace {

double residual(const planning::PlanningScene& s, int robot, const JointVector& q, const Pose& object) {
  kinematics::KinematicsWorkspace ws(*s.problem->team->members[static_cast<std::size_t>(robot)].robot);
  const Pose tip = kinematics::endEffectorPose(*s.problem->team->members[static_cast<std::size_t>(robot)].robot, q, ws);
  return poseError(s.problem->team->graspInWorld(robot, object), tip).norm();
}

/// The object 5 cm further along x: one step of the decentralized layer.
Pose fiveCentimetresAlongX(const Pose& from) {
  Pose to = from;
  to.translation() += Eigen::Vector3d(0.05, 0.0, 0.0);
  return to;
}

TEST(GraspTracking, FollowsASmallObjectMotionWithoutAJump) {
  const auto& s = test::shippedPlanningScene("b");
  collision::TeamWorkspace ws(*s.problem->team);
  const Pose from = s.problem->startObjectPose;
  Pose to = from;
  to.translation() += Eigen::Vector3d(0.04, 0.01, 0.01);
  const TrackingParams params;
  for (int i = 0; i < 2; ++i) {
    const JointVector& q0 = s.problem->startConfigurations[static_cast<std::size_t>(i)];
    const auto r = trackGrasp(s, i, q0, s.problem->team->graspInWorld(i, from), s.problem->team->graspInWorld(i, to), to,
                              Eigen::Vector3d::Zero(), params, ws);
    ASSERT_TRUE(r.ok) << r.reason;
    EXPECT_TRUE(withinStepLimits(q0, r.q, params));
    EXPECT_LT(residual(s, i, r.q, to), 1e-3);
    EXPECT_GT((r.q.head<2>() - q0.head<2>()).norm(), 0.02);  // the base travels with the object
  }
}

TEST(GraspTracking, ATeleportIsRefused) {
  const auto& s = test::shippedPlanningScene("b");
  collision::TeamWorkspace ws(*s.problem->team);
  const Pose from = s.problem->startObjectPose;
  Pose to = from;
  to.translation().x() += 1.0;
  TrackingParams params;
  params.recentering = 0.0;
  const auto r = trackGrasp(s, 0, s.problem->startConfigurations[0], s.problem->team->graspInWorld(0, from),
                            s.problem->team->graspInWorld(0, to), to, Eigen::Vector3d::Zero(), params, ws);
  EXPECT_FALSE(r.ok);
}

TEST(RedundancyResolution, NeverWorseThanTrackingAndKeepsTheChainClosed) {
  const auto& s = test::shippedPlanningScene("c");
  collision::TeamWorkspace ws(*s.problem->team);
  const Pose from = s.problem->startObjectPose;
  const Pose to = fiveCentimetresAlongX(from);
  ResolverParams plain;
  plain.maxEvaluations = 0;  // tracking only
  ResolverParams optimised;
  optimised.optimizeOnlyWhenDegraded = false;  // Nelder–Mead at every call
  for (int i = 0; i < s.problem->team->size(); ++i) {
    const JointVector& q0 = s.problem->startConfigurations[static_cast<std::size_t>(i)];
    const auto base = resolveRedundancy(s, i, q0, from, to, plain, ws);
    const auto best = resolveRedundancy(s, i, q0, from, to, optimised, ws);
    ASSERT_TRUE(base.ok && best.ok);
    EXPECT_GE(best.metric.value, base.metric.value - 1e-12);
    EXPECT_GT(best.evaluations, 0);
    EXPECT_LT(residual(s, i, best.q, to), 1e-3);
    EXPECT_TRUE(withinStepLimits(q0, best.q, optimised.tracking));
  }
}

TEST(RedundancyResolution, OptimisesOnlyWhenTrackingLosesGround) {
  const auto& s = test::shippedPlanningScene("c");
  collision::TeamWorkspace ws(*s.problem->team);
  const Pose from = s.problem->startObjectPose;
  const Pose to = fiveCentimetresAlongX(from);
  const ResolverParams params;  // default: optimise when degraded
  int optimised = 0, skipped = 0;
  for (int i = 0; i < s.problem->team->size(); ++i) {
    const JointVector& q0 = s.problem->startConfigurations[static_cast<std::size_t>(i)];
    kinematics::KinematicsWorkspace kws(*s.problem->team->members[static_cast<std::size_t>(i)].robot);
    kinematics::computeFrames(*s.problem->team->members[static_cast<std::size_t>(i)].robot, q0, kws);
    const double before = s.metric->evaluate({i, q0, kws, from}).value;
    ResolverParams trackingOnly = params;
    trackingOnly.maxEvaluations = 0;
    const double tracked = resolveRedundancy(s, i, q0, from, to, trackingOnly, ws).metric.value;
    const auto r = resolveRedundancy(s, i, q0, from, to, params, ws);
    ASSERT_TRUE(r.ok);
    if (tracked < before) {
      EXPECT_GT(r.evaluations, 0) << "robot " << i;
      ++optimised;
    } else {
      EXPECT_EQ(r.evaluations, 0) << "robot " << i;
      ++skipped;
    }
  }
  EXPECT_EQ(optimised + skipped, s.problem->team->size());
}

TEST(RedundancyResolution, AFloorOptimisesExactlyWhereTrackingFallsToIt) {
  const auto& s = test::shippedPlanningScene("c");
  collision::TeamWorkspace ws(*s.problem->team);
  const Pose from = s.problem->startObjectPose;
  const Pose to = fiveCentimetresAlongX(from);
  for (int i = 0; i < s.problem->team->size(); ++i) {
    const JointVector& q0 = s.problem->startConfigurations[static_cast<std::size_t>(i)];
    ResolverParams trackingOnly;
    trackingOnly.maxEvaluations = 0;
    const double tracked = resolveRedundancy(s, i, q0, from, to, trackingOnly, ws).metric.value;
    ResolverParams below = trackingOnly;
    below.maxEvaluations = 24;
    below.optimizeBelow = 0.5 * tracked;  // tracking beats the floor: no optimisation
    EXPECT_EQ(resolveRedundancy(s, i, q0, from, to, below, ws).evaluations, 0) << "robot " << i;
    below.optimizeBelow = tracked;  // tracking only reaches it: optimise
    const auto r = resolveRedundancy(s, i, q0, from, to, below, ws);
    EXPECT_GT(r.evaluations, 0) << "robot " << i;
    EXPECT_GE(r.metric.value, tracked - 1e-12);
  }
}

TEST(RedundancyResolution, TheRescueSearchesAgainOnlyWhereTheOptimumStaysAtTheFloor) {
  const auto& s = test::shippedPlanningScene("c");
  collision::TeamWorkspace ws(*s.problem->team);
  const Pose from = s.problem->startObjectPose;
  const Pose to = fiveCentimetresAlongX(from);
  for (int i = 0; i < s.problem->team->size(); ++i) {
    const JointVector& q0 = s.problem->startConfigurations[static_cast<std::size_t>(i)];
    ResolverParams once;
    once.optimizeBelow = 1.0;  // f_RC ≤ 1 always: optimise, and the optimum never beats the floor
    const auto first = resolveRedundancy(s, i, q0, from, to, once, ws);
    ASSERT_TRUE(first.ok) << first.reason;
    ResolverParams rescued = once;
    rescued.rescueEvaluations = 96;
    const auto second = resolveRedundancy(s, i, q0, from, to, rescued, ws);
    ASSERT_TRUE(second.ok) << second.reason;
    EXPECT_GT(second.evaluations, first.evaluations) << "robot " << i;
    EXPECT_LE(second.evaluations, first.evaluations + rescued.rescueEvaluations) << "robot " << i;
    EXPECT_GE(second.metric.value, first.metric.value - 1e-12) << "robot " << i;  // it starts from the optimum
    EXPECT_LT(residual(s, i, second.q, to), 1e-3);
    // A floor the first optimum beats: no second search.
    ResolverParams lowFloor = once;
    lowFloor.optimizeBelow = 0.999 * first.metric.value;
    ResolverParams lowFloorRescued = lowFloor;
    lowFloorRescued.rescueEvaluations = 96;
    EXPECT_EQ(resolveRedundancy(s, i, q0, from, to, lowFloorRescued, ws).evaluations,
              resolveRedundancy(s, i, q0, from, to, lowFloor, ws).evaluations)
        << "robot " << i;
  }
  ResolverParams bad;
  bad.rescueEvaluations = -1;
  EXPECT_EQ(bad.validate(), "resolver.rescue_evaluations must be ≥ 0");
}

TEST(GraspTracking, KeepsTheBaseClearance) {
  const auto& s = test::shippedPlanningScene("b");
  collision::TeamWorkspace ws(*s.problem->team);
  const Pose from = s.problem->startObjectPose;
  Pose to = from;
  to.translation() += Eigen::Vector3d(0.04, 0.0, 0.0);
  const JointVector& q0 = s.problem->startConfigurations[0];
  TrackingParams params;
  const auto r = trackGrasp(s, 0, q0, s.problem->team->graspInWorld(0, from), s.problem->team->graspInWorld(0, to), to,
                            Eigen::Vector3d::Zero(), params, ws);
  ASSERT_TRUE(r.ok) << r.reason;
  const double clearance = s.checker->baseClearance(0, r.q[0], r.q[1], r.q[2]);
  EXPECT_GE(clearance, params.minBaseClearance);
  EXPECT_TRUE(baseClearEnough(s, 0, r.q, params));
  // Asking for more clearance than any base within one step has refuses the step.
  params.minBaseClearance = clearance + 1.0;
  EXPECT_FALSE(baseClearEnough(s, 0, r.q, params));
  const auto refused = trackGrasp(s, 0, q0, s.problem->team->graspInWorld(0, from), s.problem->team->graspInWorld(0, to),
                                  to, Eigen::Vector3d::Zero(), params, ws);
  EXPECT_FALSE(refused.ok);
}

TEST(RedundancyResolution, PathIsResolvedAndTimeParameterised) {
  const auto& s = test::shippedPlanningScene("a");
  std::vector<Pose> path;
  for (int k = 0; k <= 20; ++k) {
    Pose p = s.problem->startObjectPose;
    p.translation().x() += 0.04 * k;
    path.push_back(p);
  }
  const auto r = resolvePath(s, path, s.problem->startConfigurations, ResolverParams{});
  ASSERT_TRUE(r.ok) << r.failure;
  ASSERT_EQ(r.configurations.size(), path.size());
  ASSERT_EQ(r.times.size(), path.size());
  for (std::size_t k = 1; k < path.size(); ++k) {
    EXPECT_GT(r.times[k], r.times[k - 1]);
    for (int i = 0; i < 2; ++i) EXPECT_LT(residual(s, i, r.configurations[k][static_cast<std::size_t>(i)], path[k]), 1e-3);
  }
  // 0.8 m at the 1 m/s base limit takes at least 0.8 s.
  EXPECT_GE(r.times.back(), 0.8 - 1e-9);

  // Untimed (the planner times the path beside its validation): the same configurations, and
  // timeTeamPath gives the timing resolvePath would have.
  ResolverParams untimed;
  untimed.timePath = false;
  const auto u = resolvePath(s, path, s.problem->startConfigurations, untimed);
  ASSERT_TRUE(u.ok) << u.failure;
  EXPECT_TRUE(u.times.empty());
  EXPECT_TRUE(u.timing.times.empty());
  ASSERT_EQ(u.configurations, r.configurations);
  EXPECT_EQ(trajectory::timeTeamPath(*s.problem->team, u.configurations).times, r.times);
}

/// The object from its start `last` waypoints along x, `step` [m] apart.
std::vector<Pose> alongX(const planning::PlanningScene& s, int last, double step) {
  std::vector<Pose> path;
  for (int k = 0; k <= last; ++k) {
    Pose p = s.problem->startObjectPose;
    p.translation().x() += step * k;
    path.push_back(p);
  }
  return path;
}

/// One configuration per waypoint: smoothing and both refinements off.
/// Eq. (13) as resolvePath solves it, without the post-processing, at every waypoint.
ResolverParams unrefined() {
  ResolverParams p;
  p.smoothing.passes = 0;
  p.refinement.maxAngleStep = 0.0;
  p.refinement.interpolationTolerance = 0.0;
  p.optimizationStride = 1;
  return p;
}

TEST(RedundancyResolution, FormationHintsPullTheBases) {
  const auto& s = test::shippedPlanningScene("a");
  const auto& team = *s.problem->team;
  const auto path = alongX(s, 30, 0.04);
  ResolverParams tracking = unrefined();  // the easing is tracking's; Eq. (13) would move the bases too
  tracking.maxEvaluations = 0;
  const auto plain = resolvePath(s, path, s.problem->startConfigurations, tracking);
  ASSERT_TRUE(plain.ok) << plain.failure;
  // Ask each base to stand 0.2 rad turned from where it ended, relative to its grasp.
  PathHints hints;
  std::vector<Eigen::Vector3d> target;
  for (int i = 0; i < team.size(); ++i) {
    const JointVector& q = plain.configurations.back()[static_cast<std::size_t>(i)];
    target.push_back(NominalFormation::relativeBase(team.graspInWorld(i, path.back()), q[0], q[1], q[2]) +
                     Eigen::Vector3d(0.0, 0.0, 0.2));
  }
  hints.formation.assign(path.size(), target);
  const auto pulled = resolvePath(s, path, s.problem->startConfigurations, tracking, nullptr, &hints);
  ASSERT_TRUE(pulled.ok) << pulled.failure;
  for (int i = 0; i < team.size(); ++i) {
    const auto yawOffset = [&](const PathResolution& r) {
      const JointVector& q = r.configurations.back()[static_cast<std::size_t>(i)];
      return NominalFormation::relativeBase(team.graspInWorld(i, path.back()), q[0], q[1], q[2]).z();
    };
    const double goal = target[static_cast<std::size_t>(i)].z();
    EXPECT_LT(std::abs(std::remainder(yawOffset(pulled) - goal, 2 * std::numbers::pi)),
              0.5 * std::abs(std::remainder(yawOffset(plain) - goal, 2 * std::numbers::pi)))
        << "robot " << i << ": " << yawOffset(plain) << " → " << yawOffset(pulled) << ", asked " << goal;
  }
  // Hints of the wrong length are a programming error.
  hints.formation.pop_back();
  EXPECT_THROW(resolvePath(s, path, s.problem->startConfigurations, tracking, nullptr, &hints), std::invalid_argument);
}

/// Scene (a)'s object pushed 0.24 m along x from its start, in six steps.
std::vector<Pose> pushedAlongX(const planning::PlanningScene& s) {
  std::vector<Pose> path;
  for (int k = 0; k <= 6; ++k) {
    Pose p = s.problem->startObjectPose;
    p.translation().x() += 0.04 * k;
    path.push_back(p);
  }
  return path;
}

/// Each robot's best and worst configuration (f_RC,i) at waypoint `k` of a resolution with the
/// base moved 3 cm from the resolved one in each of eight directions, the arm solved by IK to hold
/// the grasp (the resolved configuration itself when no move solves).
struct NearbyConfigurations {
  std::vector<JointVector> best, worst;
  std::vector<double> bestValue, worstValue;
};
NearbyConfigurations nearbyConfigurations(const planning::PlanningScene& s, const std::vector<Pose>& path,
                                          const PathResolution& resolved, std::size_t k) {
  const auto& team = *s.problem->team;
  collision::TeamWorkspace ws(team);
  NearbyConfigurations out;
  for (int i = 0; i < team.size(); ++i) {
    const auto& model = *team.members[static_cast<std::size_t>(i)].robot;
    auto& kws = ws.robots[static_cast<std::size_t>(i)];
    const JointVector& q = resolved.configurations[k][static_cast<std::size_t>(i)];
    out.best.push_back(q);
    out.worst.push_back(q);
    out.bestValue.push_back(-1.0);
    out.worstValue.push_back(2.0);
    for (int d = 0; d < 8; ++d) {
      JointVector seed = q;
      seed[0] += 0.03 * std::cos(d * std::numbers::pi / 4);
      seed[1] += 0.03 * std::sin(d * std::numbers::pi / 4);
      const auto ik = kinematics::solveIk(model, team.graspInWorld(i, path[k]), seed, kinematics::IkMode::BaseFixed,
                                          TrackingParams{}.ik, kws);
      if (ik.status != kinematics::IkStatus::Solved) continue;
      kinematics::computeFrames(model, ik.q, kws);
      const double value = planning::safeMetric(s, i, ik.q, path[k], kws).value;
      if (value > out.bestValue.back()) out.best.back() = ik.q, out.bestValue.back() = value;
      if (value < out.worstValue.back()) out.worst.back() = ik.q, out.worstValue.back() = value;
    }
  }
  return out;
}

/// The highest f_RC,i of any robot at waypoint k (a threshold just above it no robot beats there).
double highestMetricAt(const PathResolution& r, std::size_t k) {
  double highest = 0.0;
  for (const auto& m : r.metrics[k]) highest = std::max(highest, m.value);
  return highest;
}

TEST(RedundancyResolution, AWitnessOneStepAwayIsTakenWhereItScoresHigher) {
  const auto& s = test::shippedPlanningScene("a");
  const auto& team = *s.problem->team;
  const std::vector<Pose> path = pushedAlongX(s);
  ResolverParams tracking = unrefined();
  tracking.maxEvaluations = 0;
  const auto tracked = resolvePath(s, path, s.problem->startConfigurations, tracking);
  ASSERT_TRUE(tracked.ok) << tracked.failure;
  // Candidate witnesses at the last waypoint: the best and the worst nearby configurations
  // against tracking's.
  const std::size_t last = path.size() - 1;
  collision::TeamWorkspace ws(team);
  const auto [best, worst, bestValue, worstValue] = nearbyConfigurations(s, path, tracked, last);
  const auto resolveWith = [&](const std::vector<JointVector>& witnesses) {
    PathHints hints;
    hints.witnesses.resize(path.size());
    hints.witnesses[last] = witnesses;
    return resolvePath(s, path, s.problem->startConfigurations, tracking, nullptr, &hints);
  };
  int taken = 0, refused = 0;
  for (const auto* candidates : {&best, &worst}) {
    const auto hinted = resolveWith(*candidates);
    ASSERT_TRUE(hinted.ok) << hinted.failure;
    for (std::size_t i = 0; i < 2; ++i) {
      const JointVector& w = (*candidates)[i];
      kinematics::computeFrames(*team.members[i].robot, w, ws.robots[i]);
      const bool better = planning::safeMetric(s, static_cast<int>(i), w, path[last], ws.robots[i]).value >
                          tracked.metrics[last][i].value;
      const bool near = withinStepLimits(tracked.configurations[last - 1][i], w, tracking.tracking);
      const bool isWitness = (hinted.configurations[last][i] - w).cwiseAbs().maxCoeff() < 1e-12;
      EXPECT_EQ(isWitness, better && near) << "robot " << i;
      taken += isWitness;
      refused += !isWitness;
      EXPECT_GE(hinted.metrics[last][i].value, tracked.metrics[last][i].value);  // never worse
    }
  }
  EXPECT_GT(taken, 0);  // else this test proves nothing
  EXPECT_GT(refused, 0);
}

TEST(RedundancyResolution, TheFollowedConfigurationIsTriedWhereTheWitnessLeavesARobotAtTheThreshold) {
  // At the last waypoint the ASR witness scores lower than tracking (never taken); the followed
  // configuration scores higher, one step away: taken when the robot is at or below the
  // threshold, left when followed configurations are not given.
  const auto& s = test::shippedPlanningScene("a");
  const std::vector<Pose> path = pushedAlongX(s);
  ResolverParams tracking = unrefined();
  tracking.maxEvaluations = 0;
  tracking.repositionReach = 0.0;  // what follows neither hint: the next test
  const auto tracked = resolvePath(s, path, s.problem->startConfigurations, tracking);
  ASSERT_TRUE(tracked.ok) << tracked.failure;
  const std::size_t last = path.size() - 1;
  const auto [best, worst, bestValue, worstValue] = nearbyConfigurations(s, path, tracked, last);
  // A threshold no robot's tracked configuration beats.
  const double threshold = highestMetricAt(tracked, last);
  const auto resolveWith = [&](bool withFollowed) {
    PathHints hints;
    hints.threshold = threshold + 1e-9;
    hints.witnesses.resize(path.size());
    hints.witnesses[last] = worst;
    if (withFollowed) {
      hints.followed.resize(path.size());
      hints.followed[last] = best;
    }
    return resolvePath(s, path, s.problem->startConfigurations, tracking, nullptr, &hints);
  };
  const auto without = resolveWith(false), with = resolveWith(true);
  ASSERT_TRUE(without.ok && with.ok);
  int taken = 0;
  for (std::size_t i = 0; i < 2; ++i) {
    const bool better = bestValue[i] > tracked.metrics[last][i].value;
    const bool near = withinStepLimits(tracked.configurations[last - 1][i], best[i], tracking.tracking);
    EXPECT_LT((without.configurations[last][i] - tracked.configurations[last][i]).cwiseAbs().maxCoeff(), 1e-12) << "robot " << i;
    const bool isFollowed = (with.configurations[last][i] - best[i]).cwiseAbs().maxCoeff() < 1e-12;
    EXPECT_EQ(isFollowed, better && near) << "robot " << i;
    taken += isFollowed;
  }
  EXPECT_GT(taken, 0);  // else this test proves nothing
}

TEST(RedundancyResolution, ARobotBelowTheThresholdAtACheckedStateRepositionsThereWhileTheObjectWaits) {
  // At the last waypoint, a checked state, the witnesses score lower than tracking and the
  // threshold is just above what tracking reaches: each robot moves there, the object still, to a
  // better configuration of its own, in steps within the step limits, the grasp held at each.
  const auto& s = test::shippedPlanningScene("a");
  const std::vector<Pose> path = pushedAlongX(s);
  ResolverParams params = unrefined();
  params.maxEvaluations = 0;
  params.repositionReach = 0.0;
  const auto tracked = resolvePath(s, path, s.problem->startConfigurations, params);
  ASSERT_TRUE(tracked.ok) << tracked.failure;
  const std::size_t last = path.size() - 1;
  const auto nearby = nearbyConfigurations(s, path, tracked, last);
  PathHints hints;
  hints.threshold = highestMetricAt(tracked, last) + 1e-9;
  hints.witnesses.resize(path.size());
  hints.witnesses[last] = nearby.worst;
  params.repositionReach = ResolverParams{}.repositionReach;
  const auto moved = resolvePath(s, path, s.problem->startConfigurations, params, nullptr, &hints);
  ASSERT_TRUE(moved.ok) << moved.failure;
  ASSERT_GT(moved.repositions, 0);
  // The path up to the checked state as before; its pose then repeated while robots move.
  ASSERT_GT(moved.objectPath.size(), path.size());
  for (std::size_t k = 0; k < moved.objectPath.size(); ++k) {
    EXPECT_TRUE(moved.objectPath[k].isApprox(path[std::min(k, last)], 1e-12)) << "waypoint " << k;
  }
  for (std::size_t k = 0; k <= last; ++k) {
    for (std::size_t i = 0; i < 2; ++i) {
      EXPECT_LT((moved.configurations[k][i] - tracked.configurations[k][i]).cwiseAbs().maxCoeff(), 1e-12) << k << " " << i;
    }
  }
  int above = 0;
  for (std::size_t i = 0; i < 2; ++i) {
    for (std::size_t k = last + 1; k < moved.configurations.size(); ++k) {
      EXPECT_TRUE(withinStepLimits(moved.configurations[k - 1][i], moved.configurations[k][i], params.tracking)) << k << " " << i;
      EXPECT_LT(residual(s, static_cast<int>(i), moved.configurations[k][i], path[last]), 1e-3) << k << " " << i;
    }
    EXPECT_GE(moved.metrics.back()[i].value, tracked.metrics[last][i].value) << "robot " << i;
    above += moved.metrics.back()[i].value > hints.threshold;
  }
  EXPECT_EQ(above, moved.repositions);  // each robot that moved beats the threshold where it stops
}

TEST(RedundancyResolution, ARobotBelowTheThresholdAtACheckedStateMovesToAWitnessBeyondTheSearchReach) {
  // The robots start with their bases turned up to 1.2 rad from the start formation (as a base
  // turns to pass a gap), which costs them formation. At the last waypoint, a checked state, the
  // witnesses are the configurations of tracking from the problem's start, more than the 0.5 rad
  // the search there may turn a base away; the threshold is just above what the turned robots
  // reach, and the search finds nothing (one evaluation): a robot whose witness beats the
  // threshold turns its base back there in steps while the object waits.
  const auto& s = test::shippedPlanningScene("a");
  const auto& team = *s.problem->team;
  const std::vector<Pose> path = pushedAlongX(s);
  ResolverParams params = unrefined();
  params.maxEvaluations = 0;
  params.repositionReach = 0.0;
  const auto plain = resolvePath(s, path, s.problem->startConfigurations, params);
  ASSERT_TRUE(plain.ok) << plain.failure;
  collision::TeamWorkspace ws(team);
  std::vector<JointVector> turnedStart;
  for (int i = 0; i < team.size(); ++i) {
    // As far as 1.2 rad as the arm lets it (0.1 rad less each time).
    for (double turn = 1.2; turn > 0.55; turn -= 0.1) {
      JointVector seed = s.problem->startConfigurations[static_cast<std::size_t>(i)];
      seed[2] += turn;
      const auto ik = kinematics::solveIk(*team.members[static_cast<std::size_t>(i)].robot, team.graspInWorld(i, path.front()),
                                          seed, kinematics::IkMode::BaseFixed, TrackingParams{}.ik, ws.robots[static_cast<std::size_t>(i)]);
      if (ik.status != kinematics::IkStatus::Solved) continue;
      turnedStart.push_back(ik.q);
      break;
    }
    ASSERT_EQ(turnedStart.size(), static_cast<std::size_t>(i) + 1) << "robot " << i << ": no turned start";
  }
  const auto turned = resolvePath(s, path, turnedStart, params);
  ASSERT_TRUE(turned.ok) << turned.failure;
  const std::size_t last = path.size() - 1;
  PathHints hints;
  hints.threshold = highestMetricAt(turned, last) + 1e-9;
  hints.witnesses.resize(path.size());
  hints.witnesses[last] = plain.configurations[last];
  // Robots whose witness beats the threshold beyond the search's reach: what this test checks.
  std::vector<bool> beats;
  for (std::size_t i = 0; i < hints.witnesses[last].size(); ++i) {
    const double turn = std::remainder(plain.configurations[last][i][2] - turned.configurations[last][i][2], 2.0 * std::numbers::pi);
    beats.push_back(std::abs(turn) > 0.5 && plain.metrics[last][i].value > hints.threshold);
  }
  ASSERT_TRUE(std::find(beats.begin(), beats.end(), true) != beats.end()) << "no witness beats the threshold beyond reach: this test checks nothing";
  params.repositionReach = 0.5;
  params.repositionEvaluations = 1;
  const auto moved = resolvePath(s, path, turnedStart, params, nullptr, &hints);
  ASSERT_TRUE(moved.ok) << moved.failure;
  EXPECT_GE(moved.repositions, static_cast<int>(std::count(beats.begin(), beats.end(), true)));
  ASSERT_GT(moved.objectPath.size(), path.size());
  for (std::size_t k = last; k < moved.objectPath.size(); ++k) EXPECT_TRUE(moved.objectPath[k].isApprox(path[last], 1e-12));
  for (std::size_t i = 0; i < beats.size(); ++i) {
    if (beats[i]) {
      EXPECT_LT((moved.configurations.back()[i] - plain.configurations[last][i]).cwiseAbs().maxCoeff(), 1e-9) << "robot " << i;
      EXPECT_GT(moved.metrics.back()[i].value, hints.threshold) << "robot " << i;
    }
    for (std::size_t k = last + 1; k < moved.configurations.size(); ++k) {
      EXPECT_TRUE(withinStepLimits(moved.configurations[k - 1][i], moved.configurations[k][i], params.tracking)) << k << " " << i;
      EXPECT_LT(residual(s, static_cast<int>(i), moved.configurations[k][i], path[last]), 1e-3) << k << " " << i;
    }
  }
}

TEST(RedundancyResolution, ARobotWhoseBaseCannotTakeTheStraightWayToTheWitnessStepsBesideIt) {
  // Taken from a default plan of scene (a) (seed 29, one thread): just past the wall's gap robot
  // r1 (iiwa) arrives at a checked state with its base turned 1.46 rad and 0.87 m from where the
  // state's witness has it (f_RC 0.001, its formation factor 0.002). Moving the base straight to
  // the witness's place with the arm solved for a fixed base fails at the first step (the grasp
  // leaves the arm's reach there); whole-body IK from the blend lets the base step beside it, and
  // the robot arrives at the witness while the object waits.
  const auto& s = test::shippedPlanningScene("a");
  const auto pose = [](double x, double y, double z, double qx, double qy, double qz, double qw) {
    Pose p = Pose::Identity();
    p.translation() = Eigen::Vector3d(x, y, z);
    p.linear() = Eigen::Quaterniond(qw, qx, qy, qz).normalized().toRotationMatrix();
    return p;
  };
  const std::vector<Pose> path{
      pose(10.489703555227887, 7.061633054942904, 0.9687052001551204, 0.009957868264523115, 0.010883366849669309,
           0.8177757889781722, 0.5753478531695152),
      pose(10.491235230636816, 7.061398865222758, 0.9686832515743554, 0.009960820824196328, 0.010886139150841976,
           0.817791980389502, 0.575324735113582)};
  const auto joints = [](std::initializer_list<double> v) {
    JointVector q(static_cast<Eigen::Index>(v.size()));
    std::copy(v.begin(), v.end(), q.data());
    return q;
  };
  const std::vector<JointVector> arriving{
      joints({10.439719983325919, 5.371620936876603, 0.42122572840306188, 1.5391229399460011, 1.1510145786114574,
              -0.94184629528336139, -2.0816711496638907, -0.31170123281074136, -1.7801832198091361, 0.8495423468533071}),
      joints({9.8146021301999351, 8.9435141127745013, -1.2260112524784896, -0.18450813714729239, -1.0910780364105217,
              1.1871001925519531, -3.2337868716222951, -1.3865451849392305, -1.6007608161552425})};
  const JointVector witness = joints({11.232966363585255, 5.0111258877010689, 1.8776211639165616, 0.72046037852017031,
                                      1.3745601320082887, -1.0897387578782198, -1.52646725587064, 0.21628127516557591,
                                      -0.84902966228486487, 0.96178959380360995});
  ResolverParams params = unrefined();
  params.maxEvaluations = 0;  // plain tracking: the robots arrive as they did there
  const auto plain = resolvePath(s, path, arriving, params);
  ASSERT_TRUE(plain.ok) << plain.failure;
  PathHints hints;
  hints.threshold = 0.4;
  ASSERT_LT(plain.metrics[1][0].value, hints.threshold) << "r1 arrives above the threshold: this test checks nothing";
  hints.witnesses.resize(path.size());
  hints.witnesses[1] = {witness, plain.configurations[1][1]};
  const auto moved = resolvePath(s, path, arriving, params, nullptr, &hints);
  ASSERT_TRUE(moved.ok) << moved.failure;
  EXPECT_EQ(moved.repositions, 1);
  EXPECT_GT(moved.metrics.back()[0].value, hints.threshold);
  EXPECT_LT((moved.configurations.back()[0] - witness).cwiseAbs().maxCoeff(), 1e-9);
  for (std::size_t k = 2; k < moved.configurations.size(); ++k) {
    EXPECT_TRUE(moved.objectPath[k].isApprox(path[1], 1e-12));
    EXPECT_TRUE(withinStepLimits(moved.configurations[k - 1][0], moved.configurations[k][0], params.tracking)) << k;
    EXPECT_LT(residual(s, 0, moved.configurations[k][0], path[1]), 1e-3) << k;
  }
}

TEST(RedundancyResolution, ARobotThatCannotFollowGoesBackToTheLastCheckedStateAndFollowsOnFromWhatTheChecksFollowed) {
  // Scene (a)'s object pushed 2 m toward the workspace's edge at x = 0. Robot r1 starts with its
  // base turned (its footprint reaching further along x) and keeps it turned (no recentering); the
  // minimum base clearance lies between what the turned and the straight base keep at the end, so
  // the turned chain fails there. A checked state early on whose followed configuration is the
  // straight chain's: the robot goes back there, turns its base in place and follows on.
  const auto& s = test::shippedPlanningScene("a");
  const auto& team = *s.problem->team;
  std::vector<Pose> path;
  for (int k = 0; k <= 50; ++k) {
    Pose p = s.problem->startObjectPose;
    p.translation().x() -= 0.04 * k;
    path.push_back(p);
  }
  ResolverParams params = unrefined();
  params.maxEvaluations = 0;
  params.repositionReach = 0.0;
  params.tracking.recentering = 0.0;
  params.tracking.minBaseClearance = 0.0;
  const int r1 = 0;
  collision::TeamWorkspace ws(team);
  std::vector<JointVector> turnedStart = s.problem->startConfigurations;
  {
    JointVector seed = turnedStart[r1];
    seed[2] += 0.8;
    const auto ik = kinematics::solveIk(*team.members[r1].robot, team.graspInWorld(r1, path.front()), seed,
                                        kinematics::IkMode::BaseFixed, TrackingParams{}.ik, ws.robots[r1]);
    ASSERT_EQ(ik.status, kinematics::IkStatus::Solved);
    turnedStart[r1] = ik.q;
  }
  const auto plain = resolvePath(s, path, s.problem->startConfigurations, params);
  const auto turned = resolvePath(s, path, turnedStart, params);
  ASSERT_TRUE(plain.ok) << plain.failure;
  ASSERT_TRUE(turned.ok) << turned.failure;
  const auto clearance = [&](const PathResolution& r, std::size_t k) {
    const JointVector& q = r.configurations[k][r1];
    return s.checker->baseClearance(r1, q[0], q[1], q[2]);
  };
  const std::size_t last = path.size() - 1;
  ASSERT_GT(clearance(plain, last), clearance(turned, last) + 0.02) << "the turned base does not reach further";
  params.tracking.minBaseClearance = 0.5 * (clearance(plain, last) + clearance(turned, last));
  double plainLeast = 1e9;
  for (std::size_t k = 0; k <= last; ++k) plainLeast = std::min(plainLeast, clearance(plain, k));
  ASSERT_GT(plainLeast, params.tracking.minBaseClearance);
  std::size_t firstShort = 0;
  while (clearance(turned, firstShort) >= params.tracking.minBaseClearance) ++firstShort;
  ASSERT_GE(firstShort, 3u) << "the turned chain fails too early for a checked state before it";
  const std::size_t checkedAt = 2;
  PathHints hints;
  hints.threshold = 0.0;
  hints.witnesses.resize(path.size());
  hints.followed.resize(path.size());
  hints.witnesses[checkedAt] = plain.configurations[checkedAt];
  hints.followed[checkedAt] = plain.configurations[checkedAt];

  params.resumeFromCheckedState = false;
  const auto failed = resolvePath(s, path, turnedStart, params, nullptr, &hints);
  ASSERT_FALSE(failed.ok) << "the turned chain follows: this test checks nothing";
  params.resumeFromCheckedState = true;
  const auto resumed = resolvePath(s, path, turnedStart, params, nullptr, &hints);
  ASSERT_TRUE(resumed.ok) << resumed.failure;
  EXPECT_EQ(resumed.repositions, 1);
  ASSERT_GT(resumed.objectPath.size(), path.size());
  // The object waits at the checked state while r1 turns; r1 leaves it with the followed
  // configuration and ends where the straight chain ends, every step within the limits.
  const std::size_t extra = resumed.objectPath.size() - path.size();
  for (std::size_t k = checkedAt; k <= checkedAt + extra; ++k) EXPECT_TRUE(resumed.objectPath[k].isApprox(path[checkedAt], 1e-12)) << k;
  EXPECT_LT((resumed.configurations[checkedAt + extra][r1] - plain.configurations[checkedAt][r1]).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((resumed.configurations.back()[r1] - plain.configurations.back()[r1]).cwiseAbs().maxCoeff(), 1e-9);
  for (std::size_t k = 1; k < resumed.configurations.size(); ++k) {
    EXPECT_TRUE(withinStepLimits(resumed.configurations[k - 1][r1], resumed.configurations[k][r1], params.tracking)) << k;
    EXPECT_LT(residual(s, r1, resumed.configurations[k][r1], resumed.objectPath[k]), 1e-3) << k;
  }
}

/// Scene (c)'s three robots along a short turning path; `jumpAt` > 0 teleports the object there.
std::vector<Pose> turningPath(const planning::PlanningScene& s, int jumpAt = 0) {
  std::vector<Pose> path;
  for (int k = 0; k <= 30; ++k) {
    Pose p = s.problem->startObjectPose;
    p.translation().x() += 0.03 * k + (jumpAt > 0 && k >= jumpAt ? 2.0 : 0.0);
    p.linear() = (Eigen::AngleAxisd(0.004 * k, Eigen::Vector3d::UnitZ()) * p.linear()).eval();
    path.push_back(p);
  }
  return path;
}

TEST(RedundancyResolution, RobotsOnSeveralThreadsGiveTheSameResolution) {
  const auto& s = test::shippedPlanningScene("c");
  const auto path = turningPath(s);
  ResolverParams params;
  params.optimizeOnlyWhenDegraded = false;  // Nelder–Mead at every waypoint
  const auto one = resolvePath(s, path, s.problem->startConfigurations, params);
  ASSERT_TRUE(one.ok) << one.failure;
  EXPECT_GT(one.evaluations, 0);
  for (int threads : {2, 3, 8}) {
    params.threads = threads;
    const auto many = resolvePath(s, path, s.problem->startConfigurations, params);
    ASSERT_TRUE(many.ok) << many.failure;
    EXPECT_EQ(many.configurations, one.configurations) << threads << " threads";
    EXPECT_EQ(many.times, one.times);
    EXPECT_EQ(many.evaluations, one.evaluations);
    ASSERT_EQ(many.metrics.size(), one.metrics.size());
    for (std::size_t k = 0; k < one.metrics.size(); ++k) {
      for (std::size_t i = 0; i < one.metrics[k].size(); ++i) EXPECT_EQ(many.metrics[k][i].value, one.metrics[k][i].value);
    }
  }
}

TEST(RedundancyResolution, AMotionPenaltyKeepsTheBasesNearerTheirTrackedPlaces) {
  const auto& s = test::shippedPlanningScene("c");
  const auto path = turningPath(s);
  ResolverParams params = unrefined();
  params.optimizeOnlyWhenDegraded = false;  // Nelder–Mead at every waypoint
  params.motionPenalty = 0.0;
  const auto free = resolvePath(s, path, s.problem->startConfigurations, params);
  params.motionPenalty = 0.5;
  const auto penalised = resolvePath(s, path, s.problem->startConfigurations, params);
  ASSERT_TRUE(free.ok) << free.failure;
  ASSERT_TRUE(penalised.ok) << penalised.failure;
  // Each waypoint's base against where plain tracking would carry it from the previous one.
  const auto departure = [&](const PathResolution& r) {
    const auto& team = *s.problem->team;
    ResolverParams tracking = params;
    tracking.maxEvaluations = 0;
    collision::TeamWorkspace ws(team);
    double sum = 0.0;
    for (std::size_t k = 1; k < r.configurations.size(); ++k) {
      for (int i = 0; i < team.size(); ++i) {
        const auto& previous = r.configurations[k - 1][static_cast<std::size_t>(i)];
        const auto tracked = resolveRedundancy(s, i, previous, path[k - 1], path[k], tracking, ws);
        EXPECT_TRUE(tracked.ok);
        const auto& q = r.configurations[k][static_cast<std::size_t>(i)];
        sum += (q.head<2>() - tracked.q.head<2>()).norm() + std::abs(std::remainder(q[2] - tracked.q[2], 2.0 * std::numbers::pi));
        // Never below what tracking scores there.
        EXPECT_GE(r.metrics[k][static_cast<std::size_t>(i)].value, tracked.metric.value - 1e-12) << "waypoint " << k;
      }
    }
    return sum;
  };
  const double freeDeparture = departure(free), penalisedDeparture = departure(penalised);
  EXPECT_GT(freeDeparture, 0.0);
  EXPECT_LT(penalisedDeparture, 0.5 * freeDeparture);
  params.motionPenalty = -1.0;
  EXPECT_EQ(params.validate(), "resolver.motion_penalty must be in [0, 100]");
}

TEST(RedundancyResolution, AMotionPenaltyStillLiftsARobotWhoseMetricIsLow) {
  // Formation hints (the planner's come from the ASR witnesses) ease scene (a)'s bases toward
  // places turned by `turn` from their formation places, where F, and f_RC, are low; Nelder–Mead
  // works against the easing. The penalty is a factor of f_RC, so where f_RC is low it holds a
  // base back hardly more than where f_RC is high (a subtracted penalty outweighed every gain).
  const auto& s = test::shippedPlanningScene("a");
  const auto& team = *s.problem->team;
  const auto path = alongX(s, 60, 0.02);
  int low = 0;
  for (const double turn : {1.0, 1.1}) {
    PathHints hints;
    std::vector<Eigen::Vector3d> target;
    for (int i = 0; i < team.size(); ++i) {
      const JointVector& q = s.problem->startConfigurations[static_cast<std::size_t>(i)];
      target.push_back(NominalFormation::relativeBase(team.graspInWorld(i, path.front()), q[0], q[1], q[2]) +
                       Eigen::Vector3d(0.0, 0.0, turn));
    }
    hints.formation.assign(path.size(), target);
    const auto resolved = [&](int evaluations, double penalty) {
      ResolverParams params = unrefined();
      params.maxEvaluations = evaluations;
      params.motionPenalty = penalty;
      auto r = resolvePath(s, path, s.problem->startConfigurations, params, nullptr, &hints);
      EXPECT_TRUE(r.ok) << r.failure;
      return r;
    };
    const auto tracked = resolved(0, 0.0), free = resolved(24, 0.0), penalised = resolved(24, 0.3);
    ASSERT_TRUE(tracked.ok && free.ok && penalised.ok);
    for (int i = 0; i < team.size(); ++i) {
      if (!(tracked.metrics.back()[static_cast<std::size_t>(i)].formation < 0.5)) continue;  // the easing could not turn it
      // f_RC over the last 20 waypoints.
      const auto late = [&](const PathResolution& r) {
        double sum = 0.0;
        for (std::size_t k = r.metrics.size() - 20; k < r.metrics.size(); ++k) sum += r.metrics[k][static_cast<std::size_t>(i)].value;
        return sum / 20.0;
      };
      ASSERT_LT(late(tracked), 0.2);
      ASSERT_GT(late(free), late(tracked) + 0.3);
      // A subtracted penalty of 0.3 kept 31–34 % of the free optimum's gain here, this one 61–63 %.
      EXPECT_GT(late(penalised) - late(tracked), 0.5 * (late(free) - late(tracked)))
          << "turn " << turn << ", robot " << i << ": f_RC " << late(tracked) << " tracked, " << late(free) << " free, "
          << late(penalised) << " penalised";
      ++low;
    }
  }
  EXPECT_EQ(low, 2);  // robot 1 turned each time (robot 0's arm could not follow the easing)
}

TEST(RedundancyResolution, WithAFloorThePenaltyNeverKeepsARobotBelowIt) {
  // A floor just above what tracking scores: Nelder–Mead without a penalty clears it; with a
  // heavy one it must still, since only the part above the floor is discounted.
  const auto& s = test::shippedPlanningScene("c");
  collision::TeamWorkspace ws(*s.problem->team);
  const Pose from = s.problem->startObjectPose;
  const Pose to = fiveCentimetresAlongX(from);
  int cleared = 0;
  for (int i = 0; i < s.problem->team->size(); ++i) {
    const JointVector& q0 = s.problem->startConfigurations[static_cast<std::size_t>(i)];
    ResolverParams params;
    params.maxEvaluations = 0;
    const double tracked = resolveRedundancy(s, i, q0, from, to, params, ws).metric.value;
    params.maxEvaluations = 24;
    params.optimizeBelow = tracked + 0.005;
    params.motionPenalty = 0.0;
    const auto free = resolveRedundancy(s, i, q0, from, to, params, ws);
    ASSERT_TRUE(free.ok);
    if (!(free.metric.value > params.optimizeBelow)) continue;  // no better place within a step
    params.motionPenalty = 5.0;
    const auto penalised = resolveRedundancy(s, i, q0, from, to, params, ws);
    ASSERT_TRUE(penalised.ok);
    EXPECT_GT(penalised.metric.value, params.optimizeBelow) << "robot " << i;
    ++cleared;
  }
  EXPECT_GT(cleared, 0);
}

TEST(RedundancyResolution, AFailureOnSeveralThreadsIsReportedAsOnOne) {
  const auto& s = test::shippedPlanningScene("c");
  const auto path = turningPath(s, 12);  // the object jumps 2 m at waypoint 12
  ResolverParams params;
  const auto one = resolvePath(s, path, s.problem->startConfigurations, params);
  ASSERT_FALSE(one.ok);
  EXPECT_NE(one.failure.find("at waypoint 12 of 30"), std::string::npos) << one.failure;
  params.threads = 3;
  const auto many = resolvePath(s, path, s.problem->startConfigurations, params);
  EXPECT_FALSE(many.ok);
  EXPECT_EQ(many.failure, one.failure);
  EXPECT_EQ(many.evaluations, one.evaluations);
  EXPECT_EQ(many.configurations, one.configurations);
}

TEST(RedundancyResolution, OnlyEvaluationsUpToTheFirstFailureCount) {
  // The panel rises until one arm runs out of reach while the others could still go on.
  const auto& s = test::shippedPlanningScene("c");
  const auto& team = *s.problem->team;
  std::vector<Pose> path;
  for (int k = 0; k <= 150; ++k) {
    Pose p = s.problem->startObjectPose;
    p.translation().z() += 0.01 * k;
    path.push_back(p);
  }
  ResolverParams params;
  params.optimizeOnlyWhenDegraded = false;  // every robot evaluates at every waypoint
  // Unpenalised, so that the failing robot's retry is plain tracking, without evaluations (a
  // retried penalised chain's count too: ARobotWhosePenalisedChainFails… below).
  params.motionPenalty = 0.0;
  const auto one = resolvePath(s, path, s.problem->startConfigurations, params);
  ASSERT_FALSE(one.ok);
  int failing = -1;
  for (int i = 0; i < team.size(); ++i) {
    if (one.failure.find("robot '" + team.members[static_cast<std::size_t>(i)].name + "'") != std::string::npos) failing = i;
  }
  ASSERT_GE(failing, 0) << one.failure;
  const auto at = one.failure.find("at waypoint ");
  ASSERT_NE(at, std::string::npos);
  const auto w = static_cast<std::size_t>(std::stoul(one.failure.substr(at + 12)));
  ASSERT_GT(w, 1u);
  // As if resolved in turn: every robot up to waypoint w − 1, then robots up to the failing one at w.
  const std::vector<Pose> prefix(path.begin(), path.begin() + static_cast<std::ptrdiff_t>(w));
  const auto before = resolvePath(s, prefix, s.problem->startConfigurations, params);
  ASSERT_TRUE(before.ok) << before.failure;
  collision::TeamWorkspace ws(team);
  int expected = before.evaluations;
  for (int i = 0; i <= failing; ++i) {
    const auto& q = before.configurations.back()[static_cast<std::size_t>(i)];
    const auto r = resolveRedundancy(s, i, q, path[w - 1], path[w], params, ws);
    EXPECT_EQ(r.ok, i != failing) << "robot " << i;
    expected += r.evaluations;
  }
  EXPECT_EQ(one.evaluations, expected) << one.failure;
  params.threads = 3;
  const auto many = resolvePath(s, path, s.problem->startConfigurations, params);
  EXPECT_EQ(many.failure, one.failure);
  EXPECT_EQ(many.evaluations, one.evaluations);
}

/// `r` failed because robot `robot` could not follow, its message containing `text`.
void expectFailure(const PathResolution& r, int robot, const std::string& text) {
  ASSERT_FALSE(r.ok);
  EXPECT_EQ(r.failedRobot, robot);
  EXPECT_NE(r.failure.find(text), std::string::npos) << r.failure;
}

/// The object carried south while turning (2 cm and `turn` rad a waypoint). Scene (a), 0.02 rad:
/// r1's optimised chain fails at waypoint 284 (collision), its plainly tracked one only at 290.
std::vector<Pose> southAndTurning(const planning::PlanningScene& s, int last, double turn = 0.02) {
  std::vector<Pose> path;
  for (int k = 0; k <= last; ++k) {
    Pose p = s.problem->startObjectPose;
    p.translation().y() -= 0.02 * k;
    p.linear() = Eigen::AngleAxisd(turn * k, Eigen::Vector3d::UnitZ()) * p.linear();
    path.push_back(p);
  }
  return path;
}

TEST(RedundancyResolution, ARobotWhoseOptimisedChainFailsFollowsByTrackingAndTheOthersKeepTheirs) {
  const auto& s = test::shippedPlanningScene("a");
  const auto path = southAndTurning(s, 288);
  ResolverParams retrying;
  retrying.motionPenalty = 0.0;  // the paper's Eq. (13), whose chain fails here,
  retrying.optimizationStride = 1;  // at every waypoint
  ResolverParams strictlyOptimised = retrying;
  strictlyOptimised.trackWhereOptimisationFails = false;
  const auto failed = resolvePath(s, path, s.problem->startConfigurations, strictlyOptimised);
  expectFailure(failed, 0, "robot 'r1' cannot follow the object at waypoint 284");

  const auto one = resolvePath(s, path, s.problem->startConfigurations, retrying);
  ASSERT_TRUE(one.ok) << one.failure;
  EXPECT_EQ(one.failedRobot, -1);
  ResolverParams trackingOnly;
  trackingOnly.maxEvaluations = 0;
  const auto tracked = resolvePath(s, path, s.problem->startConfigurations, trackingOnly);
  ASSERT_TRUE(tracked.ok) << tracked.failure;
  // r2 kept its optimised chain: the resolution differs from plain tracking, and r1's discarded
  // optimisation counts too.
  EXPECT_NE(one.configurations, tracked.configurations);
  EXPECT_GT(one.evaluations, failed.evaluations);
  for (int threads : {2, 3}) {
    ResolverParams more = retrying;
    more.threads = threads;
    const auto many = resolvePath(s, path, s.problem->startConfigurations, more);
    ASSERT_TRUE(many.ok) << many.failure;
    EXPECT_EQ(many.configurations, one.configurations) << threads << " threads";
    EXPECT_EQ(many.evaluations, one.evaluations);
  }
}

TEST(RedundancyResolution, WhereTrackingFailsTooTheFurtherFailureIsReportedOnAnyThreadCount) {
  const auto& s = test::shippedPlanningScene("a");
  const auto path = southAndTurning(s, 300);
  ResolverParams params;
  params.motionPenalty = 0.0;
  params.optimizationStride = 1;
  const auto one = resolvePath(s, path, s.problem->startConfigurations, params);
  expectFailure(one, 0, "robot 'r1' cannot follow the object at waypoint 290");
  ResolverParams more = params;
  more.threads = 2;
  const auto many = resolvePath(s, path, s.problem->startConfigurations, more);
  EXPECT_EQ(many.failure, one.failure);
  EXPECT_EQ(many.evaluations, one.evaluations);
  EXPECT_EQ(many.configurations, one.configurations);
}

TEST(RedundancyResolution, ARobotWhosePenalisedChainFailsTakesTheFreeOptimumBeforePlainTracking) {
  // Scene (b), south while turning the other way: with the motion penalty r1's chain fails at
  // waypoint 296, without it r1 goes through, plain tracking fails at 277.
  const auto& s = test::shippedPlanningScene("b");
  const auto path = southAndTurning(s, 300, -0.02);
  ResolverParams penalised = unrefined();
  penalised.motionPenalty = 0.3;
  ResolverParams strictly = penalised;
  strictly.trackWhereOptimisationFails = false;
  const auto failed = resolvePath(s, path, s.problem->startConfigurations, strictly);
  expectFailure(failed, 0, "robot 'r1' cannot follow the object at waypoint 296");
  ResolverParams free = strictly;
  free.motionPenalty = 0.0;
  const auto unpenalised = resolvePath(s, path, s.problem->startConfigurations, free);
  ASSERT_TRUE(unpenalised.ok) << unpenalised.failure;
  ResolverParams tracking = strictly;
  tracking.maxEvaluations = 0;
  EXPECT_FALSE(resolvePath(s, path, s.problem->startConfigurations, tracking).ok);

  const auto one = resolvePath(s, path, s.problem->startConfigurations, penalised);
  ASSERT_TRUE(one.ok) << one.failure;
  ASSERT_EQ(one.configurations.size(), unpenalised.configurations.size());
  bool othersDiffer = false;
  for (std::size_t k = 0; k < one.configurations.size(); ++k) {
    EXPECT_EQ(one.configurations[k][0], unpenalised.configurations[k][0]) << "r1 at waypoint " << k;  // the free optimum's chain
    othersDiffer = othersDiffer || one.configurations[k][1] != unpenalised.configurations[k][1];
  }
  EXPECT_TRUE(othersDiffer);  // r2 kept its penalised chain
  EXPECT_GT(one.evaluations, unpenalised.evaluations);  // r1's discarded chain counts
  ResolverParams more = penalised;
  more.threads = 2;
  const auto many = resolvePath(s, path, s.problem->startConfigurations, more);
  ASSERT_TRUE(many.ok) << many.failure;
  EXPECT_EQ(many.configurations, one.configurations);
  EXPECT_EQ(many.evaluations, one.evaluations);
}

TEST(RedundancyResolution, TheOptimizationStrideTracksBetweenOptimisedWaypointsAboveTheFloor) {
  const auto& s = test::shippedPlanningScene("a");
  const auto& team = *s.problem->team;
  const auto& start = s.problem->startConfigurations;
  const auto path = alongX(s, 40, 0.02);
  ResolverParams every = unrefined();
  every.optimizeOnlyWhenDegraded = false;  // Nelder–Mead wherever the stride allows it
  ResolverParams second = every;
  second.optimizationStride = 2;
  const auto all = resolvePath(s, path, start, every), half = resolvePath(s, path, start, second);
  ASSERT_TRUE(all.ok && half.ok) << all.failure << half.failure;
  EXPECT_LT(half.evaluations, 0.6 * static_cast<double>(all.evaluations));
  EXPECT_GT(half.evaluations, 0.4 * static_cast<double>(all.evaluations));
  // Every odd waypoint is plain tracking from the one before (f_RC is above 0 throughout), every
  // even one Nelder–Mead's.
  ResolverParams tracking = second;
  tracking.maxEvaluations = 0;
  collision::TeamWorkspace ws(team);
  int optimisedAway = 0;
  for (std::size_t k = 1; k < path.size(); ++k) {
    for (int i = 0; i < team.size(); ++i) {
      const auto u = static_cast<std::size_t>(i);
      ASSERT_GT(half.metrics[k - 1][u].value, 0.0);
      const auto t = resolveRedundancy(s, i, half.configurations[k - 1][u], path[k - 1], path[k], tracking, ws);
      ASSERT_TRUE(t.ok) << t.reason;
      if (k % 2 == 1) {
        EXPECT_EQ(half.configurations[k][u], t.q) << "waypoint " << k << ", robot " << i;
      } else {
        optimisedAway += half.configurations[k][u] != t.q;
      }
    }
  }
  EXPECT_GT(optimisedAway, 10);
  // Nelder–Mead at the waypoint before a checked state as well (the witness is at 12).
  PathHints checked;
  checked.witnesses.assign(path.size(), {});
  checked.witnesses[12] = all.configurations[12];
  const auto anchored = resolvePath(s, path, start, second, nullptr, &checked);
  ASSERT_TRUE(anchored.ok) << anchored.failure;
  int movedBeforeTheCheck = 0;
  for (int i = 0; i < team.size(); ++i) {
    const auto u = static_cast<std::size_t>(i);
    const auto t = resolveRedundancy(s, i, anchored.configurations[10][u], path[10], path[11], tracking, ws);
    movedBeforeTheCheck += anchored.configurations[11][u] != t.q;
  }
  EXPECT_GT(movedBeforeTheCheck, 0);
  // A floor above every f_RC (the hints' threshold): Eq. (13) at every waypoint, as stride 1.
  PathHints floor;
  floor.threshold = 0.99;
  EXPECT_EQ(resolvePath(s, path, start, second, nullptr, &floor).configurations,
            resolvePath(s, path, start, every, nullptr, &floor).configurations);
  second.optimizationStride = 0;
  EXPECT_EQ(second.validate(), "resolver.optimization_stride must be in [1, 100]");
}

TEST(ResolverParams, ValidationNamesTheField) {
  ResolverParams p;
  p.velocityScale = 0.0;
  EXPECT_EQ(p.validate(), "resolver.velocity_scale must be in (0, 1]");
  p = ResolverParams{};
  p.tracking.maxJointStep = -1.0;
  EXPECT_EQ(p.validate(), "tracking.max_joint_step must be > 0");
  p = ResolverParams{};
  p.threads = 0;
  EXPECT_EQ(p.validate(), "resolver.threads must be in [1, 64]");
  p = ResolverParams{};
  p.repositionReach = -0.1;
  EXPECT_EQ(p.validate(), "resolver.reposition_reach must be in [0, 5] m");
  p = ResolverParams{};
  p.repositionEvaluations = 0;
  EXPECT_EQ(p.validate(), "resolver.reposition_evaluations must be ≥ 1");
}

}  // namespace
}  // namespace m3plan::redundancy
