// The release thread: releaseLater returns before the object's destructor has run, and
// waitForReleases returns only after it has.

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <future>
#include <memory>
#include <thread>

#include "m3plan/planning/deferred_release.hpp"

namespace m3plan::planning {
namespace {

/// Its destructor blocks until `proceed` is set, then records that it ran and on which thread.
struct SlowToDestroy {
  SlowToDestroy(std::shared_future<void> p, std::atomic<bool>& d, std::thread::id& on) : proceed(std::move(p)), destroyed(d), destroyedOn(on) {}
  SlowToDestroy(const SlowToDestroy&) = delete;
  std::shared_future<void> proceed;
  std::atomic<bool>& destroyed;
  std::thread::id& destroyedOn;
  ~SlowToDestroy() {
    proceed.wait();
    destroyedOn = std::this_thread::get_id();
    destroyed = true;
  }
};

TEST(DeferredRelease, TheCallerDoesNotWaitForTheDestructor) {
  std::promise<void> proceed;
  std::atomic<bool> destroyed{false};
  std::thread::id destroyedOn;
  auto object = std::make_shared<SlowToDestroy>(proceed.get_future().share(), destroyed, destroyedOn);
  releaseLater(std::move(object));
  EXPECT_FALSE(object);
  // The destructor is blocked: had releaseLater run it here, this line would never be reached.
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  EXPECT_FALSE(destroyed.load());
  proceed.set_value();
  waitForReleases();
  EXPECT_TRUE(destroyed.load());
  EXPECT_NE(destroyedOn, std::this_thread::get_id());
}

TEST(DeferredRelease, AnObjectStillSharedElsewhereLivesOn) {
  std::promise<void> proceed;
  proceed.set_value();
  std::atomic<bool> destroyed{false};
  std::thread::id destroyedOn;
  auto object = std::make_shared<SlowToDestroy>(proceed.get_future().share(), destroyed, destroyedOn);
  releaseLater(object);  // a copy: the test keeps its reference
  waitForReleases();
  EXPECT_FALSE(destroyed.load());
  object.reset();  // the last reference, here
  EXPECT_TRUE(destroyed.load());
  EXPECT_EQ(destroyedOn, std::this_thread::get_id());
}

TEST(DeferredRelease, NullIsIgnoredAndWaitingWithNothingQueuedReturns) {
  releaseLater(nullptr);
  waitForReleases();
  SUCCEED();
}

}  // namespace
}  // namespace m3plan::planning
