// Partial shortcuts of an object path: the yaw (or tilt, or translation) of a stretch replaced by
// its straight interpolation when the stretch check accepts it, nothing changed when it refuses;
// detour vertices removed where the direct edge is valid.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include <ompl/geometric/PathGeometric.h>

#include "planning/ompl_object_space.hpp"
#include "planning/partial_shortcuts.hpp"

namespace m3plan::planning::detail {
namespace {

namespace og = ompl::geometric;

world::PoseBounds bounds() {
  world::PoseBounds b;
  b.lower << 0.0, 0.0, 0.5, -0.25, -0.25, -std::numbers::pi;
  b.upper << 20.0, 10.0, 1.5, 0.25, 0.25, std::numbers::pi;
  return b;
}

og::PathGeometric pathThrough(const ompl::base::SpaceInformationPtr& si, const std::vector<MinimalPose>& poses) {
  og::PathGeometric path(si);
  for (const auto& m : poses) {
    ompl::base::State* s = si->allocState();
    poseToState(fromMinimalPose(m), s);
    path.append(s);
    si->freeState(s);
  }
  return path;
}

/// Along x at constant height, the yaw swinging 0 → 1.2 → −0.8 → 1.2 → 0 and the roll wobbling.
og::PathGeometric swingingPath(const ompl::base::SpaceInformationPtr& si) {
  const double yaws[] = {0.0, 1.2, -0.8, 1.2, 0.0};
  const double rolls[] = {0.0, 0.2, -0.2, 0.2, 0.0};
  std::vector<MinimalPose> poses(5);
  for (int k = 0; k < 5; ++k) poses[static_cast<std::size_t>(k)] << 2.0 + 3.0 * k, 5.0, 1.0, rolls[k], 0.0, yaws[k];
  return pathThrough(si, poses);
}

double turning(const og::PathGeometric& path) {
  double sum = 0.0;
  for (std::size_t k = 1; k < path.getStateCount(); ++k) {
    const MinimalPose a = stateToMinimal(path.getState(k - 1)), b = stateToMinimal(path.getState(k));
    sum += std::abs(std::remainder(b[5] - a[5], 2.0 * std::numbers::pi)) + std::abs(b[3] - a[3]);
  }
  return sum;
}

class PartialShortcutsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    si->setStateValidityChecker([](const ompl::base::State*) { return true; });
    si->setup();
  }
  ompl::base::SpaceInformationPtr si = std::make_shared<ompl::base::SpaceInformation>(makeObjectStateSpace(bounds(), 1.0));
};

TEST_F(PartialShortcutsTest, StraightensTheRotationWhereTheCheckAccepts) {
  og::PathGeometric path = swingingPath(si);
  const double before = turning(path), length = path.length();
  subdividePath(path, *si, 1.0);
  EXPECT_GT(path.getStateCount(), 5u);
  EXPECT_NEAR(path.length(), length, 1e-9);  // new vertices lie on the edges
  long checked = 0;
  const bool changed = shortcutPartially(
      path, *si, [&](const std::vector<const ompl::base::State*>& stretch) { return ++checked, stretch.size() >= 3; }, 5);
  EXPECT_TRUE(changed);
  EXPECT_GT(checked, 0);
  EXPECT_LT(path.length(), length);
  EXPECT_LT(turning(path), 0.5 * before);
  // The ends and the ground track stay: only parts of a stretch are straightened.
  const MinimalPose first = stateToMinimal(path.getState(0)), last = stateToMinimal(path.getState(path.getStateCount() - 1));
  EXPECT_NEAR(first[0], 2.0, 1e-12);
  EXPECT_NEAR(last[0], 14.0, 1e-12);
  EXPECT_NEAR(last[5], 0.0, 1e-12);
  for (std::size_t k = 0; k < path.getStateCount(); ++k) EXPECT_NEAR(stateToMinimal(path.getState(k))[1], 5.0, 1e-9);
}

TEST_F(PartialShortcutsTest, ChangesNothingTheCheckRefuses) {
  og::PathGeometric path = swingingPath(si);
  subdividePath(path, *si, 1.0);
  og::PathGeometric copy(path);
  const bool changed = shortcutPartially(path, *si, [](const std::vector<const ompl::base::State*>&) { return false; }, 5);
  EXPECT_FALSE(changed);
  ASSERT_EQ(path.getStateCount(), copy.getStateCount());
  for (std::size_t k = 0; k < path.getStateCount(); ++k) EXPECT_EQ(si->distance(path.getState(k), copy.getState(k)), 0.0);
}

TEST_F(PartialShortcutsTest, IsReproducibleForASeed) {
  const auto run = [&](std::uint32_t seed) {
    og::PathGeometric path = swingingPath(si);
    subdividePath(path, *si, 1.0);
    shortcutPartially(path, *si, [](const std::vector<const ompl::base::State*>&) { return true; }, seed);
    return path;
  };
  const og::PathGeometric a = run(9), b = run(9);
  ASSERT_EQ(a.getStateCount(), b.getStateCount());
  for (std::size_t k = 0; k < a.getStateCount(); ++k) EXPECT_EQ(si->distance(a.getState(k), b.getState(k)), 0.0);
}

/// Along y = 5: in line to x = 8, then on to x = 11 and back to (8.5, 5.5) — an overshoot — and on
/// to x = 14.
og::PathGeometric overshootingPath(const ompl::base::SpaceInformationPtr& si) {
  const double points[][2] = {{2.0, 5.0}, {5.0, 5.0}, {8.0, 5.0}, {11.0, 5.0}, {8.5, 5.5}, {14.0, 5.0}};
  std::vector<MinimalPose> poses;
  for (const auto& p : points) {
    MinimalPose m;
    m << p[0], p[1], 1.0, 0.0, 0.0, 0.0;
    poses.push_back(m);
  }
  return pathThrough(si, poses);
}

double xAt(const og::PathGeometric& path, std::size_t k) { return stateToMinimal(path.getState(k))[0]; }

TEST_F(PartialShortcutsTest, RemovesADetourVertexAndKeepsVerticesInLine) {
  og::PathGeometric path = overshootingPath(si);
  const double length = path.length();
  EXPECT_EQ(removeDetourVertices(path, *si, 0.5), 1u);
  ASSERT_EQ(path.getStateCount(), 5u);
  EXPECT_NEAR(xAt(path, 1), 5.0, 1e-12);  // in line: a checked state that stays
  EXPECT_NEAR(xAt(path, 3), 8.5, 1e-12);  // x = 11 is gone; (8.5, 5.5) is only 0.23 out of the way
  EXPECT_LT(path.length(), length - 4.0);
}

TEST_F(PartialShortcutsTest, KeepsADetourVertexWhoseDirectEdgeIsInvalid) {
  // A small obstacle on the direct edge from (8, 5) to (8.5, 5.5), away from the path itself.
  si->setStateValidityChecker([](const ompl::base::State* s) {
    const MinimalPose m = stateToMinimal(s);
    return !(m[0] > 8.2 && m[0] < 8.3 && m[1] > 5.2 && m[1] < 5.3);
  });
  si->setup();
  og::PathGeometric path = overshootingPath(si);
  // x = 11 stays; (8.5, 5.5) goes instead, since x = 11 leads straight on to x = 14.
  EXPECT_EQ(removeDetourVertices(path, *si, 0.5), 1u);
  ASSERT_EQ(path.getStateCount(), 5u);
  EXPECT_NEAR(xAt(path, 3), 11.0, 1e-12);
  EXPECT_NEAR(xAt(path, 4), 14.0, 1e-12);
  for (std::size_t k = 1; k < path.getStateCount(); ++k) EXPECT_TRUE(si->checkMotion(path.getState(k - 1), path.getState(k)));
}

}  // namespace
}  // namespace m3plan::planning::detail
