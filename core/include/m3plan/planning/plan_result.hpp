#pragma once
/// \file
/// \brief What a planning call returns: status (separate from any transport), the object path,
/// every robot's trajectory, metrics, validation and timing.

#include <optional>
#include <string>
#include <vector>

#include "m3plan/planning/path_validation.hpp"
#include "m3plan/planning/plan_quality.hpp"
#include "m3plan/trajectory/team_trajectory.hpp"
#include "m3plan/redundancy/metric_value.hpp"

namespace m3plan::planning {

/// \brief Outcome of a planning call, in the style of OMPL's PlannerStatus.
enum class PlanStatus {
  ExactSolution,      ///< a validated composite path from start to goal
  Timeout,            ///< no object path found in the allowed time, or none resolved before it ended
  NotFollowable,      ///< object paths were found, but the robots could not follow any in time
  InvalidStart,       ///< the start breaks a constraint (message names the robot and why)
  InvalidGoal,        ///< the goal object pose is in collision or some robot cannot hold it
  InvalidParameters,  ///< a parameter is out of range (message names it)
  Cancelled,          ///< the caller cancelled
  PlannerError,       ///< the OMPL planner (or another part) threw: a fault, message says what
};

/// \brief snake_case name of a status (stable; used on the wire).
const char* toString(PlanStatus status);

/// \brief One robot's joint trajectory.
struct RobotTrajectory {
  std::string robot;                    ///< team member name
  std::vector<std::string> jointNames;  ///< configuration order: base x, y, yaw, arm joints
  std::vector<JointVector> positions;   ///< one per waypoint
  std::vector<JointVector> velocities;      ///< one per waypoint, of the team's time law [m/s, rad/s]
  std::vector<JointVector> accelerations;   ///< one per waypoint [m/s², rad/s²]
};

/// \brief Each robot's trajectory (team order) from a composite path configurations[k][i] and
/// its timing (velocities and accelerations per waypoint).
std::vector<RobotTrajectory> robotTrajectories(const model::Team& team,
                                               const std::vector<std::vector<JointVector>>& configurations,
                                               const trajectory::TeamTiming& timing);

struct PlanResult;
/// \brief A solved plan's quality (measurePlanQuality, `threshold` the thres its checked states
/// beat) and its velocity-limited execution time (redundancy::timeParameterize at velocityScale).
void measureResultQuality(PlanResult& result, const model::Team& team, double velocityScale, double threshold);

/// \brief Where the time went and how much work was done.
struct PlanTiming {
  double totalSeconds = 0.0;
  double guideSeconds = 0.0;          ///< planning the relaxed guide paths (corridor guidance)
  double centralizedSeconds = 0.0;    ///< OMPL solve (including the validity checks)
  double simplificationSeconds = 0.0;
  double decentralizedSeconds = 0.0;  ///< Eq. (13) along the path, smoothing and refinement
  double validationSeconds = 0.0;     ///< the end-to-end validation, and the team's timing beside it
  long validityChecks = 0;            ///< object states checked (Alg. 1 validChecking)
  long motionChecks = 0;              ///< edges checked
  long asrSamples = 0;                ///< base samples of Alg. 2
  long ikCalls = 0;
  long metricFailures = 0;            ///< metric evaluations that failed (NaN, range, throw)
  long resolverEvaluations = 0;       ///< Nelder–Mead objective evaluations
  int objectPathsFound = 0;           ///< object paths the centralized layer produced
  int guidePathsFound = 0;            ///< relaxed guide paths found (first ones and refreshes)
};

/// \brief The result of ObjectMotionPlanner::plan.
struct PlanResult {
  PlanStatus status = PlanStatus::Timeout;
  /// \brief What happened, naming the robot and the reason on failure.
  std::string message;
  std::string planner;
  std::string framework;
  int threads = 1;
  std::uint64_t seed = 0;
  /// \brief Object pose at every waypoint (waypoint 0 = start, last = goal).
  std::vector<Pose> objectPath;
  /// \brief Time from start of every waypoint [s].
  std::vector<double> times;
  /// \brief The waypoints that are checked states of the centralized layer: object path
  /// vertices with witnesses that beat thres for every robot — found by Alg. 1's validChecking,
  /// or followed there by a partial shortcut — the goal among them, not the start.
  std::vector<std::size_t> checkedWaypoints;
  /// \brief How many times a robot repositioned at a checked state while the object waited
  /// there (ResolverParams::repositionReach and resumeFromCheckedState); each shows as the
  /// state's pose repeated.
  int repositions = 0;
  /// \brief One trajectory per robot, in team order.
  std::vector<RobotTrajectory> trajectories;
  /// \brief metrics[k][i]: f_RC,i with μ, F, B at waypoint k.
  std::vector<std::vector<redundancy::MetricValue>> metrics;
  /// \brief The end-to-end validation (always run on a returned path).
  PathValidation validation;
  PlanTiming timing;
  /// \brief Path length and rotation, execution time, f_RC along the path (solved plans).
  PlanQuality quality;
  /// \brief The trajectory every PlanParams::controlPeriod seconds, when asked for.
  std::optional<trajectory::ResampledTrajectory> resampled;

  /// \brief True for ExactSolution.
  bool solved() const { return status == PlanStatus::ExactSolution; }
};

}  // namespace m3plan::planning
