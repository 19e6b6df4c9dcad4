// Collision queries on a small world with known free and colliding poses, the prefilter against an
// exact reference, base clearance, and 8-thread agreement with serial results.

#include <gtest/gtest.h>

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/octree/octree.h>
#include <fcl/narrowphase/collision.h>
#include <octomap/OcTree.h>

#include <algorithm>
#include <limits>
#include <random>
#include <sstream>
#include <thread>

#include "collision/box_in_grid.hpp"
#include "collision/fcl_geometry.hpp"
#include "common/test_scenes.hpp"
#include "m3plan/collision/state_check.hpp"
#include "m3plan/kinematics/forward_kinematics.hpp"

namespace m3plan::collision {
namespace {

// A 10 m x 10 m world: a low block (0.5 m) at (5, 5), a tall block at (8, 5), a beam at 1.6 m.
struct SmallWorld {
  SmallWorld() {
    world::ObstaclePrimitive low, tall, beam;
    low.center = {5, 5};
    low.size = {1, 1};
    low.height = 0.5;
    tall.center = {8, 5};
    tall.size = {1, 1};
    tall.height = 2.0;
    beam.center = {5, 8};
    beam.size = {4, 0.4};
    beam.zMin = 1.6;
    beam.height = 0.3;
    env = world::buildEnvironment({low, tall, beam}, 0.05,
                                  Eigen::AlignedBox3d(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(10, 10, 2.5)), "small");
    world = std::make_shared<const CollisionWorld>(env);
    auto t = std::make_shared<model::Team>();
    const auto ur5 = test::loadShippedRobot("ur5_omni");
    t->members.push_back({"r1", ur5, makePose(-0.5, 0, 0, 0, 1.5707963, 0)});
    t->members.push_back({"r2", ur5, makePose(0.5, 0, 0, 0, -1.5707963, 0)});
    team = t;
    auto o = std::make_shared<model::ObjectModel>();
    o->size = {1.0, 0.6, 0.08};
    object = o;
    checker = std::make_shared<const SceneCollisionChecker>(world, team, object);
  }
  std::vector<Pose> links(int robot, const JointVector& q) {
    kinematics::KinematicsWorkspace ws(*team->members[static_cast<std::size_t>(robot)].robot);
    return kinematics::computeLinkPoses(*team->members[static_cast<std::size_t>(robot)].robot, q, ws);
  }
  JointVector neutral(double x, double y, double yaw = 0.0) const {
    return team->members[0].robot->neutralConfiguration(x, y, yaw);
  }
  std::shared_ptr<const world::Environment> env;
  std::shared_ptr<const CollisionWorld> world;
  std::shared_ptr<const model::Team> team;
  std::shared_ptr<const model::ObjectModel> object;
  std::shared_ptr<const SceneCollisionChecker> checker;
};

SmallWorld& small() {
  static SmallWorld w;
  return w;
}

TEST(ObjectVsEnvironment, KnownPoses) {
  auto& w = small();
  EXPECT_FALSE(w.checker->objectCollides(makePose(2, 2, 1.0, 0, 0, 0)));    // open floor
  EXPECT_FALSE(w.checker->objectCollides(makePose(5, 5, 0.6, 0, 0, 0)));    // just above the low block
  EXPECT_TRUE(w.checker->objectCollides(makePose(5, 5, 0.5, 0, 0, 0)));     // resting in it
  EXPECT_TRUE(w.checker->objectCollides(makePose(8, 5, 1.0, 0, 0, 0)));     // through the tall block
  EXPECT_TRUE(w.checker->objectCollides(makePose(5, 5, 0.6, 0.3, 0, 0)));   // tilted into the block
  EXPECT_FALSE(w.checker->objectCollides(makePose(5, 8, 1.2, 0, 0, 0)));    // under the beam
  EXPECT_TRUE(w.checker->objectCollides(makePose(5, 8, 1.6, 0, 0, 0)));     // in the beam
  EXPECT_TRUE(w.checker->objectCollides(makePose(7.0, 5, 1.0, 0, 0, 0)));   // its end reaches the block
  EXPECT_FALSE(w.checker->objectCollides(makePose(6.9, 5, 1.0, 0, 0, 0)));  // 10 cm short of it
}

TEST(RobotVsEnvironment, CrossingLowObstacle) {
  auto& w = small();
  // The object passes over the low block while the bases stand beside it: free...
  EXPECT_FALSE(w.checker->objectCollides(makePose(5, 5, 0.8, 0, 0, 0)));
  EXPECT_FALSE(w.checker->robotEnvironmentContact(0, w.links(0, w.neutral(5, 3.5))).has_value());
  // ...while a base standing on the block collides, and the contact names the base.
  const auto contact = w.checker->robotEnvironmentContact(0, w.links(0, w.neutral(5, 5)));
  ASSERT_TRUE(contact.has_value());
  EXPECT_EQ(w.team->members[0].robot->links()[static_cast<std::size_t>(contact->linkA)].name.substr(0, 4), "base");
}

TEST(RobotVsEnvironment, ArmIntoTallBlock) {
  auto& w = small();
  JointVector q = w.neutral(6.6, 5.0);  // deck front at 7.0, block face at 7.5
  EXPECT_FALSE(w.checker->robotEnvironmentContact(0, w.links(0, q)).has_value());
  q[kBaseDof + 1] = 0.0;  // shoulder lift 0: the arm stretches forward 0.8 m into the block
  q[kBaseDof + 2] = 0.0;
  EXPECT_TRUE(w.checker->robotEnvironmentContact(0, w.links(0, q)).has_value());
}

TEST(SelfCollision, NeutralIsFreeUpperArmIntoBaseIsNot) {
  auto& w = small();
  EXPECT_GT(w.checker->selfPairCount(0), 10u);
  EXPECT_FALSE(w.checker->selfContact(0, w.links(0, w.neutral(2, 2))).has_value());
  JointVector q = w.neutral(2, 2);
  q[kBaseDof + 1] = 1.5707963;  // shoulder lift +90°: the upper arm points down into the deck
  q[kBaseDof + 2] = 0.0;
  const auto contact = w.checker->selfContact(0, w.links(0, q));
  ASSERT_TRUE(contact.has_value());
  const auto& links = w.team->members[0].robot->links();
  const std::string a = links[static_cast<std::size_t>(contact->linkA)].name;
  const std::string b = links[static_cast<std::size_t>(contact->linkB)].name;
  EXPECT_TRUE(a == "base_link" || b == "base_link") << a << " / " << b;
}

TEST(RobotVsRobot, OverlappingAndApart) {
  auto& w = small();
  const auto r1 = w.links(0, w.neutral(2, 2));
  EXPECT_TRUE(w.checker->robotRobotContact(0, r1, 1, w.links(1, w.neutral(2.5, 2.2, 1.0))).has_value());
  EXPECT_FALSE(w.checker->robotRobotContact(0, r1, 1, w.links(1, w.neutral(4, 2))).has_value());
}

TEST(RobotVsObject, GraspLinksAreAllowedOtherLinksAreNot) {
  // Scene (c)'s start holds the panel validly: no contact for any robot.
  const auto& scene = test::shippedScene("c");
  const auto& robot = *scene.problem.team->members[0].robot;
  kinematics::KinematicsWorkspace ws(robot);
  const auto& links = kinematics::computeLinkPoses(robot, scene.problem.startConfigurations[0], ws);
  EXPECT_FALSE(scene.checker->robotObjectContact(0, links, scene.problem.startObjectPose).has_value());
  // Pushed 0.3 m towards the robot along the approach axis, the panel swallows the gripper
  // (allowed) and reaches the wrist (not allowed).
  Pose pushed = scene.problem.startObjectPose;
  pushed.translation() -= 0.3 * ws.tip.linear().col(2);
  const auto contact = scene.checker->robotObjectContact(0, links, pushed);
  ASSERT_TRUE(contact.has_value());
  const auto& grasp = robot.graspLinks();
  EXPECT_EQ(std::find(grasp.begin(), grasp.end(), contact->linkA), grasp.end());
}

TEST(BaseClearance, DistanceToLowBlockAndWalls) {
  auto& w = small();
  // Footprint 0.8 x 0.6 at (3, 5), yaw 0: front edge at 3.4, block face at 4.5: 1.1 m.
  const double clear = w.checker->baseClearance(0, 3.0, 5.0, 0.0);
  EXPECT_NEAR(clear, 1.1, 0.06);
  EXPECT_LE(w.checker->baseClearance(0, 3.0, 5.0, 0.0), 1.1 + 1e-6);  // never overestimates
  // Turned by 90°, the footprint's short side faces the block: 0.1 m more room.
  EXPECT_NEAR(w.checker->baseClearance(0, 3.0, 5.0, 1.5707963), 1.2, 0.06);
  EXPECT_LE(w.checker->baseClearance(0, 5.0, 5.0, 0.0), 0.0);   // on the block
  EXPECT_LE(w.checker->baseClearance(0, 0.2, 5.0, 0.0), 0.0);   // over the workspace edge
  // The beam at 1.6 m is not a ground obstacle.
  EXPECT_GT(w.checker->baseClearance(0, 5.0, 8.0, 0.0), 1.0);
}

// Found by tests/fuzz/octree_fuzzer: a small octree file spanning a large area at a fine
// resolution asked for a ground field of billions of cells. It keeps the 3-D field's budget now,
// with coarser cells, and clearances stay conservative.
TEST(BaseClearance, TheGroundFieldKeepsTheCellBudget) {
  auto& w = small();
  CollisionParams params;
  params.maxDistanceFieldCells = 10'000;  // the 10 m x 10 m workspace at 0.05 m needs 40 000
  const auto coarse = std::make_shared<const CollisionWorld>(w.env, params);
  const auto& dims = coarse->groundField().dims();
  EXPECT_LE(static_cast<std::size_t>(dims.x()) * static_cast<std::size_t>(dims.y()), params.maxDistanceFieldCells);
  EXPECT_GT(coarse->groundField().cellSize(), w.env->resolution());
  const SceneCollisionChecker checker(coarse, w.team, w.object);
  const double clear = checker.baseClearance(0, 3.0, 5.0, 0.0);  // 1.1 m in truth (above)
  EXPECT_LE(clear, 1.1 + 1e-6);
  EXPECT_GT(clear, 0.9);
  EXPECT_LE(checker.baseClearance(0, 5.0, 5.0, 0.0), 0.0);
}

// Found by tests/fuzz/resolve_request_fuzzer: a 1.8e19 m object overflowed the cover's cell
// count. A huge box gets coarser cells within the budget, and the spheres still cover it.
TEST(SphereCover, AHugeBoxKeepsTheSphereBudgetAndIsCovered) {
  std::vector<Eigen::Vector3d> centres;
  double radius = 0.0;
  const Eigen::Vector3d extents(1e19, 0.5, 0.1);
  const Eigen::Vector3d cell = coverBox(extents, 0.3, centres, radius);
  EXPECT_LE(centres.size(), kMaxCoverSpheres);
  ASSERT_FALSE(centres.empty());
  EXPECT_GE(radius, 0.5 * cell.norm() - 1e-9);  // each sphere holds its cell
  EXPECT_NEAR(cell.x() * std::round(extents.x() / cell.x()), extents.x(), 1e-6 * extents.x());
  // A small box keeps the requested cell.
  coverBox(Eigen::Vector3d(1.2, 0.6, 0.3), 0.3, centres, radius);
  EXPECT_EQ(centres.size(), 4u * 2u * 1u);
}

// The distance-field prefilter must never change an answer: compare with FCL against every
// occupied voxel, one by one.
bool referenceObjectCollides(const SmallWorld& w, const Pose& pose) {
  const fcl::Box<double> box(w.object->size.x(), w.object->size.y(), w.object->size.z());
  fcl::Transform3<double> tf = fcl::Transform3<double>::Identity();
  tf.linear() = pose.linear();
  tf.translation() = pose.translation();
  const auto& tree = *w.env->octree();
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    if (!tree.isNodeOccupied(*it)) continue;
    const double s = it.getSize();
    const fcl::Box<double> voxel(s, s, s);
    fcl::Transform3<double> vt = fcl::Transform3<double>::Identity();
    vt.translation() = Eigen::Vector3d(it.getX(), it.getY(), it.getZ());
    fcl::CollisionResult<double> result;
    if (fcl::collide(&box, tf, &voxel, vt, fcl::CollisionRequest<double>(), result) > 0) return true;
  }
  return false;
}

TEST(Prefilter, AgreesWithExactReference) {
  auto& w = small();
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> x(3.5, 9.5), y(3.0, 9.5), z(0.2, 2.0), a(-0.5, 0.5), yaw(-3, 3);
  int colliding = 0;
  for (int i = 0; i < 300; ++i) {
    const Pose pose = makePose(x(rng), y(rng), z(rng), a(rng), a(rng), yaw(rng));
    const bool expected = referenceObjectCollides(w, pose);
    colliding += expected;
    ASSERT_EQ(w.checker->objectCollides(pose), expected) << pose.translation().transpose();
  }
  EXPECT_GT(colliding, 30);
  EXPECT_LT(colliding, 270);
}

/// Scene (c)'s checker with the distance-field prefilter off: the reference for its shortcuts.
const SceneCollisionChecker& plainCheckerOfSceneC() {
  static const SceneCollisionChecker plain = [] {
    const auto& scene = test::shippedScene("c");
    CollisionParams exact;
    exact.distanceFieldPrefilter = false;
    return SceneCollisionChecker(std::make_shared<const CollisionWorld>(scene.problem.environment, exact),
                                 scene.problem.team, scene.problem.object);
  }();
  return plain;
}

TEST(Prefilter, TheObjectsFreeMarginHolds) {
  // Poses the field proves free with margin m: every pose whose points moved less than m from
  // it (|Δt| + r·‖ΔR‖_F < m) must be free for the plain FCL check too.
  const auto& scene = test::shippedScene("c");
  const SceneCollisionChecker& plain = plainCheckerOfSceneC();
  const auto& checker = *scene.checker;
  std::mt19937_64 rng(10);
  std::uniform_real_distribution<double> x(1.0, 24.0), y(1.0, 14.0), z(0.6, 1.6), angle(-0.3, 0.3),
      yaw(-3.2, 3.2), unit(-1.0, 1.0), share(0.0, 1.0);
  int proven = 0;
  for (int i = 0; i < 3000; ++i) {
    const Pose pose = makePose(x(rng), y(rng), z(rng), angle(rng), angle(rng), yaw(rng));
    double margin = 0.0;
    if (checker.objectCollides(pose, margin) || !(margin > 0.0)) continue;
    ++proven;
    // Spend a random share of the margin on a translation, the rest on a rotation.
    const double budget = 0.999 * margin, t = share(rng) * budget;
    Pose moved = pose;
    moved.translation() += t * Eigen::Vector3d(unit(rng), unit(rng), unit(rng)).normalized();
    const Eigen::Vector3d axis = Eigen::Vector3d(unit(rng), unit(rng), unit(rng)).normalized();
    // ‖R(θ) − I‖_F = 2√2 · sin(θ/2) ≤ √2 · θ.
    const double theta = (budget - t) / (checker.objectRadius() * std::sqrt(2.0));
    moved.linear() = Eigen::AngleAxisd(theta, axis).toRotationMatrix() * pose.linear();
    ASSERT_LT((moved.translation() - pose.translation()).norm() +
                  checker.objectRadius() * (moved.linear() - pose.linear()).norm(),
              margin);
    ASSERT_FALSE(plain.objectCollides(moved)) << "margin " << margin << " at " << pose.translation().transpose();
  }
  EXPECT_GT(proven, 300);
}

TEST(Prefilter, RobotLinksAgreeWithThePlainFclCheck) {
  // The bounding spheres and the smaller sphere covers of long links may only skip FCL calls,
  // never change an answer: compare with a checker whose prefilter is off, bases near obstacles.
  auto& w = small();
  CollisionParams exact;
  exact.distanceFieldPrefilter = false;
  const SceneCollisionChecker plain(std::make_shared<const CollisionWorld>(w.env, exact), w.team, w.object);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> x(3.0, 9.5), y(3.0, 9.5), yaw(-3, 3);
  int colliding = 0;
  for (int i = 0; i < 400; ++i) {
    JointVector q = w.neutral(x(rng), y(rng), yaw(rng));
    w.team->members[0].robot->randomizeArm(q, rng);
    const auto poses = w.links(0, q);
    const bool expected = plain.robotEnvironmentContact(0, poses).has_value();
    colliding += expected;
    ASSERT_EQ(w.checker->robotEnvironmentContact(0, poses).has_value(), expected) << q.transpose();
  }
  EXPECT_GT(colliding, 40);
  EXPECT_LT(colliding, 360);
}

TEST(Prefilter, BasesCloseToGroundObstaclesAgreeWithThePlainFclCheck) {
  // The ground field clears a whole footprint (base box, wheels, arm mount) at once: bases of
  // scene (c)'s UR5 and iiwa within a few decimetres of its low boxes, pillars and walls, where
  // that shortcut and FCL disagree first if they disagree at all.
  const auto& scene = test::shippedScene("c");
  const SceneCollisionChecker& plain = plainCheckerOfSceneC();
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> jitter(-1.2, 1.2), yaw(-3.2, 3.2);
  const std::vector<Eigen::Vector2d> obstacles = {{10, 7.5}, {10, 4}, {16.5, 7}, {17, 12}, {20, 9.5}, {13, 4.5}, {7, 5.5}};
  int colliding = 0, checked = 0;
  for (const int robot : {0, 2}) {
    const auto& model = *scene.problem.team->members[static_cast<std::size_t>(robot)].robot;
    kinematics::KinematicsWorkspace ws(model);
    for (int i = 0; i < 1500; ++i) {
      const Eigen::Vector2d& o = obstacles[static_cast<std::size_t>(i) % obstacles.size()];
      JointVector q = model.neutralConfiguration(o.x() + jitter(rng), o.y() + jitter(rng), yaw(rng));
      model.randomizeArm(q, rng);
      const auto& poses = kinematics::computeLinkPoses(model, q, ws);
      const bool expected = plain.robotEnvironmentContact(robot, poses).has_value();
      colliding += expected;
      ++checked;
      ASSERT_EQ(scene.checker->robotEnvironmentContact(robot, poses).has_value(), expected)
          << "robot " << robot << " at " << q.transpose();
    }
  }
  EXPECT_GT(colliding, checked / 10);
  EXPECT_LT(colliding, checked * 9 / 10);
}

TEST(Prefilter, ObjectPosesNearObstaclesAgreeWithThePlainFclCheck) {
  // Scene (c)'s panel everywhere, much of it through its walls, openings and pillars: the finer
  // cover (proving it free) and its centres in occupied voxels (proving a collision) may only
  // skip FCL calls, never change an answer.
  const auto& scene = test::shippedScene("c");
  const SceneCollisionChecker& plain = plainCheckerOfSceneC();
  ASSERT_TRUE(scene.checker->world().obstacleCellsAreVoxels());
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> x(1.0, 24.0), y(1.0, 14.0), z(0.2, 1.8), angle(-0.6, 0.6), yaw(-3.2, 3.2);
  int colliding = 0;
  constexpr int kPoses = 6000;
  for (int i = 0; i < kPoses; ++i) {
    const Pose pose = makePose(x(rng), y(rng), z(rng), angle(rng), angle(rng), yaw(rng));
    const bool expected = plain.objectCollides(pose);
    colliding += expected;
    ASSERT_EQ(scene.checker->objectCollides(pose), expected) << pose.translation().transpose();
  }
  EXPECT_GT(colliding, kPoses / 10);
  EXPECT_LT(colliding, kPoses * 9 / 10);
}

/// Any non-grasp link shape of `robot` meeting the box, by FCL alone (no sphere tests).
bool referenceRobotObjectContact(const model::RobotModel& robot, const std::vector<Pose>& links, const Pose& objectPose,
                                 const Eigen::Vector3d& objectSize) {
  const fcl::Box<double> box(objectSize.x(), objectSize.y(), objectSize.z());
  const auto& grasp = robot.graspLinks();
  for (std::size_t l = 0; l < robot.links().size(); ++l) {
    if (std::find(grasp.begin(), grasp.end(), static_cast<int>(l)) != grasp.end()) continue;
    for (const auto& shape : robot.links()[l].shapes) {
      const FclShape fcl = makeFclShape(shape);
      if (fclIntersect(*fcl.geometry, links[l] * shape.origin, box, objectPose)) return true;
    }
  }
  return false;
}

/// Any pair of link shapes of two robots meeting, by FCL alone.
bool referenceRobotRobotContact(const model::RobotModel& a, const std::vector<Pose>& linksA, const model::RobotModel& b,
                                const std::vector<Pose>& linksB) {
  for (std::size_t la = 0; la < a.links().size(); ++la) {
    for (const auto& sa : a.links()[la].shapes) {
      const FclShape fa = makeFclShape(sa);
      for (std::size_t lb = 0; lb < b.links().size(); ++lb) {
        for (const auto& sb : b.links()[lb].shapes) {
          const FclShape fb = makeFclShape(sb);
          if (fclIntersect(*fa.geometry, linksA[la] * sa.origin, *fb.geometry, linksB[lb] * sb.origin)) return true;
        }
      }
    }
  }
  return false;
}

TEST(RobotVsObject, AgreesWithFclOnEveryLinkNearThePanel) {
  // The shapes' spheres against the box itself, not the object's 1.3 m bounding sphere, skip
  // FCL for links near the panel that miss it: scene (c)'s robot r1 with random arms and the
  // panel moved about its grasp.
  const auto& scene = test::shippedScene("c");
  const auto& robot = *scene.problem.team->members[0].robot;
  kinematics::KinematicsWorkspace ws(robot);
  std::mt19937_64 rng(13);
  int touching = 0;
  constexpr int kTrials = 1500;
  std::uniform_real_distribution<double> push(0.0, 0.5), shift(-0.3, 0.3), turn(-0.5, 0.5);
  const auto startLinks = kinematics::computeLinkPoses(robot, scene.problem.startConfigurations[0], ws);
  const Eigen::Vector3d approach = ws.tip.linear().col(2);
  for (int i = 0; i < kTrials; ++i) {
    // Pushed towards the robot along its approach axis (into the wrist and forearm), moved and
    // turned a little; every other trial with a random arm instead of the holding one.
    JointVector q = scene.problem.startConfigurations[0];
    if (i % 2 == 1) robot.randomizeArm(q, rng);
    const auto links = i % 2 == 1 ? kinematics::computeLinkPoses(robot, q, ws) : startLinks;
    Pose objectPose = scene.problem.startObjectPose;
    objectPose.translation() += -push(rng) * approach + Eigen::Vector3d(shift(rng), shift(rng), shift(rng));
    const Eigen::Matrix3d turned = Eigen::AngleAxisd(turn(rng), Eigen::Vector3d::UnitZ()).toRotationMatrix() *
                                   Eigen::AngleAxisd(turn(rng), Eigen::Vector3d::UnitX()).toRotationMatrix();
    objectPose.linear() = turned * objectPose.linear();
    const bool expected = referenceRobotObjectContact(robot, links, objectPose, scene.problem.object->size);
    touching += expected;
    ASSERT_EQ(scene.checker->robotObjectContact(0, links, objectPose).has_value(), expected) << "trial " << i;
  }
  EXPECT_GT(touching, kTrials / 30);  // mostly near misses: what the sphere-box test skips
  EXPECT_LT(touching, kTrials * 9 / 10);
}

TEST(RobotVsRobot, AgreesWithFclOnEveryShapePair) {
  // The box around one robot's spheres skips the other's shapes that miss it: two of scene (c)'s
  // robots with random arms, their bases 0.5–2.5 m apart.
  const auto& scene = test::shippedScene("c");
  const auto& a = *scene.problem.team->members[0].robot;
  const auto& b = *scene.problem.team->members[2].robot;
  kinematics::KinematicsWorkspace wa(a), wb(b);
  std::mt19937_64 rng(14);
  std::uniform_real_distribution<double> gap(0.5, 2.5), yaw(-3.2, 3.2), side(-1.0, 1.0);
  int touching = 0;
  constexpr int kTrials = 1500;
  for (int i = 0; i < kTrials; ++i) {
    const Eigen::Vector2d at(10.0, 7.5);
    const Eigen::Vector2d offset = gap(rng) * Eigen::Vector2d(side(rng), side(rng)).normalized();
    const JointVector qa = test::randomConfiguration(a, rng, at.x(), at.y(), yaw(rng));
    const JointVector qb = test::randomConfiguration(b, rng, at.x() + offset.x(), at.y() + offset.y(), yaw(rng));
    const auto la = kinematics::computeLinkPoses(a, qa, wa);
    const auto lb = kinematics::computeLinkPoses(b, qb, wb);
    const bool expected = referenceRobotRobotContact(a, la, b, lb);
    touching += expected;
    ASSERT_EQ(scene.checker->robotRobotContact(0, la, 2, lb).has_value(), expected) << "trial " << i;
  }
  EXPECT_GT(touching, kTrials / 20);
  EXPECT_LT(touching, kTrials * 19 / 20);
}

TEST(BaseClearance, TheBoundedQueryAgreesWithTheExactOneAboutItsBound) {
  // Bases all over scene (c), many near its walls, pillars and low boxes: at least `atLeast`
  // exactly when the full query says so, and the full query's value below it.
  const auto& scene = test::shippedScene("c");
  const auto& checker = *scene.checker;
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> x(0.0, 25.0), y(0.0, 15.0), yaw(-3.2, 3.2), bound(0.0, 1.5);
  int shortcut = 0;
  for (int i = 0; i < 20000; ++i) {
    const int robot = i % scene.problem.team->size();
    const double bx = x(rng), by = y(rng), byaw = yaw(rng), atLeast = bound(rng);
    const double exact = checker.baseClearance(robot, bx, by, byaw);
    const double bounded = checker.baseClearance(robot, bx, by, byaw, atLeast);
    ASSERT_EQ(bounded >= atLeast, exact >= atLeast) << bx << ", " << by << ", " << byaw << " at least " << atLeast;
    if (bounded < atLeast) {
      ASSERT_EQ(bounded, exact);
    } else {
      ASSERT_LE(bounded, exact + 1e-12);
      shortcut += bounded != exact;
    }
  }
  EXPECT_GT(shortcut, 1000);  // the bound alone answered these
}

TEST(BoxInGrid, AgreesWithFclsBoxInOctreeForBoxesOfEverySize) {
  // Boxes from 2 cm to 3 m, anywhere in scene (f), many across its walls and pillars: the block
  // search over the field's cells answers as FCL's octree test, or leaves it to FCL (a box
  // beyond the grid).
  const auto& scene = test::shippedScene("f");
  const auto& world = scene.checker->world();
  ASSERT_TRUE(world.obstacleCellsAreVoxels());
  const fcl::OcTree<double> tree(world.environment().octree());
  std::mt19937_64 rng(19);
  std::uniform_real_distribution<double> x(-0.5, 25.5), y(-0.5, 15.5), z(-0.2, 2.5), angle(-3.2, 3.2), side(0.0, 1.0);
  int meeting = 0, answered = 0;
  for (int i = 0; i < 4000; ++i) {
    const Eigen::Vector3d size = Eigen::Vector3d(side(rng), side(rng), side(rng)).unaryExpr([](double u) { return 0.02 * std::pow(150.0, u); });
    const Pose pose = makePose(x(rng), y(rng), z(rng), angle(rng), angle(rng), angle(rng));
    const fcl::Box<double> box(size.x(), size.y(), size.z());
    const bool expected = fclIntersect(box, pose, tree, Pose::Identity());
    const auto meets = boxMeetsOccupiedCells(world.obstacleField(), pose, 0.5 * size);
    if (!meets) continue;
    ++answered;
    meeting += expected;
    ASSERT_EQ(*meets, expected) << "box " << size.transpose() << " at " << pose.translation().transpose();
  }
  EXPECT_GT(answered, 2000);  // the rest reach outside the grid
  EXPECT_GT(meeting, answered / 10);
  EXPECT_LT(meeting, answered * 9 / 10);
}

TEST(Capsule, SegmentDistanceMatchesADenseSearch) {
  std::mt19937_64 rng(15);
  std::uniform_real_distribution<double> coordinate(-1.0, 1.0);
  const auto point = [&] { return Eigen::Vector3d(coordinate(rng), coordinate(rng), coordinate(rng)); };
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d p0 = point(), q0 = point();
    // Every tenth pair degenerate (a point) or parallel, where the closed form has its cases.
    const Eigen::Vector3d p1 = i % 10 == 0 ? p0 : point();
    const Eigen::Vector3d q1 = i % 10 == 1 ? q0 + (p1 - p0) : point();
    double best = std::numeric_limits<double>::infinity();
    constexpr int kSteps = 400;
    for (int a = 0; a <= kSteps; ++a) {
      for (int b = 0; b <= kSteps; ++b) {
        const Eigen::Vector3d x = p0 + (p1 - p0) * (double(a) / kSteps), y = q0 + (q1 - q0) * (double(b) / kSteps);
        best = std::min(best, (x - y).norm());
      }
    }
    const double exact = std::sqrt(segmentDistanceSquared(p0, p1, q0, q1));
    EXPECT_LE(exact, best + 1e-12) << "pair " << i;
    EXPECT_GE(exact, best - 0.01) << "pair " << i;  // the grid is 1/400 of segments ≤ 3.5 m long
  }
}

TEST(Capsule, ContainsItsShape) {
  // Points of a box, a cylinder and a sphere (each at some origin in its link) lie within their
  // capsule's radius of its segment.
  std::mt19937_64 rng(16);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  using Type = model::CollisionShape::Type;
  for (const Type type : {Type::Box, Type::Cylinder, Type::Sphere}) {
    model::CollisionShape shape;
    shape.type = type;
    shape.size = type == Type::Box ? Eigen::Vector3d(0.3, 0.12, 0.5) : type == Type::Cylinder ? Eigen::Vector3d(0.06, 0.4, 0) : Eigen::Vector3d(0.1, 0, 0);
    shape.origin = makePose(0.1, -0.2, 0.3, 0.4, -0.5, 0.6);
    const FclShape made = makeFclShape(shape);
    ShapeGeometry s;
    boundingCapsule(shape, shape.origin * made.center, made.radius, s);
    for (int i = 0; i < 2000; ++i) {
      Eigen::Vector3d local;  // a point of the shape, in its frame
      if (type == Type::Box) {
        local = 0.5 * shape.size.cwiseProduct(Eigen::Vector3d(unit(rng), unit(rng), unit(rng)));
      } else if (type == Type::Cylinder) {
        Eigen::Vector2d disc(unit(rng), unit(rng));
        if (disc.norm() > 1.0) disc.normalize();
        local << shape.size.x() * disc, 0.5 * shape.size.y() * unit(rng);
      } else {
        local = shape.size.x() * Eigen::Vector3d(unit(rng), unit(rng), unit(rng)).normalized() * std::abs(unit(rng));
      }
      const Eigen::Vector3d p = shape.origin * local;
      EXPECT_LE(std::sqrt(segmentDistanceSquared(p, p, s.capsuleFrom, s.capsuleTo)), s.capsuleRadius + 1e-12);
    }
  }
}

TEST(Concurrency, EightThreadsAgreeWithSerial) {
  const auto& scene = test::shippedScene("c");
  const auto& checker = *scene.checker;
  const auto& team = *scene.problem.team;
  struct Sample {
    Pose object;
    std::vector<JointVector> q;
  };
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> x(1, 24), y(1, 14), z(0.5, 1.5), yaw(-3, 3);
  std::vector<Sample> samples;
  for (int i = 0; i < 300; ++i) {
    Sample s{makePose(x(rng), y(rng), z(rng), 0, 0, yaw(rng)), {}};
    for (const auto& m : team.members) s.q.push_back(test::randomConfiguration(*m.robot, rng, x(rng), y(rng), yaw(rng)));
    samples.push_back(s);
  }
  auto run = [&](std::vector<std::string>& out) {
    TeamWorkspace ws(team);
    out.clear();
    for (const auto& s : samples) {
      const auto report = checkCompositeState(checker, s.object, s.q, 0.005, nullptr, ws);
      std::ostringstream line;
      line << report.summary();
      for (int i = 0; i < team.size(); ++i) {
        const auto& q = s.q[static_cast<std::size_t>(i)];
        line << ' ' << checker.baseClearance(i, q[0], q[1], q[2]);
      }
      out.push_back(line.str());
    }
  };
  std::vector<std::string> serial;
  run(serial);
  std::vector<std::vector<std::string>> parallel(8);
  std::vector<std::thread> threads;
  for (auto& out : parallel) threads.emplace_back([&run, &out] { run(out); });
  for (auto& t : threads) t.join();
  for (const auto& out : parallel) EXPECT_EQ(out, serial);
  int withCollision = 0;
  for (const auto& line : serial) withCollision += line.find("collide") != std::string::npos;
  EXPECT_GT(withCollision, 10);  // the samples exercise the exact checks too
}

}  // namespace
}  // namespace m3plan::collision
