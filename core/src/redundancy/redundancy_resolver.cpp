#include "m3plan/redundancy/redundancy_resolver.hpp"

#include <nlopt.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <map>
#include <mutex>
#include <numeric>
#include <numbers>
#include <optional>
#include <thread>

#include "m3plan/kinematics/forward_kinematics.hpp"
#include "m3plan/planning/base_candidate.hpp"
#include "m3plan/redundancy/nominal_formation.hpp"

namespace m3plan::redundancy {

std::string ResolverParams::validate() const {
  if (maxEvaluations < 0) return "resolver.max_evaluations must be ≥ 0";
  if (!(timeBudget >= 0.0)) return "resolver.time_budget must be ≥ 0";
  if (!(initialStep > 0.0)) return "resolver.initial_step must be > 0";
  if (!(velocityScale > 0.0 && velocityScale <= 1.0)) return "resolver.velocity_scale must be in (0, 1]";
  if (!(accelerationScale > 0.0 && accelerationScale <= 1.0)) return "resolver.acceleration_scale must be in (0, 1]";
  if (threads < 1 || threads > 64) return "resolver.threads must be in [1, 64]";
  if (rescueEvaluations < 0) return "resolver.rescue_evaluations must be ≥ 0";
  if (!(repositionReach >= 0.0 && repositionReach <= 5.0)) return "resolver.reposition_reach must be in [0, 5] m";
  if (repositionEvaluations < 1) return "resolver.reposition_evaluations must be ≥ 1";
  if (!(motionPenalty >= 0.0 && motionPenalty <= 100.0)) return "resolver.motion_penalty must be in [0, 100]";
  if (optimizationStride < 1 || optimizationStride > 100) return "resolver.optimization_stride must be in [1, 100]";
  if (const auto e = smoothing.validate(); !e.empty()) return "resolver." + e;
  if (const auto e = refinement.validate(); !e.empty()) return "resolver." + e;
  if (!(dynamicSafeDistance > 0.0) || !std::isfinite(dynamicSafeDistance)) return "resolver.dynamic_safe_distance must be > 0";
  return tracking.validate();
}

namespace {

/// The robot's place in the team's formation (from the problem's start).
Eigen::Vector3d nominalOffset(const planning::PlanningScene& scene, int robot) {
  const auto& p = *scene.problem;
  return NominalFormation::offsetOf(*p.team, robot, p.startObjectPose, p.startConfigurations[static_cast<std::size_t>(robot)]);
}

/// f_RC,i of q (frames computed) with the dynamic obstacles' factor of B.
MetricValue scoreWithDynamic(const planning::PlanningScene& scene, int robot, const JointVector& q, const Pose& objectPose,
                             const kinematics::KinematicsWorkspace& frames, const ResolverParams& params,
                             std::span<const collision::DynamicObstacle> dynamic) {
  MetricValue m = planning::safeMetric(scene, robot, q, objectPose, frames);
  if (dynamic.empty() || !m.ok) return m;
  const auto& model = *scene.problem->team->members[static_cast<std::size_t>(robot)].robot;
  const double d = collision::footprintDistance(model, Eigen::Vector3d(q[0], q[1], q[2]), dynamic);
  const double factor = std::clamp(d / params.dynamicSafeDistance, 0.0, 1.0);
  m.value *= factor;
  m.clearance *= factor;
  return m;
}

struct Objective {
  const planning::PlanningScene& scene;
  int robot;
  const JointVector& previous;
  const Pose& grasp;
  const Pose& objectPose;
  const ResolverParams& params;
  collision::TeamWorkspace& ws;
  std::span<const collision::DynamicObstacle> dynamic;
  double bestValue;
  JointVector best;
  MetricValue bestMetric;
  int evaluations = 0;
  /// With a motion penalty: the tracked configuration the base's departure is measured from.
  const JointVector* tracked = nullptr;
  double bestScore = bestValue;

  /// What Nelder–Mead maximises: f_RC,i times exp(−motionPenalty · d²), d the base's departure
  /// from the tracked one in steps (maxBaseStep, maxJointStep for the yaw). A factor rather than a
  /// difference, so that a base whose f_RC is near 0 (e.g. far from its formation place) still
  /// moves toward a better place: a subtracted penalty outweighed every gain there. With a floor
  /// (optimizeBelow, strict_threshold's thres) only the part above it is discounted: any
  /// configuration above the floor beats every one below it, however far it moved.
  double score(const JointVector& q, double value) const {
    if (!tracked || !(params.motionPenalty > 0.0)) return value;
    const double dxy = (q.head<2>() - tracked->head<2>()).norm() / params.tracking.maxBaseStep;
    const double dyaw = std::remainder(q[2] - (*tracked)[2], 2.0 * std::numbers::pi) / params.tracking.maxJointStep;
    const double factor = std::exp(-params.motionPenalty * (dxy * dxy + dyaw * dyaw));
    const double floor = std::max(params.optimizeBelow, 0.0);
    return value > floor ? floor + (value - floor) * factor : value;
  }

  /// Below every feasible score (f_RC ≥ 0, the factor positive), so that Nelder–Mead never
  /// prefers an infeasible point.
  static double infeasible() { return -1.0; }

  /// The score of the base (x, y, yaw) with the arm from warm-started IK; infeasible() when infeasible.
  double operator()(const double* base) {
    ++evaluations;
    const auto& model = *scene.problem->team->members[static_cast<std::size_t>(robot)].robot;
    auto& kws = ws.robots[static_cast<std::size_t>(robot)];
    JointVector seed = best;
    seed.head<3>() = Eigen::Vector3d(base[0], base[1], base[2]);
    const auto ik = kinematics::solveIk(model, grasp, seed, kinematics::IkMode::BaseFixed, params.tracking.ik, kws);
    if (ik.status != kinematics::IkStatus::Solved || !withinStepLimits(previous, ik.q, params.tracking)) return infeasible();
    // The metric first (cheap): collision matters only for a configuration that would win.
    kinematics::computeFrames(model, ik.q, kws);
    const MetricValue m = scoreWithDynamic(scene, robot, ik.q, objectPose, kws, params, dynamic);
    if (!m.ok) return infeasible();
    const double value = score(ik.q, m.value);
    if (value > bestScore) {
      if (!baseClearEnough(scene, robot, ik.q, params.tracking) || !robotFree(scene, robot, ik.q, objectPose, ws, dynamic)) {
        return infeasible();
      }
      bestScore = value;
      bestValue = m.value;
      best = ik.q;
      bestMetric = m;
    }
    return value;
  }
};

double callObjective(unsigned n, const double* x, double* grad, void* data) {
  (void)n;
  (void)grad;  // derivative-free
  return (*static_cast<Objective*>(data))(x);
}

}  // namespace

ResolvedConfiguration resolveRedundancy(const planning::PlanningScene& scene, int robot, const JointVector& previous,
                                        const Pose& previousObjectPose, const Pose& objectPose,
                                        const ResolverParams& params, collision::TeamWorkspace& ws,
                                        std::span<const collision::DynamicObstacle> dynamic, const Eigen::Vector3d* formation,
                                        const MetricValue* previousMetric) {
  ResolvedConfiguration out;
  const auto& team = *scene.problem->team;
  const Pose grasp = team.graspInWorld(robot, objectPose);
  const TrackResult tracked = trackGrasp(scene, robot, previous, team.graspInWorld(robot, previousObjectPose), grasp,
                                         objectPose, formation ? *formation : nominalOffset(scene, robot), params.tracking, ws, dynamic);
  if (!tracked.ok) {
    out.reason = tracked.reason;
    return out;
  }
  const auto& model = *team.members[static_cast<std::size_t>(robot)].robot;
  auto& kws = ws.robots[static_cast<std::size_t>(robot)];
  kinematics::computeFrames(model, tracked.q, kws);
  Objective objective{scene, robot, previous, grasp, objectPose, params, ws, dynamic, -1.0, tracked.q, {}, 0};
  objective.bestMetric = scoreWithDynamic(scene, robot, tracked.q, objectPose, kws, params, dynamic);
  objective.bestValue = objective.bestMetric.ok ? objective.bestMetric.value : -1.0;
  objective.bestScore = objective.bestValue;  // the tracked configuration departs by nothing
  objective.tracked = &tracked.q;

  // Optimise only when tracking lost ground: if the tracked configuration scores at least what
  // the robot had at the previous waypoint, the optimum has not moved away (paper, Sec. III-C:
  // a configuration is improved when its metric becomes small).
  bool degraded = true;
  if (params.optimizeBelow >= 0.0) {
    degraded = !objective.bestMetric.ok || objective.bestValue <= params.optimizeBelow;
  } else if (params.optimizeOnlyWhenDegraded && objective.bestMetric.ok) {
    MetricValue before;
    if (previousMetric) {
      before = *previousMetric;
    } else {
      kinematics::computeFrames(model, previous, kws);
      before = scoreWithDynamic(scene, robot, previous, previousObjectPose, kws, params, dynamic);
    }
    degraded = !before.ok || objective.bestValue < before.value;
  }
  // Eq. (13) by Nelder–Mead over the base from `from`, the best point seen kept in `objective`.
  const auto optimize = [&](const JointVector& from, int evaluations, double step) {
    // Box: the base may move at most one step from where it was at the previous waypoint.
    const double s = params.tracking.maxBaseStep, r = params.tracking.maxJointStep;
    nlopt::opt opt(nlopt::LN_NELDERMEAD, 3);
    opt.set_lower_bounds({previous[0] - s, previous[1] - s, previous[2] - r});
    opt.set_upper_bounds({previous[0] + s, previous[1] + s, previous[2] + r});
    opt.set_max_objective(callObjective, &objective);
    opt.set_maxeval(evaluations);
    if (params.timeBudget > 0.0) opt.set_maxtime(params.timeBudget);
    opt.set_initial_step({step, step, step});
    opt.set_xtol_abs(1e-4);
    std::vector<double> x{from[0], from[1], from[2]};
    for (int k = 0; k < 3; ++k) {
      x[static_cast<std::size_t>(k)] = std::clamp(x[static_cast<std::size_t>(k)], opt.get_lower_bounds()[static_cast<std::size_t>(k)],
                                                  opt.get_upper_bounds()[static_cast<std::size_t>(k)]);
    }
    double value = 0.0;
    try {
      opt.optimize(x, value);
    } catch (const std::exception&) {
      // NLopt reports round-off or forced stops by throwing; the best point seen is kept anyway.
    }
  };
  if (params.maxEvaluations > 0 && degraded) {
    optimize(tracked.q, params.maxEvaluations, params.initialStep);
    if (params.rescueEvaluations > 0 && params.optimizeBelow >= 0.0 && objective.bestMetric.ok &&
        objective.bestValue <= params.optimizeBelow) {
      const JointVector from = objective.best;
      optimize(from, params.rescueEvaluations, 2.0 * params.initialStep);
    }
  }
  out.ok = objective.bestMetric.ok;
  out.q = objective.best;
  out.metric = objective.bestMetric;
  out.evaluations = objective.evaluations;
  if (!out.ok) out.reason = "the metric failed";
  return out;
}

std::vector<double> timeParameterize(const model::Team& team, const std::vector<std::vector<JointVector>>& configurations,
                                     double velocityScale) {
  std::vector<double> times(configurations.size(), 0.0);
  for (std::size_t k = 1; k < configurations.size(); ++k) {
    double dt = 0.0;
    for (int i = 0; i < team.size(); ++i) {
      const auto& robot = *team.members[static_cast<std::size_t>(i)].robot;
      const JointVector& a = configurations[k - 1][static_cast<std::size_t>(i)];
      const JointVector& b = configurations[k][static_cast<std::size_t>(i)];
      dt = std::max(dt, (b.head<2>() - a.head<2>()).norm() / robot.maxLinearVelocity());
      dt = std::max(dt, std::abs(std::remainder(b[2] - a[2], 2.0 * 3.141592653589793)) / robot.maxAngularVelocity());
      for (int j = 0; j < robot.armDof(); ++j) {
        dt = std::max(dt, std::abs(b[kBaseDof + j] - a[kBaseDof + j]) / robot.armJoints()[static_cast<std::size_t>(j)].maxVelocity);
      }
    }
    times[k] = times[k - 1] + dt / velocityScale;
  }
  return times;
}

namespace {

/// A robot's motion at a checked state while the object waits there: from the configuration it
/// arrived with (the first) through the steps before the one it leaves with (RobotChain::q).
struct Reposition {
  std::vector<JointVector> q;
  std::vector<MetricValue> metrics;
};

/// One robot's resolved chain along the path, up to where it failed or was told to stop.
struct RobotChain {
  std::vector<JointVector> q;         // q[k - 1]: waypoint k
  std::vector<MetricValue> metrics;   // same indexing
  std::vector<int> evaluations;       // same indexing
  std::map<std::size_t, Reposition> repositions;  // by waypoint
  std::size_t failedAt = 0;           // waypoint that failed, 0 = none
  long discardedEvaluations = 0;      // of the attempts a fallback replaced
  std::size_t lastAnchor = 0;         // the last checked state (PathHints::witnesses) passed
  std::string reason;
};

/// `q` (an ASR witness: its IK holds the grasp to its own, looser tolerance) solved again to
/// tracking's tolerance with the base kept; none when that fails or moves a joint beyond a step.
std::optional<JointVector> polishedGrasp(const model::RobotModel& model, const Pose& grasp, const JointVector& q,
                                         const TrackingParams& tracking, kinematics::KinematicsWorkspace& kws) {
  const auto polished = kinematics::solveIk(model, grasp, q, kinematics::IkMode::BaseFixed, tracking.ik, kws);
  if (polished.status != kinematics::IkStatus::Solved || !withinStepLimits(q, polished.q, tracking)) return std::nullopt;
  return polished.q;
}

/// At a checked state (waypoint k), robot i's ASR witness w there (valid, f_RC,i > thres): taken
/// when it scores higher than the resolved r and lies one step from the previous waypoint; else,
/// when r does not beat `threshold`, an approach over the last few waypoints — the base moved
/// evenly from where it was toward w's place relative to the grasp, the arm by IK (tracking's
/// checks: step limits, collision, clearance) — replaces the chain there if it reaches w.
void takeWitness(const planning::PlanningScene& scene, int i, const std::vector<Pose>& objectPath, std::size_t k,
                 const JointVector& asrWitness, double threshold, const std::vector<JointVector>& start,
                 const TrackingParams& tracking, collision::TeamWorkspace& ws, RobotChain& chain, ResolvedConfiguration& r) {
  const auto& team = *scene.problem->team;
  const auto& model = *team.members[static_cast<std::size_t>(i)].robot;
  auto& kws = ws.robots[static_cast<std::size_t>(i)];
  const auto at = [&](std::size_t waypoint) -> const JointVector& {
    return waypoint == 0 ? start[static_cast<std::size_t>(i)] : chain.q[waypoint - 1];
  };
  const auto polished = polishedGrasp(model, team.graspInWorld(i, objectPath[k]), asrWitness, tracking, kws);
  if (!polished) return;
  const JointVector& w = *polished;
  kinematics::computeFrames(model, w, kws);
  const MetricValue witness = planning::safeMetric(scene, i, w, objectPath[k], kws);
  if (!witness.ok || !(witness.value > r.metric.value)) return;
  if (withinStepLimits(at(k - 1), w, tracking)) {
    r.q = w;
    r.metric = witness;
    return;
  }
  if (r.metric.value > threshold) return;
  // Steps the approach needs at the step limits, with a margin.
  const JointVector d = w - r.q;
  double steps = std::max(d.head<2>().norm() / tracking.maxBaseStep, std::abs(std::remainder(d[2], 2.0 * std::numbers::pi)) / tracking.maxJointStep);
  if (d.size() > kBaseDof) steps = std::max(steps, d.tail(d.size() - kBaseDof).cwiseAbs().maxCoeff() / tracking.maxJointStep);
  // Never back past the previous checked state: the approach must not undo its witness.
  const std::size_t window = std::min<std::size_t>(k - chain.lastAnchor, static_cast<std::size_t>(std::ceil(2.0 * steps)) + 2);
  if (window < 2) return;
  const std::size_t from = k - window;
  const Eigen::Vector3d offsetFrom = NominalFormation::relativeBase(team.graspInWorld(i, objectPath[from]), at(from)[0], at(from)[1], at(from)[2]);
  const Eigen::Vector3d offsetTo = NominalFormation::relativeBase(team.graspInWorld(i, objectPath[k]), w[0], w[1], w[2]);
  TrackingParams approach = tracking;
  approach.recentering = 1.0;  // to the scheduled offset at each waypoint
  std::vector<JointVector> moved;
  std::vector<MetricValue> scores;
  JointVector q = at(from);
  for (std::size_t j = from + 1; j < k; ++j) {
    const double t = static_cast<double>(j - from) / static_cast<double>(window);
    Eigen::Vector3d offset = offsetFrom + t * (offsetTo - offsetFrom);
    offset.z() = offsetFrom.z() + t * std::remainder(offsetTo.z() - offsetFrom.z(), 2.0 * std::numbers::pi);
    const TrackResult step = trackGrasp(scene, i, q, team.graspInWorld(i, objectPath[j - 1]), team.graspInWorld(i, objectPath[j]),
                                        objectPath[j], offset, approach, ws);
    if (!step.ok) return;
    q = step.q;
    kinematics::computeFrames(model, q, kws);
    moved.push_back(q);
    scores.push_back(planning::safeMetric(scene, i, q, objectPath[j], kws));
  }
  if (!withinStepLimits(q, w, tracking)) return;
  for (std::size_t j = from + 1; j < k; ++j) {
    chain.q[j - 1] = std::move(moved[j - from - 1]);
    chain.metrics[j - 1] = scores[j - from - 1];
  }
  r.q = w;
  r.metric = witness;
}

/// The steps of robot i from r.q to `target` while the object waits at `objectPose`: equal
/// steps of at most half the step limits, the arm at each solved from the blend of both arms
/// (else from the last step's), each step passing tracking's checks. Where the base cannot take
/// the blended place (the arm at the edge of its reach: a base that turned far from its formation
/// to pass a gap, scenes (a) and (e)), whole-body IK from the blend lets it step beside it; steps
/// toward `target` from wherever that left the robot follow the schedule, up to as many again.
/// The steps from r (first) up to the one before `target`; empty when a step fails.
Reposition stepInPlace(const planning::PlanningScene& scene, int i, const Pose& objectPose, const Pose& grasp,
                       const ResolvedConfiguration& r, const JointVector& target, const TrackingParams& tracking,
                       collision::TeamWorkspace& ws) {
  // How many steps of the step limits the move from a to `target` takes.
  const auto stepsTo = [&](const JointVector& a) {
    JointVector d = target - a;
    d[2] = std::remainder(d[2], 2.0 * std::numbers::pi);
    double largest = std::max(d.head<2>().norm() / tracking.maxBaseStep, std::abs(d[2]) / tracking.maxJointStep);
    if (d.size() > kBaseDof) largest = std::max(largest, d.tail(d.size() - kBaseDof).cwiseAbs().maxCoeff() / tracking.maxJointStep);
    return std::make_pair(d, largest);
  };
  const auto [d, largest] = stepsTo(r.q);
  // Twice the steps the limits need: IK from a blended seed does not land on the blend.
  const int steps = std::max(1, static_cast<int>(std::ceil(2.0 * largest)));
  const auto& model = *scene.problem->team->members[static_cast<std::size_t>(i)].robot;
  auto& kws = ws.robots[static_cast<std::size_t>(i)];
  Reposition out;
  out.q.push_back(r.q);
  out.metrics.push_back(r.metric);
  JointVector q = r.q;
  // One step from q to a configuration holding the grasp near `seed`.
  const auto advance = [&](JointVector seed) {
    const auto acceptable = [&](const kinematics::IkResult& ik) {
      return ik.status == kinematics::IkStatus::Solved && withinStepLimits(q, ik.q, tracking) &&
             baseClearEnough(scene, i, ik.q, tracking) && robotFree(scene, i, ik.q, objectPose, ws);
    };
    auto ik = kinematics::solveIk(model, grasp, seed, kinematics::IkMode::BaseFixed, tracking.ik, kws);
    if (!acceptable(ik)) {
      seed.tail(seed.size() - kBaseDof) = q.tail(q.size() - kBaseDof);  // the arm from the last step instead
      ik = kinematics::solveIk(model, grasp, seed, kinematics::IkMode::BaseFixed, tracking.ik, kws);
    }
    if (!acceptable(ik)) ik = kinematics::solveIk(model, grasp, seed, kinematics::IkMode::WholeBody, tracking.ik, kws);
    if (!acceptable(ik)) return false;
    q = ik.q;
    kinematics::computeFrames(model, q, kws);
    out.q.push_back(q);
    out.metrics.push_back(planning::safeMetric(scene, i, q, objectPose, kws));
    return true;
  };
  for (int s = 1; s < steps; ++s) {
    if (!advance(r.q + (static_cast<double>(s) / steps) * d)) return {};
  }
  for (int extra = 0; !withinStepLimits(q, target, tracking); ++extra) {
    const auto [rest, restSteps] = stepsTo(q);
    if (extra == steps || !advance(q + std::min(1.0, 0.5 / restSteps) * rest)) return {};
  }
  return out;
}

/// ResolverParams::repositionReach: robot i, resolved to r at a checked state (object at
/// `objectPose`) at or below `threshold`, moves to the best configuration Eq. (13)'s objective
/// finds near it, base up to `reach` away, the arm by IK warm-started from r's (its own branch),
/// in steps (stepInPlace). Where that finds nothing above `threshold` or cannot get there, to a
/// hinted configuration above it however far (the state's ASR witness, or what the edge checks
/// followed into it), if the steps get there: a base turned far from its formation to pass a gap
/// comes back to a witness by the formation only a long way on, and the search's box, which must
/// stay small to find good configurations, does not reach it. Returns the steps from r (first)
/// up to the one before the better configuration, which becomes r; empty when none was reached.
Reposition repositionInPlace(const planning::PlanningScene& scene, int i, const Pose& objectPose, double threshold,
                             const std::vector<const JointVector*>& hintedPlaces, const ResolverParams& params,
                             collision::TeamWorkspace& ws, ResolvedConfiguration& r) {
  const double reach = params.repositionReach;
  const auto& tracking = params.tracking;
  // The search's own step rule: the base anywhere in the box, each arm joint within
  // max(reach, two steps) rad of r's (what the move below can still take in small steps).
  ResolverParams wide = params;
  wide.tracking.maxBaseStep = reach;
  wide.tracking.maxJointStep = std::max(reach, 2.0 * tracking.maxJointStep);
  const Pose grasp = scene.problem->team->graspInWorld(i, objectPose);
  Objective objective{scene, i, r.q, grasp, objectPose, wide, ws, {}, r.metric.value, r.q, r.metric, 0};
  nlopt::opt opt(nlopt::LN_NELDERMEAD, 3);
  opt.set_lower_bounds({r.q[0] - reach, r.q[1] - reach, r.q[2] - reach});
  opt.set_upper_bounds({r.q[0] + reach, r.q[1] + reach, r.q[2] + reach});
  opt.set_max_objective(callObjective, &objective);
  opt.set_maxeval(params.repositionEvaluations);
  opt.set_initial_step({0.3 * reach, 0.3 * reach, 0.3 * reach});
  opt.set_xtol_abs(1e-4);
  std::vector<double> x{r.q[0], r.q[1], r.q[2]};
  const auto withinReach = [&](const JointVector& place) {
    return (place.head<2>() - r.q.head<2>()).cwiseAbs().maxCoeff() <= reach &&
           std::abs(std::remainder(place[2] - r.q[2], 2.0 * std::numbers::pi)) <= reach;
  };
  // The hints' base places (where a good configuration exists, maybe on another branch) with
  // the arm solved from r's: the search starts from the best of them and r.
  for (const JointVector* place : hintedPlaces) {
    if (!place || !withinReach(*place)) continue;
    const double before = objective.bestValue;
    const double base[3] = {(*place)[0], (*place)[1], r.q[2] + std::remainder((*place)[2] - r.q[2], 2.0 * std::numbers::pi)};
    objective(base);
    if (objective.bestValue > before) x = {base[0], base[1], base[2]};
  }
  double value = 0.0;
  try {
    opt.optimize(x, value);
  } catch (const std::exception&) {
    // As in resolveRedundancy: the best point seen is kept.
  }
  r.evaluations += objective.evaluations;
  if (objective.bestValue > threshold) {
    if (auto out = stepInPlace(scene, i, objectPose, grasp, r, objective.best, tracking, ws); !out.q.empty()) {
      r.q = objective.best;
      r.metric = objective.bestMetric;
      return out;
    }
  }
  const auto& model = *scene.problem->team->members[static_cast<std::size_t>(i)].robot;
  auto& kws = ws.robots[static_cast<std::size_t>(i)];
  for (const JointVector* place : hintedPlaces) {
    if (!place || place->size() != r.q.size()) continue;
    JointVector target = *place;
    target[2] = r.q[2] + std::remainder(target[2] - r.q[2], 2.0 * std::numbers::pi);  // the base turns the short way
    kinematics::computeFrames(model, target, kws);
    const MetricValue metric = planning::safeMetric(scene, i, target, objectPose, kws);
    if (!(metric.value > threshold) || !robotFree(scene, i, target, objectPose, ws)) continue;
    if (auto out = stepInPlace(scene, i, objectPose, grasp, r, target, tracking, ws); !out.q.empty()) {
      r.q = std::move(target);
      r.metric = metric;
      return out;
    }
  }
  return {};
}

/// Which checked state robot i's chain went back to last, and how many of its hints were tried.
struct ResumeState {
  std::size_t anchor = 0;
  std::size_t hintsTried = 0;
};

/// ResolverParams::resumeFromCheckedState: robot i cannot follow at some waypoint past its last
/// checked state j (chain.lastAnchor). The edge checks verified the next edge from where its check
/// started (PathHints::departures), not from wherever the chain arrived at j, so the chain is cut
/// back to j and the robot moves in place, the object waiting at j, to the next untried hint there
/// — that departure, what the edge checks followed into j, j's ASR witness (each polished to
/// tracking's tolerance) — in steps (stepInPlace), to follow on from it. Returns the hint it moved
/// to (the chain's configuration at j, the move kept as j's reposition); none when no hint is left
/// or none can be reached.
std::optional<ResolvedConfiguration> resumeAtAnchor(const planning::PlanningScene& scene, int i, const std::vector<Pose>& objectPath,
                                                    const PathHints& hints, const TrackingParams& tracking,
                                                    collision::TeamWorkspace& ws, RobotChain& chain, ResumeState& resume) {
  const std::size_t j = chain.lastAnchor;
  if (resume.anchor != j) resume = {j, 0};
  const auto& team = *scene.problem->team;
  const auto& model = *team.members[static_cast<std::size_t>(i)].robot;
  auto& kws = ws.robots[static_cast<std::size_t>(i)];
  const Pose grasp = team.graspInWorld(i, objectPath[j]);
  const std::vector<std::vector<JointVector>>* lists[] = {&hints.departures, &hints.followed, &hints.witnesses};
  const auto hinted = [&](std::size_t h) -> const JointVector* {
    const auto& list = *lists[h];
    if (list.empty() || list[j].empty()) return nullptr;
    return &list[j][static_cast<std::size_t>(i)];
  };
  constexpr double kSameStart = 1e-4;
  ResolvedConfiguration arrived;
  arrived.ok = true;
  arrived.q = chain.q[j - 1];
  arrived.metric = chain.metrics[j - 1];
  for (; resume.hintsTried < std::size(lists); ++resume.hintsTried) {
    const JointVector* hint = hinted(resume.hintsTried);
    if (!hint || hint->size() != arrived.q.size()) continue;
    // A hint within 0.1 mm / mrad of one tried before (a witness that is also what was followed)
    // is no new start.
    bool tried = false;
    for (std::size_t h = 0; h < resume.hintsTried; ++h) {
      const JointVector* earlier = hinted(h);
      tried = tried || (earlier && earlier->size() == hint->size() && (*earlier - *hint).cwiseAbs().maxCoeff() < kSameStart);
    }
    if (tried) continue;
    const auto polished = polishedGrasp(model, grasp, *hint, tracking, kws);
    if (!polished) continue;
    JointVector target = *polished;
    target[2] = arrived.q[2] + std::remainder(target[2] - arrived.q[2], 2.0 * std::numbers::pi);  // the base turns the short way
    if ((target - arrived.q).cwiseAbs().maxCoeff() < kSameStart) continue;  // there already: following on from it failed
    if (!robotFree(scene, i, target, objectPath[j], ws)) continue;
    Reposition moved = stepInPlace(scene, i, objectPath[j], grasp, arrived, target, tracking, ws);
    if (moved.q.empty()) continue;
    kinematics::computeFrames(model, target, kws);
    ResolvedConfiguration out;
    out.ok = true;
    out.metric = planning::safeMetric(scene, i, target, objectPath[j], kws);
    out.q = std::move(target);
    // Cut the chain back to j; a move already made at j is followed by this one.
    chain.discardedEvaluations += std::accumulate(chain.evaluations.begin() + static_cast<std::ptrdiff_t>(j), chain.evaluations.end(), 0L);
    chain.q.resize(j);
    chain.metrics.resize(j);
    chain.evaluations.resize(j);
    chain.repositions.erase(chain.repositions.upper_bound(j), chain.repositions.end());
    if (auto it = chain.repositions.find(j); it != chain.repositions.end()) {
      it->second.q.insert(it->second.q.end(), moved.q.begin(), moved.q.end());
      it->second.metrics.insert(it->second.metrics.end(), moved.metrics.begin(), moved.metrics.end());
    } else {
      chain.repositions.emplace(j, std::move(moved));
    }
    chain.q[j - 1] = out.q;
    chain.metrics[j - 1] = out.metric;
    ++resume.hintsTried;
    return out;
  }
  return std::nullopt;
}

}  // namespace

PathResolution resolvePath(const planning::PlanningScene& scene, const std::vector<Pose>& objectPath,
                           const std::vector<JointVector>& start, const ResolverParams& params,
                           const std::atomic<bool>* cancel, const PathHints* hints) {
  PathResolution out;
  const auto& team = *scene.problem->team;
  const int n = team.size();
  collision::TeamWorkspace ws(team);
  if (objectPath.empty()) {
    out.failure = "empty object path";
    return out;
  }
  const bool guided = hints && !hints->formation.empty();
  const bool anchored = hints && !hints->witnesses.empty();
  const bool followedKnown = anchored && !hints->followed.empty();
  if ((guided && hints->formation.size() != objectPath.size()) || (anchored && hints->witnesses.size() != objectPath.size()) ||
      (followedKnown && hints->followed.size() != objectPath.size()) ||
      (anchored && !hints->departures.empty() && hints->departures.size() != objectPath.size())) {
    throw std::invalid_argument("resolvePath: hints need one entry per waypoint");
  }
  out.configurations.push_back(start);
  std::vector<MetricValue> startMetrics;
  for (int i = 0; i < n; ++i) {
    const auto& model = *team.members[static_cast<std::size_t>(i)].robot;
    kinematics::computeFrames(model, start[static_cast<std::size_t>(i)], ws.robots[static_cast<std::size_t>(i)]);
    startMetrics.push_back(planning::safeMetric(scene, i, start[static_cast<std::size_t>(i)], objectPath.front(),
                                                ws.robots[static_cast<std::size_t>(i)]));
  }
  out.metrics.push_back(startMetrics);

  // Eq. (13) per robot: each chain needs only its own previous configuration, so the robots run
  // on `threads` workers; a failure at waypoint k stops the chains that are past it.
  const std::size_t waypoints = objectPath.size();
  std::vector<RobotChain> chains(static_cast<std::size_t>(n));
  std::atomic<std::size_t> firstFailure{waypoints};
  // An exception (e.g. out of memory) in a worker stops the others and is rethrown after them.
  std::exception_ptr error;
  std::mutex errorMutex;
  // Robot i's chain under `p`; false when a waypoint failed (chain.failedAt) or it was cut short.
  const auto runChain = [&](int i, const ResolverParams& p, collision::TeamWorkspace& workspace, RobotChain& chain) {
    JointVector previous = start[static_cast<std::size_t>(i)];
    MetricValue previousMetric = startMetrics[static_cast<std::size_t>(i)];  // f_RC,i of `previous`
    ResolverParams tracked = p;  // for the waypoints between optimisations (optimizationStride)
    tracked.maxEvaluations = 0;
    const auto stride = static_cast<std::size_t>(p.optimizationStride);
    const double floor = hints ? hints->threshold : 0.0;
    const auto checked = [&](std::size_t k) { return anchored && k < waypoints && !hints->witnesses[k].empty(); };
    ResumeState resume;
    for (std::size_t k = 1; k < waypoints && k <= firstFailure.load(std::memory_order_relaxed); ++k) {
      if (cancel && cancel->load(std::memory_order_relaxed)) return false;  // assembly reports it
      const bool onlyTrack = stride > 1 && k % stride != 0 && p.optimizeBelow < 0.0 && !checked(k) && !checked(k + 1) &&
                             previousMetric.ok && previousMetric.value > floor;
      auto r = resolveRedundancy(scene, i, previous, objectPath[k - 1], objectPath[k], onlyTrack ? tracked : p, workspace, {},
                                 guided ? &hints->formation[k][static_cast<std::size_t>(i)] : nullptr, &previousMetric);
      if (r.ok && checked(k)) {
        takeWitness(scene, i, objectPath, k, hints->witnesses[k][static_cast<std::size_t>(i)], hints->threshold, start,
                    params.tracking, workspace, chain, r);
        // The ASR witness may be out of reach of where the robot is; the configuration the
        // edge checks followed into this state is usually near.
        if (!(r.metric.value > hints->threshold) && followedKnown && !hints->followed[k].empty()) {
          takeWitness(scene, i, objectPath, k, hints->followed[k][static_cast<std::size_t>(i)], hints->threshold, start,
                      params.tracking, workspace, chain, r);
        }
        if (!(r.metric.value > hints->threshold) && p.repositionReach > 0.0) {
          const std::vector<const JointVector*> places{
              &hints->witnesses[k][static_cast<std::size_t>(i)],
              followedKnown && !hints->followed[k].empty() ? &hints->followed[k][static_cast<std::size_t>(i)] : nullptr};
          if (auto moved = repositionInPlace(scene, i, objectPath[k], hints->threshold, places, p, workspace, r); !moved.q.empty()) {
            chain.repositions.emplace(k, std::move(moved));
          }
        }
        chain.lastAnchor = k;
      }
      chain.evaluations.push_back(r.evaluations);
      if (!r.ok && p.resumeFromCheckedState && anchored && chain.lastAnchor > 0) {
        if (const auto resumed = resumeAtAnchor(scene, i, objectPath, *hints, p.tracking, workspace, chain, resume)) {
          previous = resumed->q;
          previousMetric = resumed->metric;
          k = chain.lastAnchor;  // the loop goes on at the waypoint after it
          continue;
        }
      }
      if (!r.ok) {
        chain.failedAt = k;
        chain.reason = r.reason;
        return false;
      }
      chain.q.push_back(r.q);
      chain.metrics.push_back(r.metric);
      previous = r.q;
      previousMetric = r.metric;
    }
    return chain.q.size() + 1 == waypoints;
  };
  // Nelder–Mead can leave a robot where a later waypoint is out of its reach (its base pressed to
  // an obstacle) where plain tracking, which the edge checks verified, goes on; a motion penalty
  // can keep a base near its tracked place where the free optimum steps aside. A robot whose
  // chain fails follows the path again with the next of these attempts
  // (trackWhereOptimisationFails): the optimum without the penalty, then plain tracking.
  std::vector<ResolverParams> fallbacks;
  if (params.trackWhereOptimisationFails && params.maxEvaluations > 0) {
    if (params.motionPenalty > 0.0) {
      fallbacks.push_back(params);
      fallbacks.back().motionPenalty = 0.0;
    }
    fallbacks.push_back(params);
    fallbacks.back().maxEvaluations = 0;
  }
  // retries[i][j]: robot i's chain under fallbacks[j], run only where the attempts before failed.
  std::vector<std::vector<RobotChain>> retries(static_cast<std::size_t>(n));
  // Where robot i's path ends: none (past the last waypoint) when its last attempt went through
  // or was cut short by a failure before it; else the furthest failure of its attempts.
  const auto robotEnd = [&](int i) {
    const RobotChain& chain = chains[static_cast<std::size_t>(i)];
    const auto& tried = retries[static_cast<std::size_t>(i)];
    if ((tried.empty() ? chain : tried.back()).failedAt == 0) return waypoints;
    std::size_t end = chain.failedAt;
    for (const auto& retry : tried) end = std::max(end, retry.failedAt);
    return end;
  };
  auto resolveChains = [&](int worker, int workers, collision::TeamWorkspace& workspace) {
    try {
      for (int i = worker; i < n; i += workers) {
        auto& chain = chains[static_cast<std::size_t>(i)];
        auto& tried = retries[static_cast<std::size_t>(i)];
        if (runChain(i, params, workspace, chain) || chain.failedAt == 0) continue;
        for (const auto& fallback : fallbacks) {
          if (runChain(i, fallback, workspace, tried.emplace_back()) || tried.back().failedAt == 0) break;
        }
        const std::size_t end = robotEnd(i);
        std::size_t seen = firstFailure.load();
        while (end < seen && !firstFailure.compare_exchange_weak(seen, end)) {
        }
      }
    } catch (...) {
      std::lock_guard lock(errorMutex);
      if (!error) error = std::current_exception();
      firstFailure = 0;
    }
  };
  const int workers = std::clamp(params.threads, 1, std::max(1, n));
  {
    std::vector<std::thread> helpers;
    std::vector<collision::TeamWorkspace> helperWorkspaces;
    helperWorkspaces.reserve(static_cast<std::size_t>(workers - 1));
    for (int w = 1; w < workers; ++w) helperWorkspaces.emplace_back(team);
    for (int w = 1; w < workers; ++w) {
      helpers.emplace_back(resolveChains, w, workers, std::ref(helperWorkspaces[static_cast<std::size_t>(w - 1)]));
    }
    resolveChains(0, workers, ws);
    for (auto& h : helpers) h.join();
  }
  if (error) std::rethrow_exception(error);
  // Which chain each robot keeps depends only on the waypoints before the resolution's end (a
  // chain may have been cut short past it on more threads): the first attempt that fails past
  // that end or not at all; where every attempt failed by then, the one that got furthest (the
  // later on a tie).
  std::size_t end = waypoints;
  for (int i = 0; i < n; ++i) end = std::min(end, robotEnd(i));
  for (int i = 0; i < n; ++i) {
    auto& chain = chains[static_cast<std::size_t>(i)];
    auto& tried = retries[static_cast<std::size_t>(i)];
    if (tried.empty() || chain.failedAt == 0 || chain.failedAt > end) continue;
    std::size_t keep = tried.size();  // index into tried; none = the first chain
    std::size_t furthest = chain.failedAt;
    for (std::size_t j = 0; j < tried.size(); ++j) {
      if (tried[j].failedAt == 0 || tried[j].failedAt > end) {
        keep = j;
        break;
      }
      if (tried[j].failedAt >= furthest) {
        furthest = tried[j].failedAt;
        keep = j;
      }
    }
    if (keep == tried.size()) continue;
    long discarded = std::accumulate(chain.evaluations.begin(), chain.evaluations.end(), chain.discardedEvaluations);
    for (std::size_t j = 0; j < tried.size(); ++j) {
      if (j != keep) discarded += std::accumulate(tried[j].evaluations.begin(), tried[j].evaluations.end(), tried[j].discardedEvaluations);
    }
    chain = std::move(tried[keep]);
    chain.discardedEvaluations += discarded;
  }

  // Assemble waypoint by waypoint, as if the robots had been resolved in turn at each one: the
  // first failing robot, or else a robot–robot contact, ends the resolution there. Robots that
  // reposition at a waypoint do so together while the object waits there (its pose repeated),
  // each holding its last configuration once its own move has ended.
  std::vector<Pose> poses{objectPath.front()};
  const auto robotsApart = [&](const std::vector<JointVector>& q, std::size_t k) {
    if (const auto pair = collision::firstRobotPairContact(*scene.checker, q, ws)) {
      out.failure = "robots '" + team.members[static_cast<std::size_t>(pair->first)].name + "' and '" +
                    team.members[static_cast<std::size_t>(pair->second)].name + "' collide at waypoint " + std::to_string(k);
      return false;
    }
    return true;
  };
  for (const auto& chain : chains) out.evaluations += chain.discardedEvaluations;
  for (std::size_t k = 1; k < waypoints; ++k) {
    std::vector<JointVector> resolved(static_cast<std::size_t>(n));
    std::vector<MetricValue> metrics(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
      const auto& chain = chains[static_cast<std::size_t>(i)];
      if (k - 1 < chain.evaluations.size()) out.evaluations += chain.evaluations[k - 1];
      if (chain.failedAt == k) {
        out.failure = "robot '" + team.members[static_cast<std::size_t>(i)].name + "' cannot follow the object at waypoint " +
                      std::to_string(k) + " of " + std::to_string(waypoints - 1) + ": " + chain.reason;
        out.failedRobot = i;
        return out;
      }
      if (k - 1 >= chain.q.size()) {
        // Stopped before k: cancelled (another robot's earlier failure returned above).
        out.failure = "cancelled";
        return out;
      }
      resolved[static_cast<std::size_t>(i)] = chain.q[k - 1];
      metrics[static_cast<std::size_t>(i)] = chain.metrics[k - 1];
    }
    std::size_t pause = 0;
    for (const auto& chain : chains) {
      if (const auto it = chain.repositions.find(k); it != chain.repositions.end()) {
        pause = std::max(pause, it->second.q.size());
        ++out.repositions;
      }
    }
    for (std::size_t step = 0; step < pause; ++step) {
      std::vector<JointVector> waiting = resolved;
      std::vector<MetricValue> waitingMetrics = metrics;
      for (int i = 0; i < n; ++i) {
        const auto& repositions = chains[static_cast<std::size_t>(i)].repositions;
        const auto it = repositions.find(k);
        if (it == repositions.end() || step >= it->second.q.size()) continue;
        waiting[static_cast<std::size_t>(i)] = it->second.q[step];
        waitingMetrics[static_cast<std::size_t>(i)] = it->second.metrics[step];
      }
      if (!robotsApart(waiting, k)) return out;
      poses.push_back(objectPath[k]);
      out.configurations.push_back(std::move(waiting));
      out.metrics.push_back(std::move(waitingMetrics));
    }
    // Robots were optimised independently (Eq. (13) per robot): check them against each other.
    if (!robotsApart(resolved, k)) return out;
    poses.push_back(objectPath[k]);
    out.configurations.push_back(std::move(resolved));
    out.metrics.push_back(std::move(metrics));
  }
  smoothJointPaths(scene, poses, out.configurations, out.metrics, params.tracking, params.smoothing, params.threads, cancel);
  if (cancel && cancel->load(std::memory_order_relaxed)) {
    out.failure = "cancelled";
    return out;
  }
  out.objectPath = std::move(poses);
  refineCompositePath(scene, out.objectPath, out.configurations, out.metrics, params.tracking, params.refinement, params.threads);
  refineInterpolation(scene, out.objectPath, out.configurations, out.metrics, params.tracking, params.refinement, params.threads);
  if (params.timePath) timeResolution(team, params, out);
  out.ok = true;
  return out;
}

void timeResolution(const model::Team& team, const ResolverParams& params, PathResolution& resolution) {
  trajectory::TeamTimingParams timingParams;
  timingParams.velocityScale = params.velocityScale;
  timingParams.accelerationScale = params.accelerationScale;
  resolution.timing = trajectory::timeTeamPath(team, resolution.configurations, timingParams);
  resolution.times = resolution.timing.times;
}

}  // namespace m3plan::redundancy
