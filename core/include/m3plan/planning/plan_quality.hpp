#pragma once
/// \file
/// \brief How good a returned plan is, beyond valid: how far and how much the object turns, how
/// long the team takes, and how well the robots keep their redundancy (f_RC) along the way.

#include <vector>

#include "m3plan/math/pose.hpp"
#include "m3plan/redundancy/metric_value.hpp"

namespace m3plan::planning {

/// \brief Distribution of one quantity over a path's waypoints.
struct WaypointStatistics {
  double min = 0.0;
  double p5 = 0.0;      ///< 5th percentile (nearest rank)
  double median = 0.0;  ///< 50th percentile (nearest rank)
};

/// \brief min, 5th percentile and median of `values` (empty: all 0).
WaypointStatistics waypointStatistics(std::vector<double> values);

/// \brief Quality of a composite path.
struct PlanQuality {
  /// \brief Translation of the object along the path [m].
  double pathLength = 0.0;
  /// \brief Total rotation of the object along the path: the sum of the waypoint-to-waypoint
  /// rotation angles [rad].
  double rotation = 0.0;
  /// \brief Largest difference between the object's yaw and the yaw of the straight start–goal
  /// interpolation at the same fraction of the path's translation, as an angle in [0, π] [rad]:
  /// how far the object wheels away from the turn it needs (a turn the long way round reaches π;
  /// `rotation` counts the winding).
  double maxYawExcursion = 0.0;
  /// \brief Time from start of the last waypoint [s] (the team's time-optimal timing).
  double executionSeconds = 0.0;
  /// \brief What the earlier timing (each waypoint at its slowest joint's full velocity, no
  /// acceleration limit) gave for the same path [s], for comparison.
  double velocityLimitedSeconds = 0.0;
  /// \brief Over waypoints of min_i f_RC,i: the team's redundancy, the quantity thres bounds.
  WaypointStatistics teamMetric;
  /// \brief Per robot (team order), over waypoints of f_RC,i.
  std::vector<WaypointStatistics> robotMetric;
  /// \brief Over the waypoints that are checked states of the centralized layer (their ASR
  /// witnesses beat thres), of min_i f_RC,i; and how many of those waypoints do not beat thres.
  WaypointStatistics checkedStateMetric;
  int checkedStates = 0;
  int checkedStatesNotAboveThreshold = 0;
};

/// \brief Quality of a path: object poses per waypoint, their times (may be empty),
/// metrics[k][i] of robot i at waypoint k, the indices of the checked states among the waypoints
/// and the threshold they should beat.
PlanQuality measurePlanQuality(const std::vector<Pose>& objectPath, const std::vector<double>& times,
                               const std::vector<std::vector<redundancy::MetricValue>>& metrics,
                               const std::vector<std::size_t>& checkedWaypoints = {}, double threshold = 0.0);

}  // namespace m3plan::planning
