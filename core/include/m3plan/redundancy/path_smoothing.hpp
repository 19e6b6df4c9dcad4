#pragma once
/// \file
/// \brief Smoothing the robots' joint paths without breaking the closed chain. Eq. (13) picks
/// each waypoint's base greedily, so arm joints zigzag (scene (c): second differences as large
/// as the steps); executed with acceleration limits, every zigzag costs a slow-down. Each pass
/// moves every interior waypoint's base part of the way to the mean of its neighbours' and solves
/// the arm again from the neighbours' mean (IK: the grasp is held exactly), keeping the change
/// only if it stays collision-free, within the step limits and the base clearance, and does not
/// lower f_RC,i below min(its value, floor).

#include <atomic>
#include <vector>

#include "m3plan/planning/planning_scene.hpp"
#include "m3plan/redundancy/grasp_tracking.hpp"
#include "m3plan/redundancy/metric_value.hpp"

namespace m3plan::redundancy {

/// \brief Tunables of the smoothing.
struct SmoothingParams {
  /// \brief Passes over the path (each robot, each interior waypoint); 0 = off. Default 3.
  int passes = 3;
  /// \brief Fraction of the way to the neighbours' mean a base moves per pass, in (0, 1].
  /// Default 0.5.
  double blend = 0.5;
  /// \brief A change may lower f_RC,i only while it stays above this value (the planner sets
  /// it to thres). Default 0.4.
  double metricFloor = 0.4;

  /// \brief Empty when valid, else a message naming the bad field.
  std::string validate() const;
};

/// \brief Smooths configurations[k][i] (robot i at waypoint k, along objectPath) in place and
/// updates metrics[k][i]; the first and last waypoints stay. Returns the waypoint changes kept.
/// Runs on up to `threads` threads (at most one per robot) with the result of one. Stops early
/// when `cancel` becomes true.
long smoothJointPaths(const planning::PlanningScene& scene, const std::vector<Pose>& objectPath,
                      std::vector<std::vector<JointVector>>& configurations, std::vector<std::vector<MetricValue>>& metrics,
                      const TrackingParams& tracking, const SmoothingParams& params, int threads = 1,
                      const std::atomic<bool>* cancel = nullptr);

}  // namespace m3plan::redundancy
