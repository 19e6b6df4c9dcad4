// Mesh robots answer collision queries as their primitives do, within the tessellation: the
// primitive robot P lies inside its mesh version M, which lies inside P+ (P with every round
// shape grown to its polygon's corner radius), so every contact of P is one of M and every
// contact of M one of P+. The prefilter (sphere covers of hulls, the footprint shortcut) never
// changes an answer, and a concave part checked as triangles is free where its hull is not.

#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <sstream>

#include "common/temp_dir.hpp"
#include "common/test_robots.hpp"
#include "m3plan/collision/scene_collision_checker.hpp"
#include "m3plan/kinematics/forward_kinematics.hpp"
#include "m3plan/model/robot_resources.hpp"
#include "m3plan/world/problem.hpp"
#include "mesh_files.hpp"
#include "mesh_robot.hpp"

namespace m3plan::collision {
namespace {

constexpr int kSegments = 32;  // what the shipped mesh robot is generated with

std::string readText(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::shared_ptr<const model::Team> pairOf(const std::shared_ptr<const model::RobotModel>& robot) {
  auto team = std::make_shared<model::Team>();
  team->members.push_back({"a", robot, Pose::Identity()});
  team->members.push_back({"b", robot, Pose::Identity()});
  return team;
}

/// Scene (c)'s world; per robot version (P, M, P+) a checker of two such robots, and M also with
/// the prefilter off.
struct NestedRobots {
  NestedRobots() {
    problem = world::loadProblem(test::sourceDir() / "configs/scenes/c.yaml");
    const auto description = model::loadRobotDescription(test::robotPath("ur5_omni"));
    robots = {test::loadShippedRobot("ur5_omni"), test::loadShippedRobot("ur5_omni_mesh"),
              model::buildRobotModel(description, test::inflatePrimitives(readText(description.urdfPath), kSegments),
                                     "ur5_omni inflated", model::FileRobotResources(description.baseDirectory, {}))};
    auto object = std::make_shared<model::ObjectModel>();
    object->size = {1.0, 0.6, 0.08};
    const auto world = std::make_shared<const CollisionWorld>(problem.environment);
    for (const auto& robot : robots) checkers.push_back(std::make_unique<SceneCollisionChecker>(world, pairOf(robot), object));
    CollisionParams exact;
    exact.distanceFieldPrefilter = false;
    meshWithoutPrefilter = std::make_unique<SceneCollisionChecker>(
        std::make_shared<const CollisionWorld>(problem.environment, exact), pairOf(robots[1]), object);
  }
  /// Link poses of version v at q.
  std::vector<Pose> poses(std::size_t v, const JointVector& q) const {
    kinematics::KinematicsWorkspace ws(*robots[v]);
    return kinematics::computeLinkPoses(*robots[v], q, ws);
  }
  world::Problem problem;
  std::vector<std::shared_ptr<const model::RobotModel>> robots;  // P, M, P+
  std::vector<std::unique_ptr<SceneCollisionChecker>> checkers;
  std::unique_ptr<SceneCollisionChecker> meshWithoutPrefilter;
};

const NestedRobots& nested() {
  static const NestedRobots n;
  return n;
}

/// Random configurations with the base within a metre or so of scene (c)'s obstacles.
std::vector<JointVector> configurationsNearObstacles(int count, std::uint64_t seed) {
  const auto& robot = *nested().robots[0];
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> jitter(-1.2, 1.2), yaw(-3.2, 3.2);
  const std::vector<Eigen::Vector2d> obstacles = {{10, 7.5}, {10, 4}, {16.5, 7}, {17, 12}, {20, 9.5}, {13, 4.5}, {7, 5.5}};
  std::vector<JointVector> qs;
  for (int i = 0; i < count; ++i) {
    const auto& o = obstacles[static_cast<std::size_t>(i) % obstacles.size()];
    qs.push_back(test::randomConfiguration(robot, rng, o.x() + jitter(rng), o.y() + jitter(rng), yaw(rng)));
  }
  return qs;
}

TEST(MeshRobot, EnvironmentContactsNestPrimitiveInMeshInInflated) {
  const auto& n = nested();
  int contacts[3] = {0, 0, 0};
  for (const auto& q : configurationsNearObstacles(3000, 11)) {
    bool hit[3];
    for (std::size_t v = 0; v < 3; ++v) {
      hit[v] = n.checkers[v]->robotEnvironmentContact(0, n.poses(v, q)).has_value();
      contacts[v] += hit[v];
    }
    ASSERT_TRUE(!hit[0] || hit[1]) << "the primitive robot collides, its mesh version does not, at " << q.transpose();
    ASSERT_TRUE(!hit[1] || hit[2]) << "the mesh robot collides, the inflated primitives do not, at " << q.transpose();
  }
  EXPECT_GT(contacts[0], 300);
  // Within the tessellation: the mesh robot collides hardly more often than the primitive one.
  EXPECT_LE(contacts[1] - contacts[0], contacts[0] / 50 + 5) << contacts[0] << " vs " << contacts[1];
}

TEST(MeshRobot, ThePrefilterNeverChangesAMeshRobotsAnswer) {
  const auto& n = nested();
  int colliding = 0;
  for (const auto& q : configurationsNearObstacles(3000, 12)) {
    const auto poses = n.poses(1, q);
    const bool expected = n.meshWithoutPrefilter->robotEnvironmentContact(0, poses).has_value();
    colliding += expected;
    ASSERT_EQ(n.checkers[1]->robotEnvironmentContact(0, poses).has_value(), expected) << q.transpose();
  }
  EXPECT_GT(colliding, 300);
  EXPECT_LT(colliding, 2700);
}

TEST(MeshRobot, SelfAndRobotRobotContactsNest) {
  const auto& n = nested();
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> offset(-1.2, 1.2), yaw(-3.2, 3.2);
  int selfPairs = 0, robotContacts = 0;
  for (int i = 0; i < 1500; ++i) {
    const JointVector qa = test::randomConfiguration(*n.robots[0], rng, 5, 7.5, yaw(rng));
    const JointVector qb = test::randomConfiguration(*n.robots[0], rng, 5 + offset(rng), 7.5 + offset(rng), yaw(rng));
    std::vector<std::vector<std::pair<int, int>>> pairs;
    bool hit[3];
    for (std::size_t v = 0; v < 3; ++v) {
      const auto a = n.poses(v, qa), b = n.poses(v, qb);
      pairs.push_back(n.checkers[v]->intersectingLinkPairs(0, a));
      hit[v] = n.checkers[v]->robotRobotContact(0, a, 1, b).has_value();
    }
    for (const auto& p : pairs[0]) ASSERT_NE(std::find(pairs[1].begin(), pairs[1].end(), p), pairs[1].end()) << qa.transpose();
    for (const auto& p : pairs[1]) ASSERT_NE(std::find(pairs[2].begin(), pairs[2].end(), p), pairs[2].end()) << qa.transpose();
    ASSERT_TRUE(!hit[0] || hit[1]) << qa.transpose() << " / " << qb.transpose();
    ASSERT_TRUE(!hit[1] || hit[2]) << qa.transpose() << " / " << qb.transpose();
    selfPairs += static_cast<int>(pairs[0].size());
    robotContacts += hit[0];
  }
  EXPECT_GT(selfPairs, 1000);
  EXPECT_GT(robotContacts, 100);
}

TEST(MeshRobot, AConcavePartCheckedAsTrianglesIsFreeInsideItsNotch) {
  // A U-shaped base (two uprights on a floor plate) and a small sphere in the notch above the
  // plate: the hull fills the notch, the triangle mesh does not.
  model::CollisionMesh u;
  const auto add = [&u](const Eigen::Vector3d& size, const Eigen::Vector3d& centre) {
    auto box = test::boxMesh(size);
    const int first = static_cast<int>(u.vertices.size());
    for (const auto& v : box.vertices) u.vertices.push_back(v + centre);
    for (const auto& t : box.triangles) u.triangles.push_back({t[0] + first, t[1] + first, t[2] + first});
  };
  add({0.6, 0.4, 0.05}, {0, 0, -0.125});
  add({0.05, 0.4, 0.3}, {-0.275, 0, 0});
  add({0.05, 0.4, 0.3}, {0.275, 0, 0});
  const test::TempDir dir("concave");
  dir.write("u.obj", test::meshFileContent(u, test::MeshFormat::Obj, "u"));
  const std::string urdf = R"(<?xml version="1.0"?>
<robot name="u">
  <link name="odom"/>
  <joint name="base_planar" type="planar"><parent link="odom"/><child link="base_link"/><axis xyz="0 0 1"/></joint>
  <link name="base_link"><collision><origin xyz="0 0 1"/><geometry><mesh filename="u.obj"/></geometry></collision></link>
  <joint name="j1" type="revolute"><parent link="base_link"/><child link="tip"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <link name="tip"/>
</robot>)";
  dir.write("u.urdf", urdf);
  const std::string description =
      "name: u\nurdf: u.urdf\nbase: {planar_joint: base_planar, footprint: {length: 0.6, width: 0.4}}\n"
      "arm: {root_link: base_link, tip_link: tip}\n";
  dir.write("hull.yaml", description);
  dir.write("triangles.yaml", description + "triangle_mesh_links: [base_link]\n");
  auto object = std::make_shared<model::ObjectModel>();
  object->size = {0.1, 0.1, 0.1};
  const auto world = std::make_shared<const CollisionWorld>(nested().problem.environment);
  bool contact[2];
  for (int k = 0; k < 2; ++k) {
    const auto robot = model::loadRobotModel(dir.path() / (k == 0 ? "hull.yaml" : "triangles.yaml"));
    const SceneCollisionChecker checker(world, pairOf(robot), object);
    kinematics::KinematicsWorkspace ws(*robot);
    const auto& poses = kinematics::computeLinkPoses(*robot, robot->neutralConfiguration(2, 2, 0), ws);
    contact[k] = checker.robotSphereContact(0, poses, Eigen::Vector3d(2, 2, 1.0), 0.08).has_value();
    // Both touch a sphere crossing an upright's outer face (triangles are surfaces: a sphere wholly
    // inside the upright would touch none).
    EXPECT_TRUE(checker.robotSphereContact(0, poses, Eigen::Vector3d(2.30, 2, 1.0), 0.02).has_value());
  }
  EXPECT_TRUE(contact[0]) << "the hull fills the notch";
  EXPECT_FALSE(contact[1]) << "the triangles leave the notch free";
}

}  // namespace
}  // namespace m3plan::collision
