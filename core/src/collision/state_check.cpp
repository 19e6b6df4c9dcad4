#include "m3plan/collision/state_check.hpp"

#include <cstdio>

#include "m3plan/kinematics/forward_kinematics.hpp"
#include "m3plan/world/world_error.hpp"

namespace m3plan::collision {
namespace {

std::string robotLabel(const model::Team& team, int i) {
  const auto& m = team.members[static_cast<std::size_t>(i)];
  return "robot '" + m.name + "' (" + m.robot->name() + ")";
}

std::string linkName(const model::Team& team, int robot, int link) {
  return team.members[static_cast<std::size_t>(robot)].robot->links()[static_cast<std::size_t>(link)].name;
}

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

}  // namespace

const char* toString(StateFault fault) {
  switch (fault) {
    case StateFault::BadConfiguration: return "bad_configuration";
    case StateFault::JointLimits: return "joint_limits";
    case StateFault::ClosedChain: return "closed_chain";
    case StateFault::ObjectOutOfBounds: return "object_out_of_bounds";
    case StateFault::BaseOutOfWorkspace: return "base_out_of_workspace";
    case StateFault::ObjectCollision: return "object_collision";
    case StateFault::EnvironmentCollision: return "environment_collision";
    case StateFault::SelfCollision: return "self_collision";
    case StateFault::RobotRobotCollision: return "robot_robot_collision";
    case StateFault::RobotObjectCollision: return "robot_object_collision";
  }
  return "unknown";
}

std::string StateReport::summary() const {
  std::string out;
  for (const auto& issue : issues) out += (out.empty() ? "" : "; ") + issue.message;
  return out;
}

TeamWorkspace::TeamWorkspace(const model::Team& team) {
  robots.reserve(team.members.size());
  for (const auto& m : team.members) robots.emplace_back(*m.robot);
}

std::optional<std::pair<int, int>> firstRobotPairContact(const SceneCollisionChecker& checker,
                                                         const std::vector<JointVector>& configurations,
                                                         TeamWorkspace& ws) {
  const auto& team = checker.team();
  const int n = team.size();
  if (n < 2) return std::nullopt;
  for (int i = 0; i < n; ++i) {
    kinematics::computeLinkPoses(*team.members[static_cast<std::size_t>(i)].robot,
                                 configurations[static_cast<std::size_t>(i)], ws.robots[static_cast<std::size_t>(i)]);
  }
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      if (checker.robotRobotContact(i, ws.robots[static_cast<std::size_t>(i)].linkPoses, j,
                                    ws.robots[static_cast<std::size_t>(j)].linkPoses)) {
        return std::pair{i, j};
      }
    }
  }
  return std::nullopt;
}

StateReport checkCompositeState(const SceneCollisionChecker& checker, const Pose& objectPose,
                                const std::vector<JointVector>& configurations, double tolerance,
                                const world::PoseBounds* bounds, TeamWorkspace& ws) {
  StateReport report;
  const auto& team = checker.team();
  const int n = team.size();
  auto add = [&](StateFault f, int robot, std::string message, int other = -1) {
    report.issues.push_back({f, robot, other, std::move(message)});
  };

  if (!isFinite(objectPose)) {
    add(StateFault::BadConfiguration, -1, "the object pose is not finite");
    return report;
  }
  if (auto out = bounds ? bounds->outside(toMinimalPose(objectPose)) : std::string(); !out.empty()) {
    add(StateFault::ObjectOutOfBounds, -1, "the object pose is outside the problem's bounds (" + out + ")");
  }
  if (checker.objectCollides(objectPose)) add(StateFault::ObjectCollision, -1, "the object collides with the environment");
  if (static_cast<int>(configurations.size()) != n) {
    add(StateFault::BadConfiguration, -1,
        "expected " + std::to_string(n) + " robot configurations, got " + std::to_string(configurations.size()));
    return report;
  }

  std::vector<bool> usable(static_cast<std::size_t>(n), false);
  const auto& workspace = checker.world().environment().workspace();
  for (int i = 0; i < n; ++i) {
    const auto& robot = *team.members[static_cast<std::size_t>(i)].robot;
    const JointVector& q = configurations[static_cast<std::size_t>(i)];
    if (q.size() != robot.dof() || !q.allFinite()) {
      add(StateFault::BadConfiguration, i,
          robotLabel(team, i) + ": configuration needs " + std::to_string(robot.dof()) + " finite values");
      continue;
    }
    usable[static_cast<std::size_t>(i)] = true;
    for (int k = 0; k < robot.armDof(); ++k) {
      const auto& j = robot.armJoints()[static_cast<std::size_t>(k)];
      const double v = q[kBaseDof + k];
      if (!j.continuous && (v < j.lower - 1e-9 || v > j.upper + 1e-9)) {
        add(StateFault::JointLimits, i,
            robotLabel(team, i) + ": joint '" + j.name + "' = " + number(v) + " rad is outside [" + number(j.lower) +
                ", " + number(j.upper) + "]");
      }
    }
    if (q[0] < workspace.min().x() || q[0] > workspace.max().x() || q[1] < workspace.min().y() ||
        q[1] > workspace.max().y()) {
      add(StateFault::BaseOutOfWorkspace, i,
          robotLabel(team, i) + ": base at (" + number(q[0]) + ", " + number(q[1]) + ") is outside the workspace");
    }
    auto& kws = ws.robots[static_cast<std::size_t>(i)];
    kinematics::computeLinkPoses(robot, q, kws);
    const Vector6 e = poseError(team.graspInWorld(i, objectPose), kws.tip);
    const double ep = e.head<3>().norm(), eo = e.tail<3>().norm();
    report.maxPositionResidual = std::max(report.maxPositionResidual, ep);
    report.maxOrientationResidual = std::max(report.maxOrientationResidual, eo);
    if (ep > tolerance || eo > tolerance) {
      add(StateFault::ClosedChain, i,
          robotLabel(team, i) + ": closed chain broken: the tip is " + number(ep) + " m and " + number(eo) +
              " rad from its grasp on the object (tolerance " + number(tolerance) + ")");
    }
    if (const auto c = checker.robotEnvironmentContact(i, kws.linkPoses)) {
      add(StateFault::EnvironmentCollision, i,
          robotLabel(team, i) + ": link '" + linkName(team, i, c->linkA) + "' collides with the environment");
    }
    if (const auto c = checker.selfContact(i, kws.linkPoses)) {
      add(StateFault::SelfCollision, i,
          robotLabel(team, i) + ": links '" + linkName(team, i, c->linkA) + "' and '" + linkName(team, i, c->linkB) +
              "' collide");
    }
    if (const auto c = checker.robotObjectContact(i, kws.linkPoses, objectPose)) {
      add(StateFault::RobotObjectCollision, i,
          robotLabel(team, i) + ": link '" + linkName(team, i, c->linkA) + "' collides with the object");
    }
  }
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      if (!usable[static_cast<std::size_t>(i)] || !usable[static_cast<std::size_t>(j)]) continue;
      if (const auto c = checker.robotRobotContact(i, ws.robots[static_cast<std::size_t>(i)].linkPoses, j,
                                                   ws.robots[static_cast<std::size_t>(j)].linkPoses)) {
        add(StateFault::RobotRobotCollision, i,
            robotLabel(team, i) + " and " + robotLabel(team, j) + " collide (links '" + linkName(team, i, c->linkA) +
                "' and '" + linkName(team, j, c->linkB) + "')",
            j);
      }
    }
  }
  return report;
}

void validateProblem(const world::Problem& problem, const SceneCollisionChecker& checker, double tolerance) {
  TeamWorkspace ws(*problem.team);
  const auto start = checkCompositeState(checker, problem.startObjectPose, problem.startConfigurations, tolerance,
                                         &problem.objectBounds, ws);
  const std::string source = problem.sourcePath.string();
  if (!start.valid()) throw world::WorldError(source + ": invalid start: " + start.summary());
  if (checker.objectCollides(problem.goalObjectPose)) {
    throw world::WorldError(source + ": invalid goal: the object collides with the environment");
  }
}

}  // namespace m3plan::collision
