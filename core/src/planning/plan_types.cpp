// Names and parameter validation of the planning call.

#include <cmath>

#include "m3plan/planning/object_motion_planner.hpp"
#include "m3plan/redundancy/redundancy_resolver.hpp"

namespace m3plan::planning {

TransportPlanner::~TransportPlanner() = default;

void measureResultQuality(PlanResult& result, const model::Team& team, double velocityScale, double threshold) {
  result.quality = measurePlanQuality(result.objectPath, result.times, result.metrics, result.checkedWaypoints, threshold);
  std::vector<std::vector<JointVector>> configurations(result.objectPath.size());
  for (const auto& t : result.trajectories) {
    for (std::size_t k = 0; k < t.positions.size() && k < configurations.size(); ++k) configurations[k].push_back(t.positions[k]);
  }
  const auto before = redundancy::timeParameterize(team, configurations, velocityScale);
  result.quality.velocityLimitedSeconds = before.empty() ? 0.0 : before.back();
}

std::vector<RobotTrajectory> robotTrajectories(const model::Team& team,
                                               const std::vector<std::vector<JointVector>>& configurations,
                                               const trajectory::TeamTiming& timing) {
  std::vector<RobotTrajectory> out;
  for (int i = 0; i < team.size(); ++i) {
    const auto index = static_cast<std::size_t>(i);
    RobotTrajectory t;
    t.robot = team.members[index].name;
    t.jointNames = team.members[index].robot->coordinateNames();
    for (std::size_t k = 0; k < configurations.size(); ++k) {
      t.positions.push_back(configurations[k][index]);
      t.velocities.push_back(timing.velocities[k][index]);
      t.accelerations.push_back(timing.accelerations[k][index]);
    }
    out.push_back(std::move(t));
  }
  return out;
}

const char* toString(PlanStatus status) {
  switch (status) {
    case PlanStatus::ExactSolution: return "exact_solution";
    case PlanStatus::Timeout: return "timeout";
    case PlanStatus::NotFollowable: return "not_followable";
    case PlanStatus::InvalidStart: return "invalid_start";
    case PlanStatus::InvalidGoal: return "invalid_goal";
    case PlanStatus::InvalidParameters: return "invalid_parameters";
    case PlanStatus::Cancelled: return "cancelled";
    case PlanStatus::PlannerError: return "planner_error";
  }
  return "unknown";
}

std::string PlanParams::validate() const {
  if (!(timeLimit > 0.0) || !std::isfinite(timeLimit)) return "time_limit must be > 0 s";
  if (threads < 0 || threads > 64) return "threads must be in [0, 64]";
  if (!(range >= 0.0) || !std::isfinite(range)) return "range must be ≥ 0";
  if (!(edgeResolution > 0.0) || edgeResolution > 1.0) return "edge_resolution must be in (0, 1]";
  if (!(guideBias >= 0.0 && guideBias <= 1.0)) return "guide_bias must be in [0, 1]";
  if (!(guideSpread > 0.0) || !std::isfinite(guideSpread)) return "guide_spread must be > 0";
  if (!(guideRotationSpread > 0.0) || !std::isfinite(guideRotationSpread)) return "guide_rotation_spread must be > 0";
  if (guideCandidates < 1 || guideCandidates > 100) return "guide_candidates must be in [1, 100]";
  if (guideCentringSmoothing < 0 || guideCentringSmoothing > 1000) return "guide_centring_smoothing must be in [0, 1000]";
  if (!(guideCentringYawStep >= 0.0 && guideCentringYawStep <= 1.0)) return "guide_centring_yaw_step must be in [0, 1] rad";
  if (!(guideTime >= 0.0) || !std::isfinite(guideTime)) return "guide_time must be ≥ 0 s";
  if (guideRefreshChecks < 0) return "guide_refresh_checks must be ≥ 0";
  if (!(closedChainTolerance > 0.0)) return "closed_chain_tolerance must be > 0";
  if (maxObjectPaths < 0) return "max_object_paths must be ≥ 0";
  if (!(optimizeTime >= 0.0) || !std::isfinite(optimizeTime)) return "optimize_time must be ≥ 0 s";
  if (!(controlPeriod >= 0.0) || !std::isfinite(controlPeriod) || (controlPeriod > 0.0 && controlPeriod < 1e-4)) {
    return "control_period must be 0 or at least 0.0001 s";
  }
  bool known = false;
  for (const auto& name : availablePlanners()) known = known || name == planner;
  if (!known) {
    std::string list;
    for (const auto& name : availablePlanners()) list += (list.empty() ? "" : ", ") + name;
    return "unknown planner '" + planner + "' (available: " + list + ")";
  }
  return resolver.validate();
}

}  // namespace m3plan::planning
