#include "m3plan/redundancy/path_refinement.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "m3plan/collision/state_check.hpp"
#include "m3plan/kinematics/forward_kinematics.hpp"
#include "m3plan/planning/base_candidate.hpp"
#include "m3plan/trajectory/team_trajectory.hpp"
#include "parallel_ranges.hpp"

namespace m3plan::redundancy {

std::string RefinementParams::validate() const {
  if (!(maxAngleStep >= 0.0) || !std::isfinite(maxAngleStep)) return "refinement.max_angle_step must be ≥ 0";
  if (!(baseStepPerAngle > 0.0) || !std::isfinite(baseStepPerAngle)) return "refinement.base_step_per_angle must be > 0";
  if (maxInserted < 1 || maxInserted > 100) return "refinement.max_inserted must be in [1, 100]";
  if (!(interpolationTolerance >= 0.0) || !std::isfinite(interpolationTolerance)) {
    return "refinement.interpolation_tolerance must be ≥ 0";
  }
  if (interpolationRounds < 0 || interpolationRounds > 20) return "refinement.interpolation_rounds must be in [0, 20]";
  if (!(metricFloor >= 0.0 && metricFloor <= 1.0)) return "refinement.metric_floor must be in [0, 1]";
  return {};
}

namespace {

/// A waypoint inserted between waypoints k and k + 1 (`before`, `after`): the object at `object`,
/// every arm solved by IK (`ik`) from its seed with the base where the seed puts it (the grasp
/// held to the IK's tolerance); where that arm cannot (one pinned at a joint limit at both
/// waypoints, or at the edge of its reach, cannot hold the grasp between them from the
/// interpolated base), the base and arm together from the same seed, one attempt (the least
/// motion from it: a restart would jump to another branch). The solution must lie within the
/// step limits of both neighbours — between them, not on another IK branch — pass tracking's
/// checks (base clearance, no collision, no two robots touching) and, with a metricFloor, leave
/// every f_RC,i at least min(both neighbours' f_RC,i, metricFloor). False when some arm fails.
bool solveInsertedWaypoint(const planning::PlanningScene& scene, const Pose& object, const std::vector<JointVector>& seeds,
                           const std::vector<JointVector>& before, const std::vector<JointVector>& after,
                           const std::vector<MetricValue>& metricsBefore, const std::vector<MetricValue>& metricsAfter,
                           double metricFloor, const TrackingParams& tracking, const kinematics::IkParams& ik,
                           collision::TeamWorkspace& ws, std::vector<JointVector>& configurations,
                           std::vector<MetricValue>& metrics) {
  const auto& team = *scene.problem->team;
  configurations.clear();
  metrics.clear();
  kinematics::IkParams wholeBodyIk = ik;
  wholeBodyIk.maxAttempts = 1;
  for (int i = 0; i < team.size(); ++i) {
    const auto index = static_cast<std::size_t>(i);
    const auto& model = *team.members[index].robot;
    const Pose target = team.graspInWorld(i, object);
    const auto between = [&](const kinematics::IkResult& r) {
      return r.status == kinematics::IkStatus::Solved && withinStepLimits(before[index], r.q, tracking) &&
             withinStepLimits(r.q, after[index], tracking);
    };
    auto solution = kinematics::solveIk(model, target, seeds[index], kinematics::IkMode::BaseFixed, ik, ws.robots[index]);
    if (!between(solution)) {
      solution = kinematics::solveIk(model, target, seeds[index], kinematics::IkMode::WholeBody, wholeBodyIk, ws.robots[index]);
      if (!between(solution)) return false;
    }
    // The base interpolated between two clear ones can still graze an obstacle's corner, and the
    // arm move: tracking's checks, so that the validation never refuses what this inserted.
    if (!baseClearEnough(scene, i, solution.q, tracking) || !robotFree(scene, i, solution.q, object, ws)) return false;
    kinematics::computeFrames(model, solution.q, ws.robots[index]);
    const MetricValue m = planning::safeMetric(scene, i, solution.q, object, ws.robots[index]);
    if (metricFloor > 0.0 &&
        !(m.ok && m.value >= std::min({metricsBefore[index].value, metricsAfter[index].value, metricFloor}))) {
      return false;
    }
    metrics.push_back(m);
    configurations.push_back(solution.q);
  }
  return !collision::firstRobotPairContact(*scene.checker, configurations, ws);
}

/// A composite path being rebuilt waypoint by waypoint, then swapped in for the old one.
struct RebuiltPath {
  std::vector<Pose> poses;
  std::vector<std::vector<JointVector>> configurations;
  std::vector<std::vector<MetricValue>> metrics;
  void add(const Pose& pose, std::vector<JointVector> q, std::vector<MetricValue> m) {
    poses.push_back(pose);
    configurations.push_back(std::move(q));
    metrics.push_back(std::move(m));
  }
  void replace(std::vector<Pose>& objectPath, std::vector<std::vector<JointVector>>& q, std::vector<std::vector<MetricValue>>& m) {
    objectPath = std::move(poses);
    q = std::move(configurations);
    m = std::move(metrics);
  }
};

}  // namespace

long refineCompositePath(const planning::PlanningScene& scene, std::vector<Pose>& objectPath,
                         std::vector<std::vector<JointVector>>& configurations, std::vector<std::vector<MetricValue>>& metrics,
                         const TrackingParams& tracking, const RefinementParams& params, int threads) {
  if (params.maxAngleStep <= 0.0 || configurations.size() < 2) return 0;
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  const auto& team = *scene.problem->team;
  // Each interval is refined from its own two ends alone: the intervals are split over threads.
  const std::size_t intervals = configurations.size() - 1;
  std::vector<RebuiltPath> added(intervals);  // what interval k gets (nothing when IK fails)
  detail::forEachRange(intervals, threads, [&](std::size_t begin, std::size_t end) {
    collision::TeamWorkspace ws(team);
    for (std::size_t k = begin; k < end; ++k) {
      double largest = 0.0;
      for (std::size_t i = 0; i < configurations[k].size(); ++i) {
        const JointVector& a = configurations[k][i];
        const JointVector& b = configurations[k + 1][i];
        largest = std::max(largest, (b.head<2>() - a.head<2>()).norm() / params.baseStepPerAngle);
        largest = std::max(largest, std::abs(std::remainder(b[2] - a[2], kTwoPi)));
        if (a.size() > kBaseDof) largest = std::max(largest, (b.tail(b.size() - kBaseDof) - a.tail(a.size() - kBaseDof)).cwiseAbs().maxCoeff());
      }
      const int pieces = std::min(params.maxInserted + 1, static_cast<int>(std::ceil(largest / params.maxAngleStep - 1e-9)));
      RebuiltPath inserted;
      bool solved = pieces > 1;
      for (int p = 1; p < pieces && solved; ++p) {
        const double f = static_cast<double>(p) / pieces;
        const Pose object = interpolatePose(objectPath[k], objectPath[k + 1], f);
        std::vector<JointVector> seeds;
        for (std::size_t i = 0; i < configurations[k].size(); ++i) {
          const JointVector& a = configurations[k][i];
          const JointVector& b = configurations[k + 1][i];
          seeds.push_back((1.0 - f) * a + f * b);
          seeds.back()[2] = a[2] + f * std::remainder(b[2] - a[2], kTwoPi);
        }
        std::vector<JointVector> atWaypoint;
        std::vector<MetricValue> metricsAtWaypoint;
        solved = solveInsertedWaypoint(scene, object, seeds, configurations[k], configurations[k + 1], metrics[k], metrics[k + 1],
                                       params.metricFloor, tracking, tracking.ik, ws, atWaypoint, metricsAtWaypoint);
        inserted.add(object, std::move(atWaypoint), std::move(metricsAtWaypoint));
      }
      if (solved) added[k] = std::move(inserted);
    }
  });
  RebuiltPath rebuilt;
  rebuilt.add(objectPath.front(), std::move(configurations.front()), std::move(metrics.front()));
  long inserted = 0;
  for (std::size_t k = 0; k < intervals; ++k) {
    auto& a = added[k];
    inserted += static_cast<long>(a.poses.size());
    for (std::size_t j = 0; j < a.poses.size(); ++j) rebuilt.add(a.poses[j], std::move(a.configurations[j]), std::move(a.metrics[j]));
    rebuilt.add(objectPath[k + 1], std::move(configurations[k + 1]), std::move(metrics[k + 1]));
  }
  rebuilt.replace(objectPath, configurations, metrics);
  return inserted;
}

long refineInterpolation(const planning::PlanningScene& scene, std::vector<Pose>& objectPath,
                         std::vector<std::vector<JointVector>>& configurations, std::vector<std::vector<MetricValue>>& metrics,
                         const TrackingParams& tracking, const RefinementParams& params, int threads) {
  if (!(params.interpolationTolerance > 0.0) || configurations.size() < 2) return 0;
  const auto& team = *scene.problem->team;
  // Tracking's IK budget (40 iterations, 0.1 mm) leaves some arms near singular poses just short
  // of its tolerance, where the interpolation is off by millimetres: more iterations, and half
  // the tolerance sought here is close enough.
  kinematics::IkParams ik = tracking.ik;
  ik.maxIterations = std::max(ik.maxIterations, 200);
  ik.tolerance = std::max(ik.tolerance, 0.5 * params.interpolationTolerance);
  long inserted = 0;
  // The interpolation's error vanishes at the waypoints and mostly peaks halfway, but not always
  // (an S-shaped interval): a quarter and three quarters along are checked too.
  constexpr double kFractions[] = {0.25, 0.5, 0.75};
  /// The waypoint a round inserts into one interval, if any.
  struct Insertion {
    bool made = false;
    Pose object = Pose::Identity();
    std::vector<JointVector> configurations;
    std::vector<MetricValue> metrics;
  };
  for (int round = 0; round < params.interpolationRounds; ++round) {
    const auto along = trajectory::teamPointsWithinIntervals(team, configurations, kFractions);
    // Each interval is checked and refined from its own two ends: split over threads.
    const std::size_t intervals = configurations.size() - 1;
    std::vector<Insertion> insertions(intervals);
    detail::forEachRange(intervals, threads, [&](std::size_t begin, std::size_t end) {
      collision::TeamWorkspace ws(team);
      for (std::size_t k = begin; k < end; ++k) {
        double worst = 0.0;
        std::size_t worstAt = 1;
        for (std::size_t f = 0; f < std::size(kFractions); ++f) {
          const Pose object = interpolatePose(objectPath[k], objectPath[k + 1], kFractions[f]);
          for (int i = 0; i < team.size(); ++i) {
            const auto index = static_cast<std::size_t>(i);
            const Pose& tip = kinematics::endEffectorPose(*team.members[index].robot, along[f][k][index], ws.robots[index]);
            const Vector6 error = poseError(team.graspInWorld(i, object), tip);
            if (const double e = std::max(error.head<3>().norm(), error.tail<3>().norm()); e > worst) {
              worst = e;
              worstAt = f;
            }
          }
        }
        if (!(worst > params.interpolationTolerance)) continue;
        Insertion& insertion = insertions[k];
        insertion.object = interpolatePose(objectPath[k], objectPath[k + 1], kFractions[worstAt]);
        insertion.made = solveInsertedWaypoint(scene, insertion.object, along[worstAt][k], configurations[k], configurations[k + 1],
                                               metrics[k], metrics[k + 1], params.metricFloor, tracking, ik, ws,
                                               insertion.configurations, insertion.metrics);
      }
    });
    RebuiltPath rebuilt;
    rebuilt.add(objectPath.front(), std::move(configurations.front()), std::move(metrics.front()));
    long added = 0;
    for (std::size_t k = 0; k < intervals; ++k) {
      if (Insertion& insertion = insertions[k]; insertion.made) {
        rebuilt.add(insertion.object, std::move(insertion.configurations), std::move(insertion.metrics));
        ++added;
      }
      rebuilt.add(objectPath[k + 1], std::move(configurations[k + 1]), std::move(metrics[k + 1]));
    }
    rebuilt.replace(objectPath, configurations, metrics);
    inserted += added;
    if (added == 0) break;
  }
  return inserted;
}

}  // namespace m3plan::redundancy
