// The team following the object through a motion (the edge checks' robots): split over a crew of
// threads it gives the one-thread answer — the pose reached, the configurations, the kept ones
// and the work counted — and the crew runs every worker once per call.

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <thread>
#include <vector>

#include "common/test_planning.hpp"
#include "m3plan/redundancy/nominal_formation.hpp"
#include "planning/helper_crew.hpp"
#include "planning/team_following.hpp"

namespace m3plan::planning::detail {
namespace {

TEST(HelperCrew, RunsEveryWorkerOncePerCallOnAsManyThreads) {
  for (const int helpers : {0, 1, 3}) {
    HelperCrew crew(helpers);
    ASSERT_EQ(crew.workers(), helpers + 1);
    std::vector<std::atomic<int>> calls(static_cast<std::size_t>(crew.workers()));
    for (int round = 0; round < 500; ++round) {
      // Spinning between calls, then asleep again (not with more spinning threads than cores:
      // the caller would wait for time slices).
      if (round == 100 && crew.workers() <= static_cast<int>(std::thread::hardware_concurrency())) crew.beginShift();
      if (round == 400) crew.endShift();
      crew.run([&](int w) { calls[static_cast<std::size_t>(w)].fetch_add(1); });
      for (const auto& c : calls) ASSERT_EQ(c.load(), round + 1) << "helpers " << helpers << ", round " << round;
    }
  }
}

TEST(HelperCrew, RethrowsAHelpersExceptionOnceAllEnded) {
  HelperCrew crew(1);
  std::atomic<bool> callerEnded{false};
  EXPECT_THROW(crew.run([&](int w) {
    if (w == 1) throw std::runtime_error("helper failed");
    callerEnded = true;
  }),
               std::runtime_error);
  EXPECT_TRUE(callerEnded.load());
  int after = 0;
  crew.run([&](int w) {
    if (w == 0) ++after;
  });
  EXPECT_EQ(after, 1);  // the crew works on after an exception
}

/// The object from the start, moved by `shift` (world frame) in steps of at most 2 cm.
std::vector<Pose> straightMotion(const PlanningScene& scene, const Eigen::Vector3d& shift) {
  const Pose start = scene.problem->startObjectPose;
  const int steps = static_cast<int>(std::ceil(shift.norm() / 0.02));
  std::vector<Pose> poses;
  for (int k = 0; k <= steps; ++k) {
    Pose p = start;
    p.translation() += shift * (static_cast<double>(k) / steps);
    poses.push_back(p);
  }
  return poses;
}

struct Followed {
  std::size_t reached = 0;
  std::vector<JointVector> q;
  std::vector<std::vector<JointVector>> kept;
  FollowCounts counts;
};

Followed followWith(const PlanningScene& scene, const std::vector<Pose>& poses, const FollowSettings& settings,
                    const std::vector<std::size_t>& keep, HelperCrew* crew) {
  const auto& team = *scene.problem->team;
  collision::TeamWorkspace ws(team);
  FollowWorkspace buffers(team);
  const auto target =
      redundancy::NominalFormation::fromConfiguration(team, scene.problem->startObjectPose, scene.problem->startConfigurations)
          .offsets;
  Followed out;
  out.q = scene.problem->startConfigurations;
  out.reached = followObject(scene, poses, out.q, target, settings, ws, buffers, out.counts, &keep, &out.kept, crew);
  return out;
}

void expectSameAnswer(const Followed& alone, const Followed& split) {
  EXPECT_EQ(split.reached, alone.reached);
  EXPECT_EQ(split.counts.ikCalls, alone.counts.ikCalls);
  EXPECT_EQ(split.counts.resolverEvaluations, alone.counts.resolverEvaluations);
  ASSERT_EQ(split.kept.size(), alone.kept.size());
  for (std::size_t m = 0; m < alone.kept.size(); ++m) {
    for (std::size_t i = 0; i < alone.kept[m].size(); ++i) EXPECT_EQ(split.kept[m][i], alone.kept[m][i]) << "kept " << m;
  }
}

/// Scene (e): four robots, so a crew of two follows two each (robots 0 and 2, 1 and 3).
TEST(TeamFollowing, ACrewGivesTheOneThreadAnswerAlongAFreeMotion) {
  const auto& scene = test::shippedPlanningScene("e");
  const auto poses = straightMotion(scene, {0.0, 0.4, 0.05});
  const std::vector<std::size_t> keep{0, 7, poses.size() - 1};
  FollowSettings settings;
  const Followed alone = followWith(scene, poses, settings, keep, nullptr);
  ASSERT_EQ(alone.reached, poses.size() - 1) << "the motion should be free";
  for (const int helpers : {1, 3}) {
    HelperCrew crew(helpers);
    const Followed split = followWith(scene, poses, settings, keep, &crew);
    expectSameAnswer(alone, split);
    for (std::size_t i = 0; i < alone.q.size(); ++i) EXPECT_EQ(split.q[i], alone.q[i]) << "robot " << i;
  }
}

TEST(TeamFollowing, ACrewStopsWhereTheFirstRobotFailsAndCountsAsOneThreadWould) {
  const auto& scene = test::shippedPlanningScene("e");
  // Far to the east, through the first wall: some robot fails part of the way.
  const auto poses = straightMotion(scene, {4.0, 0.0, 0.0});
  const std::vector<std::size_t> keep{0, 5, 20, poses.size() - 1};
  FollowSettings settings;
  const Followed alone = followWith(scene, poses, settings, keep, nullptr);
  ASSERT_GT(alone.reached, 0u);
  ASSERT_LT(alone.reached, poses.size() - 1) << "the motion should fail part of the way";
  HelperCrew crew(1);
  expectSameAnswer(alone, followWith(scene, poses, settings, keep, &crew));
}

TEST(TeamFollowing, ACrewGivesTheOneThreadAnswerWithStrictSteps) {
  const auto& scene = test::shippedPlanningScene("a");
  const auto poses = straightMotion(scene, {0.3, 0.0, 0.0});
  redundancy::ResolverParams strict;
  strict.optimizeBelow = 2.0;  // above any f_RC: Eq. (13) at every step
  FollowSettings settings;
  settings.strict = &strict;
  settings.threshold = 0.0;
  const Followed alone = followWith(scene, poses, settings, {}, nullptr);
  ASSERT_EQ(alone.reached, poses.size() - 1);
  ASSERT_GT(alone.counts.resolverEvaluations, 0) << "the strict steps should optimise somewhere";
  HelperCrew crew(1);
  const Followed split = followWith(scene, poses, settings, {}, &crew);
  expectSameAnswer(alone, split);
  for (std::size_t i = 0; i < alone.q.size(); ++i) EXPECT_EQ(split.q[i], alone.q[i]) << "robot " << i;
}

}  // namespace
}  // namespace m3plan::planning::detail
