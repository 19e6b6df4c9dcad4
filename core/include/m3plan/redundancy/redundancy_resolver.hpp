#pragma once
/// \file
/// \brief The decentralized layer (paper, Eq. (13)): per robot, maximise f_RC,i(q_i) subject to
/// FK(q_i) = grasp and collision-freedom, by Nelder–Mead (NLopt LN_NELDERMEAD) over the
/// redundant coordinates — the base pose — with the arm from warm-started IK, so the closed chain
/// holds exactly at every evaluation.

#include <atomic>
#include <string>
#include <vector>

#include "m3plan/redundancy/grasp_tracking.hpp"
#include "m3plan/redundancy/metric_value.hpp"
#include "m3plan/redundancy/path_refinement.hpp"
#include "m3plan/redundancy/path_smoothing.hpp"
#include "m3plan/trajectory/team_trajectory.hpp"

namespace m3plan::redundancy {

/// \brief Tunables of the per-robot optimisation.
struct ResolverParams {
  /// \brief Objective evaluations per robot and waypoint. Default 24.
  int maxEvaluations = 24;
  /// \brief Time budget per robot and waypoint [s]; 0 = evaluations only. Default 0, which keeps
  /// results reproducible; a real-time caller sets e.g. 0.002 (500 Hz).
  double timeBudget = 0.0;
  /// \brief Initial simplex step of the base (x, y [m], yaw [rad]). Default 0.03.
  double initialStep = 0.03;
  /// \brief Eq. (13) maximises f_RC,i times exp(−motionPenalty · d²), d the base's departure from
  /// plain tracking's in steps (d² = (Δxy / maxBaseStep)² + (Δyaw / maxJointStep)²): Nelder–Mead
  /// then moves a base from its tracked place only for a gain worth it, in proportion to f_RC,i.
  /// The paper's Eq. (13) (0) lets the bases chase f_RC from waypoint to waypoint, and their
  /// reversals make the executed, acceleration-bound motion slower: 0.3 executes the shipped
  /// scenes' plans 16–22 % faster at about the same f_RC and planning time (docs/benchmarks.md).
  /// The result never scores below plain tracking; where a penalised chain fails, resolvePath
  /// retries that robot without the penalty (trackWhereOptimisationFails). Default 0.3; the
  /// paper's setting is 0.
  double motionPenalty = 0.3;
  /// \brief Run Nelder–Mead only when plain tracking scores below the previous waypoint's
  /// f_RC,i (the metric is degrading). Default true; false optimises at every waypoint.
  bool optimizeOnlyWhenDegraded = true;
  /// \brief resolvePath: Nelder–Mead at every optimizationStride-th waypoint only, plain tracking
  /// at those between, while the robot's f_RC,i at the previous waypoint is above the hints'
  /// threshold (0 without hints); at a checked state (PathHints::witnesses) and the waypoint
  /// before it, and wherever f_RC,i is not above the threshold, at every waypoint. One step of
  /// tracking loses little of what the next optimisation regains: 2 makes the decentralized layer
  /// 20–27 % faster on the shipped scenes at a median f_RC 0.01–0.02 lower, about the same
  /// execution time and no more checked states at or below thres (docs/benchmarks.md). Not with optimizeBelow
  /// (strict_threshold), whose floor is kept at every waypoint. Default 2; 1 is the paper's
  /// Eq. (13) at every waypoint.
  int optimizationStride = 2;
  /// \brief When ≥ 0, replaces the rule above: optimise exactly when plain tracking scores at
  /// most this value, so that a floor on f_RC,i costs optimisation only where it is needed (the
  /// planner's strict_threshold sets it to thres). Default −1 (off).
  double optimizeBelow = -1.0;
  /// \brief With optimizeBelow set: where the optimum found is still at most optimizeBelow,
  /// Nelder–Mead once more from it with this many evaluations and twice the initial step (a
  /// waypoint left at f_RC 0.398 against thres 0.4 refuses a whole strict plan). Default 0 (off);
  /// the planner's strict_threshold sets 4 × maxEvaluations for the decentralized layer (not for
  /// the edge checks, where a failing step only refuses its edge).
  int rescueEvaluations = 0;
  /// \brief A robot that reaches a checked state (PathHints::witnesses) at or below thres and
  /// cannot take either hint repositions there while the object waits: Eq. (13)'s objective over
  /// base places up to this far [m] (and as many radians of yaw) from where it is, the arm by IK
  /// from its own configuration (so on its own branch), then its base moved there in steps
  /// within the step limits, the arm solved at each; where that search finds nothing above
  /// thres or cannot get there, the same steps toward a hint above thres however far away.
  /// Default 0.5; 0 = off.
  double repositionReach = 0.5;
  /// \brief Objective evaluations of that search. Default 60.
  int repositionEvaluations = 60;
  /// \brief resolvePath with PathHints: a robot that cannot follow at a waypoint goes back to
  /// the last checked state it passed and, while the object waits there, moves in steps to the
  /// configuration the next edge's check started from (PathHints::departures; else the one the
  /// edge checks followed into the state, else its ASR witness), then follows on from there —
  /// the edge checks verified the next edge from that configuration, not from wherever the
  /// robot's chain arrived (shortcuts, graph and bidirectional planners join edges checked from
  /// different configurations). Each hint is tried once per checked state. Default true.
  bool resumeFromCheckedState = true;
  /// \brief resolvePath: a robot whose optimised chain fails (Nelder–Mead can leave its base
  /// where a later waypoint is out of reach; a motion penalty can keep it where the free optimum
  /// steps aside) follows the whole path again — without the penalty where there was one, then by
  /// plain tracking, which the centralized layer's edge checks verified — the other robots keeping
  /// their chains. Default true; false fails the path there.
  bool trackWhereOptimisationFails = true;
  /// \brief Tracking (and step limits) used for every evaluation.
  TrackingParams tracking;
  /// \brief Fraction of the velocity limits (URDF, description) the timing uses, in (0, 1].
  /// Default 1.
  double velocityScale = 1.0;
  /// \brief Fraction of the acceleration limits (description) the timing uses, in (0, 1].
  /// Default 1.
  double accelerationScale = 1.0;
  /// \brief Dynamic obstacles: the clearance from the base footprint to the nearest one at which
  /// their factor of B saturates at 1 [m]. Default 1.0.
  double dynamicSafeDistance = 1.0;
  /// \brief resolvePath times the team's path (PathResolution::timing and times). False leaves
  /// both empty, for a caller that times it beside other work (trajectory::timeTeamPath with
  /// velocityScale and accelerationScale; the planner does while it validates). Default true.
  bool timePath = true;
  /// \brief resolvePath smooths the joint paths before timing them (path_smoothing.hpp).
  SmoothingParams smoothing;
  /// \brief ... and refines intervals with large joint steps (path_refinement.hpp).
  RefinementParams refinement;
  /// \brief Threads resolvePath spreads the robots over (each robot's chain depends only on its
  /// own previous configuration, so any count gives the same result). Default 1.
  int threads = 1;

  /// \brief Empty when valid, else a message naming the bad field.
  std::string validate() const;
};

/// \brief One robot's resolved configuration.
struct ResolvedConfiguration {
  bool ok = false;
  JointVector q;
  MetricValue metric;
  int evaluations = 0;
  std::string reason;
};

/// \brief Eq. (13) for robot i at one waypoint, warm-started from `previous` (the configuration
/// at the previous waypoint). Never returns a configuration worse than plain tracking.
/// `dynamic` obstacles (e.g. a pedestrian) must not touch any link, and multiply B (and f_RC)
/// by clamp(d / dynamicSafeDistance, 0, 1), d the base footprint's distance to the nearest one.
/// `formation`: the base offset from the grasp (NominalFormation::relativeBase) the tracking
/// eases toward; null = the robot's place in the start formation. `previousMetric`: f_RC,i of
/// `previous` at previousObjectPose with the same `dynamic` obstacles, when the caller has it
/// (e.g. the previous waypoint's result); null = computed here where needed.
ResolvedConfiguration resolveRedundancy(const planning::PlanningScene& scene, int robot, const JointVector& previous,
                                        const Pose& previousObjectPose, const Pose& objectPose,
                                        const ResolverParams& params, collision::TeamWorkspace& ws,
                                        std::span<const collision::DynamicObstacle> dynamic = {},
                                        const Eigen::Vector3d* formation = nullptr, const MetricValue* previousMetric = nullptr);

/// \brief Every robot's joint trajectory along an object path.
struct PathResolution {
  bool ok = false;
  /// \brief The object at each waypoint: the input path with the waypoints refinement inserted,
  /// and a checked state's pose repeated where robots reposition there
  /// (ResolverParams::repositionReach, resumeFromCheckedState).
  std::vector<Pose> objectPath;
  /// \brief How many times a robot repositioned at a checked state while the object waited.
  int repositions = 0;
  /// \brief configurations[k][i]: robot i at waypoint k (waypoint 0 = the start).
  std::vector<std::vector<JointVector>> configurations;
  /// \brief metrics[k][i].
  std::vector<std::vector<MetricValue>> metrics;
  /// \brief The team's time-optimal timing (trajectory/team_trajectory.hpp): times, q̇ and q̈
  /// per waypoint.
  trajectory::TeamTiming timing;
  /// \brief Time from start of each waypoint [s] (timing.times).
  std::vector<double> times;
  /// \brief Why it failed, naming the robot and the waypoint.
  std::string failure;
  /// \brief The robot that could not follow the object where that ended the resolution (with
  /// trackWhereOptimisationFails, by none of its attempts either); −1 otherwise (ok, robots in
  /// contact, cancelled).
  int failedRobot = -1;
  long evaluations = 0;
};

/// \brief What the centralized layer knows of a path it hands to resolvePath: the ASR witnesses
/// of its checked states (Alg. 1: each beats thres). Both vectors have one entry per waypoint.
struct PathHints {
  /// \brief formation[k][i]: the base offset from the grasp (NominalFormation::relativeBase)
  /// robot i's tracking eases toward at waypoint k — the witness offsets of the next checked
  /// state, so that robots arrive there near their witnesses. Empty: the start formation.
  std::vector<std::vector<Eigen::Vector3d>> formation;
  /// \brief witnesses[k]: at a waypoint that is a checked state, every robot's ASR witness
  /// there; empty elsewhere. A robot whose resolved configuration scores lower takes its witness
  /// when that is within the step limits of the previous waypoint; one that does not beat
  /// `threshold` there moves toward it over the waypoints before (base evenly toward the
  /// witness's place, arm by IK) where that reaches it.
  std::vector<std::vector<JointVector>> witnesses;
  /// \brief followed[k]: at a checked state, the configurations the centralized layer's edge
  /// checks followed into it (they beat `threshold` too, and are near where tracking arrives);
  /// tried like the witnesses where those leave a robot at or below `threshold`. Empty elsewhere,
  /// or all empty.
  std::vector<std::vector<JointVector>> followed;
  /// \brief departures[k]: at a checked state, the configurations the edge check of the path's
  /// next edge started from (or, where that edge was checked the other way, arrived with):
  /// following on from them repeats the check. A state's followed configuration is whichever
  /// edge was checked into it last, so it need not be this. Empty elsewhere, or all empty.
  std::vector<std::vector<JointVector>> departures;
  /// \brief The f_RC threshold the witnesses beat. Default 0 (no approach moves).
  double threshold = 0.0;
};

/// \brief Times a resolution's configurations for the team with params' velocity and
/// acceleration scales (resolution.timing and times): what resolvePath does unless
/// params.timePath is false.
void timeResolution(const model::Team& team, const ResolverParams& params, PathResolution& resolution);

/// \brief Resolves every waypoint of `objectPath` in order, each robot warm-started from the
/// previous waypoint, smooths the joint paths (params.smoothing), refines intervals with large
/// joint steps (params.refinement: the result's objectPath) and times the result for the
/// team (time-optimal, velocity and acceleration limits). The robots are
/// optimised independently; a robot–robot contact at a waypoint ends the resolution with a
/// failure naming both robots (the planner then looks for another object path).
/// `hints` (optional): what the centralized layer knows of the path (see PathHints).
PathResolution resolvePath(const planning::PlanningScene& scene, const std::vector<Pose>& objectPath,
                           const std::vector<JointVector>& start, const ResolverParams& params,
                           const std::atomic<bool>* cancel = nullptr, const PathHints* hints = nullptr);

/// \brief Times from start of a joint path when each waypoint takes the time of its slowest
/// joint at full velocity (arm URDF limits, base limits of the description), scaled by
/// 1 / velocityScale: the timing before the time-optimal one, which ignored accelerations (the
/// velocity jumps at every waypoint). Kept to compare execution times with.
std::vector<double> timeParameterize(const model::Team& team, const std::vector<std::vector<JointVector>>& configurations,
                                     double velocityScale);

}  // namespace m3plan::redundancy
