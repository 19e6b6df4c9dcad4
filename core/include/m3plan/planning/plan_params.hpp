#pragma once
/// \file
/// \brief PlanParams: every tunable of one planning call, with documented defaults and units.

#include <cstdint>
#include <string>

#include "m3plan/redundancy/redundancy_resolver.hpp"

namespace m3plan::planning {

/// \brief Parameters of ObjectMotionPlanner::plan.
struct PlanParams {
  /// \brief OMPL geometric planner by name (see availablePlanners()). Default "RRTConnect".
  std::string planner = "RRTConnect";
  /// \brief Allowed time for the whole call: centralized + decentralized + validation [s].
  /// Default 10.
  double timeLimit = 10.0;
  /// \brief Seed: with one thread equal seeds give equal results (not with BKPIECE1 or PRM,
  /// whose OMPL code draws on generators it does not let us seed); racing threads follow timing.
  std::uint64_t seed = 1;
  /// \brief Planner instances racing on the problem (first validated solution wins); 0 = one
  /// per hardware thread. Default 0.
  int threads = 0;
  /// \brief Planner extension range in state-space distance (m, with rotations weighted by the
  /// object's half length); 0 leaves the planner's default. Default 2.5.
  double range = 2.5;
  /// \brief Step along edges for collision checks and path following [m]: no point of the object
  /// and no base (rotations count at the team's radius) moves more per step. Default 0.05.
  double edgeResolution = 0.05;
  /// \brief Corridor guidance (docs/planning.md): the fraction of the planner's uniform samples
  /// drawn near a relaxed object path planned first (object free, every base centre at its
  /// formation place ≥ 0.3 m from ground obstacles), and of its samples near a tree's state (EST,
  /// KPIECE, STRIDE, PRM's expansion) drawn along that path; 0 = off. Robot-checking samplers
  /// only. Default 0.8 (0.5 before the calm guide: samples nearer it turn the object less).
  double guideBias = 0.8;
  /// \brief How far guide samples spread around the relaxed path in each coordinate, in
  /// state-space distance (m; rotations at the object's half length). Default 0.3.
  double guideSpread = 0.3;
  /// \brief How far guide samples spread in tilt and yaw, in state-space distance (m at the
  /// object's half length): less than in position, since the samples' headings become the
  /// path's and the guide's are calm. Default 0.1.
  double guideRotationSpread = 0.1;
  /// \brief Relaxed paths planned per guide (independent seeds, each straightened); the shortest,
  /// rotations counted at twice the team's radius, is the guide — the first one sets the route, e.g. a turn
  /// by π/2 and back round a pillar — and those within 1.15 times its cost serve the next refreshes. Default 3.
  int guideCandidates = 3;
  /// \brief The guide's centring moves are averaged over this many poses (~0.1 m apart) on either
  /// side, so that neighbours do not turn different ways; 0 = each pose its own. Default 10.
  int guideCentringSmoothing = 10;
  /// \brief Step of the guide's centring turns [rad]; 0 = one that moves the farthest base 0.05 m
  /// (a centring step). Default 0. (The guide before, docs/benchmarks.md "Calm guides":
  /// guideBias 0.5, guideRotationSpread 0.3, guideCandidates 1, guideCentringSmoothing 0,
  /// guideCentringYawStep 0.05.)
  double guideCentringYawStep = 0.0;
  /// \brief Time the relaxed path may take; planning goes on unguided after it [s]. Default 1.
  double guideTime = 1.0;
  /// \brief After this many validity checks without an object path, a new relaxed path (a spare
  /// candidate of the last guide planning, else one planned with another seed) replaces the guide
  /// and the search goes on with its trees; 0 = never. Counted in checks, not seconds, so that
  /// runs stay reproducible. Default 4000 (10000 before: a wrong guide then held one-thread
  /// searches up to 11 s on scenes (c) and (f), and a made-up four-robot team failed 1 run in 6
  /// in 30 s; 2500 and 6000 with spare candidates: (c) 0.48 → 0.67 and 0.50 s; docs/benchmarks.md
  /// "Faster still").
  long guideRefreshChecks = 4000;
  /// \brief Shortcut the object path before the decentralized layer (OMPL's shortcutting and
  /// vertex reduction, every shortcut checked like an edge). Default true.
  bool simplify = true;
  /// \brief Anytime improvement of the object path [s]. With an asymptotically optimal planner
  /// (RRTstar, RRTsharp, PRMstar, BITstar) its search goes on this long (and at least
  /// until its first solution), shortening the path in state-space distance (rotation weighted
  /// at the object's half length), and keeps the best path; with any other planner, rounds of
  /// shortcuts and vertex reduction after the first ones until they stop improving or this time
  /// has passed. Every change is checked like an edge, all within timeLimit. A clock bounds it,
  /// so results then depend on the machine's speed. Default 0 (off).
  double optimizeTime = 0.0;
  /// \brief The threshold as a guarantee of the returned trajectory: every waypoint has
  /// f_RC,i > thres for every robot (Eq. (15) at the edge resolution, not only at the checked
  /// states). Edges are followed above the threshold, and a resolved path that dips below it is
  /// refused (another object path is planned); resolver.motionPenalty is not used (the floor comes
  /// first). Default false: the checked states and their
  /// witnesses beat thres, the trajectory between them is the decentralized layer's best.
  bool strictThreshold = false;
  /// \brief Object paths the centralized layer hands to the decentralized layer before the plan
  /// gives up (NotFollowable); 0 = no limit, planning again until the time limit. 1 is the paper's
  /// fully decoupled framework (Table IV): one object path, and the robots follow it or fail.
  /// Default 0.
  int maxObjectPaths = 0;
  /// \brief Also sample the timed trajectory every controlPeriod seconds into
  /// PlanResult::resampled (e.g. 0.01: 100 Hz), with the closed chain measured at every sample;
  /// 0 = waypoints only. Default 0.
  double controlPeriod = 0.0;
  /// \brief Closed-chain tolerance of the end-to-end validation (position [m] and orientation
  /// [rad]). Default 0.005 (paper).
  double closedChainTolerance = 0.005;
  /// \brief The decentralized layer (Eq. (13)) and its tracking limits.
  redundancy::ResolverParams resolver;

  /// \brief Empty when valid, else a message naming the bad field.
  std::string validate() const;
};

}  // namespace m3plan::planning
