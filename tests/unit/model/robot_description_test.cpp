// Parsing robot description files: required keys, ranges, unknown keys, YAML syntax.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "m3plan/model/model_error.hpp"
#include "m3plan/model/robot_description.hpp"

namespace m3plan::model {
namespace {

using ::testing::HasSubstr;

const char* kValid = R"(
name: r1
urdf: r1.urdf
base:
  planar_joint: base_planar
  footprint: {length: 0.8, width: 0.6}
arm:
  root_link: arm_base
  tip_link: tool0
)";

std::string parseError(const std::string& text) {
  try {
    parseRobotDescription(text, "/robots", "r1.yaml");
  } catch (const ModelError& e) {
    return e.what();
  }
  return "<parsed without error>";
}

TEST(RobotDescription, ParsesAndResolvesUrdfRelativeToTheFile) {
  const auto d = parseRobotDescription(kValid, "/robots", "r1.yaml");
  EXPECT_EQ(d.name, "r1");
  EXPECT_EQ(d.urdfPath, std::filesystem::path("/robots/r1.urdf"));
  ASSERT_TRUE(d.planarJoint.has_value());
  EXPECT_EQ(*d.planarJoint, "base_planar");
  EXPECT_DOUBLE_EQ(d.footprintLength, 0.8);
  EXPECT_DOUBLE_EQ(d.maxLinearVelocity, 1.0);  // default
  EXPECT_FALSE(d.nominalReach.has_value());
}

TEST(RobotDescription, AccelerationLimitsHaveDefaultsAndCanBeGiven) {
  const auto defaults = parseRobotDescription(kValid, "/robots", "r1.yaml");
  EXPECT_DOUBLE_EQ(defaults.maxLinearAcceleration, 0.5);
  EXPECT_DOUBLE_EQ(defaults.maxAngularAcceleration, 1.0);
  EXPECT_TRUE(defaults.armAccelerations.empty());  // 2.0 rad/s² per joint
  std::string text = kValid;
  text.insert(text.find("  footprint"), "  max_linear_acceleration: 0.8\n  max_angular_acceleration: 1.5\n");
  const auto one = parseRobotDescription(text + "  max_joint_acceleration: 3.0\n", "/robots", "r1.yaml");
  EXPECT_DOUBLE_EQ(one.maxLinearAcceleration, 0.8);
  EXPECT_DOUBLE_EQ(one.maxAngularAcceleration, 1.5);
  EXPECT_EQ(one.armAccelerations, std::vector<double>{3.0});
  const auto each = parseRobotDescription(text + "  max_joint_acceleration: [1, 2, 3]\n", "/robots", "r1.yaml");
  EXPECT_EQ(each.armAccelerations, (std::vector<double>{1, 2, 3}));
  EXPECT_THAT(parseError(std::string(kValid) + "  max_joint_acceleration: [1, -2]\n"),
              HasSubstr("'arm.max_joint_acceleration' values must be finite and > 0"));
  EXPECT_THAT(parseError(std::string(kValid) + "  max_joint_acceleration: 0\n"), HasSubstr("must be > 0"));
}

TEST(RobotDescription, ThreeJointBase) {
  std::string text = kValid;
  text.replace(text.find("planar_joint: base_planar"), 25, "joints: {x: bx, y: by, yaw: byaw}");
  const auto d = parseRobotDescription(text, "/robots", "r1.yaml");
  ASSERT_TRUE(d.baseJoints.has_value());
  EXPECT_EQ(d.baseJoints->yaw, "byaw");
}

TEST(RobotDescription, UnknownKeyIsNamed) {
  EXPECT_THAT(parseError(std::string(kValid) + "colour: red\n"), HasSubstr("unknown key 'colour' in the description"));
}

TEST(RobotDescription, MissingKeyIsNamed) {
  std::string text = kValid;
  text.erase(text.find("  tip_link: tool0\n"), 18);
  EXPECT_THAT(parseError(text), HasSubstr("r1.yaml: missing required key 'arm.tip_link'"));
}

TEST(RobotDescription, NegativeFootprint) {
  std::string text = kValid;
  text.replace(text.find("length: 0.8"), 11, "length: -1");
  EXPECT_THAT(parseError(text), HasSubstr("'base.footprint.length' must be > 0"));
}

TEST(RobotDescription, NonNumericValue) {
  std::string text = kValid;
  text.replace(text.find("width: 0.6"), 10, "width: wide");
  EXPECT_THAT(parseError(text), HasSubstr("'base.footprint.width' must be a number"));
}

TEST(RobotDescription, BothBaseFormsAreRefused) {
  std::string text = kValid;
  text.insert(text.find("  footprint"), "  joints: {x: a, y: b, yaw: c}\n");
  EXPECT_THAT(parseError(text), HasSubstr("both 'planar_joint' and 'joints'"));
}

TEST(RobotDescription, InvalidYaml) {
  EXPECT_THAT(parseError("name: [unclosed\n"), HasSubstr("invalid YAML at line"));
}

TEST(RobotDescription, NotAMapping) { EXPECT_THAT(parseError("- a\n- b\n"), HasSubstr("must be a YAML mapping")); }

TEST(RobotDescription, AllowedCollisionPairsNeedTwoLinks) {
  EXPECT_THAT(parseError(std::string(kValid) + "allowed_collisions: [[a, b, c]]\n"),
              HasSubstr("'allowed_collisions[0]' must name exactly two links"));
}

}  // namespace
}  // namespace m3plan::model
