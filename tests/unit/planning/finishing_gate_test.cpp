// The racers' finishing gate: waiters block while a racer finishes and go on when it ends or when
// a stop is requested.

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
  { const FinishingScope scope(gate); }
  EXPECT_EQ(gate.waitWhileFinishing(kNever), 0.0);  // the scope ended
}

TEST(FinishingGate, AWaiterGoesOnOnlyWhenTheFinishingRacerEnds) {
  FinishingGate gate;
  std::atomic<bool> ended{false}, returnedBeforeEnd{false};
  gate.begin();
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

TEST(FinishingGate, TwoFinishingRacersHoldTheGateUntilBothEnd) {
  FinishingGate gate;
  std::atomic<int> ends{0};
  std::atomic<int> endsSeen{-1};
  gate.begin();
  gate.begin();
  std::thread waiter([&] {
    gate.waitWhileFinishing(kNever);
    endsSeen = ends.load();
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ++ends;
  gate.end();
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ++ends;
  gate.end();
  waiter.join();
  EXPECT_EQ(endsSeen.load(), 2);
}

}  // namespace
}  // namespace m3plan::planning::detail
