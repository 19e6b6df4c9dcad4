// The wavefront that runs the smoothing's robots on threads: every step reads what it would
// read in the loops' own order.

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <vector>

#include "redundancy/wavefront.hpp"

namespace m3plan::redundancy::detail {
namespace {

/// Runs the loops on `threads` threads with steps of uneven length, each writing the number of
/// passes its robot has made at its waypoint; returns the steps that read another value than the
/// loops in order would have given them, and counts the steps run.
long stepsThatReadOutOfOrder(int passes, int robots, long steps, int threads, long& ran) {
  std::vector<std::atomic<int>> grid(static_cast<std::size_t>(robots * steps));
  for (auto& g : grid) g.store(0);
  const auto at = [&](long k, int r) -> std::atomic<int>& { return grid[static_cast<std::size_t>(k * robots + r)]; };
  std::atomic<long> wrong{0}, count{0};
  forEachStepInLoopOrder(passes, robots, steps, threads, [&](int pass, int r, long k) {
    // Uneven work, so that the threads drift apart.
    volatile double sink = 0.0;
    for (long w = 0; w < ((k * 7 + r * 13) % 5) * 2000; ++w) sink = sink + 1.0;
    bool ok = at(k, r).load() == pass;
    for (int j = 0; j < robots; ++j) {
      if (j != r) ok = ok && at(k, j).load() == (j < r ? pass + 1 : pass);
    }
    if (k > 0) ok = ok && at(k - 1, r).load() == pass + 1;
    if (k + 1 < steps) ok = ok && at(k + 1, r).load() == pass;
    if (!ok) ++wrong;
    at(k, r).store(pass + 1);
    ++count;
    return true;
  });
  ran = count.load();
  return wrong.load();
}

TEST(Wavefront, EveryStepReadsWhatTheLoopsInOrderGiveIt) {
  for (const int robots : {2, 3, 5}) {
    for (const int threads : {1, 2, 3}) {
      long ran = 0;
      EXPECT_EQ(stepsThatReadOutOfOrder(3, robots, 200, threads, ran), 0) << robots << " robots, " << threads << " threads";
      EXPECT_EQ(ran, 3L * robots * 200) << robots << " robots, " << threads << " threads";
    }
  }
}

TEST(Wavefront, AStepThatStopsStopsEveryThread) {
  std::atomic<long> count{0};
  forEachStepInLoopOrder(3, 4, 100, 2, [&](int, int r, long k) {
    ++count;
    return !(r == 1 && k == 50);
  });
  // Robot 1's step 50 stops it; robot 0 may run ahead by a pass at most, the others wait on 1.
  EXPECT_LT(count.load(), 3L * 4 * 100);
}

TEST(Wavefront, AnExceptionReachesTheCaller) {
  EXPECT_THROW(forEachStepInLoopOrder(2, 3, 50, 2,
                                      [&](int, int r, long k) {
                                        if (r == 2 && k == 10) throw std::runtime_error("step failed");
                                        return true;
                                      }),
               std::runtime_error);
}

}  // namespace
}  // namespace m3plan::redundancy::detail
