// The racers' finishing gate: one racer finishes at a time; waiters block while it finishes and
// go on when it ends or when a stop is requested.

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "planning/finishing_gate.hpp"

namespace m3plan::planning::detail {
namespace {

const auto kNever = [] { return false; };

TEST(FinishingGate, DoesNotBlockWhileNoRacerFinishes) {
  FinishingGate gate;
  EXPECT_EQ(gate.waitWhileFinishing(kNever), 0.0);
  {
    ASSERT_TRUE(gate.beginAlone(kNever));
    const FinishingScope scope(gate);
  }
  EXPECT_EQ(gate.waitWhileFinishing(kNever), 0.0);  // the scope ended
}

TEST(FinishingGate, AWaiterGoesOnOnlyWhenTheFinishingRacerEnds) {
  FinishingGate gate;
  std::atomic<bool> ended{false}, returnedBeforeEnd{false};
  ASSERT_TRUE(gate.beginAlone(kNever));
  std::thread waiter([&] {
    gate.waitWhileFinishing(kNever);
    returnedBeforeEnd = !ended.load();
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(30));
  ended = true;
  gate.end();
  waiter.join();
  EXPECT_FALSE(returnedBeforeEnd);
}

TEST(FinishingGate, AStopReleasesTheWaitersWhileTheRacerStillFinishes) {
  FinishingGate gate;
  std::atomic<bool> stop{false}, returnedBeforeStop{false};
  ASSERT_TRUE(gate.beginAlone(kNever));
  const FinishingScope scope(gate);  // never ends during the test
  std::thread waiter([&] {
    gate.waitWhileFinishing([&] { return stop.load(); });
    returnedBeforeStop = !stop.load();
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(30));
  stop = true;  // no notification: the waiter must poll
  waiter.join();
  EXPECT_FALSE(returnedBeforeStop);
}

TEST(FinishingGate, ASecondRacerBeginsOnlyOnceTheFirstEnds) {
  FinishingGate gate;
  std::atomic<bool> ended{false}, begunBeforeEnd{false}, begun{false};
  ASSERT_TRUE(gate.beginAlone(kNever));
  std::thread second([&] {
    begun = gate.beginAlone(kNever);
    begunBeforeEnd = !ended.load();
    gate.end();
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(30));
  ended = true;
  gate.end();
  second.join();
  EXPECT_TRUE(begun.load());
  EXPECT_FALSE(begunBeforeEnd.load());
  EXPECT_EQ(gate.waitWhileFinishing(kNever), 0.0);  // both ended
}

TEST(FinishingGate, AStopEndsTheWaitToBeginWithoutBeginning) {
  FinishingGate gate;
  std::atomic<bool> stop{false}, begun{true}, returnedBeforeStop{false};
  ASSERT_TRUE(gate.beginAlone(kNever));
  std::thread second([&] {
    begun = gate.beginAlone([&] { return stop.load(); });
    returnedBeforeStop = !stop.load();
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(30));
  stop = true;
  second.join();
  EXPECT_FALSE(begun.load());
  EXPECT_FALSE(returnedBeforeStop.load());
  gate.end();
  EXPECT_EQ(gate.waitWhileFinishing(kNever), 0.0);  // the second never began
}

}  // namespace
}  // namespace m3plan::planning::detail
