#pragma once
// The team following the object through a densely cut motion, as the centralized layer's edge
// checks do (Alg. 1's edges made something the robots can execute): each robot tracks its grasp
// from pose to pose — warm-started IK, no jumps, no collision, or with strict_threshold the
// decentralized layer's step, which must beat thres — and no two robots touch. Internal to
// core/planning.

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "m3plan/collision/state_check.hpp"
#include "m3plan/math/joint_vector.hpp"
#include "m3plan/math/pose.hpp"
#include "m3plan/planning/planning_scene.hpp"
#include "m3plan/redundancy/redundancy_resolver.hpp"

namespace m3plan::planning::detail {

class HelperCrew;

/// How the robots follow.
struct FollowSettings {
  /// Plain tracking's parameters (step limits, recentring, clearance).
  redundancy::TrackingParams tracking;
  /// Non-null: each step is Eq. (13)'s (redundancy::resolveRedundancy with these parameters) and
  /// must score above `threshold` (strict_threshold).
  const redundancy::ResolverParams* strict = nullptr;
  double threshold = 0.0;
  /// Each base moved evenly from its place relative to its grasp at the first pose to its place in
  /// the target formation, reaching it at the last pose, instead of easing toward it.
  bool scheduled = false;
};

/// Work done, counted as the robots would be tried one after another at each pose.
struct FollowCounts {
  long ikCalls = 0;
  long resolverEvaluations = 0;
};

/// Buffers of followObject beyond the caller's workspace, kept between calls.
struct FollowWorkspace {
  explicit FollowWorkspace(const model::Team& team) : pairs(team) {}
  collision::TeamWorkspace pairs;               ///< robot–robot checks beside the tracking
  std::vector<std::vector<JointVector>> along;  ///< along[i][k]: robot i at pose k
  std::vector<std::vector<int>> evaluations;    ///< evaluations[i][k] of robot i's strict step
  std::vector<std::size_t> failedAt;            ///< the pose robot i failed at (none: past the last)
  std::vector<JointVector> atPose;              ///< every robot at one pose, for the pair check
};

/// Every robot follows the object from poses[0] (configurations q) through the poses, its base
/// easing toward its offset in `target` (NominalFormation::relativeBase, one per robot). Returns
/// the index of the last pose every robot reached with no two touching; q then holds the
/// configurations at the last pose when all were reached (after a failure, unspecified). With
/// `keep` (sorted pose indices), the configurations at the ones reached go to `kept`. Robot i's
/// tracking uses ws.robots[i] only. With a crew of more than one worker the robots are split over
/// its threads, each following its own robots through the poses while the caller checks the
/// robot pairs behind them: the one-thread answer, configurations and counts for any crew.
std::size_t followObject(const PlanningScene& scene, const std::vector<Pose>& poses, std::vector<JointVector>& q,
                         const std::vector<Eigen::Vector3d>& target, const FollowSettings& settings,
                         collision::TeamWorkspace& ws, FollowWorkspace& buffers, FollowCounts& counts,
                         const std::vector<std::size_t>* keep = nullptr, std::vector<std::vector<JointVector>>* kept = nullptr,
                         HelperCrew* crew = nullptr);

}  // namespace m3plan::planning::detail
