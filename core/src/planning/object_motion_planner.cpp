// The centralized layer (Alg. 1) on OMPL, the decentralized layer after it, and the race of
// planner instances. One PlannerInstance per thread owns everything mutable: OMPL objects, the
// witness cache and the robots' workspaces.

#include "m3plan/planning/object_motion_planner.hpp"

#include <ompl/base/MotionValidator.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <functional>
#include <iomanip>
#include <map>
#include <sstream>
#include <mutex>
#include <optional>
#include <thread>
#include <unordered_map>

#include "m3plan/kinematics/forward_kinematics.hpp"
#include "m3plan/planning/base_candidate.hpp"
#include "m3plan/planning/ground_reachability.hpp"
#include "m3plan/redundancy/nominal_formation.hpp"
#include "corridor_guide.hpp"
#include "edge_steps.hpp"
#include "finishing_gate.hpp"
#include "helper_crew.hpp"
#include "ompl_object_space.hpp"
#include "partial_shortcuts.hpp"
#include "planner_registry.hpp"
#include "seed_mixing.hpp"
#include "seeded_ompl.hpp"
#include "start_check.hpp"
#include "team_following.hpp"

namespace m3plan::planning {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;
using Clock = std::chrono::steady_clock;
using detail::edgeSteps;
using detail::mix;
using detail::Seeded;
using detail::SeededSimplifier;
using detail::PlannerEntry;
using detail::PathLengthWithRejectionSampling;
using detail::hasFoundSolution;
using detail::plannerFactories;

double seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }


/// The six coordinates of a state, bit-exact: the key of the witness cache.
struct StateKey {
  std::array<double, 6> v;
  bool operator==(const StateKey& o) const { return std::memcmp(v.data(), o.v.data(), sizeof v) == 0; }
};
struct StateKeyHash {
  std::size_t operator()(const StateKey& k) const {
    std::uint64_t h = 0;
    for (double d : k.v) {
      std::uint64_t bits;
      std::memcpy(&bits, &d, sizeof bits);
      h = mix(h, bits);
    }
    return static_cast<std::size_t>(h);
  }
};
StateKey keyOf(const ob::State* s) {
  const MinimalPose m = detail::stateToMinimal(s);
  return {{m[0], m[1], m[2], m[3], m[4], m[5]}};
}

double teamRadius(const world::Problem& problem);

/// With strict_threshold, edges and the decentralized layer take the same step: plain tracking
/// while it beats thres, Nelder–Mead (Eq. (13)) only where it does not — the floor costs
/// optimisation where it is needed, and resolving a path in order repeats its edge checks. No
/// motion penalty: it holds bases back from where they beat thres (scene (f), 20 strict plans:
/// mean 6.5 → 9.7 s and one time-out with it, even discounting only the part above thres).
redundancy::ResolverParams strictResolverParams(const PlanParams& params, const AsrSampler& sampler) {
  redundancy::ResolverParams p = params.resolver;
  p.optimizeBelow = sampler.threshold();
  p.motionPenalty = 0.0;
  p.refinement.metricFloor = sampler.threshold();  // inserted waypoints too must beat thres
  return p;
}

/// Counters of one instance.
struct Counters {
  long validityChecks = 0, motionChecks = 0, asrSamples = 0, ikCalls = 0, metricFailures = 0, resolverEvaluations = 0;
  long validMotions = 0, validStates = 0;
  int objectPathsFound = 0, guidesFound = 0;
  double guide = 0, centralized = 0, simplification = 0, decentralized = 0, validation = 0;
};

/// The cores this machine reports (at least 1).
int hardwareThreads() { return std::max(1, static_cast<int>(std::thread::hardware_concurrency())); }

/// Everything one planner instance (one thread) mutates.
class PlannerInstance {
 public:
  PlannerInstance(const PlanningScene& scene, const AsrSampler& sampler, const PlanParams& params, std::uint64_t seed)
      : scene_(scene), sampler_(sampler), params_(params), strictResolver_(strictResolverParams(params, sampler)),
        seed_(seed), ws_(*scene.problem->team), followWs_(*scene.problem->team),
        radius_(teamRadius(*scene.problem)),
        nominal_(redundancy::NominalFormation::fromConfiguration(*scene.problem->team, scene.problem->startObjectPose,
                                                                 scene.problem->startConfigurations)
                     .offsets) {}

  Counters& counters() { return counters_; }
  /// Each robot's base offset in the start formation, and the team's radius (see teamRadius).
  const std::vector<Eigen::Vector3d>& nominalOffsets() const { return nominal_; }
  double radius() const { return radius_; }

  /// Alg. 1 validChecking: object collision-free and every robot's ASR non-empty (witnesses
  /// cached). Fills `why` on failure when asked. `neighbour`: a valid state whose witnesses each
  /// robot's search tries first, carried to this state's grasps.
  bool validChecking(const ob::State* s, std::string* why = nullptr, const ob::State* neighbour = nullptr) {
    ++counters_.validityChecks;
    const StateKey key = keyOf(s);
    if (cache_.count(key)) return true;
    const Pose pose = detail::stateToPose(s);
    if (scene_.checker->objectCollides(pose)) {
      if (why) *why = "the object collides with the environment";
      return false;
    }
    if (auto refusal = sampler_.objectPoseRefusal(scene_, pose); !refusal.empty()) {
      if (why) *why = std::move(refusal);
      return false;
    }
    std::vector<JointVector> witnesses;
    if (sampler_.checksRobots()) {
      const auto& team = *scene_.problem->team;
      witnesses.resize(static_cast<std::size_t>(team.size()));
      const std::vector<JointVector>* carried = nullptr;
      Pose neighbourPose = Pose::Identity();
      if (neighbour) {
        if (auto it = cache_.find(keyOf(neighbour)); it != cache_.end() && !it->second.empty()) {
          carried = &it->second;
          neighbourPose = detail::stateToPose(neighbour);
        }
      }
      // The robot that failed last is the likeliest to fail again: ask it first.
      for (int k = 0; k < team.size(); ++k) {
        const int i = (k + lastFailed_) % team.size();
        AsrQuery q{i, team.graspInWorld(i, pose), pose, mix(mix(seed_, StateKeyHash{}(key)), static_cast<std::uint64_t>(i)), {},
                   params_.resolver.tracking.minBaseClearance};
        if (carried) {
          const JointVector& w = (*carried)[static_cast<std::size_t>(i)];
          q.preferred = w;
          q.preferred.head<3>() = redundancy::NominalFormation::absoluteBase(
              q.grasp, redundancy::NominalFormation::relativeBase(team.graspInWorld(i, neighbourPose), w[0], w[1], w[2]));
        }
        const AsrResult r = sampler_.sample(scene_, q, ws_);
        counters_.asrSamples += r.samples;
        counters_.ikCalls += r.ikCalls;
        counters_.metricFailures += r.metricFailures;
        if (!r.nonEmpty) {
          lastFailed_ = i;
          if (why) *why = "robot '" + team.members[static_cast<std::size_t>(i)].name + "': " + r.reason;
          return false;
        }
        witnesses[static_cast<std::size_t>(i)] = r.witness;
      }
    }
    if (sampler_.checksRobots()) recordWitness(s, witnesses);
    cache_.emplace(key, std::move(witnesses));
    ++counters_.validStates;
    return true;
  }

  /// The ASR witnesses that made state s valid, and each robot's base offset in them
  /// (NominalFormation::relativeBase).
  struct Witness {
    std::vector<JointVector> configurations;
    std::vector<Eigen::Vector3d> offsets;
  };
  /// State s's ASR witness, or null when s has none (the start, states inside a followed stretch).
  const Witness* asrWitness(const ob::State* s) const {
    const auto it = asrWitnesses_.find(keyOf(s));
    return it == asrWitnesses_.end() ? nullptr : &it->second;
  }
  const std::vector<Eigen::Vector3d>* witnessOffsets(const ob::State* s) const {
    const Witness* w = asrWitness(s);
    return w ? &w->offsets : nullptr;
  }

  /// What the decentralized layer should know of `path`, densified with `edgeEnds` (see densify):
  /// each waypoint's tracking eases toward the ASR witness of the next checked vertex, as the
  /// edge checks did (follow), and a checked vertex's witness is taken where it scores higher.
  redundancy::PathHints hintsFor(const og::PathGeometric& path, const std::vector<std::size_t>& edgeEnds) const {
    std::vector<const Witness*> ahead(path.getStateCount(), nullptr);
    for (std::size_t v = path.getStateCount(); v-- > 0;) {
      ahead[v] = asrWitness(path.getState(v));
      if (!ahead[v] && v + 1 < ahead.size()) ahead[v] = ahead[v + 1];
    }
    redundancy::PathHints hints;
    hints.threshold = sampler_.threshold();
    hints.formation.reserve(edgeEnds.size());
    hints.witnesses.resize(edgeEnds.size());
    hints.followed.resize(edgeEnds.size());
    hints.departures.resize(edgeEnds.size());
    for (std::size_t k = 0; k < edgeEnds.size(); ++k) {
      const std::size_t end = edgeEnds[k];
      hints.formation.push_back(ahead[end] ? ahead[end]->offsets : nominal_);
      // Vertex `end` is the last waypoint its edge leads to (the start keeps its configuration).
      const bool atVertex = k > 0 && (k + 1 == edgeEnds.size() || edgeEnds[k + 1] != end);
      if (const Witness* own = atVertex ? asrWitness(path.getState(end)) : nullptr) {
        hints.witnesses[k] = own->configurations;
        if (const auto it = cache_.find(keyOf(path.getState(end))); it != cache_.end()) hints.followed[k] = it->second;
        // Where the check of the edge on to the next vertex started.
        if (end + 1 < path.getStateCount()) {
          const std::vector<JointVector>* next = departure(path.getState(end), path.getState(end + 1));
          if (next) hints.departures[k] = *next;
        }
      }
    }
    return hints;
  }

  /// The waypoints of a resolved `objectPath` that are checked vertices of `path` (their poses
  /// are copied exactly into the dense and the refined path, in order); where robots repositioned
  /// at one (its pose repeated), the last, which the team leaves it with.
  std::vector<std::size_t> checkedWaypoints(const og::PathGeometric& path, const std::vector<Pose>& objectPath) const {
    std::vector<std::size_t> out;
    for (std::size_t v = 1, k = 0; v < path.getStateCount(); ++v) {
      if (!asrWitness(path.getState(v))) continue;
      const Pose vertex = detail::stateToPose(path.getState(v));
      while (k < objectPath.size() && !objectPath[k].isApprox(vertex, 1e-12)) ++k;
      while (k + 1 < objectPath.size() && objectPath[k + 1].isApprox(vertex, 1e-12)) ++k;
      if (k < objectPath.size()) out.push_back(k);
    }
    return out;
  }

  /// Keeps a checked state's witnesses (f_RC,i > thres for every robot) apart from the followed
  /// configurations that replace them in the cache: followed motions ease toward their offsets
  /// from the grasps (see follow), and the decentralized layer takes them where it can
  /// (PathHints), so that robots arrive at a checked state near its good configuration.
  void recordWitness(const ob::State* s, const std::vector<JointVector>& configurations) {
    Witness& w = asrWitnesses_[keyOf(s)];
    w.configurations = configurations;
    w.offsets.clear();
    const Pose pose = detail::stateToPose(s);
    const auto& team = *scene_.problem->team;
    for (int i = 0; i < team.size(); ++i) {
      const JointVector& q = configurations[static_cast<std::size_t>(i)];
      w.offsets.push_back(redundancy::NominalFormation::relativeBase(team.graspInWorld(i, pose), q[0], q[1], q[2]));
    }
  }

  /// What an edge check from `from` toward `to` verified the robots can follow on from: the
  /// configurations it started from (or, checked the other way, arrived with). A state's cached
  /// witness is replaced by whichever edge is checked into it last, so where the decentralized
  /// layer arrives at a vertex by one edge it may not be where the next edge was checked from
  /// (PathHints::departures).
  void recordDeparture(const ob::State* from, const ob::State* to, const std::vector<JointVector>& configurations) {
    auto& list = departures_[keyOf(from)];
    // A roadmap's milestone is checked toward many neighbours: the latest few are enough.
    if (list.size() >= kDeparturesPerState) list.erase(list.begin());
    list.push_back({detail::stateToPose(to), configurations});
  }
  /// The departure from `from` along the edge toward `next`: an edge checked from `from` that
  /// `next` lies on (a shortcut's end or a subdivision cut an edge short), the latest such.
  const std::vector<JointVector>* departure(const ob::State* from, const ob::State* next) const {
    const auto it = departures_.find(keyOf(from));
    if (it == departures_.end()) return nullptr;
    ob::State* to = si_->allocState();
    const std::vector<JointVector>* found = nullptr;
    const double toNext = si_->distance(from, next);
    for (auto d = it->second.rbegin(); d != it->second.rend() && !found; ++d) {
      detail::poseToState(d->to, to);
      // On the interpolation from `from` to `to` (each subspace's geodesic), the distances add up.
      if (toNext + si_->distance(next, to) <= si_->distance(from, to) + 1e-6) found = &d->configurations;
    }
    si_->freeState(to);
    return found;
  }
  static constexpr std::size_t kDeparturesPerState = 64;

  /// Sets (or replaces) the witness of a state: the start's is the problem's start configuration.
  void setWitness(const ob::State* s, std::vector<JointVector> configurations) {
    cache_[keyOf(s)] = std::move(configurations);
  }
  /// Makes s a checked state with these ASR witnesses, as if validChecking had found them.
  void setCheckedWitness(const ob::State* s, const std::vector<JointVector>& configurations) {
    recordWitness(s, configurations);
    cache_[keyOf(s)] = configurations;
  }
  /// The witnesses cached for s (null when it has none).
  const std::vector<JointVector>* cachedWitness(const ob::State* s) const {
    const auto it = cache_.find(keyOf(s));
    return it == cache_.end() ? nullptr : &it->second;
  }

  /// Edge check: object collision every `edgeResolution`, both ends valid (validChecking), then
  /// every robot follows its witness from one end to the other (warm-started IK, no jumps, no
  /// collision) and arrives with every f_RC,i > thres; the far end's witness becomes the followed
  /// configuration. Returns the last valid fraction in `lastValid`.
  bool checkEdge(const ob::State* s1, const ob::State* s2, double* lastValid) {
    ++counters_.motionChecks;
    std::vector<Pose> poses = edgePoses(s1, s2);
    const std::size_t steps = poses.size() - 1;
    const auto fraction = [steps](std::size_t k) { return static_cast<double>(k) / static_cast<double>(steps); };
    if (const std::size_t lastFree = objectFreeUntil(poses); lastFree < steps) {
      if (lastValid) *lastValid = fraction(lastFree);
      return false;
    }
    if (!sampler_.checksRobots()) {
      ++counters_.validMotions;
      return true;
    }

    // Both ends must pass Alg. 1's validChecking before anything is followed: a far end whose ASR
    // is empty costs one ASR search, where following first would spend the whole edge's IK and
    // collision checks only to fail there (scene (c): half the time, (f): two thirds; see
    // docs/benchmarks.md).
    // Follow from the end that already had a witness (a tree node, whose witness continues its
    // tree's motion) — s1 when both or neither had one, and always when the caller needs the last
    // valid point (it is measured from s1).
    const bool s1Known = cache_.count(keyOf(s1)) > 0, s2Known = cache_.count(keyOf(s2)) > 0;
    const bool forward = lastValid != nullptr || s1Known || !s2Known;
    if (!validChecking(s1)) {
      if (lastValid) *lastValid = 0.0;
      return false;
    }
    if (!validChecking(s2, nullptr, s1)) {
      if (lastValid) *lastValid = fraction(steps - 1);
      return false;
    }
    if (!forward) std::reverse(poses.begin(), poses.end());
    const std::vector<JointVector>& origin = cache_.at(keyOf(forward ? s1 : s2));
    const std::vector<Eigen::Vector3d>* toward = witnessOffsets(forward ? s2 : s1);
    std::vector<JointVector> q = origin;
    if (const std::size_t reached = follow(poses, q, toward); reached < steps) {
      if (lastValid) *lastValid = fraction(reached);
      return false;
    }
    // The robots must arrive at the far end above thres, as at an ASR witness (Alg. 1's condition
    // held by configurations they can reach): the decentralized layer, following the same way,
    // then has a good configuration to take there (PathHints::followed). Easing toward the
    // witness may arrive short of it: then the bases are moved evenly to the witness's places.
    if (!allAboveThreshold(poses.back(), q)) {
      q = origin;
      if (!toward || follow(poses, q, toward, nullptr, nullptr, true) < steps || !allAboveThreshold(poses.back(), q)) {
        if (lastValid) *lastValid = fraction(steps - 1);
        return false;
      }
    }
    // Following on from s1 toward s2 repeats this check from `origin`, or reverses it from q.
    recordDeparture(s1, s2, forward ? origin : q);
    // The far end's witness becomes the configuration followed into it, so that along a tree the
    // witnesses form one continuous motion from its root.
    setWitness(forward ? s2 : s1, std::move(q));
    ++counters_.validMotions;
    return true;
  }

  /// A stretch of consecutive edges checked as one motion: the object free along every edge, the
  /// ends valid (validChecking), the robots following from the first state's witness through all
  /// of them without stopping. The interior states need no ASR search of their own: the followed
  /// configurations there (and at the end, as in checkEdge) must beat thres, and become their
  /// witnesses (checked states).
  bool checkStretch(const std::vector<const ob::State*>& states) {
    counters_.motionChecks += static_cast<long>(states.size()) - 1;
    std::vector<Pose> poses{detail::stateToPose(states.front())};
    std::vector<std::size_t> vertexPoses{0};
    for (std::size_t m = 0; m + 1 < states.size(); ++m) {
      const std::vector<Pose> edge = edgePoses(states[m], states[m + 1]);
      poses.insert(poses.end(), edge.begin() + 1, edge.end());
      vertexPoses.push_back(poses.size() - 1);
    }
    if (objectFreeUntil(poses) < poses.size() - 1) return false;
    if (sampler_.checksRobots()) {
      if (!validChecking(states.front()) || !validChecking(states.back(), nullptr, states.front())) return false;
      std::vector<JointVector> q = cache_.at(keyOf(states.front()));
      std::vector<std::vector<JointVector>> atVertices;
      if (follow(poses, q, witnessOffsets(states.back()), &vertexPoses, &atVertices) < poses.size() - 1) return false;
      // The interior states become checked states: every robot's followed configuration there
      // must beat thres (Alg. 1's condition), and is their witness; the end's must too, as in
      // checkEdge. A straighter stretch that takes the robots through poorer configurations is
      // refused (unchecked, partial shortcuts lowered the median f_RC on scene (e) from 0.48 to 0.31).
      for (std::size_t m = 1; m < states.size(); ++m) {
        if (!allAboveThreshold(detail::stateToPose(states[m]), atVertices[m])) return false;
      }
      recordDeparture(states[0], states[1], cache_.at(keyOf(states.front())));
      for (std::size_t m = 1; m + 1 < states.size(); ++m) recordDeparture(states[m], states[m + 1], atVertices[m]);
      for (std::size_t m = 1; m < states.size(); ++m) {
        if (m + 1 < states.size()) recordWitness(states[m], atVertices[m]);
        setWitness(states[m], std::move(atVertices[m]));
      }
    }
    counters_.validMotions += static_cast<long>(states.size()) - 1;
    return true;
  }

  void attach(const ob::SpaceInformationPtr& si) { si_ = si; }
  /// Threads the robots' following may be split over (null: the caller's alone); set only while
  /// the other racers wait, so that their cores are free.
  void setCrew(detail::HelperCrew* crew) { crew_ = crew; }

 private:
  /// Whether every robot's configuration in q scores f_RC,i > thres with the object at `pose`.
  bool allAboveThreshold(const Pose& pose, const std::vector<JointVector>& q) {
    const auto& team = *scene_.problem->team;
    for (int i = 0; i < team.size(); ++i) {
      const JointVector& qi = q[static_cast<std::size_t>(i)];
      auto& kws = ws_.robots[static_cast<std::size_t>(i)];
      kinematics::computeFrames(*team.members[static_cast<std::size_t>(i)].robot, qi, kws);
      const auto metric = safeMetric(scene_, i, qi, pose, kws);
      if (!metric.ok || !(metric.value > sampler_.threshold())) return false;
    }
    return true;
  }

  /// The poses an edge is checked at, both ends included: edgeSteps' cut of the interpolation.
  std::vector<Pose> edgePoses(const ob::State* s1, const ob::State* s2) const {
    const auto& space = *si_->getStateSpace();
    const Pose p1 = detail::stateToPose(s1), p2 = detail::stateToPose(s2);
    const int steps = edgeSteps(p1, p2, radius_, params_.edgeResolution);
    std::vector<Pose> poses(static_cast<std::size_t>(steps) + 1);
    poses.front() = p1;
    poses.back() = p2;
    ob::State* tmp = space.allocState();
    for (int k = 1; k < steps; ++k) {
      space.interpolate(s1, s2, static_cast<double>(k) / steps, tmp);
      poses[static_cast<std::size_t>(k)] = detail::stateToPose(tmp);
    }
    space.freeState(tmp);
    return poses;
  }

  /// The index of the last pose before the first one where the object collides or the sampler
  /// refuses it (objectPoseRefusal; the last index when none does); poses[0] is taken as checked.
  std::size_t objectFreeUntil(const std::vector<Pose>& poses) const {
    // A pose the distance field proves free with margin m vouches for the following poses whose
    // points are all within m of it (SceneCollisionChecker::freeByMargin); the edge's small steps
    // mostly stay within it.
    const Pose* proven = nullptr;
    double margin = 0.0;
    for (std::size_t k = 1; k < poses.size(); ++k) {
      const Pose& pose = poses[k];
      if (!sampler_.objectPoseRefusal(scene_, pose).empty()) return k - 1;
      if (proven && scene_.checker->freeByMargin(*proven, margin, pose)) continue;
      proven = nullptr;
      if (scene_.checker->objectCollides(pose, margin)) return k - 1;
      if (margin > 0.0) proven = &pose;
    }
    return poses.size() - 1;
  }

  /// Every robot follows the object from poses[0] (configurations q) through the poses
  /// (team_following.hpp): plain tracking, the base easing toward `toward` (the ASR witness's
  /// offsets at the end followed to; the start formation when null), or with strict_threshold
  /// the decentralized layer's strict step, which must beat thres (see strictResolverParams).
  /// Returns the index of the last pose reached; `keep`, `kept` and `scheduled` as there.
  std::size_t follow(const std::vector<Pose>& poses, std::vector<JointVector>& q, const std::vector<Eigen::Vector3d>* toward,
                     const std::vector<std::size_t>* keep = nullptr, std::vector<std::vector<JointVector>>* kept = nullptr,
                     bool scheduled = false) {
    detail::FollowSettings settings;
    settings.tracking = params_.resolver.tracking;
    settings.strict = params_.strictThreshold ? &strictResolver_ : nullptr;
    settings.threshold = sampler_.threshold();
    settings.scheduled = scheduled;
    detail::FollowCounts counts;
    const std::size_t reached = detail::followObject(scene_, poses, q, toward ? *toward : nominal_, settings, ws_, followWs_,
                                                     counts, keep, kept, crew_);
    counters_.ikCalls += counts.ikCalls;
    counters_.resolverEvaluations += counts.resolverEvaluations;
    return reached;
  }

  const PlanningScene& scene_;
  const AsrSampler& sampler_;
  const PlanParams& params_;
  redundancy::ResolverParams strictResolver_;
  std::uint64_t seed_;
  collision::TeamWorkspace ws_;
  detail::FollowWorkspace followWs_;
  detail::HelperCrew* crew_ = nullptr;
  double radius_;
  std::vector<Eigen::Vector3d> nominal_;
  std::unordered_map<StateKey, std::vector<JointVector>, StateKeyHash> cache_;
  std::unordered_map<StateKey, Witness, StateKeyHash> asrWitnesses_;
  /// departures_[from]: the edges checked from that state, the latest last (see recordDeparture).
  struct Departure {
    Pose to;
    std::vector<JointVector> configurations;
  };
  std::unordered_map<StateKey, std::vector<Departure>, StateKeyHash> departures_;
  int lastFailed_ = 0;
  Counters counters_;
  ob::SpaceInformationPtr si_;
};

class ValidityChecker : public ob::StateValidityChecker {
 public:
  ValidityChecker(const ob::SpaceInformationPtr& si, PlannerInstance& instance)
      : ob::StateValidityChecker(si), instance_(instance) {}
  bool isValid(const ob::State* state) const override {
    return si_->satisfiesBounds(state) && instance_.validChecking(state);
  }

 private:
  PlannerInstance& instance_;
};

class FollowingMotionValidator : public ob::MotionValidator {
 public:
  FollowingMotionValidator(const ob::SpaceInformationPtr& si, PlannerInstance& instance)
      : ob::MotionValidator(si), instance_(instance) {}
  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    const bool ok = si_->satisfiesBounds(s2) && instance_.checkEdge(s1, s2, nullptr);
    ok ? ++valid_ : ++invalid_;
    return ok;
  }
  bool checkMotion(const ob::State* s1, const ob::State* s2, std::pair<ob::State*, double>& lastValid) const override {
    double fraction = 0.0;
    const bool ok = si_->satisfiesBounds(s2) && instance_.checkEdge(s1, s2, &fraction);
    if (!ok) {
      lastValid.second = fraction;
      if (lastValid.first) si_->getStateSpace()->interpolate(s1, s2, fraction, lastValid.first);
    }
    ok ? ++valid_ : ++invalid_;
    return ok;
  }

 private:
  PlannerInstance& instance_;
};

/// Dense object path: every edge cut like checkEdge cuts it. `edgeEnds[k]`: the path vertex that
/// waypoint k's edge leads to (waypoint k lies after the previous vertex, up to and including
/// that one).
std::vector<Pose> densify(const og::PathGeometric& path, double radius, double resolution, std::vector<std::size_t>& edgeEnds) {
  std::vector<Pose> poses;
  edgeEnds.clear();
  const auto& space = *path.getSpaceInformation()->getStateSpace();
  ob::State* tmp = space.allocState();
  for (std::size_t k = 0; k + 1 < path.getStateCount(); ++k) {
    const auto* a = path.getState(k);
    const auto* b = path.getState(k + 1);
    const int steps = edgeSteps(detail::stateToPose(a), detail::stateToPose(b), radius, resolution);
    for (int s = 0; s < steps; ++s) {
      space.interpolate(a, b, static_cast<double>(s) / steps, tmp);
      poses.push_back(detail::stateToPose(tmp));
      edgeEnds.push_back(s == 0 ? k : k + 1);
    }
  }
  poses.push_back(detail::stateToPose(path.getState(path.getStateCount() - 1)));
  edgeEnds.push_back(path.getStateCount() - 1);
  space.freeState(tmp);
  return poses;
}

struct RaceOutcome {
  std::mutex mutex;
  bool solved = false;
  PlanResult result;
  std::string lastFailure;
  std::string resamplingFailure;
  std::string fault;  ///< what a racer threw (the first one), which ends the race
  Counters total;
  /// Object paths handed to the decentralized layer by all racers (PlanParams::maxObjectPaths).
  std::atomic<int> handed{0};

  /// Lets the other racers wait while one turns its object path into a plan.
  detail::FinishingGate finishing;
};

/// The counters in the result's timing (its wall time is set apart).
void reportCounters(const Counters& c, PlanTiming& t) {
  t.guideSeconds = c.guide;
  t.centralizedSeconds = c.centralized;
  t.simplificationSeconds = c.simplification;
  t.decentralizedSeconds = c.decentralized;
  t.validationSeconds = c.validation;
  t.validityChecks = c.validityChecks;
  t.motionChecks = c.motionChecks;
  t.asrSamples = c.asrSamples;
  t.ikCalls = c.ikCalls;
  t.metricFailures = c.metricFailures;
  t.resolverEvaluations = c.resolverEvaluations;
  t.objectPathsFound = c.objectPathsFound;
  t.guidePathsFound = c.guidesFound;
}

void addCounters(Counters& to, const Counters& c) {
  to.validityChecks += c.validityChecks;
  to.motionChecks += c.motionChecks;
  to.asrSamples += c.asrSamples;
  to.ikCalls += c.ikCalls;
  to.metricFailures += c.metricFailures;
  to.resolverEvaluations += c.resolverEvaluations;
  to.objectPathsFound += c.objectPathsFound;
  to.guide += c.guide;
  to.guidesFound += c.guidesFound;
  to.centralized += c.centralized;
  to.simplification += c.simplification;
  to.decentralized += c.decentralized;
  to.validation += c.validation;
}

/// The team's radius: the farthest base from the object's centre at the start (at least half the
/// object's length). A rotation by θ moves that base by about radius · θ.
double teamRadius(const world::Problem& problem) {
  double radius = 0.5 * problem.object->size.maxCoeff();
  const Eigen::Vector2d centre = problem.startObjectPose.translation().head<2>();
  for (const auto& q : problem.startConfigurations) radius = std::max(radius, (q.head<2>() - centre).norm());
  return radius;
}

/// With strict_threshold: the first waypoint and robot whose f_RC,i does not beat `threshold`,
/// as a failure message; empty when every one does.
std::string firstBelowThreshold(const world::Problem& problem, const redundancy::PathResolution& resolution, double threshold) {
  for (std::size_t k = 0; k < resolution.metrics.size(); ++k) {
    for (std::size_t i = 0; i < resolution.metrics[k].size(); ++i) {
      const double value = resolution.metrics[k][i].value;
      if (value > threshold) continue;
      std::ostringstream out;
      out.precision(3);
      out << "robot '" << problem.team->members[i].name << "' has f_RC " << std::fixed << value << " at waypoint " << k
          << ", not above the threshold " << threshold << " (strict_threshold)";
      return out.str();
    }
  }
  return {};
}

/// Adds what one racer did since its last report to the shared progress (if any).
class ProgressReporter {
 public:
  ProgressReporter(PlanProgress* progress, const Counters& counters) : progress_(progress), counters_(counters) {}
  void enter(PlanPhase phase) {
    if (!progress_) return;
    publish();
    progress_->phase.store(phase, std::memory_order_relaxed);
  }
  void publish() {
    if (!progress_) return;
    const auto add = [](auto& to, auto now, auto& before) {
      if (now != before) to.fetch_add(now - before, std::memory_order_relaxed);
      before = now;
    };
    add(progress_->validityChecks, counters_.validityChecks, sent_.validityChecks);
    add(progress_->motionChecks, counters_.motionChecks, sent_.motionChecks);
    add(progress_->validMotions, counters_.validMotions, sent_.validMotions);
    add(progress_->validStates, counters_.validStates, sent_.validStates);
    add(progress_->objectPathsFound, counters_.objectPathsFound, sent_.objectPathsFound);
    add(progress_->guidePathsFound, counters_.guidesFound, sent_.guidesFound);
  }

 private:
  PlanProgress* progress_;
  const Counters& counters_;
  Counters sent_;
};

/// One racer: plan, simplify, resolve, validate; again with fresh trees until done or stopped.
void race(const PlanningScene& scene, const AsrSampler& sampler, const PlanParams& params, int index,
          const std::vector<JointVector>& goalWitness, const std::function<bool()>& stopRequested, std::atomic<bool>& stop,
          RaceOutcome& outcome, PlanProgress* progress) {
  const std::uint64_t seed = mix(params.seed, static_cast<std::uint64_t>(index) + 1);
  PlannerInstance instance(scene, sampler, params, seed);
  const auto& problem = *scene.problem;
  ProgressReporter reporter(progress, instance.counters());
  auto space = detail::makeObjectStateSpace(problem.objectBounds, detail::objectRotationWeight(problem));
  space->registerDefaultProjection(std::make_shared<detail::GroundProjection>(space.get()));
  auto& c = instance.counters();
  // Corridor guidance: a relaxed path planned first steers part of the samples (docs/planning.md).
  const bool guided = params.guideBias > 0.0 && sampler.checksRobots();
  auto guide = std::make_shared<detail::GuideSlot>();
  int guidesPlanned = 0;
  // The other routes of a guide's planning (GuideParams::spareRouteCost), the shortest last: a
  // refresh takes the next of them before it plans again (scene (c) refreshes ~4 times per plan,
  // a planning takes ~0.1 s there).
  std::vector<std::vector<MinimalPose>> spareRoutes;
  auto planGuide = [&] {
    reporter.enter(PlanPhase::Guide);
    const auto t0 = Clock::now();
    detail::GuideParams guideParams;
    guideParams.candidates = params.guideCandidates;
    guideParams.centringSmoothing = params.guideCentringSmoothing;
    guideParams.centringYawStep = params.guideCentringYawStep;
    double guideWaited = 0.0;
    if (spareRoutes.empty()) {
      // Paused while another racer finishes its path, as the search is: that racer has the cores.
      const ob::PlannerTerminationCondition guideStop([&] {
        guideWaited += outcome.finishing.waitWhileFinishing(stopRequested);
        return stopRequested() || seconds(Clock::now() - t0) - guideWaited > params.guideTime;
      });
      const auto seed32 = static_cast<std::uint32_t>(mix(seed, 0x67756964ULL + static_cast<std::uint64_t>(guidesPlanned++)));
      spareRoutes = detail::planGuideRoutes(scene, instance.nominalOffsets(), instance.radius(), guideParams, seed32, guideStop);
      std::reverse(spareRoutes.begin(), spareRoutes.end());
    }
    if (!spareRoutes.empty()) {
      auto route = std::move(spareRoutes.back());
      spareRoutes.pop_back();
      // The earlier guides stay for near samples (GuideSlot).
      guide->replace(detail::guideFromRoute(scene, instance.nominalOffsets(), instance.radius(), guideParams, std::move(route)));
      ++c.guidesFound;
    }
    c.guide += seconds(Clock::now() - t0) - guideWaited;
  };
  if (guided) planGuide();
  std::uint32_t samplerCount = 0;
  space->setStateSamplerAllocator([seed, &samplerCount, guide, guided, &params](const ob::StateSpace* s) {
    auto stateSampler = std::make_shared<detail::ObjectStateSampler>(s, static_cast<std::uint32_t>(mix(seed, ++samplerCount)));
    if (guided) stateSampler->setGuide(guide, params.guideBias, params.guideSpread, params.guideRotationSpread);
    return stateSampler;
  });
  auto si = std::make_shared<ob::SpaceInformation>(space);
  instance.attach(si);
  si->setStateValidityChecker(std::make_shared<ValidityChecker>(si, instance));
  si->setMotionValidator(std::make_shared<FollowingMotionValidator>(si, instance));
  si->setup();

  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  ob::ScopedState<> start(space), goal(space);
  detail::poseToState(problem.startObjectPose, start.get());
  detail::poseToState(problem.goalObjectPose, goal.get());
  instance.setWitness(start.get(), problem.startConfigurations);
  if (!goalWitness.empty()) instance.setCheckedWitness(goal.get(), goalWitness);
  pdef->setStartAndGoalStates(start, goal, 1e-9);
  const PlannerEntry& entry = plannerFactories().at(params.planner);
  // An asymptotically optimal planner given optimize_time searches that long (and at least until
  // its first solution), improving the path's state-space length — rotation weighted at the
  // object's half length — and keeps the best; any other planner stops at its first solution.
  const bool anytime = entry.optimal && params.optimizeTime > 0.0;
  auto objective = std::make_shared<PathLengthWithRejectionSampling>(si);
  objective->setCostThreshold(anytime ? ob::Cost(0.0) : objective->infiniteCost());  // 0: never good enough
  pdef->setOptimizationObjective(objective);

  auto planner = entry.make(si, static_cast<std::uint32_t>(seed));
  if (params.range > 0.0 && planner->params().hasParam("range")) {
    planner->params().setParam("range", std::to_string(params.range));
  }
  // STRIDE grows from states it picks where its tree is sparse, by a GNAT over the states; over
  // their ground projection (the one KPIECE uses) it grows where the tree is sparse on the ground,
  // along the corridor, instead of filling the six-dimensional neighbourhood of the start (scene
  // (a), 30 seeds, one thread: validity checks −33 %; (d), (e), (f): 3, 2, 0 of 5 seeds solved →
  // 5, 3, 3; docs/benchmarks.md, eleventh round).
  if (planner->params().hasParam("use_projected_distance")) planner->params().setParam("use_projected_distance", "1");
  planner->setProblemDefinition(pdef);
  planner->setup();
  // The decentralized layer spreads the robots over the plan's threads (same result for any count).
  redundancy::ResolverParams resolver = params.strictThreshold ? strictResolverParams(params, sampler) : params.resolver;
  if (params.strictThreshold) resolver.rescueEvaluations = 4 * resolver.maxEvaluations;
  resolver.smoothing.metricFloor = sampler.threshold();  // smoothing may not take f_RC,i below thres
  resolver.refinement.realignFloor = sampler.threshold();  // nor may realigning a waypoint
  resolver.threads = params.threads > 0 ? params.threads : hardwareThreads();
  resolver.timePath = false;  // timed beside the validation (below)
  // A guided search that is stuck pauses after guideRefreshChecks validity checks for a new guide.
  const bool refreshing = guided && params.guideRefreshChecks > 0;
  long refreshAt = c.validityChecks + params.guideRefreshChecks;
  double waited = 0.0;  // in solve(), while another racer finished (not centralized work)
  Clock::time_point solveStart;
  double searchTime = params.optimizeTime;  // of this anytime solve() (see below for the later ones)
  const auto improvedLongEnough = [&] {
    return anytime && seconds(Clock::now() - solveStart) - waited >= searchTime && hasFoundSolution(*planner);
  };
  // With max_object_paths, a racer stops searching once that many paths were handed on (the one
  // being resolved finishes: the race's stop is not set for it).
  const auto pathLimitReached = [&] {
    return params.maxObjectPaths > 0 && outcome.handed.load(std::memory_order_relaxed) >= params.maxObjectPaths;
  };
  const auto terminationFn = [&] {
    reporter.publish();
    waited += outcome.finishing.waitWhileFinishing(stopRequested);
    if (stopRequested() || improvedLongEnough() || pathLimitReached()) return true;
    // A guide refresh would interrupt an anytime search that has a path already.
    return refreshing && c.validityChecks >= refreshAt && !(anytime && hasFoundSolution(*planner));
  };

  // Helper threads for the finishing racer (the others wait meanwhile, their cores idle): started
  // when first needed, asleep between uses.
  std::optional<detail::HelperCrew> crewThreads;
  const int crewHelpers = std::min({resolver.threads, problem.team->size(), hardwareThreads()}) - 1;
  const auto crew = [&]() -> detail::HelperCrew* {
    if (crewHelpers <= 0) return nullptr;
    if (!crewThreads) crewThreads.emplace(crewHelpers);
    return &*crewThreads;
  };
  while (!stopRequested() && !pathLimitReached()) {
    auto t0 = Clock::now();
    solveStart = t0;
    waited = 0.0;
    reporter.enter(PlanPhase::Centralized);
    // A condition of its own for each solve(): OMPL's RRT* and RRT# call terminate() on the one
    // they were given when they return a path (an approximate one too), which latches it, so that
    // every later solve() with it — after a guide refresh, with fresh trees, or the anytime search
    // going on after a path the robots could not follow — returned at once, and the search spun
    // until the time limit.
    const ob::PlannerTerminationCondition ptc(terminationFn);
    const ob::PlannerStatus status = planner->solve(ptc);
    c.centralized += seconds(Clock::now() - t0) - waited;
    if (status != ob::PlannerStatus::EXACT_SOLUTION || !pdef->hasExactSolution()) {
      if (stopRequested()) continue;
      if (refreshing && c.validityChecks >= refreshAt) {
        planGuide();  // keeps the trees: the next solve() goes on from them
        refreshAt = c.validityChecks + params.guideRefreshChecks;
        continue;
      }
      planner->clear();
      pdef->clearSolutionPaths();
      continue;
    }
    // Two racers may find paths at once: one beyond the limit is dropped.
    if (params.maxObjectPaths > 0 && outcome.handed.fetch_add(1) >= params.maxObjectPaths) break;
    ++c.objectPathsFound;
    // One racer finishes at a time, the others waiting until it ends (another found its path at
    // the same moment): the finishing racer's layers take every core.
    if (!outcome.finishing.beginAlone(stopRequested)) continue;
    const detail::FinishingScope finishing(outcome.finishing);
    og::PathGeometric path(*pdef->getSolutionPath()->as<og::PathGeometric>());
    // An anytime search keeps its graph: if the robots cannot follow this path, the search goes on
    // for a tenth of optimize_time and offers its best path then (rewiring leaves witnesses that
    // do not chain from the start, so its paths are less often followable than a tree's).
    if (anytime) {
      searchTime = 0.1 * params.optimizeTime;
    } else {
      planner->clear();
    }
    pdef->clearSolutionPaths();
    std::optional<og::PathGeometric> unstraightened;  // the path before partial shortcuts, if any ran
    if (params.simplify) {
      reporter.enter(PlanPhase::Simplifying);
      // Shortcuts are validated by checkEdge (the robots must follow them); step counts, not a
      // clock, bound the work so that results stay reproducible.
      t0 = Clock::now();
      // The crew follows some of the robots in the edge checks.
      const struct CrewShift {
        PlannerInstance& instance;
        detail::HelperCrew* crew;
        CrewShift(PlannerInstance& in, detail::HelperCrew* c) : instance(in), crew(c) {
          instance.setCrew(crew);
          if (crew) crew->beginShift();
        }
        ~CrewShift() {
          if (crew) crew->endShift();
          instance.setCrew(nullptr);
        }
      } crewShift(instance, crew());
      SeededSimplifier simplifier(si, static_cast<std::uint32_t>(mix(seed, static_cast<std::uint64_t>(c.objectPathsFound))));
      simplifier.shortcutPath(path, 0, 0, 0.33, 0.005);
      simplifier.reduceVertices(path, 0, 0, 0.33);
      // Straightening the translation, tilt or yaw alone removes the swings full shortcuts cannot,
      // where the straight translation would meet an obstacle (its stretches are checked from the
      // witnesses, like OMPL's shortcuts; see the fallback below).
      std::uint32_t round = 0;
      const auto straighten = [&] {
        if (!sampler.checksRobots()) return false;
        if (!unstraightened) unstraightened = path;
        detail::subdividePath(path, *si, 1.0);
        const auto partialSeed = static_cast<std::uint32_t>(mix(seed, 0x70617274ULL + ++round + 1000ULL * c.objectPathsFound));
        const bool changed = detail::shortcutPartially(
            path, *si, [&](const std::vector<const ob::State*>& stretch) { return instance.checkStretch(stretch); }, partialSeed);
        simplifier.reduceVertices(path, 0, 0, 0.33);
        return changed;
      };
      straighten();
      // Random vertex reduction can leave a detour (scene (f): the object ran 0.7 m past the low
      // block and back) that one direct edge replaces; vertices in line stay as checked states.
      // Only detours of more than 0.25 (state-space distance) are tried: smaller ones are most of
      // the candidates and cost an edge check each for little (docs/benchmarks.md).
      detail::removeDetourVertices(path, *si, 0.25);
      if (params.optimizeTime > 0.0 && !anytime) {
        const auto until = Clock::now() + std::chrono::duration<double>(params.optimizeTime);
        // Shortcuts, partial shortcuts and vertex reduction, not OMPL's simplify(): it also smooths
        // with B-splines and perturbs states, which on this state space traded translation for
        // rotation (scene (c), 1 s: total rotation 8.7 → 11.2 rad) and lowered f_RC along the path.
        while (!stopRequested() && Clock::now() < until) {
          const bool shorter = simplifier.shortcutPath(path, 0, 0, 0.33, 0.005);
          const bool straighter = straighten();
          const bool fewer = simplifier.reduceVertices(path, 0, 0, 0.33);
          if (!shorter && !straighter && !fewer) break;
        }
      }
      c.simplification += seconds(Clock::now() - t0);
    }
    reporter.enter(PlanPhase::Decentralized);
    t0 = Clock::now();
    const auto resolve = [&](const og::PathGeometric& objectPath) {
      std::vector<std::size_t> edgeEnds;
      const std::vector<Pose> dense = densify(objectPath, instance.radius(), params.edgeResolution, edgeEnds);
      const redundancy::PathHints hints = instance.hintsFor(objectPath, edgeEnds);
      auto resolution = redundancy::resolvePath(scene, dense, problem.startConfigurations, resolver, &stop, &hints);
      // A robot that could not follow by any of its attempts (plain tracking the last) fails the
      // same way tracked (its chain does not depend on the others'); robots in contact might not.
      const bool trackedAlready = resolution.failedRobot >= 0 && resolver.trackWhereOptimisationFails;
      if (!resolution.ok && params.resolver.maxEvaluations > 0 && !trackedAlready && !stopRequested()) {
        // The optimised configurations can drift where the next waypoint is out of reach; plain
        // tracking is what the edge checks verified, so try it before planning again.
        redundancy::ResolverParams tracking = resolver;
        tracking.maxEvaluations = 0;
        auto tracked = redundancy::resolvePath(scene, dense, problem.startConfigurations, tracking, &stop, &hints);
        if (tracked.ok) resolution = std::move(tracked);
      }
      return resolution;
    };
    auto resolution = resolve(path);
    const og::PathGeometric* resolvedPath = &path;
    if (!resolution.ok && unstraightened && !stopRequested()) {
      // The checks follow each stretch from its witnesses, the decentralized layer from the start:
      // a straightened path it cannot follow falls back to the path before straightening, which
      // costs one resolution rather than a new object path.
      auto before = resolve(*unstraightened);
      if (before.ok) {
        resolution = std::move(before);
        resolvedPath = &*unstraightened;
      }
    }
    if (resolution.ok && params.strictThreshold) {
      if (auto below = firstBelowThreshold(problem, resolution, sampler.threshold()); !below.empty()) {
        resolution.ok = false;
        resolution.failure = std::move(below);
      }
    }
    c.decentralized += seconds(Clock::now() - t0);
    c.resolverEvaluations += resolution.evaluations;
    if (!resolution.ok) {
      // A resolution the stop cut short says nothing about the path: keep the last real failure.
      if (stopRequested()) continue;
      std::lock_guard lock(outcome.mutex);
      outcome.lastFailure = resolution.failure;
      continue;
    }
    reporter.enter(PlanPhase::Validating);
    t0 = Clock::now();
    // The timing needs only the configurations and the validation only the path: with a crew
    // (threads to spare) they run side by side, the timing being one thread's work.
    PathValidation validation;
    const auto validate = [&](int threads) {
      validation = validateCompositePath(scene, resolution.objectPath, resolution.configurations, params.closedChainTolerance,
                                         params.resolver.tracking, threads);
    };
    const auto timeTeam = [&] { redundancy::timeResolution(*problem.team, resolver, resolution); };
    if (detail::HelperCrew* helpers = crew()) {
      helpers->run([&](int w) {
        if (w == 0) validate(std::max(1, resolver.threads - 1));
        if (w == 1) timeTeam();
      });
    } else {
      validate(resolver.threads);
      timeTeam();
    }
    c.validation += seconds(Clock::now() - t0);
    if (!validation.valid) {
      std::lock_guard lock(outcome.mutex);
      outcome.lastFailure = "validation: " + validation.firstFailure;
      continue;
    }
    std::lock_guard lock(outcome.mutex);
    if (outcome.solved) break;
    outcome.solved = true;
    stop = true;
    PlanResult& r = outcome.result;
    r.status = PlanStatus::ExactSolution;
    r.objectPath = resolution.objectPath;
    r.times = resolution.times;
    r.checkedWaypoints = instance.checkedWaypoints(*resolvedPath, r.objectPath);
    r.repositions = resolution.repositions;
    if (params.controlPeriod > 0.0) {
      try {
        r.resampled = trajectory::resampleTeamPath(*problem.team, resolution.timing, resolution.objectPath, params.controlPeriod);
      } catch (const std::invalid_argument& e) {
        outcome.resamplingFailure = e.what();  // too many samples: the plan stands without them
      }
    }
    r.metrics = resolution.metrics;
    r.validation = std::move(validation);
    r.trajectories = robotTrajectories(*problem.team, resolution.configurations, resolution.timing);
    break;
  }
  reporter.publish();
  std::lock_guard lock(outcome.mutex);
  addCounters(outcome.total, c);
}

}  // namespace

std::vector<std::string> availablePlanners() {
  std::vector<std::string> names;
  for (const auto& [name, entry] : plannerFactories()) names.push_back(name);
  return names;
}

ObjectMotionPlanner::ObjectMotionPlanner(PlanningScene scene, std::shared_ptr<const AsrSampler> sampler)
    : scene_(std::move(scene)), sampler_(std::move(sampler)) {
  if (!scene_.problem || !scene_.checker || !scene_.metric || !sampler_) {
    throw std::invalid_argument("ObjectMotionPlanner needs a complete scene and a sampler");
  }
}

const char* toString(PlanPhase phase) {
  switch (phase) {
    case PlanPhase::Checking: return "checking";
    case PlanPhase::Guide: return "guide";
    case PlanPhase::Centralized: return "centralized";
    case PlanPhase::Simplifying: return "simplifying";
    case PlanPhase::Decentralized: return "decentralized";
    case PlanPhase::Validating: return "validating";
    case PlanPhase::Done: return "done";
  }
  return "unknown";
}

PlanResult ObjectMotionPlanner::plan(const PlanParams& params, const std::atomic<bool>* cancel,
                                     PlanProgress* progress) const {
  const auto startTime = Clock::now();
  PlanResult result;
  result.planner = params.planner;
  result.framework = sampler_->name();
  result.seed = params.seed;
  const int threads = params.threads > 0 ? params.threads : hardwareThreads();
  result.threads = threads;
  if (progress) progress->phase = PlanPhase::Checking;
  auto finish = [&](PlanStatus status, std::string message) {
    if (progress) progress->phase = PlanPhase::Done;
    result.status = status;
    result.message = std::move(message);
    result.timing.totalSeconds = seconds(Clock::now() - startTime);
    return result;
  };
  if (const auto error = params.validate(); !error.empty()) return finish(PlanStatus::InvalidParameters, error);
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);

  const auto& problem = *scene_.problem;
  std::vector<JointVector> goalWitness;  // the goal's, when its first ASR search failed (below)
  // Alg. 1: the start must be a valid composite configuration, the goal must pass validChecking.
  {
    if (auto why = detail::startRefusal(scene_, params); !why.empty()) return finish(PlanStatus::InvalidStart, why);
    collision::TeamWorkspace ws(*problem.team);
    for (int i = 0; i < problem.team->size(); ++i) {
      const JointVector& q = problem.startConfigurations[static_cast<std::size_t>(i)];
      if (params.strictThreshold && sampler_->checksRobots()) {
        const auto& model = *problem.team->members[static_cast<std::size_t>(i)].robot;
        kinematics::computeFrames(model, q, ws.robots[static_cast<std::size_t>(i)]);
        const auto m = safeMetric(scene_, i, q, problem.startObjectPose, ws.robots[static_cast<std::size_t>(i)]);
        if (!(m.ok && m.value > sampler_->threshold())) {
          std::ostringstream why;
          why.precision(3);
          why << "robot '" << problem.team->members[static_cast<std::size_t>(i)].name << "': f_RC at the start is "
              << std::fixed << (m.ok ? m.value : 0.0) << ", not above the threshold " << sampler_->threshold()
              << " that strict_threshold requires at every waypoint";
          return finish(PlanStatus::InvalidStart, why.str());
        }
      }
    }
    if (auto out = problem.objectBounds.outside(toMinimalPose(problem.goalObjectPose)); !out.empty()) {
      return finish(PlanStatus::InvalidGoal, "the goal object pose is outside the bounds (" + out + ")");
    }
    auto space = detail::makeObjectStateSpace(problem.objectBounds, detail::objectRotationWeight(problem));
    ob::ScopedState<> goal(space);
    detail::poseToState(problem.goalObjectPose, goal.get());
    // The ASR search is sampling: a goal with few good configurations can fail one search and
    // pass the next (a 4-robot team failed 1 seed in 10 at once). The goal is searched up to
    // kGoalSearches times with other seeds; when the first search failed, the racers start from
    // the witnesses found (each racer's own search of the goal could fail the same way).
    constexpr int kGoalSearches = 5;
    std::string why;
    bool found = false;
    for (int search = 0; search < kGoalSearches; ++search) {
      PlannerInstance probe(scene_, *sampler_, params, search == 0 ? params.seed : mix(params.seed, 0x676f616cULL + search));
      found = probe.validChecking(goal.get(), &why);
      if (found) {
        if (search > 0 && sampler_->checksRobots()) goalWitness = *probe.cachedWitness(goal.get());
        break;
      }
      // An object in collision fails every search alike.
      if (search + 1 == kGoalSearches || scene_.checker->objectCollides(problem.goalObjectPose)) {
        reportCounters(probe.counters(), result.timing);  // e.g. how often a metric plugin failed
        break;
      }
    }
    if (!found) {
      // A robot's reason names the last search's samples; say how many searches there were.
      if (why.rfind("robot '", 0) == 0) why += " (" + std::to_string(kGoalSearches) + " searches)";
      return finish(PlanStatus::InvalidGoal, "goal: " + why);
    }
    // A goal no base can drive to would be searched for until the time limit.
    if (auto out = groundReachabilityRefusal(scene_, params.closedChainTolerance); !out.empty()) {
      return finish(PlanStatus::InvalidGoal, "goal unreachable: " + out);
    }
  }

  const auto deadline = startTime + std::chrono::duration<double>(params.timeLimit);
  std::atomic<bool> stop{false};
  const std::function<bool()> stopRequested = [&] {
    return stop.load(std::memory_order_relaxed) || (cancel && cancel->load(std::memory_order_relaxed)) ||
           Clock::now() > deadline;
  };
  RaceOutcome outcome;
  // Loops that read only `stop` (the decentralized layer) end within milliseconds of a
  // cancellation or the time limit: this watcher turns either into `stop`.
  std::atomic<bool> racing{true};
  std::thread watcher([&] {
    while (racing.load(std::memory_order_relaxed) && !stop.load(std::memory_order_relaxed)) {
      if (stopRequested()) {
        stop = true;
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
  });
  // A racer that throws (an OMPL planner refusing the problem, say) must not take the process
  // down with it: its message ends the race and becomes the result.
  const auto guardedRace = [&](int index) {
    try {
      race(scene_, *sampler_, params, index, goalWitness, stopRequested, stop, outcome, progress);
    } catch (const std::exception& e) {
      std::lock_guard lock(outcome.mutex);
      if (outcome.fault.empty()) outcome.fault = e.what();
      stop = true;
    }
  };
  std::vector<std::thread> racers;
  for (int t = 1; t < threads; ++t) racers.emplace_back(guardedRace, t);
  guardedRace(0);
  for (auto& r : racers) r.join();
  racing = false;
  watcher.join();

  const Counters& c = outcome.total;
  if (outcome.solved) result = std::move(outcome.result);
  result.planner = params.planner;
  result.framework = sampler_->name();
  result.seed = params.seed;
  result.threads = threads;
  reportCounters(c, result.timing);
  if (outcome.solved) {
    measureResultQuality(result, *problem.team, params.resolver.velocityScale, sampler_->threshold());
    return finish(PlanStatus::ExactSolution,
                  "validated path with " + std::to_string(result.objectPath.size()) + " waypoints" +
                      (outcome.resamplingFailure.empty() ? "" : " (not resampled: " + outcome.resamplingFailure + ")"));
  }
  if (!outcome.fault.empty()) return finish(PlanStatus::PlannerError, "planner " + params.planner + " failed: " + outcome.fault);
  if (cancel && cancel->load()) return finish(PlanStatus::Cancelled, "cancelled by the caller");
  std::ostringstream limit;
  limit << std::setprecision(3) << params.timeLimit;  // a deadline's share is no round number
  // No failure recorded: the time limit cut every resolution short, so nothing says the robots
  // could not follow — that is a time-out.
  if (c.objectPathsFound > 0 && outcome.lastFailure.empty()) {
    return finish(PlanStatus::Timeout, std::to_string(c.objectPathsFound) + " object paths found, but the time limit (" +
                                           limit.str() + " s) ended the decentralized layer before a resolution was done");
  }
  if (c.objectPathsFound > 0) {
    const bool limited = params.maxObjectPaths > 0 && c.objectPathsFound >= params.maxObjectPaths;
    return finish(PlanStatus::NotFollowable, std::to_string(c.objectPathsFound) +
                                                 " object paths found, the robots could follow none (last: " +
                                                 outcome.lastFailure + ")" +
                                                 (limited ? "; max_object_paths " + std::to_string(params.maxObjectPaths) +
                                                                " reached"
                                                          : ""));
  }
  return finish(PlanStatus::Timeout, "no object path found in " + limit.str() + " s");
}

}  // namespace m3plan::planning
