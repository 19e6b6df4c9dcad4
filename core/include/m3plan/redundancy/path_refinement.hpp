#pragma once
/// \file
/// \brief Refining a composite path where its joints take large steps, so that the closed chain
/// also holds between waypoints. Between two waypoints an executed (interpolated) joint motion
/// bends the tip away from the object's straight motion by about the arc's sagitta: up to 12 mm
/// at the 0.15 rad step limit (scene (a), 100 Hz samples). Intervals whose yaw or arm joints move
/// more than a bound get intermediate waypoints with the object interpolated and every arm
/// solved by IK there (the grasp held exactly).

#include <vector>

#include "m3plan/planning/planning_scene.hpp"
#include "m3plan/redundancy/grasp_tracking.hpp"
#include "m3plan/redundancy/metric_value.hpp"

namespace m3plan::redundancy {

/// \brief Tunables of the refinement.
struct RefinementParams {
  /// \brief Largest step of a base yaw or an arm joint between waypoints after refinement [rad];
  /// 0 = off. Default 0.04 (100 Hz residual ≤ 1 mm on scenes (a)–(f), docs/timing.md).
  double maxAngleStep = 0.04;
  /// \brief A base translation of this many metres counts as one radian [m/rad]. Default 1.
  double baseStepPerAngle = 1.0;
  /// \brief At most this many intermediate waypoints per interval. Default 8.
  int maxInserted = 8;
  /// \brief Closed-chain tolerance of the interpolated motion [m; rad at 1 m]: an interval
  /// where some tip, a quarter, half or three quarters along the timed interpolation, is farther
  /// than this from its grasp on the interpolated object gets a waypoint where it is worst (IK,
  /// grasp held exactly), for up to interpolationRounds rounds; 0 = off. Default 0.0005 (100 Hz
  /// residual ≤ 1 mm: docs/timing.md).
  double interpolationTolerance = 0.0005;
  /// \brief Rounds of that refinement, until one inserts nothing (a new waypoint reshapes its
  /// neighbours' interpolation, which the next round checks). Default 10.
  int interpolationRounds = 10;
  /// \brief An inserted waypoint must leave every robot's f_RC,i at least min(the value at both
  /// neighbouring waypoints, metricFloor), else its interval stays as it was; 0 = no such rule.
  /// Default 0; strict_threshold sets it to thres (an interpolated waypoint would otherwise dip
  /// just below thres between two that beat it, and the whole resolution would be refused).
  double metricFloor = 0.0;
  /// \brief A waypoint out of line with its neighbours (the interpolation off on both sides of it)
  /// is first solved again from their interpolation, kept where that lowers the interpolation's
  /// error around it; its f_RC,i may then fall at most 0.005 below its own, and not from above
  /// this value to at or below it (a checked state must stay above thres). The planner sets
  /// thres. Default 0.4.
  double realignFloor = 0.4;

  /// \brief Empty when valid, else a message naming the bad field.
  std::string validate() const;
};

/// \brief Inserts waypoints into objectPath / configurations[k][i] / metrics[k][i] where an
/// interval needs them; an interval where some arm's IK fails stays as it was. Returns the
/// number of waypoints inserted. The intervals are spread over `threads` threads (the same
/// result for any count).
long refineCompositePath(const planning::PlanningScene& scene, std::vector<Pose>& objectPath,
                         std::vector<std::vector<JointVector>>& configurations, std::vector<std::vector<MetricValue>>& metrics,
                         const TrackingParams& tracking, const RefinementParams& params, int threads = 1);

/// \brief Inserts a waypoint into every interval whose timed interpolation
/// (trajectory::teamPointsWithinIntervals) leaves the closed chain by more than
/// params.interpolationTolerance (checked at a quarter, half and three quarters; inserted where
/// it is worst), solved by IK from the interpolated configuration (an arm that cannot from the
/// interpolated base moves its base too); an interval where that fails or leaves the step limits
/// stays as it was. A waypoint with such intervals on both sides is first solved again from its
/// neighbours' interpolation (params.realignFloor). Returns the number of
/// waypoints inserted. The intervals are spread over `threads` threads (the same result for any
/// count).
long refineInterpolation(const planning::PlanningScene& scene, std::vector<Pose>& objectPath,
                         std::vector<std::vector<JointVector>>& configurations, std::vector<std::vector<MetricValue>>& metrics,
                         const TrackingParams& tracking, const RefinementParams& params, int threads = 1);

}  // namespace m3plan::redundancy
