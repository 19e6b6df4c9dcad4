// Problem files: the six shipped scenes load and validate; bad files give precise errors.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "common/test_scenes.hpp"
#include "m3plan/collision/state_check.hpp"
#include "m3plan/world/world_error.hpp"

namespace m3plan::world {
namespace {

using ::testing::HasSubstr;

class ShippedScene : public ::testing::TestWithParam<std::pair<const char*, int>> {};

TEST_P(ShippedScene, LoadsAndValidates) {
  const auto& [name, robots] = GetParam();
  const auto& s = test::shippedScene(name);
  EXPECT_EQ(s.problem.name, name);
  EXPECT_EQ(s.problem.team->size(), robots);
  EXPECT_EQ(s.problem.startConfigurations.size(), static_cast<std::size_t>(robots));
  EXPECT_DOUBLE_EQ(s.problem.environment->resolution(), 0.05);
  // 15 m x 25 m, start on the left, goal on the right.
  EXPECT_NEAR(s.problem.environment->workspace().sizes().x(), 25.0, 1e-9);
  EXPECT_NEAR(s.problem.environment->workspace().sizes().y(), 15.0, 1e-9);
  EXPECT_LT(s.problem.startObjectPose.translation().x(), 5.0);
  EXPECT_GT(s.problem.goalObjectPose.translation().x(), 20.0);
  EXPECT_NO_THROW(collision::validateProblem(s.problem, *s.checker));
}

INSTANTIATE_TEST_SUITE_P(Fig4, ShippedScene,
                         ::testing::Values(std::pair{"a", 2}, std::pair{"b", 2}, std::pair{"c", 3}, std::pair{"d", 3},
                                           std::pair{"e", 4}, std::pair{"f", 4}));

TEST(ShippedScenes, TeamsAreHeterogeneousInAAndIdenticalInB) {
  const auto& a = test::shippedScene("a").problem;
  EXPECT_NE(a.team->members[0].robot->name(), a.team->members[1].robot->name());
  const auto& b = test::shippedScene("b").problem;
  EXPECT_EQ(b.team->members[0].robot, b.team->members[1].robot);  // one shared model
}

TEST(ShippedScenes, SomeObstaclesAreLowerThanTheHighestObjectPose) {
  for (const char* name : {"a", "b", "c", "d", "e", "f"}) {
    const auto& p = test::shippedScene(name).problem;
    const double highest = p.objectBounds.upper[2] - 0.5 * p.object->size.z();
    bool lowFound = false;
    for (double x = 0.5; x < 25 && !lowFound; x += 0.25) {
      for (double y = 0.5; y < 15 && !lowFound; y += 0.25) {
        // a column occupied at the floor but free just under the object's highest bottom
        lowFound = p.environment->isOccupied({x, y, 0.1}) && !p.environment->isOccupied({x, y, highest - 0.05}) &&
                   !p.environment->isOccupied({x, y, 2.4});
      }
    }
    EXPECT_TRUE(lowFound) << name;
  }
}

// A valid problem text; tests break one thing at a time.
const char* kPrimitives = R"(  resolution: 0.1
  workspace: {min: [0, 0, 0], max: [10, 10, 2]}
  obstacles:
    - box: {center: [5, 5], size: [1, 1], height: 0.5}
)";

std::string validProblem(const std::string& environment = kPrimitives) {
  return R"(name: tiny
environment:
)" + environment + R"(object: {size: [1.0, 0.5, 0.1]}
team:
  - name: r1
    robot: )" + test::robotPath("ur5_omni").string() + R"(
    grasp: {xyz: [-0.5, 0, 0], rpy: [0, 1.5707963, 0]}
    start: [0, 0, 0, 0, 0, 0, 0, 0, 0]
start: {xyz: [2, 2, 1], rpy: [0, 0, 0]}
goal: {xyz: [8, 8, 1]}
bounds: {x: [0, 10], y: [0, 10], z: [0.5, 1.5], roll: [0, 0], pitch: [0, 0], yaw: [-3.2, 3.2]}
)";
}

std::string problemError(const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / ("m3plan_problem_" + std::to_string(::getpid()) + ".yaml");
  std::ofstream(path) << text;
  try {
    loadProblem(path);
  } catch (const std::exception& e) {
    std::filesystem::remove(path);
    return e.what();
  }
  std::filesystem::remove(path);
  return "<loaded without error>";
}

std::string replaced(const std::string& text, const std::string& from, const std::string& to) {
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  if (pos == std::string::npos) return text;
  return text.substr(0, pos) + to + text.substr(pos + from.size());
}

TEST(ProblemFile, ValidTextLoads) { EXPECT_EQ(problemError(validProblem()), "<loaded without error>"); }

TEST(ProblemFile, UnknownKey) {
  EXPECT_THAT(problemError(validProblem() + "colour: red\n"), HasSubstr("unknown key 'colour' in the problem"));
}

TEST(ProblemFile, StartOfWrongLength) {
  EXPECT_THAT(problemError(replaced(validProblem(), "start: [0, 0, 0, 0, 0, 0, 0, 0, 0]", "start: [0, 0, 0]")),
              HasSubstr("'team[0].start' must have 9 values for ur5_omni (got 3; `m3plan solve-start` proposes"));
  EXPECT_THAT(problemError(replaced(validProblem(), "    start: [0, 0, 0, 0, 0, 0, 0, 0, 0]\n", "")),
              HasSubstr("missing required key 'team[0].start' (`m3plan solve-start` proposes"));
}

TEST(ProblemText, ADraftMayLeaveOutOrMissizeTheRobotsStarts) {
  // What `m3plan solve-start` reads: a new scene without starts, or one whose robot was swapped.
  ProblemReferences refs;
  const auto model = model::loadRobotModel(test::robotPath("ur5_omni"));
  refs.robot = [&](const std::string&) { return model; };
  refs.environment = [](const std::string&, const Eigen::AlignedBox3d&) -> std::shared_ptr<const Environment> { return nullptr; };
  const std::string two = validProblem();
  const std::string second = "  - name: r2\n    robot: the-ur5\n    grasp: {xyz: [0.5, 0, 0], rpy: [0, -1.5707963, 0]}\n";
  const std::string text = replaced(two, "start: {xyz: [2, 2, 1]", second + "start: {xyz: [2, 2, 1]");
  const Problem draft = parseProblem(replaced(text, "start: [0, 0, 0, 0, 0, 0, 0, 0, 0]", "start: [1, 2]"), "draft", refs,
                                     {.startsOptional = true});
  EXPECT_EQ(draft.unsetStarts, (std::vector<int>{0, 1}));
  ASSERT_EQ(draft.startConfigurations.size(), 2u);
  EXPECT_EQ(draft.startConfigurations[1], model->neutralConfiguration());
  const Problem given = parseProblem(replaced(text, "  - name: r2\n", "  - name: r2\n    start: [1, 1, 0, 0, 0, 0, 0, 0, 0]\n"),
                                     "draft", refs, {.startsOptional = true});
  EXPECT_TRUE(given.unsetStarts.empty());
  EXPECT_EQ(given.startConfigurations[1][0], 1.0);
  EXPECT_THROW(parseProblem(text, "strict", refs), WorldError);  // r2's start is required otherwise
  // Three values are where the base is parked: kept in the start configuration, the arm neutral.
  const Problem parked = parseProblem(replaced(text, "  - name: r2\n", "  - name: r2\n    start: [1.5, -2, 0.5]\n"), "draft", refs,
                                      {.startsOptional = true});
  EXPECT_EQ(parked.unsetStarts, (std::vector<int>{1}));
  EXPECT_EQ(parked.givenBases, (std::vector<int>{1}));
  EXPECT_EQ(parked.startConfigurations[1].head<3>(), Eigen::Vector3d(1.5, -2.0, 0.5));
  EXPECT_EQ(parked.startConfigurations[1].tail(model->armDof()), model->neutralArmConfiguration());
  EXPECT_TRUE(draft.givenBases.empty());  // two values are no base
}

TEST(ProblemFile, StartOutsideBounds) {
  EXPECT_THAT(problemError(replaced(validProblem(), "start: {xyz: [2, 2, 1]", "start: {xyz: [2, 2, 3]")),
              HasSubstr("the start object pose is outside 'bounds'"));
}

TEST(ProblemFile, UnknownObstacleType) {
  EXPECT_THAT(problemError(replaced(validProblem(), "- box: {center: [5, 5]", "- cone: {center: [5, 5]")),
              HasSubstr("unknown obstacle type 'cone'"));
}

TEST(ProblemFile, MissingRobotFileNamesTheTeamMember) {
  EXPECT_THAT(problemError(replaced(validProblem(), test::robotPath("ur5_omni").string(), "/nonexistent/r.yaml")),
              HasSubstr("'team[0].robot': /nonexistent/r.yaml: cannot open robot description"));
}

TEST(ProblemFile, DuplicateRobotNames) {
  std::string text = validProblem();
  const auto member = text.substr(text.find("  - name: r1"), text.find("start: {xyz") - text.find("  - name: r1"));
  text = replaced(text, "start: {xyz", member + "start: {xyz");
  EXPECT_THAT(problemError(text), HasSubstr("'team[1].name' repeats the robot name 'r1'"));
}

TEST(ProblemFile, InvertedBounds) {
  EXPECT_THAT(problemError(replaced(validProblem(), "z: [0.5, 1.5]", "z: [1.5, 0.5]")),
              HasSubstr("'bounds.z' must be [low, high] with low ≤ high"));
}

TEST(ProblemFile, MissingEnvironmentFile) {
  const std::string text = validProblem("  file: nowhere.bt\n  workspace: {min: [0, 0, 0], max: [10, 10, 2]}\n");
  EXPECT_THAT(problemError(text), HasSubstr("environment.file: "));
  EXPECT_THAT(problemError(text), HasSubstr("nowhere.bt: cannot read octree file"));
}

TEST(ProblemFile, NegativeObjectSize) {
  EXPECT_THAT(problemError(replaced(validProblem(), "size: [1.0, 0.5, 0.1]", "size: [1.0, -0.5, 0.1]")),
              HasSubstr("'object.size' must be within (0, 100] m"));
}

// Found by tests/fuzz/resolve_request_fuzzer (a standalone object of 1.8e19 m overflowed the
// collision cover's cell count): sizes are bounded (infinity is not a number here).
TEST(ProblemFile, HugeOrInfiniteObjectSize) {
  EXPECT_THAT(problemError(replaced(validProblem(), "size: [1.0, 0.5, 0.1]", "size: [.inf, 0.5, 0.1]")),
              HasSubstr("'object.size[0]' must be finite"));
  for (const char* size : {"size: [1.0, 0.5, 1e19]", "size: [150, 0.5, 0.1]"}) {
    EXPECT_THAT(problemError(replaced(validProblem(), "size: [1.0, 0.5, 0.1]", size)),
                HasSubstr("'object.size' must be within (0, 100] m"))
        << size;
  }
}

TEST(ProblemFile, NotYaml) { EXPECT_THAT(problemError("name: [x\n"), HasSubstr("invalid YAML at line")); }

// Validation of the start names the robot and the reason.
class StartValidation : public ::testing::Test {
 protected:
  std::string errorWith(const std::function<void(Problem&)>& corrupt) {
    Problem p = test::shippedScene("c").problem;
    corrupt(p);
    try {
      collision::validateProblem(p, *test::shippedScene("c").checker);
    } catch (const WorldError& e) {
      return e.what();
    }
    return "<valid>";
  }
};

TEST_F(StartValidation, ClosedChainBroken) {
  EXPECT_THAT(errorWith([](Problem& p) { p.startConfigurations[1][kBaseDof + 2] += 0.2; }),
              HasSubstr("robot 'r2' (ur5_omni): closed chain broken"));
}

TEST_F(StartValidation, JointLimitViolated) {
  EXPECT_THAT(errorWith([](Problem& p) { p.startConfigurations[2][kBaseDof + 1] = 2.5; }),
              HasSubstr("robot 'r3' (iiwa14_omni): joint 'iiwa_joint_2' = 2.5 rad is outside"));
}

TEST_F(StartValidation, RobotInsideAnObstacle) {
  // Move the whole team (object and bases) onto the first wall: the object and the robots collide.
  const auto message = errorWith([](Problem& p) {
    const Eigen::Vector3d shift(3.5, -5.5, 0.0);
    p.startObjectPose.pretranslate(shift);
    for (auto& q : p.startConfigurations) q.head<2>() += shift.head<2>();
  });
  EXPECT_THAT(message, HasSubstr("collides with the environment"));
  EXPECT_THAT(message, HasSubstr("robot '"));
}

TEST_F(StartValidation, RobotsOverlapping) {
  EXPECT_THAT(errorWith([](Problem& p) { p.startConfigurations[1].head<3>() = p.startConfigurations[0].head<3>(); }),
              HasSubstr("robot 'r1' (ur5_omni) and robot 'r2' (ur5_omni) collide"));
}


// Problems as text with references resolved by the caller (what a server does with requests).
TEST(ProblemText, ReferencesResolveThroughTheCallersFunctions) {
  const auto model = model::loadRobotModel(test::robotPath("ur5_omni"));
  ProblemReferences refs;
  std::vector<std::string> asked;
  refs.robot = [&](const std::string& ref) -> std::shared_ptr<const model::RobotModel> {
    asked.push_back(ref);
    return ref == "the-ur5" ? model : nullptr;
  };
  refs.environment = [](const std::string&, const Eigen::AlignedBox3d&) -> std::shared_ptr<const Environment> { return nullptr; };
  const auto text = replaced(validProblem(), test::robotPath("ur5_omni").string(), "the-ur5");
  const Problem p = parseProblem(text, "request", refs);
  EXPECT_EQ(p.team->members[0].robot, model);  // the caller's model, not a copy
  EXPECT_EQ(asked, std::vector<std::string>{"the-ur5"});
  EXPECT_TRUE(p.sourcePath.empty());
  try {
    parseProblem(replaced(validProblem(), test::robotPath("ur5_omni").string(), "ghost"), "request", refs);
    FAIL() << "an unknown robot loaded";
  } catch (const WorldError& e) {
    EXPECT_THAT(e.what(), HasSubstr("request: 'team[0].robot': unknown robot 'ghost'"));
  }
}

TEST(ProblemText, AnEnvironmentFileIsAReferenceToo) {
  const auto built = buildEnvironment({}, 0.1, Eigen::AlignedBox3d(Eigen::Vector3d::Zero(), Eigen::Vector3d(10, 10, 2)), "x");
  ProblemReferences refs = fileReferences(test::robotPath("ur5_omni").parent_path());
  Eigen::AlignedBox3d seen;
  refs.environment = [&](const std::string& ref, const Eigen::AlignedBox3d& workspace) -> std::shared_ptr<const Environment> {
    seen = workspace;
    return ref == "warehouse" ? built : nullptr;
  };
  const std::string env = "  file: warehouse\n  workspace: {min: [0, 0, 0], max: [10, 10, 2]}\n";
  const Problem p = parseProblem(validProblem(env), "request", refs);
  EXPECT_EQ(p.environment, built);
  EXPECT_TRUE(seen.isApprox(Eigen::AlignedBox3d(Eigen::Vector3d::Zero(), Eigen::Vector3d(10, 10, 2))));
  try {
    parseProblem(validProblem(replaced(env, "warehouse", "attic")), "request", refs);
    FAIL() << "an unknown environment loaded";
  } catch (const WorldError& e) {
    EXPECT_THAT(e.what(), HasSubstr("'environment.file': unknown environment 'attic'"));
  }
}

}  // namespace
}  // namespace m3plan::world
