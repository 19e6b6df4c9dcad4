#include "offline_commands.hpp"

#include <cmath>
#include <algorithm>
#include <cstdio>
#include <limits>
#include <numbers>
#include <string>
#include <random>
#include <iostream>

#include "m3plan/collision/scene_collision_checker.hpp"
#include "m3plan/collision/state_check.hpp"
#include "m3plan/kinematics/forward_kinematics.hpp"
#include "m3plan/kinematics/inverse_kinematics.hpp"
#include "m3plan/kinematics/jacobian.hpp"
#include "m3plan/planning/base_candidate.hpp"
#include "m3plan/planning/ground_reachability.hpp"
#include "m3plan/planning/object_motion_planner.hpp"
#include "m3plan/planning/path_validation.hpp"
#include "m3plan/redundancy/grasp_tracking.hpp"
#include "m3plan/redundancy/metric_factors.hpp"
#include "m3plan/plugin_host/planning_setup.hpp"
#include "m3plan/render/top_view.hpp"
#include "m3plan/world/problem.hpp"
#include "m3plan/world/world_error.hpp"
#include "message_conversion.hpp"
#include "plan_report.hpp"

namespace m3plan::cli {
namespace {

std::shared_ptr<collision::SceneCollisionChecker> makeChecker(const world::Problem& p) {
  auto world = std::make_shared<const collision::CollisionWorld>(p.environment);
  return std::make_shared<collision::SceneCollisionChecker>(world, p.team, p.object);
}

/// How far robot `model` at `q` is from its nearest joint limit [rad] (continuous joints have
/// none), and which joint that is.
struct LimitMargin {
  double margin = std::numeric_limits<double>::infinity();
  std::string joint;
};

LimitMargin jointLimitMargin(const model::RobotModel& model, const JointVector& q) {
  LimitMargin out;
  for (int j = 0; j < model.armDof(); ++j) {
    const auto& joint = model.armJoints()[static_cast<std::size_t>(j)];
    if (joint.continuous) continue;
    const double v = q[kBaseDof + j];
    if (const double m = std::min(v - joint.lower, joint.upper - v); m < out.margin) {
      out.margin = m;
      out.joint = joint.name;
    }
  }
  return out;
}

/// A six-joint arm's start joint closer than this to its limit pins the arm: `check` says so [rad].
constexpr double kTightLimitMargin = 0.1;
/// A goal whose best f_RC,i beats the threshold by less than this is thin: `check` says so.
constexpr double kThinGoalMargin = 0.05;

}  // namespace

int checkScene(const std::string& path, const std::vector<std::string>& pluginDirectories) {
  auto problem = std::make_shared<const world::Problem>(world::loadProblem(path));
  const auto registry = plugin_host::loadPlugins({pluginDirectories.begin(), pluginDirectories.end()}, std::cerr);
  const auto scene = plugin_host::createPlanningScene(registry, problem);
  try {
    collision::validateProblem(*problem, *scene.checker);
  } catch (const world::WorldError& e) {
    // A start or goal in collision: the file is read, the problem cannot be planned — what a
    // plan returns as INVALID_START / INVALID_GOAL (exit 3), not an error in the file.
    std::cout << e.what() << '\n';
    return 3;
  }
  std::cout << problem->name << ": " << problem->team->size() << " robots, " << problem->environment->occupiedLeafCount()
            << " occupied voxels at " << problem->environment->resolution() << " m; start and goal valid\n";
  // Alg. 2 at the goal with SCHF's fCC, and the best f_RC the centralized fCC finds.
  const auto schf = registry.createSampler(plugin_host::kDefaultSampler);
  const auto best = registry.createSampler("centralized");
  const auto& team = *problem->team;
  collision::TeamWorkspace ws(team);
  bool plannable = true;
  for (int i = 0; i < team.size(); ++i) {
    const auto& member = team.members[static_cast<std::size_t>(i)];
    const auto query = [&](const Pose& object) {
      return planning::AsrQuery{i, team.graspInWorld(i, object), object, 7, {}, redundancy::TrackingParams{}.minBaseClearance};
    };
    const auto atGoal = schf->sample(scene, query(problem->goalObjectPose), ws);
    const auto bestStart = best->sample(scene, query(problem->startObjectPose), ws);
    const auto bestGoal = best->sample(scene, query(problem->goalObjectPose), ws);
    plannable = plannable && atGoal.nonEmpty;
    // The start as given: its own f_RC,i (strict_threshold needs it above the threshold).
    const JointVector& q = problem->startConfigurations[static_cast<std::size_t>(i)];
    kinematics::computeFrames(*member.robot, q, ws.robots[static_cast<std::size_t>(i)]);
    const auto atStart = planning::safeMetric(scene, i, q, problem->startObjectPose, ws.robots[static_cast<std::size_t>(i)]);
    // The argmax search keeps only configurations above thres: none found is said, not printed as 0.
    const auto bestText = [](const planning::AsrResult& r) {
      char text[32];
      std::snprintf(text, sizeof text, "%.3f", r.metric.value);
      return r.nonEmpty ? std::string(text) : std::string("none above the threshold");
    };
    std::printf("  %-6s (%s): goal ASR at threshold %.2f %s; f_RC at the start %.3f%s; best f_RC start %s, goal %s\n",
                member.name.c_str(), member.robot->name().c_str(), schf->threshold(),
                atGoal.nonEmpty ? "non-empty" : ("EMPTY (" + atGoal.reason + ")").c_str(), atStart.ok ? atStart.value : 0.0,
                atStart.ok && atStart.value > schf->threshold() ? "" : " (not above the threshold: --strict-threshold refuses it)",
                bestText(bestStart).c_str(), bestText(bestGoal).c_str());
    // A goal this robot beats thres at by a hair has a small ASR: the planner's goal search
    // (random samples, a few seeds) may miss it, and the edges into it rarely pass.
    if (atGoal.nonEmpty && bestGoal.nonEmpty && bestGoal.metric.value < schf->threshold() + kThinGoalMargin) {
      std::printf("         warning: its best f_RC at the goal beats the threshold by %.3f only: plans may end InvalidGoal or time out; a lower threshold or a goal with more room for its base helps\n",
                  bestGoal.metric.value - schf->threshold());
    }
    // A joint of a six-joint arm at its limit at the start pins the arm: tracking cannot move
    // that joint on, and the arm cannot change to an IK branch with room while it holds the
    // object. A redundant arm moves off the limit along its self-motion (docs/problem-files.md).
    const auto limit = jointLimitMargin(*member.robot, q);
    if (member.robot->armDof() <= 6 && limit.margin < kTightLimitMargin) {
      std::printf("         warning: joint '%s' starts %.3f rad from its limit; `m3plan solve-start --keep-bases` proposes an arm with room\n",
                  limit.joint.c_str(), limit.margin);
    }
  }
  if (const auto why = planning::groundReachabilityRefusal(scene, planning::PlanParams{}.closedChainTolerance); !why.empty()) {
    std::cout << "the goal is unreachable: " << why << '\n';
    return 3;
  }
  if (!plannable) std::cout << "the goal cannot be planned to at this threshold\n";
  return plannable ? 0 : 3;
}

int renderScene(const std::string& path, const std::string& out) {
  const auto problem = world::loadProblem(path);
  render::drawTopView(problem, {}, out);
  std::cout << "wrote " << out << '\n';
  return 0;
}

// Places each base around its grasp — behind it along the approach direction (the tip's z axis
// projected on the ground) ± 0.4 rad, facing it ± 0.4 rad, 0.35–1.0 m from the shoulder — and
// solves the arm from the neutral and a few random seeds; of the collision-free solutions whose
// base keeps the default clearance it keeps the best μ · B · L: the metric's dexterity and base
// clearance factors (F is 1 at the start by definition: the start is the formation) and L, how far
// the arm is from its joint limits (1 beyond 0.3 rad). A start near a limit or a singularity
// leaves no room to move, and then no goal configuration beats the threshold. With keepBases each
// base stays where the problem puts it and only the arm is solved, from more random seeds.
int solveStart(const std::string& path, bool keepBases) {
  // A draft: the robots' starts may be missing (a new scene) or of another size (a robot swapped).
  const auto problem = world::loadProblem(path, {.startsOptional = true});
  const auto& team = *problem.team;
  const auto baseGiven = [&](int i) {
    return std::find(problem.givenBases.begin(), problem.givenBases.end(), i) != problem.givenBases.end();
  };
  for (const int i : problem.unsetStarts) {
    const auto& member = team.members[static_cast<std::size_t>(i)];
    if (baseGiven(i)) {
      const JointVector& q = problem.startConfigurations[static_cast<std::size_t>(i)];
      std::printf("# %s: only its base in the file (%.3f, %.3f, %.3f); its arm solved there\n", member.name.c_str(), q[0], q[1],
                  q[2]);
      continue;
    }
    if (keepBases) {
      std::cerr << "robot '" << member.name << "': --keep-bases needs its start (" << member.robot->dof()
                << " values for " << member.robot->name() << ", or its base alone: [x, y, yaw]); without --keep-bases every "
                << "base not given is proposed\n";
      return 1;
    }
    std::printf("# %s: no start of %d values in the file; solved from its grasp\n", member.name.c_str(), member.robot->dof());
  }
  const auto checker = makeChecker(problem);
  const double minClearance = redundancy::TrackingParams{}.minBaseClearance;
  std::vector<JointVector> solved;
  kinematics::IkParams ik;
  ik.tolerance = 1e-9;
  ik.maxAttempts = 1;
  ik.maxIterations = 200;
  std::mt19937_64 rng(1);
  // Link poses of the robots placed so far: a base is not proposed on top of another robot.
  std::vector<std::vector<Pose>> placedLinks;
  for (int i = 0; i < team.size(); ++i) {
    const auto& robot = *team.members[static_cast<std::size_t>(i)].robot;
    const Pose grasp = team.graspInWorld(i, problem.startObjectPose);
    Eigen::Vector2d approach = grasp.linear().col(2).head<2>();
    if (approach.norm() < 0.3) {
      // A grasp from above (or below) points nowhere on the ground: the base stands outward of
      // the object's centre, behind the grasp as seen from it.
      approach = problem.startObjectPose.translation().head<2>() - grasp.translation().head<2>();
      if (approach.norm() < 1e-6) approach = Eigen::Vector2d::UnitX();
    }
    approach.normalize();
    const double behind = std::atan2(approach.y(), approach.x());
    const double mount = robot.armJoints().front().origin.translation().x();
    const double muMax = redundancy::estimateMaxManipulability(robot, 5000);
    kinematics::KinematicsWorkspace ws(robot);
    std::vector<JointVector> seeds{robot.neutralConfiguration()};
    for (int k = 0; k < (keepBases || baseGiven(i) ? 32 : 4); ++k) {
      JointVector q = robot.neutralConfiguration();
      robot.randomizeArm(q, rng);
      seeds.push_back(q);
    }
    double bestScore = -1.0, bestMu = 0.0, bestB = 0.0, bestMargin = 0.0;
    JointVector best;
    std::vector<Pose> bestLinks;
    // Why no candidate was kept, counted: what the failure message says.
    int solutions = 0, inCollision = 0, onAnotherRobot = 0;
    // Scores a collision-free configuration q (base clearance `clearance`); `preference` > 1
    // lets it win against candidates that score up to that factor more.
    const auto consider = [&](const JointVector& q, double clearance, double preference) {
      ++solutions;
      kinematics::computeLinkPoses(robot, q, ws);
      if (checker->robotEnvironmentContact(i, ws.linkPoses) || checker->selfContact(i, ws.linkPoses) ||
          checker->robotObjectContact(i, ws.linkPoses, problem.startObjectPose)) {
        ++inCollision;
        return;
      }
      for (int j = 0; j < i; ++j) {
        if (checker->robotRobotContact(i, ws.linkPoses, j, placedLinks[static_cast<std::size_t>(j)])) {
          ++onAnotherRobot;
          return;
        }
      }
      const double margin = std::min(1e9, jointLimitMargin(robot, q).margin);
      const double mu = std::clamp(kinematics::manipulability(robot, q, ws) / muMax, 0.0, 1.0);
      const double b = std::clamp(clearance / 0.5, 0.0, 1.0);
      const double score = mu * b * std::clamp(margin / 0.3, 0.0, 1.0);
      if (score * preference > bestScore) {
        bestScore = score * preference;
        best = q;
        bestMu = mu;
        bestB = b;
        bestMargin = margin;
        bestLinks = ws.linkPoses;
      }
    };
    int basesTried = 0, basesTooClose = 0;
    const auto tryBase = [&](const Eigen::Vector3d& base) {
      ++basesTried;
      const double clearance = checker->baseClearance(i, base.x(), base.y(), base.z());
      if (clearance < minClearance) {
        ++basesTooClose;
        return;
      }
      for (const auto& s : seeds) {
        JointVector seed = s;
        seed.head<3>() = base;
        const auto r = kinematics::solveIk(robot, grasp, seed, kinematics::IkMode::BaseFixed, ik, ws);
        if (r.status == kinematics::IkStatus::Solved) consider(r.q, clearance, 1.0);
      }
    };
    const bool keepBase = keepBases || baseGiven(i);
    if (keepBase) {
      // The file's own arm stays unless another scores over 5 % more: a start with room keeps
      // the posture its author chose.
      const JointVector& own = problem.startConfigurations[static_cast<std::size_t>(i)];
      const double clearance = checker->baseClearance(i, own[0], own[1], own[2]);
      if (clearance >= minClearance) {
        kinematics::computeFrames(robot, own, ws);
        if (poseError(grasp, ws.tip).norm() <= 1e-4) consider(own, clearance, 1.05);
      }
      tryBase(own.head<3>());
    } else {
      for (double standoff = 0.35; standoff <= 1.0 + 1e-9; standoff += 0.05) {
        for (const double bearing : {0.0, -0.4, 0.4}) {
          const Eigen::Vector2d direction(std::cos(behind + bearing), std::sin(behind + bearing));
          const Eigen::Vector2d base = grasp.translation().head<2>() - direction * (standoff + mount);
          for (const double turn : {0.0, -0.4, 0.4}) tryBase({base.x(), base.y(), behind + bearing + turn});
        }
      }
    }
    if (bestScore < 0) {
      const std::string& name = team.members[static_cast<std::size_t>(i)].name;
      std::cerr << "robot '" << name << "': ";
      if (keepBase && basesTooClose > 0) {
        const JointVector& own = problem.startConfigurations[static_cast<std::size_t>(i)];
        std::cerr << "its start base is " << checker->baseClearance(i, own[0], own[1], own[2])
                  << " m from the nearest obstacle or the workspace edge (at least " << minClearance << " m needed)\n";
      } else if (basesTooClose == basesTried) {
        std::cerr << "no base place around its grasp keeps " << minClearance << " m from the obstacles (" << basesTried
                  << " tried)\n";
      } else if (solutions == 0) {
        std::cerr << "the grasp is out of the arm's reach " << (keepBase ? "from its start base" : "from every base place tried")
                  << " (no IK solution from " << (basesTried - basesTooClose) * static_cast<int>(seeds.size()) << " seeds)\n";
      } else {
        std::cerr << "no collision-free IK solution " << (keepBase ? "from its start base" : "around its grasp") << ": of "
                  << solutions << " solutions, " << inCollision << " in collision with the environment, itself or the object, "
                  << onAnotherRobot << " with a robot placed before it\n";
      }
      return 1;
    }
    // F is 1 at the start (the start is the formation): f_RC there is μ · B.
    const double startMetric = bestMu * bestB, defaultThreshold = planning::AsrParams{}.threshold;
    char note[160] = "";
    if (!(startMetric > defaultThreshold)) {
      std::snprintf(note, sizeof note, " (f_RC at the start %.2f, not above the default threshold %.1f: --strict-threshold refuses it)",
                    startMetric, defaultThreshold);
    } else if (startMetric <= 0.5) {
      std::snprintf(note, sizeof note, " (f_RC at the start %.2f: little margin above the default threshold %.1f)", startMetric,
                    defaultThreshold);
    }
    std::printf("# %s: dexterity %.2f, base clearance factor %.2f, %.2f rad from the nearest joint limit%s\n",
                team.members[static_cast<std::size_t>(i)].name.c_str(), bestMu, bestB, bestMargin, note);
    best[2] = std::remainder(best[2], 2.0 * std::numbers::pi);  // the base's yaw in [-π, π]
    solved.push_back(best);
    placedLinks.push_back(std::move(bestLinks));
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

int listPlugins(const std::vector<std::string>& extra) {
  const auto registry = plugin_host::loadPlugins({extra.begin(), extra.end()}, std::cerr);
  std::printf("%-8s %-30s %-8s %s\n", "kind", "name", "version", "file (build id)");
  for (const auto& p : registry.plugins()) {
    std::printf("%-8s %-30s %-8s %s (%s)\n", plugin_host::toString(p.kind), p.name.c_str(), p.version.c_str(),
                p.file.c_str(), p.buildId.c_str());
  }
  for (const auto& r : registry.rejections()) std::printf("rejected %s: %s\n", r.file.c_str(), r.reason.c_str());
  return registry.rejections().empty() ? 0 : 4;
}

int listPlanners() {
  for (const auto& name : planning::availablePlanners()) std::cout << name << (name == "RRTConnect" ? " (default)" : "") << '\n';
  return 0;
}

int validatePlan(const std::string& planJson, const std::string& scenePath) {
  v1::PlanObjectPathResponse response;
  readJson(planJson, response);
  if (response.status() != v1::PLAN_STATUS_SOLVED) {
    std::cerr << planJson << ": the plan's status is " << v1::PlanStatus_Name(response.status()) << ", nothing to validate\n";
    return 3;
  }
  auto problem = std::make_shared<const world::Problem>(world::loadProblem(scenePath));
  const auto registry = plugin_host::loadPlugins({}, std::cerr);
  const auto scene = plugin_host::createPlanningScene(registry, problem);
  const auto path = server::readCompositePath(response, *problem);
  planning::PlanParams params;
  const auto v = planning::validateCompositePath(scene, path.objectPath, path.configurations, params.closedChainTolerance,
                                                 params.resolver.tracking);
  for (const auto& c : v.checks) {
    std::printf("  %-14s %s  worst %.3g %s%s%s\n", c.name.c_str(), c.passed ? "passed" : "FAILED", c.worst, c.unit.c_str(),
                c.detail.empty() ? "" : "; first at ", c.detail.c_str());
  }
  // The plan must be one of this scene's problem: from its start (object and robots) to its goal.
  std::string endsFailure;
  if (!path.objectPath.empty()) {
    const auto poseOff = [](const Pose& a, const Pose& b) {
      return std::max((a.translation() - b.translation()).norm(), Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle());
    };
    constexpr double kTolerance = 1e-6;  // [m, rad]: the plan copies them exactly
    char text[200] = "";
    const double offStart = poseOff(path.objectPath.front(), problem->startObjectPose);
    const double offGoal = poseOff(path.objectPath.back(), problem->goalObjectPose);
    if (offStart > kTolerance) {
      std::snprintf(text, sizeof text, "the plan's object starts %.3g m/rad from the scene's start pose", offStart);
    } else if (offGoal > kTolerance) {
      std::snprintf(text, sizeof text, "the plan's object ends %.3g m/rad from the scene's goal pose", offGoal);
    } else {
      for (int i = 0; i < problem->team->size() && !*text; ++i) {
        JointVector d = path.configurations.front()[static_cast<std::size_t>(i)] - problem->startConfigurations[static_cast<std::size_t>(i)];
        d[2] = std::remainder(d[2], 2.0 * std::numbers::pi);
        if (d.cwiseAbs().maxCoeff() > kTolerance) {
          std::snprintf(text, sizeof text, "robot '%s' starts %.3g (m or rad, the largest coordinate) from the scene's start configuration",
                        problem->team->members[static_cast<std::size_t>(i)].name.c_str(), d.cwiseAbs().maxCoeff());
        }
      }
    }
    endsFailure = text;
    std::printf("  %-14s %s%s%s\n", "start_and_goal", endsFailure.empty() ? "passed" : "FAILED", endsFailure.empty() ? "" : ": ",
                endsFailure.c_str());
  }
  const bool valid = v.valid && endsFailure.empty();
  std::printf("%s: %d waypoints, %s\n", planJson.c_str(), v.waypoints,
              valid ? "valid" : ("INVALID: " + (v.valid ? endsFailure : v.firstFailure)).c_str());
  return valid ? 0 : 3;
}

}  // namespace m3plan::cli
