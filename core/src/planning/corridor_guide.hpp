#pragma once
// Corridor guidance for the object motion planner: a cheap relaxation of Alg. 1's problem is
// planned first, and the state sampler then draws part of its samples near that relaxed path.
// Internal to core/planning (OMPL types).

#include <memory>
#include <vector>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/util/RandomNumbers.h>

#include "m3plan/math/pose.hpp"
#include "m3plan/planning/planning_scene.hpp"
#include "m3plan/world/pose_bounds.hpp"

namespace m3plan::planning::detail {

/// A dense object path with its length measured like the state space's distance (rotations at
/// `rotationWeight` metres per radian), from which points are drawn uniformly by length, or by
/// length times a per-pose density.
class GuidePath {
 public:
  /// Throws std::invalid_argument without poses. `density` (empty, or one finite value > 0 per
  /// pose) weights the draw: a stretch is drawn in proportion to its length times its density.
  GuidePath(std::vector<MinimalPose> poses, double rotationWeight, std::vector<double> density = {});
  const std::vector<MinimalPose>& poses() const { return poses_; }
  /// A point of the path at `fraction` of its (weighted) length.
  MinimalPose pointAt(double fraction) const;
  MinimalPose randomPoint(ompl::RNG& random) const { return pointAt(random.uniform01()); }
  /// The path's length in state-space distance (densities ignored).
  double arcLength() const { return arc_.back(); }
  /// The path's point nearest `m`: its arc length from the start and its distance from `m`
  /// (state-space distance), searched on the two segments at the nearest pose (exact on a dense
  /// path but where it passes close to itself).
  struct Nearest {
    double arcLength, distance;
  };
  Nearest nearest(const MinimalPose& m) const;
  /// The point at arc length `s` from the start, `s` clamped to the path.
  MinimalPose pointAtArcLength(double s) const;

 private:
  std::vector<MinimalPose> poses_;
  double rotationWeight_;
  std::vector<double> cumulative_;  // density-weighted length from the start to each pose
  std::vector<double> arc_;         // plain length from the start to each pose
};

/// The guide one planner instance's samplers draw from; the instance replaces the path when its
/// search is stuck (PlanParams::guideRefreshChecks). Null path: uniform sampling. The replaced
/// paths stay for near samples (a tree grown along one keeps following it, see
/// ObjectStateSampler::sampleUniformNear), the latest `kept` of them.
struct GuideSlot {
  std::shared_ptr<const GuidePath> path;
  std::vector<std::shared_ptr<const GuidePath>> earlier;
  static constexpr std::size_t kept = 4;
  /// Makes `next` the guide, keeping the current one among the earlier.
  void replace(std::shared_ptr<const GuidePath> next);
};

/// The relaxation of validChecking (Alg. 1) the guide is planned with: the object free of the
/// environment (exact), and every base centre, at its place in the start formation, at least
/// `baseRadius` from the ground obstacles (no IK, no ASR search, no metric). It is neither
/// necessary nor sufficient for the real check — a base may move inside its ASR, an arm may fail
/// — so it only steers sampling; a state check costs a few µs instead of ~100 µs.
class RelaxedTeamCheck {
 public:
  RelaxedTeamCheck(const PlanningScene& scene, std::vector<Eigen::Vector3d> nominalOffsets, double baseRadius);
  bool valid(const Pose& objectPose) const;
  /// valid() for consecutive poses of an edge: `provenFree` (null at first) and `margin` carry
  /// the last pose the distance field proved the object free at, which spares the object checks
  /// of the poses near it (the bases' room is checked at every one).
  bool valid(const Pose& objectPose, const Pose*& provenFree, double& margin) const;
  /// The tightest nominal base centre's distance from the ground obstacles [m].
  double room(const Pose& objectPose) const;
  /// Poses checked so far (by this check's one planning, single-threaded).
  std::size_t checks() const { return checks_; }

 private:
  const PlanningScene& scene_;
  std::vector<Eigen::Vector3d> nominal_;
  double baseRadius_;
  mutable std::size_t checks_ = 0;
};

/// Tunables of corridor guidance.
struct GuideParams {
  /// Step along relaxed edges [m] (rotations at the team's radius). Default 0.1.
  double edgeResolution = 0.1;
  /// Extension range of the relaxed RRTConnect (state-space distance). Default 2.0.
  double range = 2.0;
  /// Clearance each nominal base centre needs from the ground obstacles [m]: about the base's
  /// half width (a footprint of 0.8 m × 0.6 m), so that the base roughly fits, while the rigid
  /// footprint test would close gaps that bases moving inside their ASR pass. Default 0.3.
  double baseRadius = 0.3;
  /// Room the guide's poses are moved towards [m] (centreGuidePoses): the base radius plus the
  /// clearance at which the default metric's B saturates (0.5 m), i.e. where the real check is
  /// likeliest to pass. 0 leaves the poses where the relaxed planner put them. Default 0.8.
  double centringRoom = 0.8;
  /// Step of a centring move in x and y [m]. Default 0.05.
  double centringStep = 0.05;
  /// Step of a centring turn [rad]; 0 = one that moves the team's farthest base by centringStep
  /// (centringStep / team radius, the radius at least 1 m). Default 0.
  double centringYawStep = 0.0;
  /// Most centring moves per pose (so a pose moves at most this × step). Default 10.
  int centringMoves = 10;
  /// The centring moves are averaged over this many poses on either side (about 0.1 m apart), so
  /// that neighbouring poses move alike instead of each turning its own way. 0 = each pose its
  /// own move. Default 10.
  int centringSmoothing = 10;
  /// Guide points are drawn with density ∝ 1 / (densityOffset + room) [m]: narrow stretches,
  /// where uniform samples rarely pass, get more of them. 0 = uniform in length. Default 1.0.
  double densityOffset = 1.0;
  /// Straightening of the relaxed path (partial shortcuts, see partial_shortcuts.hpp): longest
  /// edge before it, in state-space distance, and attempts per vertex. Defaults 0.5 and 4.
  double straighteningSegment = 0.5;
  double straighteningAttempts = 4.0;
  /// Relaxed paths planned (independent seeds, each straightened); the guide is the shortest,
  /// rotations counted at candidateRotationCost times the team's radius. Default 3.
  int candidates = 3;
  /// A relaxed path that turns the team costs the real plan more than the bases' travel: its
  /// turns become the plan's, and the real check's narrow spots add to them. Default 2 (scenes
  /// (b), (e), (f), 30 seeds: median rotation 1.94 → 1.86, 4.48 → 4.44, 2.08 → 2.02 rad; 1 =
  /// the bases' travel; 4 gained nothing more).
  double candidateRotationCost = 2.0;
  /// planGuideRoutes also returns the other candidates costing at most this times the shortest:
  /// the planner's refreshes take them before planning again. Costlier ones are mostly another
  /// way round (scene (c), 60 seeds, one thread: with every candidate median rotation 6.87 → 9.10
  /// rad; with 1.15 6.97 rad and planning 1.34 → 1.09 s). Default 1.15.
  double spareRouteCost = 1.15;
  /// A winding route often has a calm twin the uniform candidates missed: when the shortest
  /// candidate turns more than the straight start–goal turn plus headingBandWinding [rad], one
  /// more relaxed search keeps every sample's yaw within headingBand [rad] of the straight heading
  /// at its progress along the start–goal line, for at most headingBandChecks relaxed checks, and
  /// its path joins the pick. headingBand 0 = never. Defaults 0.5, π, 6000 (scene (e), 30 seeds,
  /// one thread: median rotation 4.47 → 2.14 rad, validity checks −53 %; the band searches that
  /// succeeded took 900–5 900 checks; where none exists, (c), (d), a failed one costs ~3 % and
  /// ~10 % of the guide time).
  double headingBand = 0.5;
  double headingBandWinding = 3.141592653589793;
  long headingBandChecks = 6000;
};

/// Moves every pose but the first and last, by steps in x, y and yaw, towards `centringRoom` for
/// its tightest base: the relaxed planner's path may graze a gap's side where the real check fails
/// (B is low there), while the middle of the gap passes. The moves are then averaged along the
/// path (`centringSmoothing`). A moved pose is kept only if it still passes the relaxation (else
/// its own move, else none); poses stay within `bounds`.
void centreGuidePoses(std::vector<MinimalPose>& poses, const RelaxedTeamCheck& check, const world::PoseBounds& bounds,
                      const GuideParams& params, double teamRadius);

/// The per-pose density GuidePath draws with (empty when `densityOffset` is 0).
std::vector<double> guideDensity(const std::vector<MinimalPose>& poses, const RelaxedTeamCheck& check,
                                 const GuideParams& params);

/// Plans the relaxed problem from start to goal `candidates` times with OMPL's RRTConnect
/// (seeded) and straightens each: the shortest route (rotations counted at candidateRotationCost
/// times the team's radius) and those within `spareRouteCost` of it, shortest first, densified
/// at `edgeResolution`; empty when `ptc` ends first or start or goal fail the relaxation.
std::vector<std::vector<MinimalPose>> planGuideRoutes(const PlanningScene& scene, const std::vector<Eigen::Vector3d>& nominalOffsets,
                                                      double teamRadius, const GuideParams& params, std::uint32_t seed,
                                                      const ompl::base::PlannerTerminationCondition& ptc);

/// A route of planGuideRoutes made a guide: centred (centreGuidePoses) and weighted by room
/// (guideDensity); null for an empty route.
std::shared_ptr<const GuidePath> guideFromRoute(const PlanningScene& scene, const std::vector<Eigen::Vector3d>& nominalOffsets,
                                                double teamRadius, const GuideParams& params, std::vector<MinimalPose> route);

/// The shortest route of planGuideRoutes made a guide; null when there is none.
std::shared_ptr<const GuidePath> planGuidePath(const PlanningScene& scene, const std::vector<Eigen::Vector3d>& nominalOffsets,
                                               double teamRadius, const GuideParams& params, std::uint32_t seed,
                                               const ompl::base::PlannerTerminationCondition& ptc);

}  // namespace m3plan::planning::detail
