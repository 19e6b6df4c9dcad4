#include "m3plan/redundancy/redundancy_resolver.hpp"

#include <nlopt.hpp>

#include <chrono>
#include <cmath>

#include "m3plan/kinematics/forward_kinematics.hpp"
#include "m3plan/planning/base_candidate.hpp"
#include "m3plan/redundancy/nominal_formation.hpp"

namespace m3plan::redundancy {

std::string ResolverParams::validate() const {
  if (maxEvaluations < 0) return "resolver.max_evaluations must be ≥ 0";
  if (!(timeBudget >= 0.0)) return "resolver.time_budget must be ≥ 0";
  if (!(initialStep > 0.0)) return "resolver.initial_step must be > 0";
  if (!(velocityScale > 0.0)) return "resolver.velocity_scale must be > 0";
  return tracking.validate();
}

namespace {

/// The robot's place in the team's formation (from the problem's start).
Eigen::Vector3d nominalOffset(const planning::PlanningScene& scene, int robot) {
  const auto& p = *scene.problem;
  return NominalFormation::offsetOf(*p.team, robot, p.startObjectPose, p.startConfigurations[static_cast<std::size_t>(robot)]);
}

struct Objective {
  const planning::PlanningScene& scene;
  int robot;
  const JointVector& previous;
  const Pose& grasp;
  const Pose& objectPose;
  const ResolverParams& params;
  collision::TeamWorkspace& ws;
  double bestValue;
  JointVector best;
  MetricValue bestMetric;
  int evaluations = 0;

  /// f_RC,i of the base (x, y, yaw) with the arm from warm-started IK; −1 when infeasible.
  double operator()(const double* base) {
    ++evaluations;
    const auto& model = *scene.problem->team->members[static_cast<std::size_t>(robot)].robot;
    auto& kws = ws.robots[static_cast<std::size_t>(robot)];
    JointVector seed = best;
    seed.head<3>() = Eigen::Vector3d(base[0], base[1], base[2]);
    const auto ik = kinematics::solveIk(model, grasp, seed, kinematics::IkMode::BaseFixed, params.tracking.ik, kws);
    if (ik.status != kinematics::IkStatus::Solved || !withinStepLimits(previous, ik.q, params.tracking)) return -1.0;
    // The metric first (cheap): collision matters only for a configuration that would win.
    kinematics::computeFrames(model, ik.q, kws);
    const MetricValue m = planning::safeMetric(scene, robot, ik.q, objectPose, kws);
    if (!m.ok) return -1.0;
    if (m.value > bestValue) {
      if (!robotFree(scene, robot, ik.q, objectPose, ws)) return -1.0;
      bestValue = m.value;
      best = ik.q;
      bestMetric = m;
    }
    return m.value;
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
                                        const ResolverParams& params, collision::TeamWorkspace& ws) {
  ResolvedConfiguration out;
  const auto& team = *scene.problem->team;
  const Pose grasp = team.graspInWorld(robot, objectPose);
  const TrackResult tracked = trackGrasp(scene, robot, previous, team.graspInWorld(robot, previousObjectPose), grasp,
                                         objectPose, nominalOffset(scene, robot), params.tracking, ws);
  if (!tracked.ok) {
    out.reason = tracked.reason;
    return out;
  }
  const auto& model = *team.members[static_cast<std::size_t>(robot)].robot;
  auto& kws = ws.robots[static_cast<std::size_t>(robot)];
  kinematics::computeFrames(model, tracked.q, kws);
  Objective objective{scene, robot, previous, grasp, objectPose, params, ws, -1.0, tracked.q, {}, 0};
  objective.bestMetric = planning::safeMetric(scene, robot, tracked.q, objectPose, kws);
  objective.bestValue = objective.bestMetric.ok ? objective.bestMetric.value : -1.0;

  // Optimise only when tracking lost ground: if the tracked configuration scores at least what
  // the robot had at the previous waypoint, the optimum has not moved away (paper, Sec. III-C:
  // a configuration is improved when its metric becomes small).
  bool degraded = true;
  if (params.optimizeOnlyWhenDegraded && objective.bestMetric.ok) {
    kinematics::computeFrames(model, previous, kws);
    const MetricValue before = planning::safeMetric(scene, robot, previous, previousObjectPose, kws);
    degraded = !before.ok || objective.bestValue < before.value;
  }
  if (params.maxEvaluations > 0 && degraded) {
    // Box: the base may move at most one step from where it was at the previous waypoint.
    const double s = params.tracking.maxBaseStep, r = params.tracking.maxJointStep;
    nlopt::opt opt(nlopt::LN_NELDERMEAD, 3);
    opt.set_lower_bounds({previous[0] - s, previous[1] - s, previous[2] - r});
    opt.set_upper_bounds({previous[0] + s, previous[1] + s, previous[2] + r});
    opt.set_max_objective(callObjective, &objective);
    opt.set_maxeval(params.maxEvaluations);
    if (params.timeBudget > 0.0) opt.set_maxtime(params.timeBudget);
    opt.set_initial_step({params.initialStep, params.initialStep, params.initialStep});
    opt.set_xtol_abs(1e-4);
    std::vector<double> x{tracked.q[0], tracked.q[1], tracked.q[2]};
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

PathResolution resolvePath(const planning::PlanningScene& scene, const std::vector<Pose>& objectPath,
                           const std::vector<JointVector>& start, const ResolverParams& params,
                           const std::atomic<bool>* cancel) {
  PathResolution out;
  const auto& team = *scene.problem->team;
  const int n = team.size();
  collision::TeamWorkspace ws(team);
  if (objectPath.empty()) {
    out.failure = "empty object path";
    return out;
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

  for (std::size_t k = 1; k < objectPath.size(); ++k) {
    if (cancel && cancel->load(std::memory_order_relaxed)) {
      out.failure = "cancelled";
      return out;
    }
    const auto& previous = out.configurations.back();
    std::vector<JointVector> resolved(static_cast<std::size_t>(n));
    std::vector<MetricValue> metrics(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
      const auto r = resolveRedundancy(scene, i, previous[static_cast<std::size_t>(i)], objectPath[k - 1], objectPath[k],
                                       params, ws);
      out.evaluations += r.evaluations;
      if (!r.ok) {
        out.failure = "robot '" + team.members[static_cast<std::size_t>(i)].name + "' cannot follow the object at waypoint " +
                      std::to_string(k) + " of " + std::to_string(objectPath.size() - 1) + ": " + r.reason;
        return out;
      }
      resolved[static_cast<std::size_t>(i)] = r.q;
      metrics[static_cast<std::size_t>(i)] = r.metric;
    }
    // Robots were optimised independently (Eq. (13) per robot): check them against each other.
    if (const auto pair = collision::firstRobotPairContact(*scene.checker, resolved, ws)) {
      out.failure = "robots '" + team.members[static_cast<std::size_t>(pair->first)].name + "' and '" +
                    team.members[static_cast<std::size_t>(pair->second)].name + "' collide at waypoint " + std::to_string(k);
      return out;
    }
    out.configurations.push_back(std::move(resolved));
    out.metrics.push_back(std::move(metrics));
  }
  out.times = timeParameterize(team, out.configurations, params.velocityScale);
  out.ok = true;
  return out;
}

}  // namespace m3plan::redundancy
