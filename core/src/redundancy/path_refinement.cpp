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
  if (!(realignFloor >= 0.0 && realignFloor <= 1.0)) return "refinement.realign_floor must be in [0, 1]";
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
/// checks (base clearance, no collision, no two robots touching) and leave every f_RC,i at least
/// floors[i] (empty: no such rule); an arm below its floor is solved again from either
/// neighbour's configuration. False when some arm fails.
bool solveInsertedWaypoint(const planning::PlanningScene& scene, const Pose& object, const std::vector<JointVector>& seeds,
                           const std::vector<JointVector>& before, const std::vector<JointVector>& after,
                           const std::vector<double>& floors, const TrackingParams& tracking, const kinematics::IkParams& ik,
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
    enum class Outcome { Solved, Failed, BelowFloor };
    kinematics::IkResult solution;
    MetricValue m;
    const auto solveFrom = [&](const JointVector& seed) {
      solution = kinematics::solveIk(model, target, seed, kinematics::IkMode::BaseFixed, ik, ws.robots[index]);
      if (!between(solution)) {
        solution = kinematics::solveIk(model, target, seed, kinematics::IkMode::WholeBody, wholeBodyIk, ws.robots[index]);
        if (!between(solution)) return Outcome::Failed;
      }
      // The base interpolated between two clear ones can still graze an obstacle's corner, and
      // the arm move: tracking's checks, so that the validation never refuses what this inserted.
      if (!baseClearEnough(scene, i, solution.q, tracking) || !robotFree(scene, i, solution.q, object, ws)) return Outcome::Failed;
      kinematics::computeFrames(model, solution.q, ws.robots[index]);
      m = planning::safeMetric(scene, i, solution.q, object, ws.robots[index]);
      return floors.empty() || (m.ok && m.value >= floors[index]) ? Outcome::Solved : Outcome::BelowFloor;
    };
    Outcome outcome = solveFrom(seeds[index]);
    // Between two configurations above a floor the interpolated one can dip just below it (f_RC
    // is not concave along the self-motion): the grasp solved from either neighbour's own
    // configuration stays nearer to where f_RC was high.
    if (outcome == Outcome::BelowFloor) outcome = solveFrom(before[index]);
    if (outcome == Outcome::BelowFloor) outcome = solveFrom(after[index]);
    if (outcome != Outcome::Solved) return false;
    metrics.push_back(m);
    configurations.push_back(solution.q);
  }
  return !collision::firstRobotPairContact(*scene.checker, configurations, ws);
}

/// The floors of solveInsertedWaypoint for a waypoint inserted between two with these metrics:
/// min(both neighbours' f_RC,i, metricFloor), none without a metricFloor.
std::vector<double> insertionFloors(const std::vector<MetricValue>& before, const std::vector<MetricValue>& after, double metricFloor) {
  std::vector<double> floors;
  if (!(metricFloor > 0.0)) return floors;
  for (std::size_t i = 0; i < before.size(); ++i) floors.push_back(std::min({before[i].value, after[i].value, metricFloor}));
  return floors;
}

/// Configurations a fraction `f` of the way from `a` to `b`, robot by robot (base yaw the short
/// way round).
std::vector<JointVector> interpolateConfigurations(const std::vector<JointVector>& a, const std::vector<JointVector>& b, double f) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  std::vector<JointVector> out;
  out.reserve(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    out.push_back((1.0 - f) * a[i] + f * b[i]);
    out.back()[2] = a[i][2] + f * std::remainder(b[i][2] - a[i][2], kTwoPi);
  }
  return out;
}

/// How far configurations are from `seeds`, summed over the robots (base yaw the short way round).
double distanceFrom(const std::vector<JointVector>& q, const std::vector<JointVector>& seeds) {
  double d = 0.0;
  for (std::size_t i = 0; i < q.size(); ++i) {
    JointVector delta = q[i] - seeds[i];
    delta[2] = std::remainder(delta[2], 2.0 * std::numbers::pi);
    d += delta.norm();
  }
  return d;
}

/// Where an interval's interpolation is checked. Its error vanishes at the waypoints and mostly
/// peaks halfway, but not always (an S-shaped interval): a quarter and three quarters too.
constexpr double kInterpolationChecks[] = {0.25, 0.5, 0.75};

/// The interpolation's largest closed-chain error in interval k (object from `a` to `b`), at
/// which of kInterpolationChecks, from the team's configurations `along` them
/// (trajectory::teamPointsWithinIntervals).
struct IntervalError {
  double worst = 0.0;
  std::size_t at = 1;
};
IntervalError intervalError(const model::Team& team, const Pose& a, const Pose& b,
                            const std::vector<std::vector<std::vector<JointVector>>>& along, std::size_t k,
                            collision::TeamWorkspace& ws) {
  IntervalError out;
  for (std::size_t f = 0; f < std::size(kInterpolationChecks); ++f) {
    const Pose object = interpolatePose(a, b, kInterpolationChecks[f]);
    for (int i = 0; i < team.size(); ++i) {
      const auto index = static_cast<std::size_t>(i);
      const Pose& tip = kinematics::endEffectorPose(*team.members[index].robot, along[f][k][index], ws.robots[index]);
      const Vector6 error = poseError(team.graspInWorld(i, object), tip);
      if (const double e = std::max(error.head<3>().norm(), error.tail<3>().norm()); e > out.worst) {
        out.worst = e;
        out.at = f;
      }
    }
  }
  return out;
}

/// The interpolation's largest closed-chain error over the intervals whose spline depends on
/// waypoint j — j − 2 … j + 1, their tangents coming from one waypoint further out — with
/// waypoint j's configurations replaced by `atJ` if given.
double localInterpolationError(const planning::PlanningScene& scene, const std::vector<Pose>& objectPath,
                               const std::vector<std::vector<JointVector>>& configurations, std::size_t j,
                               const std::vector<JointVector>* atJ, collision::TeamWorkspace& ws) {
  const auto& team = *scene.problem->team;
  const std::size_t first = j >= 3 ? j - 3 : 0, last = std::min(j + 3, configurations.size() - 1);
  std::vector<std::vector<JointVector>> window(configurations.begin() + static_cast<std::ptrdiff_t>(first),
                                               configurations.begin() + static_cast<std::ptrdiff_t>(last) + 1);
  if (atJ) window[j - first] = *atJ;
  const auto along = trajectory::teamPointsWithinIntervals(team, window, kInterpolationChecks);
  // Window intervals whose both tangents are the whole path's: not the window's first or last
  // interval unless the window ends where the path does.
  const std::size_t from = first == 0 ? 0 : 1, to = last == configurations.size() - 1 ? window.size() - 1 : window.size() - 2;
  double worst = 0.0;
  for (std::size_t k = from; k < to; ++k) {
    worst = std::max(worst, intervalError(team, objectPath[first + k], objectPath[first + k + 1], along, k, ws).worst);
  }
  return worst;
}

/// How far the object moves between two poses: translation plus rotation angle at 1 m [m].
double objectDistance(const Pose& a, const Pose& b) {
  return (b.translation() - a.translation()).norm() + rotationLog(a.linear().transpose() * b.linear()).norm();
}

/// How far a realigned waypoint's f_RC,i may fall below its own.
constexpr double kRealignMetricSlack = 0.005;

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
        const std::vector<JointVector> seeds = interpolateConfigurations(configurations[k], configurations[k + 1], f);
        std::vector<JointVector> atWaypoint;
        std::vector<MetricValue> metricsAtWaypoint;
        solved = solveInsertedWaypoint(scene, object, seeds, configurations[k], configurations[k + 1],
                                       insertionFloors(metrics[k], metrics[k + 1], params.metricFloor), tracking, tracking.ik, ws,
                                       atWaypoint, metricsAtWaypoint);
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
  /// A waypoint a round inserts into an interval or solves again, if made.
  struct Insertion {
    bool made = false;
    Pose object = Pose::Identity();
    std::vector<JointVector> configurations;
    std::vector<MetricValue> metrics;
  };
  // The interpolation's worst closed-chain error per interval, and where. An interval's spline
  // depends on its two ends and their neighbours (Catmull–Rom tangents), so after the first round
  // only the intervals within kSplineReach waypoints of one a round inserted or moved are checked
  // again; the others keep their error.
  // The tangents reach one waypoint beyond an interval's ends; two more for repeated waypoints,
  // which share one spline point.
  constexpr std::size_t kSplineReach = 3;
  std::vector<IntervalError> errors;
  std::vector<bool> changedWaypoint(configurations.size(), true);
  for (int round = 0; round < params.interpolationRounds; ++round) {
    const auto along = trajectory::teamPointsWithinIntervals(team, configurations, kInterpolationChecks);
    const std::size_t intervals = configurations.size() - 1;
    errors.resize(intervals);
    std::vector<bool> stale(intervals, false);
    for (std::size_t j = 0; j < changedWaypoint.size(); ++j) {
      if (!changedWaypoint[j]) continue;
      for (std::size_t k = j >= kSplineReach + 1 ? j - kSplineReach - 1 : 0; k <= std::min(j + kSplineReach, intervals - 1); ++k) stale[k] = true;
    }
    // Each interval is checked from its own two ends, split over threads.
    detail::forEachRange(intervals, threads, [&](std::size_t begin, std::size_t end) {
      collision::TeamWorkspace ws(team);
      for (std::size_t k = begin; k < end; ++k) {
        if (stale[k]) errors[k] = intervalError(team, objectPath[k], objectPath[k + 1], along, k, ws);
      }
    });
    const auto off = [&](std::size_t k) { return errors[k].worst > params.interpolationTolerance; };
    // A waypoint out of line with its neighbours — a redundant arm or the base resolved a little
    // elsewhere in its self-motion (seen: an iiwa's joints 0.005 rad off their neighbours' line
    // over 2 cm of object motion) — puts the interpolation off around it, and waypoints inserted
    // beside it only move the kink (the spline's tangents come from the neighbours). So next to an
    // interval that is off, the waypoint farthest from its neighbours' interpolation is first
    // solved again from there, and kept where that lowers the interpolation's error around it.
    // Not two neighbours in one round: each is solved between unchanged ones.
    std::vector<std::size_t> candidates;
    std::vector<std::vector<JointVector>> seeds(configurations.size());
    std::vector<double> outOfLine(configurations.size(), 0.0);
    for (std::size_t j = 1; j < intervals; ++j) {
      if (!off(j - 1) && !off(j)) continue;
      const double before = objectDistance(objectPath[j - 1], objectPath[j]);
      const double after = objectDistance(objectPath[j], objectPath[j + 1]);
      seeds[j] = interpolateConfigurations(configurations[j - 1], configurations[j + 1],
                                           before + after > 0.0 ? before / (before + after) : 0.5);
      outOfLine[j] = distanceFrom(configurations[j], seeds[j]);
      candidates.push_back(j);
    }
    std::stable_sort(candidates.begin(), candidates.end(), [&](std::size_t a, std::size_t b) { return outOfLine[a] > outOfLine[b]; });
    std::vector<std::size_t> outliers;
    std::vector<bool> taken(configurations.size(), false);
    for (const std::size_t j : candidates) {
      if (taken[j - 1] || taken[j + 1]) continue;
      taken[j] = true;
      outliers.push_back(j);
    }
    std::vector<Insertion> realigned(outliers.size());
    detail::forEachRange(outliers.size(), threads, [&](std::size_t begin, std::size_t end) {
      collision::TeamWorkspace ws(team);
      for (std::size_t m = begin; m < end; ++m) {
        const std::size_t j = outliers[m];
        // f_RC,i may fall by a hair from the waypoint's own (it was optimised there), not from
        // above realignFloor to at or below it, nor below what an inserted waypoint must keep.
        std::vector<double> floors(static_cast<std::size_t>(team.size()));
        for (std::size_t i = 0; i < floors.size(); ++i) {
          const double own = metrics[j][i].value;
          floors[i] = own - kRealignMetricSlack;
          if (own > params.realignFloor) floors[i] = std::max(floors[i], std::nextafter(params.realignFloor, 2.0));
          if (params.metricFloor > 0.0) {
            floors[i] = std::max(floors[i], std::min({metrics[j - 1][i].value, metrics[j + 1][i].value, params.metricFloor}));
          }
        }
        Insertion& r = realigned[m];
        r.made = solveInsertedWaypoint(scene, objectPath[j], seeds[j], configurations[j - 1], configurations[j + 1], floors, tracking,
                                       ik, ws, r.configurations, r.metrics) &&
                 localInterpolationError(scene, objectPath, configurations, j, &r.configurations, ws) <
                     localInterpolationError(scene, objectPath, configurations, j, nullptr, ws);
      }
    });
    std::vector<bool> realignedNextTo(intervals, false);  // intervals whose spline a realigned waypoint changed
    long moved = 0;
    std::vector<bool> realignedWaypoint(configurations.size(), false);
    for (std::size_t m = 0; m < outliers.size(); ++m) {
      if (!realigned[m].made) continue;
      const std::size_t j = outliers[m];
      configurations[j] = std::move(realigned[m].configurations);
      metrics[j] = std::move(realigned[m].metrics);
      realignedWaypoint[j] = true;
      for (std::size_t k = j >= 2 ? j - 2 : 0; k <= std::min(j + 1, intervals - 1); ++k) realignedNextTo[k] = true;
      ++moved;
    }
    // Then a waypoint where an interval is still off, solved from the interpolated configuration.
    std::vector<Insertion> insertions(intervals);
    detail::forEachRange(intervals, threads, [&](std::size_t begin, std::size_t end) {
      collision::TeamWorkspace ws(team);
      for (std::size_t k = begin; k < end; ++k) {
        if (!off(k) || realignedNextTo[k]) continue;
        Insertion& insertion = insertions[k];
        insertion.object = interpolatePose(objectPath[k], objectPath[k + 1], kInterpolationChecks[errors[k].at]);
        insertion.made = solveInsertedWaypoint(scene, insertion.object, along[errors[k].at][k], configurations[k], configurations[k + 1],
                                               insertionFloors(metrics[k], metrics[k + 1], params.metricFloor), tracking, ik, ws,
                                               insertion.configurations, insertion.metrics);
      }
    });
    RebuiltPath rebuilt;
    rebuilt.add(objectPath.front(), std::move(configurations.front()), std::move(metrics.front()));
    // The errors carried to the rebuilt path's intervals, and which of its waypoints are new.
    std::vector<IntervalError> carried;
    std::vector<bool> changed{realignedWaypoint.front()};
    long added = 0;
    for (std::size_t k = 0; k < intervals; ++k) {
      if (Insertion& insertion = insertions[k]; insertion.made) {
        rebuilt.add(insertion.object, std::move(insertion.configurations), std::move(insertion.metrics));
        carried.push_back({});
        changed.push_back(true);
        ++added;
      }
      rebuilt.add(objectPath[k + 1], std::move(configurations[k + 1]), std::move(metrics[k + 1]));
      carried.push_back(errors[k]);
      changed.push_back(realignedWaypoint[k + 1]);
    }
    rebuilt.replace(objectPath, configurations, metrics);
    errors = std::move(carried);
    changedWaypoint = std::move(changed);
    inserted += added;
    if (added == 0 && moved == 0) break;
  }
  return inserted;
}

}  // namespace m3plan::redundancy
