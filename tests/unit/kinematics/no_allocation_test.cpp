// The kinematics hot path (FK, link poses, Jacobians, manipulability, IK) never allocates: every
// call runs on the caller's workspace and fixed-capacity vectors. Counted by replacing the
// global operator new in this executable only.

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <random>

#include "common/test_robots.hpp"
#include "m3plan/kinematics/closed_form_ik.hpp"
#include "m3plan/kinematics/forward_kinematics.hpp"
#include "m3plan/kinematics/inverse_kinematics.hpp"
#include "m3plan/kinematics/jacobian.hpp"

namespace {
std::atomic<long> g_allocations{0};
}

void* operator new(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return ::operator new(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace m3plan::kinematics {
namespace {

TEST(NoAllocation, KinematicsHotPathDoesNotAllocate) {
  for (const char* name : {"ur5_omni", "iiwa14_omni"}) {
    const auto m = test::loadShippedRobot(name);
    KinematicsWorkspace ws(*m);
    std::mt19937_64 rng(41);
    const JointVector q = test::randomConfiguration(*m, rng, 1.0, 1.0, 1.0);
    const Pose reachable = endEffectorPose(*m, test::randomConfiguration(*m, rng), ws);
    const Pose unreachable = makePose(9.0, 0.0, 0.0, 0, 0, 0);
    IkParams few;
    few.maxAttempts = 4;  // exercises restarts
    RobotJacobian j;

    const long before = g_allocations.load();
    double sink = 0.0;
    for (int i = 0; i < 10; ++i) {
      sink += endEffectorPose(*m, q, ws).translation().x();
      sink += computeLinkPoses(*m, q, ws).front().translation().y();
      geometricJacobian(*m, q, ws, j);
      sink += j(0, 0);
      sink += analyticJacobian(*m, q, ws, j) ? 1.0 : 0.0;
      sink += manipulability(*m, q, ws);
      sink += solveIk(*m, reachable, m->neutralConfiguration(), IkMode::BaseFixed, IkParams{}, ws).positionError;
      sink += solveIk(*m, reachable, m->neutralConfiguration(), IkMode::WholeBody, IkParams{}, ws).positionError;
      sink += solveIk(*m, unreachable, q, IkMode::BaseFixed, few, ws).positionError;
      if (const auto r = solveIkClosedForm(*m, reachable, m->neutralConfiguration(), IkParams{}, ws)) {
        sink += r->positionError;
      }
      if (const auto r = solveIkClosedForm(*m, unreachable, q, IkParams{}, ws)) sink += r->positionError;
    }
    const long after = g_allocations.load();
    EXPECT_EQ(after - before, 0) << name;
    EXPECT_TRUE(std::isfinite(sink));
  }
}

}  // namespace
}  // namespace m3plan::kinematics
