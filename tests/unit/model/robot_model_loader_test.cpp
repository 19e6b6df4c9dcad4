// Loading robot models from URDF + description: the shipped robots, and one test per bad input.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <numbers>

#include "common/test_robots.hpp"
#include "m3plan/model/model_error.hpp"
#include "m3plan/model/robot_model.hpp"
#include "m3plan/model/robot_resources.hpp"

namespace m3plan::model {
namespace {

using ::testing::HasSubstr;

TEST(ShippedRobots, Ur5OmniLoadsWithPlanarBase) {
  const auto m = test::loadShippedRobot("ur5_omni");
  EXPECT_EQ(m->name(), "ur5_omni");
  EXPECT_EQ(m->armDof(), 6);
  EXPECT_EQ(m->dof(), 9);
  EXPECT_EQ(m->baseLinkName(), "base_link");
  EXPECT_EQ(m->tipLinkName(), "grasp_frame");
  EXPECT_EQ(m->coordinateName(0), "base_planar/x");
  EXPECT_EQ(m->coordinateName(2), "base_planar/theta");
  EXPECT_EQ(m->coordinateName(3), "shoulder_pan_joint");
  EXPECT_EQ(m->coordinateName(8), "wrist_3_joint");
  EXPECT_EQ(m->passiveJoints().size(), 4u);  // the four wheels
  EXPECT_NEAR(m->armJoints()[2].lower, -3.1416, 1e-9);
  EXPECT_NEAR(m->armJoints()[2].upper, 3.1416, 1e-9);
  EXPECT_NEAR(m->armJoints()[0].maxVelocity, 3.15, 1e-12);
  EXPECT_DOUBLE_EQ(m->footprintLength(), 0.80);
  EXPECT_DOUBLE_EQ(m->footprintWidth(), 0.60);
  EXPECT_DOUBLE_EQ(m->nominalReach(), 0.85);
  EXPECT_EQ(m->graspLinks().size(), 4u);
  EXPECT_EQ(m->allowedCollisions().size(), 3u);
  // Links keep the moving frame they are carried by.
  EXPECT_EQ(m->links()[static_cast<std::size_t>(m->linkIndex("base_link"))].frame, 0);
  EXPECT_EQ(m->links()[static_cast<std::size_t>(m->linkIndex("wheel_fl"))].frame, 0);
  EXPECT_EQ(m->links()[static_cast<std::size_t>(m->linkIndex("ur5_base_link"))].frame, 0);
  EXPECT_EQ(m->links()[static_cast<std::size_t>(m->linkIndex("shoulder_link"))].frame, 1);
  EXPECT_EQ(m->links()[static_cast<std::size_t>(m->linkIndex("gripper"))].frame, 6);
  EXPECT_EQ(m->linkIndex("no_such_link"), -1);
  // The arm mount is folded into the first joint's origin: 0.45 deck + 0.089159 shoulder height.
  EXPECT_NEAR(m->armJoints()[0].origin.translation().z(), 0.45 + 0.089159, 1e-12);
  EXPECT_NEAR(m->armJoints()[0].origin.translation().x(), 0.20, 1e-12);
  EXPECT_TRUE(m->withinLimits(m->neutralConfiguration()));
}

TEST(ShippedRobots, Iiwa14OmniLoadsWithThreeJointBase) {
  const auto m = test::loadShippedRobot("iiwa14_omni");
  EXPECT_EQ(m->armDof(), 7);
  EXPECT_EQ(m->dof(), 10);
  EXPECT_EQ(m->baseJointNames(), (std::vector<std::string>{"base_x", "base_y", "base_yaw"}));
  EXPECT_EQ(m->coordinateName(2), "base_yaw");
  EXPECT_EQ(m->armJoints()[3].axisKind, JointAxis::Y);
  EXPECT_DOUBLE_EQ(m->armJoints()[3].axisSign, -1.0);
  EXPECT_NEAR(m->armJoints()[1].upper, 120.0 * std::numbers::pi / 180.0, 1e-6);
  EXPECT_NEAR(m->armJoints()[6].upper, 175.0 * std::numbers::pi / 180.0, 1e-6);
  EXPECT_TRUE(m->passiveJoints().empty());
  EXPECT_TRUE(m->withinLimits(m->neutralConfiguration()));
}

TEST(RobotModel, EnforceLimitsClampsAndWraps) {
  const auto m = test::loadShippedRobot("iiwa14_omni");
  JointVector q = m->neutralConfiguration(1.0, 2.0, 5.0);
  q[kBaseDof + 1] = 3.0;   // above +120°
  q[kBaseDof + 3] = -9.0;  // below −120°
  m->enforceLimits(q);
  EXPECT_NEAR(q[kBaseDof + 1], m->armJoints()[1].upper, 1e-12);
  EXPECT_NEAR(q[kBaseDof + 3], m->armJoints()[3].lower, 1e-12);
  EXPECT_DOUBLE_EQ(q[2], 5.0);  // the base yaw is unbounded
  EXPECT_TRUE(m->withinLimits(q));
  q[kBaseDof] = std::nan("");
  EXPECT_FALSE(m->withinLimits(q));
}

// A small valid robot: planar base, a two-joint arm, a tip. Tests break one thing at a time.
struct TinyRobot {
  std::string base = R"(<box size="0.5 0.4 0.3"/>)";
  std::string armOrigin = R"(xyz="0 0 0.3")";
  std::string joint2Type = "revolute";
  std::string joint2Limit = R"(<limit lower="-2" upper="2" effort="1" velocity="1"/>)";
  std::string extra;
  std::string urdf() const {
    return R"(<?xml version="1.0"?>
<robot name="tiny">
  <link name="odom"/>
  <joint name="base_planar" type="planar"><parent link="odom"/><child link="base_link"/><axis xyz="0 0 1"/></joint>
  <link name="base_link"><collision><geometry>)" + base + R"(</geometry></collision></link>
  <joint name="mount" type="fixed"><parent link="base_link"/><child link="arm_root"/><origin )" + armOrigin + R"(/></joint>
  <link name="arm_root"/>
  <joint name="j1" type="revolute"><parent link="arm_root"/><child link="link1"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
  <link name="link1"><collision><origin xyz="0 0 0.1"/><geometry><cylinder radius="0.05" length="0.2"/></geometry></collision></link>
  <joint name="j2" type=")" + joint2Type + R"("><parent link="link1"/><child link="link2"/><origin xyz="0 0 0.2"/><axis xyz="0 1 0"/>
    )" + joint2Limit + R"(</joint>
  <link name="link2"><collision><geometry><sphere radius="0.05"/></geometry></collision></link>
  <joint name="tip_joint" type="fixed"><parent link="link2"/><child link="tip"/><origin xyz="0 0 0.3"/></joint>
  <link name="tip"/>
  )" + extra + R"(
</robot>)";
  }
};

RobotDescription tinyDescription() {
  RobotDescription d;
  d.name = "tiny";
  d.planarJoint = "base_planar";
  d.footprintLength = 0.5;
  d.footprintWidth = 0.4;
  d.armRootLink = "arm_root";
  d.tipLink = "tip";
  return d;
}

std::string loadError(const RobotDescription& d, const std::string& urdf) {
  try {
    buildRobotModel(d, urdf, "tiny.urdf", FileRobotResources(".", {}));
  } catch (const ModelError& e) {
    return e.what();
  }
  return "<loaded without error>";
}

TEST(RobotModelErrors, TinyRobotIsValid) {
  const auto m = buildRobotModel(tinyDescription(), TinyRobot{}.urdf(), "tiny.urdf", FileRobotResources(".", {}));
  EXPECT_EQ(m->armDof(), 2);
  EXPECT_NEAR(m->tipOffset().translation().z(), 0.3, 1e-12);
  EXPECT_NEAR(m->nominalReach(), 0.5, 1e-12);  // 0.2 + 0.3 from the chain
}

TEST(RobotModelErrors, AccelerationLimitsPerJointOrForAll) {
  auto d = tinyDescription();
  const auto defaults = buildRobotModel(d, TinyRobot{}.urdf(), "tiny.urdf", FileRobotResources(".", {}));
  EXPECT_DOUBLE_EQ(defaults->armJoints()[1].maxAcceleration, 2.0);
  EXPECT_DOUBLE_EQ(defaults->maxLinearAcceleration(), 0.5);
  d.armAccelerations = {1.5, 4.0};
  const auto each = buildRobotModel(d, TinyRobot{}.urdf(), "tiny.urdf", FileRobotResources(".", {}));
  EXPECT_DOUBLE_EQ(each->armJoints()[0].maxAcceleration, 1.5);
  EXPECT_DOUBLE_EQ(each->armJoints()[1].maxAcceleration, 4.0);
  d.armAccelerations = {1.0, 2.0, 3.0};
  EXPECT_THAT(loadError(d, TinyRobot{}.urdf()), HasSubstr("arm.max_joint_acceleration has 3 values but the arm has 2 joints"));
}

TEST(RobotModelErrors, MissingTipLink) {
  auto d = tinyDescription();
  d.tipLink = "gripper";
  EXPECT_THAT(loadError(d, TinyRobot{}.urdf()), HasSubstr("arm.tip_link 'gripper' is not a link of the URDF"));
}

TEST(RobotModelErrors, MissingRootLink) {
  auto d = tinyDescription();
  d.armRootLink = "shoulder";
  EXPECT_THAT(loadError(d, TinyRobot{}.urdf()), HasSubstr("arm.root_link 'shoulder' is not a link"));
}

TEST(RobotModelErrors, NoChainFromRootToTip) {
  auto d = tinyDescription();
  d.armRootLink = "link2";
  d.tipLink = "link1";
  EXPECT_THAT(loadError(d, TinyRobot{}.urdf()),
              HasSubstr("no kinematic chain from arm root 'link2' to tip 'link1'"));
}

// Found by tests/fuzz/robot_description_fuzzer: urdfdom accepts a joint whose parent is its child
// (walking the arm chain up from the tip then never ended) and leaks the model of a cyclic file.
TEST(RobotModelErrors, AJointWhoseParentIsItsChildIsRefused) {
  std::string urdf = TinyRobot{}.urdf();
  const std::string j2 = R"(<parent link="link1"/><child link="link2"/>)";
  urdf.replace(urdf.find(j2), j2.size(), R"(<parent link="link2"/><child link="link2"/>)");
  EXPECT_THAT(loadError(tinyDescription(), urdf), HasSubstr("joint 'j2' has link 'link2' as both its parent and its child"));
  // XML that urdfdom's TinyXML reads though it is not well-formed (a tag named "-x") is refused
  // before it, whatever it holds.
  urdf.replace(urdf.find("<link name=\"link2\">"), 0, "<-x/>");
  EXPECT_THAT(loadError(tinyDescription(), urdf), HasSubstr("tiny.urdf: invalid URDF: not well-formed XML: Error=XML_ERROR_PARSING"));
}

TEST(RobotModelErrors, ALinkWithTwoParentJointsIsRefused) {
  TinyRobot r;
  r.extra = R"(<joint name="again" type="fixed"><parent link="arm_root"/><child link="link2"/></joint>)";
  EXPECT_THAT(loadError(tinyDescription(), r.urdf()), HasSubstr("link 'link2' is the child of two joints, 'j2' and 'again'"));
}

TEST(RobotModelErrors, ACycleOfJointsIsRefused) {
  TinyRobot r;
  r.extra = R"(<link name="c1"/><link name="c2"/>
  <joint name="c12" type="fixed"><parent link="c1"/><child link="c2"/></joint>
  <joint name="c21" type="fixed"><parent link="c2"/><child link="c1"/></joint>)";
  const auto message = loadError(tinyDescription(), r.urdf());
  EXPECT_THAT(message, HasSubstr("is on a cycle of joints"));
}

TEST(RobotModelErrors, NanOrigin) {
  TinyRobot r;
  r.armOrigin = R"(xyz="0 nan 0.3")";
  const auto message = loadError(tinyDescription(), r.urdf());
  EXPECT_THAT(message, HasSubstr("tiny.urdf"));
  EXPECT_THAT(message, ::testing::AnyOf(HasSubstr("non-finite origin"), HasSubstr("nan")));
}

TEST(RobotModelErrors, UnknownBaseJoint) {
  auto d = tinyDescription();
  d.planarJoint = "base_holonomic";
  EXPECT_THAT(loadError(d, TinyRobot{}.urdf()), HasSubstr("unknown base joint 'base_holonomic'"));
}

TEST(RobotModelErrors, BaseJointOfWrongType) {
  auto d = tinyDescription();
  d.planarJoint = "j1";
  EXPECT_THAT(loadError(d, TinyRobot{}.urdf()), HasSubstr("base joint 'j1' is not a planar joint"));
}

TEST(RobotModelErrors, ThreeJointBaseMustBePrismaticPrismaticRevolute) {
  auto d = tinyDescription();
  d.planarJoint.reset();
  d.baseJoints = BaseJointNames{"j1", "j2", "mount"};
  EXPECT_THAT(loadError(d, TinyRobot{}.urdf()), HasSubstr("base x joint 'j1' must be prismatic"));
}

TEST(RobotModelErrors, ZeroSizeGeometry) {
  TinyRobot r;
  r.base = R"(<box size="0.5 0 0.3"/>)";
  EXPECT_THAT(loadError(tinyDescription(), r.urdf()),
              HasSubstr("link 'base_link' has a collision box size y of 0"));
}

TEST(RobotModelErrors, AnUnresolvedMeshNamesTheLinkAndTheUri) {
  TinyRobot r;
  r.base = R"(<mesh filename="package://tiny/base.stl"/>)";
  EXPECT_THAT(loadError(tinyDescription(), r.urdf()),
              HasSubstr("link 'base_link' mesh 'package://tiny/base.stl': cannot resolve 'package://tiny/base.stl': no package 'tiny'"));
}

TEST(RobotModelErrors, MalformedXml) {
  EXPECT_THAT(loadError(tinyDescription(), "<robot name=\"tiny\"><link name=\"a\">"), HasSubstr("invalid URDF"));
}

TEST(RobotModelErrors, PrismaticArmJoint) {
  TinyRobot r;
  r.joint2Type = "prismatic";
  EXPECT_THAT(loadError(tinyDescription(), r.urdf()), HasSubstr("arm joint 'j2' is prismatic"));
}

TEST(RobotModelErrors, ZeroVelocityLimit) {
  TinyRobot r;
  r.joint2Limit = R"(<limit lower="-2" upper="2" effort="1" velocity="0"/>)";
  EXPECT_THAT(loadError(tinyDescription(), r.urdf()), HasSubstr("arm joint 'j2' has velocity limit 0"));
}

TEST(RobotModelErrors, InvertedLimits) {
  TinyRobot r;
  r.joint2Limit = R"(<limit lower="2" upper="-2" effort="1" velocity="1"/>)";
  EXPECT_THAT(loadError(tinyDescription(), r.urdf()), HasSubstr("arm joint 'j2' has lower limit"));
}

TEST(RobotModelErrors, NeutralOfWrongSize) {
  auto d = tinyDescription();
  d.neutral = std::vector<double>{0.0, 0.0, 0.0};
  EXPECT_THAT(loadError(d, TinyRobot{}.urdf()), HasSubstr("arm.neutral has 3 values but the arm has 2 joints"));
}

TEST(RobotModelErrors, NeutralOutsideLimits) {
  auto d = tinyDescription();
  d.neutral = std::vector<double>{0.0, 2.5};
  EXPECT_THAT(loadError(d, TinyRobot{}.urdf()), HasSubstr("outside the limits of joint 'j2'"));
}

TEST(RobotModelErrors, UnknownGraspLink) {
  auto d = tinyDescription();
  d.graspLinks = {"finger"};
  EXPECT_THAT(loadError(d, TinyRobot{}.urdf()), HasSubstr("grasp_links names link 'finger'"));
}

TEST(RobotModelErrors, GeometryOutsideTheRobot) {
  TinyRobot r;
  r.extra = R"(<link name="wall"><collision><geometry><box size="1 1 1"/></geometry></collision></link>
  <joint name="wall_joint" type="fixed"><parent link="odom"/><child link="wall"/></joint>)";
  EXPECT_THAT(loadError(tinyDescription(), r.urdf()),
              HasSubstr("link 'wall' has collision geometry but is not carried by the base link"));
}

TEST(RobotModelErrors, MovableMountIsRefused) {
  auto d = tinyDescription();
  d.armRootLink = "link1";  // j1 would then sit between the base and the arm: not a rigid mount
  EXPECT_THAT(loadError(d, TinyRobot{}.urdf()),
              HasSubstr("joint 'j1' between the base link and the arm root is movable"));
}

TEST(RobotModelErrors, MissingDescriptionFile) {
  try {
    loadRobotModel("/nonexistent/robot.yaml");
    FAIL() << "expected ModelError";
  } catch (const ModelError& e) {
    EXPECT_THAT(e.what(), HasSubstr("/nonexistent/robot.yaml: cannot open robot description"));
  }
}

}  // namespace
}  // namespace m3plan::model
