#pragma once
/// \file
/// \brief Following the object's motion with one robot: from its configuration at the previous
/// waypoint to one holding the next grasp pose, without a jump.

#include <string>

#include "m3plan/planning/planning_scene.hpp"
#include "m3plan/collision/dynamic_obstacle.hpp"
#include "m3plan/collision/state_check.hpp"
#include "m3plan/kinematics/inverse_kinematics.hpp"

namespace m3plan::redundancy {

/// \brief Tunables of grasp tracking (also bound the steps of a valid path).
struct TrackingParams {
  /// \brief Warm-started IK: one attempt (a restart would jump), tight tolerance.
  kinematics::IkParams ik = [] {
    kinematics::IkParams p;
    p.tolerance = 1e-4;
    p.maxAttempts = 1;
    p.maxIterations = 40;
    return p;
  }();
  /// \brief Largest change of an arm joint or the base yaw between waypoints [rad]. Default 0.15.
  double maxJointStep = 0.15;
  /// \brief Largest base translation between waypoints [m]. Default 0.10.
  double maxBaseStep = 0.10;
  /// \brief Fraction of the way back to the nominal formation the base moves per waypoint when it
  /// has been pushed off it. Default 0.1.
  double recentering = 0.1;
  /// \brief Smallest clearance a base footprint keeps from ground obstacles and the workspace
  /// edge along the path [m] (DESIGN.md: bases clear of obstacles by a margin). Default 0.05.
  double minBaseClearance = 0.05;

  /// \brief Empty when valid, else a message naming the bad field.
  std::string validate() const;
};

/// \brief Result of one tracking step.
struct TrackResult {
  bool ok = false;
  JointVector q;
  /// \brief Why it failed ("IK lost the grasp", "collision", "step too large").
  std::string reason;
};

/// \brief Moves robot i from `previous` to a configuration holding `grasp` (world) with the
/// object at `objectPose`: the base is carried with the grasp (keeping its place in the
/// formation, drifting back towards `nominalOffset`), the arm follows by warm-started IK; if that
/// is blocked, whole-body IK from `previous`, then a few small base moves around the carried base.
/// The result respects joint limits, the step limits and the base clearance, and is free of
/// environment, self, object and `dynamic` obstacle collisions (robot–robot is the caller's check).
TrackResult trackGrasp(const planning::PlanningScene& scene, int robot, const JointVector& previous,
                       const Pose& previousGrasp, const Pose& grasp, const Pose& objectPose,
                       const Eigen::Vector3d& nominalOffset, const TrackingParams& params,
                       collision::TeamWorkspace& ws, std::span<const collision::DynamicObstacle> dynamic = {});

/// \brief True when robot i's base at q keeps params.minBaseClearance.
bool baseClearEnough(const planning::PlanningScene& scene, int robot, const JointVector& q, const TrackingParams& params);

/// \brief True when `next` is within the step limits of `previous` (same robot).
bool withinStepLimits(const JointVector& previous, const JointVector& next, const TrackingParams& params);

/// \brief Environment, self, object and `dynamic` obstacle collision of robot i at q (link poses
/// left in ws).
bool robotFree(const planning::PlanningScene& scene, int robot, const JointVector& q, const Pose& objectPose,
               collision::TeamWorkspace& ws, std::span<const collision::DynamicObstacle> dynamic = {});

}  // namespace m3plan::redundancy
