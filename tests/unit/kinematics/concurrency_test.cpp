// One shared RobotModel, eight threads with their own workspaces: results equal the serial ones.

#include <gtest/gtest.h>

#include <random>
#include <thread>

#include "common/test_robots.hpp"
#include "m3plan/kinematics/forward_kinematics.hpp"
#include "m3plan/kinematics/inverse_kinematics.hpp"

namespace m3plan::kinematics {
namespace {

TEST(Concurrency, IkFromEightThreadsMatchesSerial) {
  for (const char* name : {"ur5_omni", "iiwa14_omni"}) {
    const auto m = test::loadShippedRobot(name);
    std::mt19937_64 rng(31);
    std::vector<Pose> targets;
    {
      KinematicsWorkspace ws(*m);
      for (int i = 0; i < 100; ++i) targets.push_back(endEffectorPose(*m, test::randomConfiguration(*m, rng), ws));
    }
    auto solveAll = [&](std::vector<IkResult>& out) {
      KinematicsWorkspace ws(*m);
      out.clear();
      for (const auto& t : targets) {
        out.push_back(solveIk(*m, t, m->neutralConfiguration(), IkMode::BaseFixed, IkParams{}, ws));
      }
    };
    std::vector<IkResult> serial;
    solveAll(serial);

    std::vector<std::vector<IkResult>> parallel(8);
    std::vector<std::thread> threads;
    for (auto& out : parallel) threads.emplace_back([&solveAll, &out] { solveAll(out); });
    for (auto& t : threads) t.join();

    for (const auto& out : parallel) {
      ASSERT_EQ(out.size(), serial.size());
      for (std::size_t i = 0; i < serial.size(); ++i) {
        EXPECT_EQ(out[i].status, serial[i].status) << name << " target " << i;
        EXPECT_EQ(out[i].q, serial[i].q) << name << " target " << i;
        EXPECT_EQ(out[i].iterations, serial[i].iterations) << name << " target " << i;
      }
    }
  }
}

}  // namespace
}  // namespace m3plan::kinematics
