#include "robot_check.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <random>
#include <set>

#include "m3plan/collision/scene_collision_checker.hpp"
#include "m3plan/kinematics/closed_form_ik.hpp"
#include "m3plan/kinematics/forward_kinematics.hpp"
#include "m3plan/model/robot_model.hpp"
#include "m3plan/model/robot_resources.hpp"
#include "m3plan/model/srdf.hpp"
#include "m3plan/world/environment.hpp"
#include "m3plan/world/obstacle_primitive.hpp"

namespace m3plan::cli {
namespace {

using Clock = std::chrono::steady_clock;
double microseconds(Clock::duration d) { return std::chrono::duration<double, std::micro>(d).count(); }

/// Pairs colliding in at least this share of random configurations are reported as "always".
constexpr double kAlwaysShare = 0.95;
/// IK must solve this share of reachable poses for the robot to be usable.
constexpr double kMinimumIkSuccess = 0.9;

struct Percentiles {
  double median = 0.0;
  double p99 = 0.0;
};

Percentiles percentiles(std::vector<double> values) {
  if (values.empty()) return {};
  std::sort(values.begin(), values.end());
  const auto at = [&](double q) { return values[static_cast<std::size_t>(q * static_cast<double>(values.size() - 1))]; };
  return {at(0.5), at(0.99)};
}

const char* shapeKind(const model::CollisionShape& s) {
  switch (s.type) {
    case model::CollisionShape::Type::Box: return "box";
    case model::CollisionShape::Type::Cylinder: return "cylinder";
    case model::CollisionShape::Type::Sphere: return "sphere";
    case model::CollisionShape::Type::Mesh:
      return s.mesh->collision == model::MeshCollision::ConvexHull ? "mesh (convex hull)" : "mesh (triangles)";
  }
  return "?";
}

/// A 6 m room around the robot at the origin: low boxes, a tall block and a shelf at arm height,
/// so the collision query time includes queries close to obstacles.
std::shared_ptr<const world::Environment> probeEnvironment() {
  const auto box = [](double x, double y, double sx, double sy, double zMin, double height) {
    world::ObstaclePrimitive o;
    o.center = {x, y};
    o.size = {sx, sy};
    o.zMin = zMin;
    o.height = height;
    return o;
  };
  return world::buildEnvironment({box(1.1, 0, 0.4, 1.0, 0, 0.4), box(0, 1.2, 0.6, 0.3, 0, 2.0), box(-1.0, 0, 0.5, 1.2, 0.9, 0.1),
                                  box(0.7, -0.9, 0.3, 0.3, 0.5, 0.6)},
                                 0.05, Eigen::AlignedBox3d(Eigen::Vector3d(-3, -3, 0), Eigen::Vector3d(3, 3, 2.5)),
                                 "check-robot room");
}

}  // namespace

int checkRobot(const RobotCheckOptions& options) {
  const auto t0 = Clock::now();
  model::RobotFiles files;
  const auto robot = model::loadRobotModel(options.description, &files);
  const double loadMs = microseconds(Clock::now() - t0) / 1000.0;
  const auto& m = *robot;
  std::size_t meshBytes = 0;
  for (const auto& [ref, content] : files.files) meshBytes += content.size();
  std::printf("%s: loaded in %.1f ms (%zu files besides the description and URDF, %.1f kB)\n", m.name().c_str(), loadMs,
              files.files.size(), static_cast<double>(meshBytes) / 1024.0);

  // Joints and geometry.
  if (m.baseJointNames().size() == 1) {
    std::printf("base: planar joint '%s' drives link '%s'", m.baseJointNames()[0].c_str(), m.baseLinkName().c_str());
  } else {
    std::printf("base: joints x '%s', y '%s', yaw '%s' drive link '%s'", m.baseJointNames()[0].c_str(),
                m.baseJointNames()[1].c_str(), m.baseJointNames()[2].c_str(), m.baseLinkName().c_str());
  }
  std::printf("; footprint %.2f x %.2f m; limits %.2f m/s, %.2f rad/s\n", m.footprintLength(), m.footprintWidth(),
              m.maxLinearVelocity(), m.maxAngularVelocity());
  std::printf("arm: %s -> %s, %d joints\n", m.armRootLinkName().c_str(), m.tipLinkName().c_str(), m.armDof());
  for (const auto& j : m.armJoints()) {
    std::printf("  %-22s axis (%5.2f %5.2f %5.2f)  %s [%7.3f, %7.3f] rad  %.2f rad/s\n", j.name.c_str(), j.axis.x(),
                j.axis.y(), j.axis.z(), j.continuous ? "continuous" : "revolute  ", j.lower, j.upper, j.maxVelocity);
  }
  if (!m.passiveJoints().empty()) {
    std::string list;
    for (const auto& p : m.passiveJoints()) list += (list.empty() ? "" : ", ") + p;
    std::printf("passive joints (held at 0): %s\n", list.c_str());
  }
  std::map<std::string, int> kinds;
  std::size_t hullVertices = 0, meshTriangles = 0;
  for (const auto& link : m.links()) {
    for (const auto& s : link.shapes) {
      ++kinds[shapeKind(s)];
      if (s.mesh) {
        hullVertices += s.mesh->vertices.size();
        meshTriangles += s.mesh->triangles.size();
      }
    }
  }
  std::string geometry;
  for (const auto& [kind, count] : kinds) geometry += (geometry.empty() ? "" : ", ") + std::to_string(count) + " " + kind;
  std::printf("links: %zu; collision shapes: %s", m.links().size(), geometry.empty() ? "none" : geometry.c_str());
  if (meshTriangles > 0) std::printf(" (%zu vertices, %zu triangles checked)", hullVertices, meshTriangles);
  std::printf("\n");

  // A scene of this robot alone, to reuse the planner's own collision checker.
  auto team = std::make_shared<model::Team>();
  team->members.push_back({"robot", robot, Pose::Identity()});
  auto object = std::make_shared<model::ObjectModel>();
  object->size = {0.05, 0.05, 0.05};
  const auto world = std::make_shared<const collision::CollisionWorld>(probeEnvironment());
  const collision::SceneCollisionChecker checker(world, team, object);
  kinematics::KinematicsWorkspace ws(m);

  // Reach and FK/IK on reachable poses (FK of random in-limit configurations).
  std::mt19937_64 rng(options.seed);
  const int n = options.samples;
  const Eigen::Vector3d shoulder =
      (m.baseOffset() * m.armJoints().front().origin).translation();
  double reach = 0.0;
  int solved = 0;
  std::vector<double> fkTimes, ikTimes, selfTimes, envTimes;
  std::map<std::pair<int, int>, int> collisionCounts;
  const kinematics::IkParams ik;
  for (int k = 0; k < n; ++k) {
    JointVector q = m.neutralConfiguration();
    m.randomizeArm(q, rng);
    auto t = Clock::now();
    const Pose tip = kinematics::endEffectorPose(m, q, ws);
    fkTimes.push_back(microseconds(Clock::now() - t));
    reach = std::max(reach, (tip.translation() - shoulder).norm());
    t = Clock::now();
    const auto r = kinematics::solveBaseFixedIk(m, tip, m.neutralConfiguration(), ik, ws);
    ikTimes.push_back(microseconds(Clock::now() - t));
    solved += r.status == kinematics::IkStatus::Solved;

    const auto& poses = kinematics::computeLinkPoses(m, q, ws);
    t = Clock::now();
    (void)checker.selfContact(0, poses);
    selfTimes.push_back(microseconds(Clock::now() - t));
    t = Clock::now();
    (void)checker.robotEnvironmentContact(0, poses);
    envTimes.push_back(microseconds(Clock::now() - t));
    for (const auto& pair : checker.intersectingLinkPairs(0, poses)) ++collisionCounts[pair];
  }
  const double ikShare = n > 0 ? static_cast<double>(solved) / n : 1.0;
  const auto fk = percentiles(fkTimes), ikT = percentiles(ikTimes), self = percentiles(selfTimes), env = percentiles(envTimes);
  std::printf("reach: nominal %.3f m, farthest sampled tip %.3f m from the first joint\n", m.nominalReach(), reach);
  std::printf("FK: median %.2f us; IK (base fixed, from the neutral seed) solved %d/%d (%.1f %%), median %.1f us, p99 %.1f us\n",
              fk.median, solved, n, 100.0 * ikShare, ikT.median, ikT.p99);
  std::printf("collision queries: self %zu pairs, median %.2f us (p99 %.2f); all links vs octree median %.2f us (p99 %.2f)\n",
              checker.selfPairCount(0), self.median, self.p99, env.median, env.p99);

  // Self-collision survey, like MoveIt's setup assistant: which pairs collide where.
  const auto& links = m.links();
  std::set<std::pair<int, int>> excluded(m.allowedCollisions().begin(), m.allowedCollisions().end());
  const auto adjacent = [&](int a, int b) {
    return std::abs(links[static_cast<std::size_t>(a)].frame - links[static_cast<std::size_t>(b)].frame) <= 1;
  };
  const auto pairName = [&](const std::pair<int, int>& p) {
    return links[static_cast<std::size_t>(p.first)].name + " - " + links[static_cast<std::size_t>(p.second)].name;
  };
  const auto checked = [&](const std::pair<int, int>& p) { return !adjacent(p.first, p.second) && !excluded.count(p); };
  const auto neutralPairs = checker.intersectingLinkPairs(0, kinematics::computeLinkPoses(m, m.neutralConfiguration(), ws));
  bool usable = true;
  std::vector<std::string> problems;
  for (const auto& p : neutralPairs) {
    if (!checked(p)) continue;
    std::printf("self-collision at the neutral configuration: %s\n", pairName(p).c_str());
    usable = false;
    problems.push_back("self-collision at the neutral configuration (" + pairName(p) + ")");
  }
  std::vector<std::pair<double, std::pair<int, int>>> frequent;
  for (const auto& [pair, count] : collisionCounts) {
    if (checked(pair)) frequent.emplace_back(static_cast<double>(count) / n, pair);
  }
  std::sort(frequent.rbegin(), frequent.rend());
  std::printf("checked pairs colliding in %d random configurations:%s\n", n, frequent.empty() ? " none" : "");
  for (const auto& [share, pair] : frequent) {
    std::printf("  %5.1f %%  %s%s\n", 100.0 * share, pairName(pair).c_str(),
                share >= kAlwaysShare ? "  <- almost always: exclude it (allowed_collisions or the SRDF)" : "");
    if (share >= kAlwaysShare) {
      usable = false;
      problems.push_back(pairName(pair) + " collides in " + std::to_string(static_cast<int>(100 * share)) + " % of configurations");
    }
  }
  int never = 0;
  model::SrdfCollisionRules srdf;
  srdf.robotName = m.name();
  std::set<std::pair<int, int>> neutralSet(neutralPairs.begin(), neutralPairs.end());
  for (int a = 0; a < static_cast<int>(links.size()); ++a) {
    if (links[static_cast<std::size_t>(a)].shapes.empty()) continue;
    for (int b = a + 1; b < static_cast<int>(links.size()); ++b) {
      if (links[static_cast<std::size_t>(b)].shapes.empty()) continue;
      const std::pair<int, int> p(a, b);
      const auto count = collisionCounts.count(p) ? collisionCounts.at(p) : 0;
      const char* reason = nullptr;
      if (adjacent(a, b)) {
        reason = "Adjacent";
      } else if (neutralSet.count(p)) {
        reason = "Default";
      } else if (count >= kAlwaysShare * n) {
        reason = "Always";
      } else if (count == 0) {
        reason = "Never";
        ++never;
      } else {
        continue;
      }
      srdf.disabled.push_back({links[static_cast<std::size_t>(a)].name, links[static_cast<std::size_t>(b)].name, reason});
    }
  }
  std::printf("pairs never colliding in the samples (SRDF candidates): %d\n", never);
  if (ikShare < kMinimumIkSuccess) {
    usable = false;
    problems.push_back("IK solves only " + std::to_string(static_cast<int>(100 * ikShare)) + " % of reachable poses");
  }
  if (!options.srdfOut.empty()) {
    std::ofstream out(options.srdfOut);
    out << model::writeSrdf(srdf);
    if (!out) throw std::runtime_error(options.srdfOut + ": cannot write");
    std::printf("wrote %zu disabled pairs to %s\n", srdf.disabled.size(), options.srdfOut.c_str());
  }
  if (usable) {
    std::printf("usable: yes\n");
    return 0;
  }
  std::printf("usable: no\n");
  for (const auto& p : problems) std::printf("  - %s\n", p.c_str());
  return 3;
}

}  // namespace m3plan::cli
