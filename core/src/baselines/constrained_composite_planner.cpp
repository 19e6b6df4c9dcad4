// PJ / AT / TB: one OMPL planner over the composite configuration on the closed-chain manifold
// (paper, Simulation 1 and Appendix A–B). Racing instances as in SCHF; each owns its OMPL
// objects, its constraint (with the robots' kinematics workspaces) and its collision workspace.

#include "m3plan/baselines/constrained_composite_planner.hpp"

#include <ompl/base/ConstrainedSpaceInformation.h>
#include <ompl/base/Constraint.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/constraint/AtlasStateSpace.h>
#include <ompl/base/spaces/constraint/ProjectedStateSpace.h>
#include <ompl/base/spaces/constraint/TangentBundleStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>

#include <chrono>
#include <cmath>
#include <iomanip>
#include <mutex>
#include <numbers>
#include <sstream>
#include <thread>

#include "m3plan/baselines/closed_chain_constraint.hpp"
#include "m3plan/collision/state_check.hpp"
#include "m3plan/kinematics/forward_kinematics.hpp"
#include "m3plan/planning/base_candidate.hpp"
#include "m3plan/planning/ground_reachability.hpp"
#include "m3plan/planning/deferred_release.hpp"
#include "m3plan/redundancy/grasp_tracking.hpp"
#include "../planning/planner_registry.hpp"
#include "../planning/seed_mixing.hpp"
#include "../planning/seeded_ompl.hpp"
#include "../planning/start_check.hpp"
#include "seeded_atlas.hpp"

namespace m3plan::baselines {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;
using Clock = std::chrono::steady_clock;
using planning::PlanParams;
using planning::PlanPhase;
using planning::PlanResult;
using planning::PlanStatus;
using planning::detail::mix;

double seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

std::string number(double v) {
  std::ostringstream s;
  s.precision(3);
  s << std::fixed << v;
  return s.str();
}

/// f_C³ for OMPL: OMPL calls function() and jacobian() from the one planner thread that owns
/// this instance, so the mutable kinematics workspaces are safe.
class OmplClosedChain : public ob::Constraint {
 public:
  OmplClosedChain(const model::Team& team, double tolerance, int iterations)
      : ob::Constraint(static_cast<unsigned>(CompositeLayout(team).dimension()), static_cast<unsigned>(6 * team.size()),
                       tolerance),
        f_(team) {
    setMaxIterations(static_cast<unsigned>(iterations));
  }
  void function(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> out) const override {
    f_.value(x, out);
  }
  void jacobian(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::MatrixXd> out) const override {
    f_.jacobian(x, out);
  }
  // The same Newton iteration as OMPL's, here so that the benchmark's scaling measures what PJ runs.
  using ob::Constraint::project;
  bool project(Eigen::Ref<Eigen::VectorXd> x) const override {
    return f_.project(x, getTolerance(), static_cast<int>(getMaxIterations()));
  }

 private:
  mutable ClosedChainFunction f_;
};

/// The ambient space's uniform sampler with its own seed (OMPL's default seeds come from one
/// process-wide sequence); PJ samples through it.
class SeededRealVectorSampler : public ob::RealVectorStateSampler {
 public:
  SeededRealVectorSampler(const ob::StateSpace* space, std::uint32_t seed) : ob::RealVectorStateSampler(space) {
    rng_.setLocalSeed(seed);
  }
};

/// Bounds of c: bases in the workspace, yaw and continuous joints over two turns, arm joints
/// within their limits, the object within the problem's pose bounds.
ob::RealVectorBounds compositeBounds(const world::Problem& problem, const CompositeLayout& layout,
                                     const collision::SceneCollisionChecker& checker) {
  ob::RealVectorBounds b(static_cast<unsigned>(layout.dimension()));
  const auto set = [&b](int index, double low, double high) {
    b.setLow(static_cast<unsigned>(index), low);
    b.setHigh(static_cast<unsigned>(index), std::max(high, low + 1e-9));
  };
  const auto& workspace = checker.world().environment().workspace();
  constexpr double kTwoTurns = 2.0 * std::numbers::pi;
  for (int i = 0; i < layout.robots(); ++i) {
    const int o = layout.robotOffset(i);
    set(o, workspace.min().x(), workspace.max().x());
    set(o + 1, workspace.min().y(), workspace.max().y());
    set(o + 2, -kTwoTurns, kTwoTurns);
    const auto& joints = problem.team->members[static_cast<std::size_t>(i)].robot->armJoints();
    for (std::size_t k = 0; k < joints.size(); ++k) {
      const int index = o + kBaseDof + static_cast<int>(k);
      if (joints[k].continuous) {
        set(index, -kTwoTurns, kTwoTurns);
      } else {
        set(index, joints[k].lower, joints[k].upper);
      }
    }
  }
  for (int k = 0; k < 6; ++k) set(layout.objectOffset() + k, problem.objectBounds.lower[k], problem.objectBounds.upper[k]);
  return b;
}

/// `angle` plus the whole turns that bring it nearest `reference`, if that stays within ±2π.
double nearestTurn(double angle, double reference) {
  const double turned = angle + 2.0 * std::numbers::pi * std::round((reference - angle) / (2.0 * std::numbers::pi));
  return std::abs(turned) <= 2.0 * std::numbers::pi ? turned : angle;
}

/// What the racing instances share.
struct RaceOutcome {
  std::mutex mutex;
  bool solved = false;
  PlanResult result;
  std::string lastFailure;
  std::string fault;
  long validityChecks = 0;
  int pathsFound = 0;
  double centralized = 0, simplification = 0, validation = 0;
};

/// The start's and goal's composite configurations.
struct Endpoints {
  Eigen::VectorXd start, goal;
};

class CompositeInstance {
 public:
  CompositeInstance(const planning::PlanningScene& scene, const ConstrainedParams& cparams, const PlanParams& params,
                    std::uint64_t seed)
      : scene_(scene), params_(params), layout_(*scene.problem->team), ws_(*scene.problem->team) {
    const auto& problem = *scene.problem;
    auto ambient = std::make_shared<ob::RealVectorStateSpace>(static_cast<unsigned>(layout_.dimension()));
    ambient->setBounds(compositeBounds(problem, layout_, *scene.checker));
    const auto samplerSeed = static_cast<std::uint32_t>(mix(seed, 0x616d6269ULL));
    ambient->setStateSamplerAllocator([samplerSeed](const ob::StateSpace* s) {
      return std::make_shared<SeededRealVectorSampler>(s, samplerSeed);
    });
    constraint_ = std::make_shared<OmplClosedChain>(*problem.team, cparams.tolerance, cparams.projectionIterations);
    const auto atlasSeed = static_cast<std::uint32_t>(mix(seed, 0x61746c73ULL));  // chart picks, atlas samples
    switch (cparams.method) {
      case ConstrainedMethod::Projection:
        space_ = std::make_shared<ob::ProjectedStateSpace>(ambient, constraint_);
        break;
      case ConstrainedMethod::Atlas:
        space_ = std::make_shared<detail::SeededAtlasStateSpace>(ambient, constraint_, atlasSeed);
        break;
      case ConstrainedMethod::TangentBundle:
        space_ = std::make_shared<detail::SeededTangentBundleStateSpace>(ambient, constraint_, atlasSeed);
        break;
    }
    space_->setDelta(cparams.delta);
    space_->setLambda(cparams.lambda);
    if (auto* atlas = dynamic_cast<ob::AtlasStateSpace*>(space_.get())) {
      if (cparams.atlasEpsilon > 0.0) atlas->setEpsilon(cparams.atlasEpsilon);
      if (cparams.atlasRho > 0.0) atlas->setRho(cparams.atlasRho);
      if (cparams.atlasExploration > 0.0) atlas->setExploration(cparams.atlasExploration);
    }
    if (cparams.method == ConstrainedMethod::TangentBundle) {
      si_ = std::make_shared<ob::TangentBundleSpaceInformation>(space_);
    } else {
      si_ = std::make_shared<ob::ConstrainedSpaceInformation>(space_);
    }
    si_->setStateValidityChecker([this](const ob::State* s) { return isValid(s); });
    si_->setup();
  }

  /// The composite state is collision-free everywhere, within its bounds, every base clear of
  /// ground obstacles by min_base_clearance (the validation's checks; the closed chain is the
  /// manifold's).
  bool isValid(const ob::State* s) {
    ++validityChecks_;
    if (progress_) progress_->validityChecks.fetch_add(1, std::memory_order_relaxed);
    return refusal(s).empty();
  }

  /// Why the state is invalid (empty when it is valid): the checks of isValid, named.
  std::string refusal(const ob::State* s) {
    const auto& x = *s->as<ob::ConstrainedStateSpace::StateType>();
    if (!space_->satisfiesBounds(s)) {
      const auto& bounds = space_->getSpace()->as<ob::RealVectorStateSpace>()->getBounds();
      for (int k = 0; k < layout_.dimension(); ++k) {
        if (x[k] < bounds.low[static_cast<std::size_t>(k)] || x[k] > bounds.high[static_cast<std::size_t>(k)]) {
          return "coordinate " + std::to_string(k) + " of c (" + number(x[k]) + ") is outside its bounds";
        }
      }
      return "outside the bounds";
    }
    const auto& checker = *scene_.checker;
    const Pose object = layout_.objectPose(x);
    if (checker.objectCollides(object)) return "the object collides with the environment";
    const auto& team = *scene_.problem->team;
    const double clearance = params_.resolver.tracking.minBaseClearance;
    for (int i = 0; i < layout_.robots(); ++i) {
      const JointVector q = layout_.robotConfiguration(x, i);
      // Named only on failure: this is the baselines' innermost loop.
      const auto robot = [&] { return "robot '" + team.members[static_cast<std::size_t>(i)].name + "'"; };
      if (checker.baseClearance(i, q[0], q[1], q[2]) < clearance) return robot() + ": base closer than min_base_clearance";
      auto& kws = ws_.robots[static_cast<std::size_t>(i)];
      kinematics::computeLinkPoses(*team.members[static_cast<std::size_t>(i)].robot, q, kws);
      if (checker.robotEnvironmentContact(i, kws.linkPoses)) return robot() + " collides with the environment";
      if (checker.selfContact(i, kws.linkPoses)) return robot() + " collides with itself";
      if (checker.robotObjectContact(i, kws.linkPoses, object)) return robot() + " collides with the object";
    }
    for (int i = 0; i < layout_.robots(); ++i) {
      for (int j = i + 1; j < layout_.robots(); ++j) {
        if (checker.robotRobotContact(i, ws_.robots[static_cast<std::size_t>(i)].linkPoses, j,
                                      ws_.robots[static_cast<std::size_t>(j)].linkPoses)) {
          return "robots '" + team.members[static_cast<std::size_t>(i)].name + "' and '" +
                 team.members[static_cast<std::size_t>(j)].name + "' collide";
        }
      }
    }
    return "";
  }

  /// Projects c onto the manifold and keeps it within the bounds: a joint at its limit may leave
  /// it by the projection's step, so the bounds are enforced and c projected again.
  bool projectWithinBounds(Eigen::VectorXd& c) const {
    const auto& bounds = space_->getSpace()->as<ob::RealVectorStateSpace>()->getBounds();
    for (int round = 0; round < 5; ++round) {
      if (!constraint_->isSatisfied(c) && !constraint_->project(c)) return false;
      bool inside = true;
      for (int k = 0; k < c.size(); ++k) {
        const double clamped = std::clamp(c[k], bounds.low[static_cast<std::size_t>(k)], bounds.high[static_cast<std::size_t>(k)]);
        inside = inside && clamped == c[k];
        c[k] = clamped;
      }
      if (inside) return true;
    }
    return false;
  }

  void setProgress(planning::PlanProgress* progress) { progress_ = progress; }
  long validityChecks() const { return validityChecks_; }
  const ob::ConstrainedStateSpacePtr& space() const { return space_; }
  const ob::SpaceInformationPtr& spaceInformation() const { return si_; }
  const CompositeLayout& layout() const { return layout_; }

  /// Copies c into a new state of this space (anchoring an atlas chart there for AT/TB).
  ob::ScopedState<> makeState(const Eigen::VectorXd& c, bool anchor) const {
    ob::ScopedState<> state(space_);
    state->as<ob::ConstrainedStateSpace::StateType>()->copy(c);
    if (anchor) {
      if (auto* atlas = dynamic_cast<ob::AtlasStateSpace*>(space_.get())) atlas->anchorChart(state.get());
    }
    return state;
  }

  /// The solution's states at the manifold's resolution, every one projected onto it (TB's
  /// lazy states may lie off it) and none farther than the tracking step limits from the next;
  /// false with `why` when a state cannot be brought onto the manifold.
  bool densePath(og::PathGeometric& path, std::vector<Eigen::VectorXd>& points, std::string& why) const {
    path.interpolate();
    points.clear();
    const auto& limits = params_.resolver.tracking;
    const auto tooFar = [&](const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
      for (int i = 0; i < layout_.robots(); ++i) {
        if (!redundancy::withinStepLimits(layout_.robotConfiguration(a, i), layout_.robotConfiguration(b, i), limits)) {
          return true;
        }
      }
      return false;
    };
    ob::ScopedState<> scratch(space_);
    auto* scratchState = scratch->as<ob::ConstrainedStateSpace::StateType>();
    for (std::size_t k = 0; k < path.getStateCount(); ++k) {
      Eigen::VectorXd x = *path.getState(k)->as<ob::ConstrainedStateSpace::StateType>();
      if (!constraint_->isSatisfied(x) && !(constraint_->project(x) && constraint_->isSatisfied(x))) {
        why = "state " + std::to_string(k) + " of the interpolated path does not project onto the closed-chain manifold";
        return false;
      }
      // Bisect along the manifold's geodesic where a step is larger than tracking allows.
      for (int depth = 0; !points.empty() && tooFar(points.back(), x) && depth < 12; ++depth) {
        const auto from = makeState(points.back(), false), to = makeState(x, false);
        double t = 0.5;
        Eigen::VectorXd mid;
        for (int halving = 0; halving < 12; ++halving, t *= 0.5) {
          space_->interpolate(from.get(), to.get(), t, scratchState);
          mid = *scratchState;
          if (!constraint_->isSatisfied(mid)) constraint_->project(mid);
          if (!tooFar(points.back(), mid)) break;
        }
        points.push_back(mid);
      }
      points.push_back(std::move(x));
    }
    return true;
  }

 private:
  const planning::PlanningScene& scene_;
  const PlanParams& params_;
  CompositeLayout layout_;
  collision::TeamWorkspace ws_;
  std::shared_ptr<OmplClosedChain> constraint_;
  ob::ConstrainedStateSpacePtr space_;
  ob::SpaceInformationPtr si_;
  planning::PlanProgress* progress_ = nullptr;
  long validityChecks_ = 0;
};

/// Why the composite path `points` (the true start first) fails, or empty; on success fills the
/// result's path, trajectories, timing and metrics.
std::string finishPath(const planning::PlanningScene& scene, const PlanParams& params, const CompositeLayout& layout,
                       const std::vector<Eigen::VectorXd>& points, PlanResult& r, double& validationSeconds) {
  const auto& team = *scene.problem->team;
  std::vector<Pose> objectPath;
  std::vector<std::vector<JointVector>> configurations;
  for (const auto& c : points) {
    objectPath.push_back(layout.objectPose(c));
    configurations.push_back(layout.configurations(c));
  }
  const auto t0 = Clock::now();
  auto validation = planning::validateCompositePath(scene, objectPath, configurations, params.closedChainTolerance,
                                                    params.resolver.tracking);
  validationSeconds += seconds(Clock::now() - t0);
  if (!validation.valid) return "validation: " + validation.firstFailure;
  trajectory::TeamTimingParams timingParams;
  timingParams.velocityScale = params.resolver.velocityScale;
  timingParams.accelerationScale = params.resolver.accelerationScale;
  trajectory::TeamTiming timing;
  try {
    timing = trajectory::timeTeamPath(team, configurations, timingParams);
  } catch (const std::invalid_argument& e) {
    return std::string("timing: ") + e.what();
  }
  collision::TeamWorkspace ws(team);
  r.metrics.assign(points.size(), {});
  for (std::size_t k = 0; k < points.size(); ++k) {
    for (int i = 0; i < team.size(); ++i) {
      auto& kws = ws.robots[static_cast<std::size_t>(i)];
      const auto& q = configurations[k][static_cast<std::size_t>(i)];
      kinematics::computeFrames(*team.members[static_cast<std::size_t>(i)].robot, q, kws);
      r.metrics[k].push_back(planning::safeMetric(scene, i, q, objectPath[k], kws));
    }
  }
  if (params.controlPeriod > 0.0) {
    try {
      r.resampled = trajectory::resampleTeamPath(team, timing, objectPath, params.controlPeriod);
    } catch (const std::invalid_argument&) {
      // Too many samples: the plan stands without them (as SCHF's).
    }
  }
  r.status = PlanStatus::ExactSolution;
  r.trajectories = planning::robotTrajectories(team, configurations, timing);
  r.times = timing.times;
  r.objectPath = std::move(objectPath);
  r.validation = std::move(validation);
  return "";
}

}  // namespace

const char* frameworkName(ConstrainedMethod method) {
  switch (method) {
    case ConstrainedMethod::Projection: return "pj";
    case ConstrainedMethod::Atlas: return "at";
    case ConstrainedMethod::TangentBundle: return "tb";
  }
  return "unknown";
}

std::optional<ConstrainedMethod> constrainedMethodOf(const std::string& framework) {
  for (auto m : {ConstrainedMethod::Projection, ConstrainedMethod::Atlas, ConstrainedMethod::TangentBundle}) {
    if (framework == frameworkName(m)) return m;
  }
  return std::nullopt;
}

std::string ConstrainedParams::validate() const {
  if (!(tolerance > 0.0 && tolerance <= 0.1)) return "constraint tolerance must be in (0, 0.1]";
  if (projectionIterations < 1 || projectionIterations > 10000) return "projection iterations must be in [1, 10000]";
  if (!(delta > 0.0 && delta <= 1.0)) return "delta must be in (0, 1]";
  if (!(lambda > 1.0) || !std::isfinite(lambda)) return "lambda must be > 1";
  if (!(atlasEpsilon >= 0.0) || !std::isfinite(atlasEpsilon)) return "atlas epsilon must be ≥ 0";
  if (!(atlasRho >= 0.0) || !std::isfinite(atlasRho)) return "atlas rho must be ≥ 0";
  if (!(atlasExploration >= 0.0 && atlasExploration < 1.0)) return "atlas exploration must be in [0, 1)";
  if (!(range >= 0.0) || !std::isfinite(range)) return "range must be ≥ 0";
  if (goalSearches < 1 || goalSearches > 1000) return "goal searches must be in [1, 1000]";
  return "";
}

ConstrainedCompositePlanner::ConstrainedCompositePlanner(planning::PlanningScene scene,
                                                         std::shared_ptr<const planning::AsrSampler> goalSampler,
                                                         ConstrainedParams params)
    : scene_(std::move(scene)), goalSampler_(std::move(goalSampler)), params_(params) {
  if (!scene_.problem || !scene_.checker || !scene_.metric || !goalSampler_) {
    throw std::invalid_argument("ConstrainedCompositePlanner needs a complete scene and a goal sampler");
  }
  if (!goalSampler_->checksRobots()) {
    throw std::invalid_argument("ConstrainedCompositePlanner: the goal sampler '" + goalSampler_->name() +
                                "' returns no robot configurations");
  }
  if (const auto error = params_.validate(); !error.empty()) throw std::invalid_argument("ConstrainedParams: " + error);
}

PlanResult ConstrainedCompositePlanner::plan(const PlanParams& params, const std::atomic<bool>* cancel,
                                             planning::PlanProgress* progress) const {
  const auto startTime = Clock::now();
  PlanResult result;
  result.planner = params.planner;
  result.framework = frameworkName(params_.method);
  result.seed = params.seed;
  const int threads = params.threads > 0 ? params.threads : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  result.threads = threads;
  auto finish = [&](PlanStatus status, std::string message) {
    if (progress) progress->phase = PlanPhase::Done;
    result.status = status;
    result.message = std::move(message);
    result.timing.totalSeconds = seconds(Clock::now() - startTime);
    return result;
  };
  if (progress) progress->phase = PlanPhase::Checking;
  if (const auto error = params.validate(); !error.empty()) return finish(PlanStatus::InvalidParameters, error);
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);

  const auto& problem = *scene_.problem;
  const auto& team = *problem.team;
  const CompositeLayout layout(team);
  Endpoints ends;
  {
    if (auto why = planning::detail::startRefusal(scene_, params); !why.empty()) return finish(PlanStatus::InvalidStart, why);
    collision::TeamWorkspace ws(team);
    const double minClearance = params.resolver.tracking.minBaseClearance;
    if (auto out = problem.objectBounds.outside(toMinimalPose(problem.goalObjectPose)); !out.empty()) {
      return finish(PlanStatus::InvalidGoal, "the goal object pose is outside the bounds (" + out + ")");
    }
    if (scene_.checker->objectCollides(problem.goalObjectPose)) {
      return finish(PlanStatus::InvalidGoal, "goal: the object collides with the environment");
    }
    ends.start = layout.pack(problem.startObjectPose, problem.startConfigurations);
    // c_goal: every robot's ASR witness at t_goal (Alg. 2 with the goal sampler), the team free
    // of robot–robot contact; angles turned to the start's nearest equivalents.
    std::string why;
    for (int search = 0; search < params_.goalSearches && ends.goal.size() == 0; ++search) {
      std::vector<JointVector> goal(static_cast<std::size_t>(team.size()));
      bool found = true;
      for (int i = 0; i < team.size() && found; ++i) {
        planning::AsrQuery query;
        query.robot = i;
        query.objectPose = problem.goalObjectPose;
        query.grasp = team.graspInWorld(i, problem.goalObjectPose);
        query.seed = mix(params.seed, 0x676f616cULL + static_cast<std::uint64_t>(search * 131 + i));
        query.minBaseClearance = minClearance;
        const auto asr = goalSampler_->sample(scene_, query, ws);
        result.timing.asrSamples += asr.samples;
        result.timing.ikCalls += asr.ikCalls;
        if (!asr.nonEmpty) {
          why = "robot '" + team.members[static_cast<std::size_t>(i)].name + "': " + asr.reason;
          found = false;
          break;
        }
        JointVector q = asr.witness;
        const JointVector& s = problem.startConfigurations[static_cast<std::size_t>(i)];
        q[2] = nearestTurn(q[2], s[2]);
        const auto& joints = team.members[static_cast<std::size_t>(i)].robot->armJoints();
        for (std::size_t k = 0; k < joints.size(); ++k) {
          const int index = kBaseDof + static_cast<int>(k);
          if (joints[k].continuous) q[index] = nearestTurn(q[index], s[index]);
        }
        goal[static_cast<std::size_t>(i)] = q;
      }
      if (!found) continue;
      if (const auto pair = collision::firstRobotPairContact(*scene_.checker, goal, ws)) {
        why = "robots '" + team.members[static_cast<std::size_t>(pair->first)].name + "' and '" +
              team.members[static_cast<std::size_t>(pair->second)].name + "' collide at their goal configurations";
        continue;
      }
      ends.goal = layout.pack(problem.goalObjectPose, goal);
    }
    if (ends.goal.size() == 0) {
      return finish(PlanStatus::InvalidGoal, "goal: no composite configuration found in " +
                                                 std::to_string(params_.goalSearches) + " searches (last: " + why + ")");
    }
    if (auto out = planning::groundReachabilityRefusal(scene_, params.closedChainTolerance); !out.empty()) {
      return finish(PlanStatus::InvalidGoal, "goal unreachable: " + out);
    }
  }

  const auto deadline = startTime + std::chrono::duration<double>(params.timeLimit);
  std::atomic<bool> stop{false};
  const auto stopRequested = [&] {
    return stop.load(std::memory_order_relaxed) || (cancel && cancel->load(std::memory_order_relaxed)) ||
           Clock::now() > deadline;
  };
  RaceOutcome outcome;
  const auto race = [&](int index) {
    const std::uint64_t seed = index == 0 ? params.seed : mix(params.seed, static_cast<std::uint64_t>(index));
    // The planner's graph and the atlas are destroyed on the release thread (deferred_release.hpp):
    // freeing an atlas after a long search takes seconds, past the time limit. `release` is
    // declared first, so it hands them over once this racer's own references are gone; the
    // leftovers are destroyed planner first (its states live in the space), the scene last.
    struct Leftovers {
      planning::PlanningScene scene;
      std::shared_ptr<CompositeInstance> instance;
      ob::ProblemDefinitionPtr pdef;
      ob::PlannerPtr planner;
    };
    struct ReleaseOnExit {
      std::shared_ptr<const Leftovers> leftovers;
      ~ReleaseOnExit() { planning::releaseLater(std::move(leftovers)); }
    } release;
    const auto owned = std::make_shared<CompositeInstance>(scene_, params_, params, seed);
    CompositeInstance& instance = *owned;
    instance.setProgress(progress);
    long reported = 0;
    const auto report = [&](double centralized, double simplification) {
      std::lock_guard lock(outcome.mutex);
      outcome.validityChecks += instance.validityChecks() - reported;
      reported = instance.validityChecks();
      outcome.centralized += centralized;
      outcome.simplification += simplification;
    };
    // The start and goal onto the manifold (both are on it within the validation's tolerance;
    // the constraint's is tighter). The true start stays the path's first waypoint.
    Eigen::VectorXd start = ends.start, goal = ends.goal;
    if (!instance.projectWithinBounds(start)) {
      throw std::runtime_error("the start does not project onto the closed-chain manifold within the joint limits");
    }
    if (!instance.projectWithinBounds(goal)) {
      throw std::runtime_error("the goal configuration does not project onto the closed-chain manifold within the joint limits");
    }
    const auto startState = instance.makeState(start, true);
    const auto goalState = instance.makeState(goal, true);
    // A start or goal the composite checks refuse would make every solve() return at once.
    if (auto why = instance.refusal(startState.get()); !why.empty()) {
      throw std::runtime_error("the start, on the manifold, is invalid for the composite planner: " + why);
    }
    if (auto why = instance.refusal(goalState.get()); !why.empty()) {
      throw std::runtime_error("the goal configuration, on the manifold, is invalid for the composite planner: " + why);
    }
    auto pdef = std::make_shared<ob::ProblemDefinition>(instance.spaceInformation());
    pdef->setStartAndGoalStates(startState, goalState);
    auto planner = planning::detail::plannerFactories().at(params.planner).make(instance.spaceInformation(),
                                                                               static_cast<std::uint32_t>(seed));
    if (params_.range > 0.0 && planner->params().hasParam("range")) {
      planner->params().setParam("range", std::to_string(params_.range));
    }
    planner->setProblemDefinition(pdef);
    planner->setup();
    release.leftovers = std::make_shared<Leftovers>(Leftovers{scene_, owned, pdef, planner});
    const auto stopFn = [&] { return stopRequested(); };
    while (!stopRequested()) {
      // A condition of its own for each solve(): OMPL's RRT* and RRT# call terminate() on theirs,
      // which latches it (see ObjectMotionPlanner).
      const ob::PlannerTerminationCondition ptc(stopFn);
      if (progress) progress->phase = PlanPhase::Centralized;
      auto t0 = Clock::now();
      const ob::PlannerStatus status = planner->solve(ptc);
      const double centralized = seconds(Clock::now() - t0);
      if (status == ob::PlannerStatus::INVALID_START || status == ob::PlannerStatus::INVALID_GOAL ||
          status == ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE || status == ob::PlannerStatus::CRASH) {
        throw std::runtime_error(std::string("the planner refused the problem: ") + status.asString());
      }
      if (status != ob::PlannerStatus::EXACT_SOLUTION || !pdef->hasExactSolution()) {
        report(centralized, 0.0);
        continue;
      }
      og::PathGeometric path(*pdef->getSolutionPath()->as<og::PathGeometric>());
      {
        std::lock_guard lock(outcome.mutex);
        ++outcome.pathsFound;
      }
      if (progress) progress->objectPathsFound.fetch_add(1, std::memory_order_relaxed);
      t0 = Clock::now();
      if (params.simplify) {
        if (progress) progress->phase = PlanPhase::Simplifying;
        planning::detail::SeededSimplifier simplifier(instance.spaceInformation(), static_cast<std::uint32_t>(mix(seed, 5)));
        simplifier.simplify(path, ptc, false);
      }
      std::vector<Eigen::VectorXd> points;
      std::string why;
      const bool dense = instance.densePath(path, points, why);
      const double simplification = seconds(Clock::now() - t0);
      report(centralized, simplification);
      if (dense) {
        // The true start first: the manifold's start is its projection (within the tolerance).
        if ((points.front() - ends.start).norm() > 1e-12) points.insert(points.begin(), ends.start);
        if (progress) progress->phase = PlanPhase::Validating;
        PlanResult candidate;
        double validation = 0.0;
        why = finishPath(scene_, params, instance.layout(), points, candidate, validation);
        std::lock_guard lock(outcome.mutex);
        outcome.validation += validation;
        if (why.empty()) {
          if (!outcome.solved) {
            outcome.solved = true;
            outcome.result = std::move(candidate);
          }
          stop = true;
          break;
        }
      }
      if (!why.empty()) {
        std::lock_guard lock(outcome.mutex);
        outcome.lastFailure = why;
      }
      // Search again from scratch (as SCHF's racers do after a path the robots cannot follow).
      planner->clear();
      pdef->clearSolutionPaths();
    }
    report(0.0, 0.0);
  };
  const auto guardedRace = [&](int index) {
    try {
      race(index);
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

  const long asrSamples = result.timing.asrSamples, ikCalls = result.timing.ikCalls;
  if (outcome.solved) result = std::move(outcome.result);
  result.planner = params.planner;
  result.framework = frameworkName(params_.method);
  result.seed = params.seed;
  result.threads = threads;
  result.timing.asrSamples = asrSamples;
  result.timing.ikCalls = ikCalls;
  result.timing.validityChecks = outcome.validityChecks;
  result.timing.objectPathsFound = outcome.pathsFound;
  result.timing.centralizedSeconds = outcome.centralized;
  result.timing.simplificationSeconds = outcome.simplification;
  result.timing.validationSeconds = outcome.validation;
  if (outcome.solved) {
    planning::measureResultQuality(result, team, params.resolver.velocityScale, 0.0);
    return finish(PlanStatus::ExactSolution,
                  "validated composite path with " + std::to_string(result.objectPath.size()) + " waypoints");
  }
  if (!outcome.fault.empty()) {
    return finish(PlanStatus::PlannerError, std::string(frameworkName(params_.method)) + " with " + params.planner +
                                                " failed: " + outcome.fault);
  }
  if (cancel && cancel->load()) return finish(PlanStatus::Cancelled, "cancelled by the caller");
  std::ostringstream limit;
  limit << std::setprecision(3) << params.timeLimit;
  if (outcome.pathsFound > 0 && !outcome.lastFailure.empty()) {
    return finish(PlanStatus::NotFollowable, std::to_string(outcome.pathsFound) +
                                                 " composite paths found, none passed the validation (last: " +
                                                 outcome.lastFailure + ")");
  }
  return finish(PlanStatus::Timeout, "no composite path found in " + limit.str() + " s");
}

}  // namespace m3plan::baselines
