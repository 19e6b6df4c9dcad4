// m3plan-scene: inspect problem files.
//   m3plan-scene check <scene.yaml>            load, validate the start and goal, print a summary
//   m3plan-scene render <scene.yaml> <out.png> top-view picture
//   m3plan-scene solve-start <scene.yaml>      suggest start configurations (YAML) that close the
//                                              chain: each base behind its grasp, arm by IK
//   m3plan-scene plan <scene.yaml> [--png out.png] [--planner P] [--framework F] [--time s]
//                                              plan in process, print a summary, draw the path
//                     [--sampler S] [--metric M] [--sampler-config Y] [--metric-config Y] [--plugin-path D]
//   m3plan-scene plugins [--plugin-path D]       list the sampler and metric plugins that load

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <iostream>

#include "m3plan/collision/scene_collision_checker.hpp"
#include "m3plan/collision/state_check.hpp"
#include "m3plan/kinematics/forward_kinematics.hpp"
#include "m3plan/kinematics/inverse_kinematics.hpp"
#include "m3plan/kinematics/jacobian.hpp"
#include "m3plan/plugin_host/planning_setup.hpp"
#include "m3plan/planning/object_motion_planner.hpp"
#include "m3plan/render/top_view.hpp"
#include "m3plan/world/problem.hpp"

namespace {

using namespace m3plan;

std::shared_ptr<collision::SceneCollisionChecker> makeChecker(const world::Problem& p) {
  auto world = std::make_shared<const collision::CollisionWorld>(p.environment);
  return std::make_shared<collision::SceneCollisionChecker>(world, p.team, p.object);
}

int checkScene(const std::string& path) {
  const auto problem = world::loadProblem(path);
  const auto checker = makeChecker(problem);
  collision::validateProblem(problem, *checker);
  std::cout << problem.name << ": " << problem.team->size() << " robots, " << problem.environment->occupiedLeafCount()
            << " occupied voxels at " << problem.environment->resolution() << " m; start and goal valid\n";
  return 0;
}

int renderScene(const std::string& path, const std::string& out) {
  const auto problem = world::loadProblem(path);
  render::renderTopView(problem).writePng(out);
  std::cout << "wrote " << out << '\n';
  return 0;
}

// Places each base behind its grasp along the approach direction (the tip's z axis projected on
// the ground), facing it, at the shoulder-to-grasp distance in [0.35, 1.0] m whose IK solution is
// collision-free and has the highest arm manipulability.
int solveStart(const std::string& path) {
  const auto problem = world::loadProblem(path);
  const auto checker = makeChecker(problem);
  const auto& team = *problem.team;
  std::vector<JointVector> solved;
  kinematics::IkParams ik;
  ik.tolerance = 1e-9;
  ik.maxAttempts = 200;
  for (int i = 0; i < team.size(); ++i) {
    const auto& robot = *team.members[static_cast<std::size_t>(i)].robot;
    const Pose grasp = team.graspInWorld(i, problem.startObjectPose);
    Eigen::Vector2d approach = grasp.linear().col(2).head<2>();
    if (approach.norm() < 1e-6) approach = Eigen::Vector2d::UnitX();
    approach.normalize();
    const double yaw = std::atan2(approach.y(), approach.x());
    const double mount = robot.armJoints().front().origin.translation().x();
    kinematics::KinematicsWorkspace ws(robot);
    double bestScore = -1.0;
    JointVector best;
    for (double standoff = 0.35; standoff <= 1.0 + 1e-9; standoff += 0.05) {
      const Eigen::Vector2d base = grasp.translation().head<2>() - approach * (standoff + mount);
      const auto r = kinematics::solveIk(robot, grasp, robot.neutralConfiguration(base.x(), base.y(), yaw),
                                         kinematics::IkMode::BaseFixed, ik, ws);
      if (r.status != kinematics::IkStatus::Solved) continue;
      kinematics::computeLinkPoses(robot, r.q, ws);
      if (checker->robotEnvironmentContact(i, ws.linkPoses) || checker->selfContact(i, ws.linkPoses) ||
          checker->robotObjectContact(i, ws.linkPoses, problem.startObjectPose)) {
        continue;
      }
      const double score = kinematics::manipulability(robot, r.q, ws);
      if (score > bestScore) {
        bestScore = score;
        best = r.q;
      }
    }
    if (bestScore < 0) {
      std::cerr << "robot '" << team.members[static_cast<std::size_t>(i)].name
                << "': no collision-free IK solution behind its grasp\n";
      return 1;
    }
    solved.push_back(best);
  }
  collision::TeamWorkspace tws(team);
  const auto report = collision::checkCompositeState(*checker, problem.startObjectPose, solved, 1e-6,
                                                     &problem.objectBounds, tws);
  for (int i = 0; i < team.size(); ++i) {
    std::cout << "    start: [";
    const auto& q = solved[static_cast<std::size_t>(i)];
    for (int k = 0; k < q.size(); ++k) std::printf("%s%.6f", k ? ", " : "", q[k]);
    std::cout << "]   # " << team.members[static_cast<std::size_t>(i)].name << '\n';
  }
  std::cout << (report.valid() ? "# valid start\n" : "# INVALID: " + report.summary() + "\n");
  return report.valid() ? 0 : 1;
}

/// The plugin directories after the built-ins: --plugin-path, then M3PLAN_PLUGIN_PATH.
plugin_host::PluginRegistry loadPlugins(const std::vector<std::string>& extra) {
  return plugin_host::loadPlugins({extra.begin(), extra.end()}, std::cerr);
}

int listPlugins(const std::vector<std::string>& extra) {
  const auto registry = loadPlugins(extra);
  std::printf("%-8s %-30s %-8s %s\n", "kind", "name", "version", "file (build id)");
  for (const auto& p : registry.plugins()) {
    std::printf("%-8s %-30s %-8s %s (%s)\n", plugin_host::toString(p.kind), p.name.c_str(), p.version.c_str(),
                p.file.c_str(), p.buildId.c_str());
  }
  for (const auto& r : registry.rejections()) std::printf("rejected %s: %s\n", r.file.c_str(), r.reason.c_str());
  return registry.rejections().empty() ? 0 : 4;
}

struct PlanOptions {
  std::string png;
  std::string planner = "RRTConnect";
  std::string framework = "schf";
  std::string sampler;
  std::string samplerConfig;
  std::string metric = plugin_host::kDefaultMetric;
  std::string metricConfig;
  std::vector<std::string> pluginDirs;
  double time = 30.0;
  std::uint64_t seed = 1;
  int threads = 0;
};

int planScene(const std::string& path, const PlanOptions& o) {
  auto problem = std::make_shared<const world::Problem>(world::loadProblem(path));
  const auto registry = loadPlugins(o.pluginDirs);
  const planning::ObjectMotionPlanner planner(
      plugin_host::createPlanningScene(registry, problem, {o.metric, o.metricConfig}),
      registry.createSampler(o.sampler.empty() ? plugin_host::frameworkSampler(o.framework) : o.sampler,
                             o.samplerConfig));
  planning::PlanParams params;
  params.planner = o.planner;
  params.timeLimit = o.time;
  params.seed = o.seed;
  params.threads = o.threads;
  const auto r = planner.plan(params);
  const auto& t = r.timing;
  std::printf("scene %s: %d robots, sampler %s, metric %s, planner %s, %d threads\n", problem->name.c_str(),
              problem->team->size(), r.framework.c_str(), o.metric.c_str(), r.planner.c_str(), r.threads);
  std::printf("status %s: %s\n", planning::toString(r.status), r.message.c_str());
  std::printf("time %.3f s (guide %.3f, centralized %.3f, simplification %.3f, decentralized %.3f, validation %.3f; "
              "CPU-seconds over all threads)\n",
              t.totalSeconds, t.guideSeconds, t.centralizedSeconds, t.simplificationSeconds, t.decentralizedSeconds,
              t.validationSeconds);
  std::printf("work: %ld validity checks, %ld edges, %ld ASR samples, %ld IK calls, %d object paths, %d guide paths\n",
              t.validityChecks, t.motionChecks, t.asrSamples, t.ikCalls, t.objectPathsFound, t.guidePathsFound);
  if (r.solved()) {
    const auto& v = r.validation;
    std::printf("path: %zu waypoints, %.2f m and %.2f rad of object motion, %.1f s to execute, min f_RC %.3f\n",
                r.objectPath.size(), r.pathLength, r.pathRotation, r.times.back(), r.minMetric);
    std::printf("validation: %s; closed-chain residual %.2e m / %.2e rad, min base clearance %.3f m, max joint step "
                "%.3f rad, max base step %.3f m, %d limit violations, %d collisions\n",
                v.valid ? "passed" : v.firstFailure.c_str(), v.maxPositionResidual, v.maxOrientationResidual,
                v.minBaseClearance, v.maxJointStep, v.maxBaseStep, v.limitViolations, v.collisions);
  }
  if (!o.png.empty()) {
    std::vector<render::TeamSnapshot> snapshots;
    for (std::size_t k = 0; k < r.objectPath.size(); ++k) {
      render::TeamSnapshot snap{r.objectPath[k], {}};
      for (const auto& traj : r.trajectories) snap.configurations.push_back(traj.positions[k]);
      snapshots.push_back(std::move(snap));
    }
    render::renderTopView(*problem, snapshots).writePng(o.png);
    std::printf("picture: %s\n", o.png.c_str());
  }
  return r.solved() ? 0 : 3;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"m3plan-scene: check, render and complete problem files"};
  app.require_subcommand(1);
  std::string scene, out;
  auto* checkCmd = app.add_subcommand("check", "load and validate a problem file");
  checkCmd->add_option("scene", scene, "problem YAML")->required();
  auto* renderCmd = app.add_subcommand("render", "write a top-view PNG");
  renderCmd->add_option("scene", scene, "problem YAML")->required();
  renderCmd->add_option("out", out, "PNG file")->required();
  auto* solveCmd = app.add_subcommand("solve-start", "print start configurations that close the chain");
  solveCmd->add_option("scene", scene, "problem YAML")->required();
  PlanOptions planOptions;
  auto* planCmd = app.add_subcommand("plan", "plan the scene in process and report");
  planCmd->add_option("scene", scene, "problem YAML")->required();
  planCmd->add_option("--png", planOptions.png, "write a top view with the planned path");
  planCmd->add_option("--planner", planOptions.planner, "OMPL planner name");
  planCmd->add_option("--framework", planOptions.framework, "schf, decoupled or centralized");
  planCmd->add_option("--sampler", planOptions.sampler, "sampler (fCC) plugin (default: the framework's)");
  planCmd->add_option("--sampler-config", planOptions.samplerConfig, "sampler parameters, YAML/JSON text");
  planCmd->add_option("--metric", planOptions.metric, "metric (fRC) plugin");
  planCmd->add_option("--metric-config", planOptions.metricConfig, "metric parameters, YAML/JSON text");
  planCmd->add_option("--plugin-path", planOptions.pluginDirs, "extra plugin directory (repeatable)");
  std::vector<std::string> listDirs;
  auto* pluginsCmd = app.add_subcommand("plugins", "list the plugins that load (and those refused)");
  pluginsCmd->add_option("--plugin-path", listDirs, "extra plugin directory (repeatable)");
  planCmd->add_option("--time", planOptions.time, "time limit [s]");
  planCmd->add_option("--seed", planOptions.seed, "seed");
  planCmd->add_option("--threads", planOptions.threads, "racing planner instances (0 = all cores)");
  CLI11_PARSE(app, argc, argv);
  try {
    if (*checkCmd) return checkScene(scene);
    if (*renderCmd) return renderScene(scene, out);
    if (*solveCmd) return solveStart(scene);
    if (*planCmd) return planScene(scene, planOptions);
    if (*pluginsCmd) return listPlugins(listDirs);
  } catch (const std::exception& e) {
    std::cerr << "m3plan-scene: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
