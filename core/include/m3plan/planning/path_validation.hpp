#pragma once
/// \file
/// \brief End-to-end check of a composite path (DESIGN.md, "What a plan must guarantee").

#include <string>
#include <vector>

#include "m3plan/planning/planning_scene.hpp"
#include "m3plan/redundancy/grasp_tracking.hpp"

namespace m3plan::planning {

/// \brief One check over the whole path and its worst value.
struct PathCheck {
  std::string name;    ///< "closed_chain", "collision", "joint_limits", "continuity", "object_bounds",
                       ///< "base_clearance"
  bool passed = true;
  double worst = 0.0;  ///< the worst value seen (unit in `unit`)
  std::string unit;
  std::string detail;  ///< first failure, naming the waypoint and robot
};

/// \brief Result of validateCompositePath.
struct PathValidation {
  bool valid = false;
  std::vector<PathCheck> checks;
  int waypoints = 0;
  double maxPositionResidual = 0.0;     ///< [m]
  double maxOrientationResidual = 0.0;  ///< [rad]
  double minBaseClearance = 0.0;        ///< [m], over robots and waypoints
  double maxJointStep = 0.0;            ///< [rad], arm joints and base yaw
  double maxBaseStep = 0.0;             ///< [m]
  int limitViolations = 0;
  int collisions = 0;
  /// \brief The first failure, or empty.
  std::string firstFailure;
};

/// \brief Checks every waypoint (closed chain within `tolerance`, joint limits, object bounds,
/// every collision pair, every base at least stepLimits.minBaseClearance from ground obstacles
/// and the workspace edge) and every consecutive pair (joint and base steps within the tracking
/// limits). configurations[k][i] is robot i at waypoint k. The waypoints are checked on up to
/// `threads` threads; the result does not depend on how many.
PathValidation validateCompositePath(const PlanningScene& scene, const std::vector<Pose>& objectPath,
                                     const std::vector<std::vector<JointVector>>& configurations, double tolerance,
                                     const redundancy::TrackingParams& stepLimits, int threads = 1);

}  // namespace m3plan::planning
