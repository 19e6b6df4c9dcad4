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

long refineCompositePath(const planning::PlanningScene& scene, std::vector<Pose>& objectPath,
                         std::vector<std::vector<JointVector>>& configurations, std::vector<std::vector<MetricValue>>& metrics,
                         const TrackingParams& tracking, const RefinementParams& params) {
  if (params.maxAngleStep <= 0.0 || configurations.size() < 2) return 0;
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  const auto& team = *scene.problem->team;
  collision::TeamWorkspace ws(team);
  std::vector<Pose> poses{objectPath.front()};
  std::vector<std::vector<JointVector>> refined{configurations.front()};
  std::vector<std::vector<MetricValue>> refinedMetrics{metrics.front()};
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
    std::vector<Pose> newPoses;
    std::vector<std::vector<JointVector>> newConfigurations;
    std::vector<std::vector<MetricValue>> newMetrics;
    bool solved = pieces > 1;
    for (int p = 1; p < pieces && solved; ++p) {
      const double f = static_cast<double>(p) / pieces;
      const Pose object = interpolatePose(objectPath[k], objectPath[k + 1], f);
      std::vector<JointVector> atWaypoint;
      std::vector<MetricValue> metricsAtWaypoint;
      for (int i = 0; i < team.size() && solved; ++i) {
        const auto index = static_cast<std::size_t>(i);
        const auto& model = *team.members[index].robot;
        const JointVector& a = configurations[k][index];
        const JointVector& b = configurations[k + 1][index];
        JointVector seed = (1.0 - f) * a + f * b;
        seed[2] = a[2] + f * std::remainder(b[2] - a[2], kTwoPi);
        const auto ik = kinematics::solveIk(model, team.graspInWorld(i, object), seed, kinematics::IkMode::BaseFixed,
                                            tracking.ik, ws.robots[index]);
        // The solution must lie between its neighbours, not on another IK branch.
        solved = ik.status == kinematics::IkStatus::Solved && withinStepLimits(a, ik.q, tracking) &&
                 withinStepLimits(ik.q, b, tracking);
        if (!solved) break;
        kinematics::computeFrames(model, ik.q, ws.robots[index]);
        metricsAtWaypoint.push_back(planning::safeMetric(scene, i, ik.q, object, ws.robots[index]));
        atWaypoint.push_back(ik.q);
      }
      newPoses.push_back(object);
      newConfigurations.push_back(std::move(atWaypoint));
      newMetrics.push_back(std::move(metricsAtWaypoint));
    }
    if (solved) {
      inserted += static_cast<long>(newPoses.size());
      poses.insert(poses.end(), newPoses.begin(), newPoses.end());
      refined.insert(refined.end(), std::make_move_iterator(newConfigurations.begin()), std::make_move_iterator(newConfigurations.end()));
      refinedMetrics.insert(refinedMetrics.end(), std::make_move_iterator(newMetrics.begin()), std::make_move_iterator(newMetrics.end()));
    }
    poses.push_back(objectPath[k + 1]);
    refined.push_back(configurations[k + 1]);
    refinedMetrics.push_back(metrics[k + 1]);
  }
  objectPath = std::move(poses);
  configurations = std::move(refined);
  metrics = std::move(refinedMetrics);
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
    std::vector<Pose> poses{objectPath.front()};
    std::vector<std::vector<JointVector>> refined{configurations.front()};
    std::vector<std::vector<MetricValue>> refinedMetrics{metrics.front()};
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
      if (worst > params.interpolationTolerance) {
        std::vector<JointVector> atWaypoint;
        std::vector<MetricValue> metricsAtWaypoint;
        bool solved = true;
        for (int i = 0; i < team.size() && solved; ++i) {
          const auto index = static_cast<std::size_t>(i);
          const auto& model = *team.members[index].robot;
          const auto ik = kinematics::solveIk(model, team.graspInWorld(i, object), halfway[k][index], kinematics::IkMode::BaseFixed,
                                              tracking.ik, ws.robots[index]);
          solved = ik.status == kinematics::IkStatus::Solved && withinStepLimits(configurations[k][index], ik.q, tracking) &&
                   withinStepLimits(ik.q, configurations[k + 1][index], tracking);
          if (!solved) break;
          kinematics::computeFrames(model, ik.q, ws.robots[index]);
          metricsAtWaypoint.push_back(planning::safeMetric(scene, i, ik.q, object, ws.robots[index]));
          atWaypoint.push_back(ik.q);
        }
        if (solved) {
          poses.push_back(object);
          refined.push_back(std::move(atWaypoint));
          refinedMetrics.push_back(std::move(metricsAtWaypoint));
          ++added;
        }
      }
      poses.push_back(objectPath[k + 1]);
      refined.push_back(configurations[k + 1]);
      refinedMetrics.push_back(metrics[k + 1]);
    }
    objectPath = std::move(poses);
    configurations = std::move(refined);
    metrics = std::move(refinedMetrics);
    inserted += added;
    if (added == 0) break;
  }
  return inserted;
}

}  // namespace m3plan::redundancy
