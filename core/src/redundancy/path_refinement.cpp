#include "m3plan/redundancy/path_refinement.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "m3plan/collision/state_check.hpp"
#include "m3plan/kinematics/forward_kinematics.hpp"
#include "m3plan/planning/base_candidate.hpp"
#include "m3plan/trajectory/team_trajectory.hpp"

namespace m3plan::redundancy {

std::string RefinementParams::validate() const {
  if (!(maxAngleStep >= 0.0) || !std::isfinite(maxAngleStep)) return "refinement.max_angle_step must be ≥ 0";
  if (!(baseStepPerAngle > 0.0) || !std::isfinite(baseStepPerAngle)) return "refinement.base_step_per_angle must be > 0";
  if (maxInserted < 1 || maxInserted > 100) return "refinement.max_inserted must be in [1, 100]";
  if (!(interpolationTolerance >= 0.0) || !std::isfinite(interpolationTolerance)) {
    return "refinement.interpolation_tolerance must be ≥ 0";
  }
  if (interpolationRounds < 0 || interpolationRounds > 10) return "refinement.interpolation_rounds must be in [0, 10]";
  return {};
}

namespace {

/// A waypoint inserted between waypoints k and k + 1 (`before`, `after`): the object at `object`,
/// every arm solved by IK from its seed with the base where the seed puts it (the grasp held
/// exactly). The solution must lie within the step limits of both neighbours — between them, not
/// on another IK branch. False when some arm fails.
bool solveInsertedWaypoint(const planning::PlanningScene& scene, const Pose& object, const std::vector<JointVector>& seeds,
                           const std::vector<JointVector>& before, const std::vector<JointVector>& after,
                           const TrackingParams& tracking, collision::TeamWorkspace& ws, std::vector<JointVector>& configurations,
                           std::vector<MetricValue>& metrics) {
  const auto& team = *scene.problem->team;
  configurations.clear();
  metrics.clear();
  for (int i = 0; i < team.size(); ++i) {
    const auto index = static_cast<std::size_t>(i);
    const auto& model = *team.members[index].robot;
    const auto ik = kinematics::solveIk(model, team.graspInWorld(i, object), seeds[index], kinematics::IkMode::BaseFixed,
                                        tracking.ik, ws.robots[index]);
    if (ik.status != kinematics::IkStatus::Solved || !withinStepLimits(before[index], ik.q, tracking) ||
        !withinStepLimits(ik.q, after[index], tracking)) {
      return false;
    }
    kinematics::computeFrames(model, ik.q, ws.robots[index]);
    metrics.push_back(planning::safeMetric(scene, i, ik.q, object, ws.robots[index]));
    configurations.push_back(ik.q);
  }
  return true;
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
                         const TrackingParams& tracking, const RefinementParams& params) {
  if (params.maxAngleStep <= 0.0 || configurations.size() < 2) return 0;
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  const auto& team = *scene.problem->team;
  collision::TeamWorkspace ws(team);
  RebuiltPath rebuilt;
  rebuilt.add(objectPath.front(), configurations.front(), metrics.front());
  long inserted = 0;
  for (std::size_t k = 0; k + 1 < configurations.size(); ++k) {
    double largest = 0.0;
    for (std::size_t i = 0; i < configurations[k].size(); ++i) {
      const JointVector& a = configurations[k][i];
      const JointVector& b = configurations[k + 1][i];
      largest = std::max(largest, (b.head<2>() - a.head<2>()).norm() / params.baseStepPerAngle);
      largest = std::max(largest, std::abs(std::remainder(b[2] - a[2], kTwoPi)));
      if (a.size() > kBaseDof) largest = std::max(largest, (b.tail(b.size() - kBaseDof) - a.tail(a.size() - kBaseDof)).cwiseAbs().maxCoeff());
    }
    const int pieces = std::min(params.maxInserted + 1, static_cast<int>(std::ceil(largest / params.maxAngleStep - 1e-9)));
    RebuiltPath added;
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
      solved = solveInsertedWaypoint(scene, object, seeds, configurations[k], configurations[k + 1], tracking, ws, atWaypoint,
                                     metricsAtWaypoint);
      added.add(object, std::move(atWaypoint), std::move(metricsAtWaypoint));
    }
    if (solved) {
      inserted += static_cast<long>(added.poses.size());
      for (std::size_t j = 0; j < added.poses.size(); ++j) {
        rebuilt.add(added.poses[j], std::move(added.configurations[j]), std::move(added.metrics[j]));
      }
    }
    rebuilt.add(objectPath[k + 1], configurations[k + 1], metrics[k + 1]);
  }
  rebuilt.replace(objectPath, configurations, metrics);
  return inserted;
}

long refineInterpolation(const planning::PlanningScene& scene, std::vector<Pose>& objectPath,
                         std::vector<std::vector<JointVector>>& configurations, std::vector<std::vector<MetricValue>>& metrics,
                         const TrackingParams& tracking, const RefinementParams& params) {
  if (!(params.interpolationTolerance > 0.0) || configurations.size() < 2) return 0;
  const auto& team = *scene.problem->team;
  collision::TeamWorkspace ws(team);
  long inserted = 0;
  for (int round = 0; round < params.interpolationRounds; ++round) {
    const auto halfway = trajectory::teamPointsWithinIntervals(team, configurations, 0.5);
    RebuiltPath rebuilt;
    rebuilt.add(objectPath.front(), configurations.front(), metrics.front());
    long added = 0;
    for (std::size_t k = 0; k + 1 < configurations.size(); ++k) {
      const Pose object = interpolatePose(objectPath[k], objectPath[k + 1], 0.5);
      double worst = 0.0;
      for (int i = 0; i < team.size(); ++i) {
        const auto index = static_cast<std::size_t>(i);
        const Pose& tip = kinematics::endEffectorPose(*team.members[index].robot, halfway[k][index], ws.robots[index]);
        const Vector6 error = poseError(team.graspInWorld(i, object), tip);
        worst = std::max({worst, error.head<3>().norm(), error.tail<3>().norm()});
      }
      std::vector<JointVector> atWaypoint;
      std::vector<MetricValue> metricsAtWaypoint;
      if (worst > params.interpolationTolerance) {
        if (solveInsertedWaypoint(scene, object, halfway[k], configurations[k], configurations[k + 1], tracking, ws, atWaypoint,
                                  metricsAtWaypoint)) {
          rebuilt.add(object, std::move(atWaypoint), std::move(metricsAtWaypoint));
          ++added;
        }
      }
      rebuilt.add(objectPath[k + 1], configurations[k + 1], metrics[k + 1]);
    }
    rebuilt.replace(objectPath, configurations, metrics);
    inserted += added;
    if (added == 0) break;
  }
  return inserted;
}

}  // namespace m3plan::redundancy
