#pragma once
// Racing planner instances yield the cores to one that is turning its object path into a plan.
// Internal to core/planning.

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <functional>
#include <mutex>

namespace m3plan::planning::detail {

/// One racer at a time finishes (between beginAlone() and end(): simplification, the
/// decentralized layer, validation) while the others block — in waitWhileFinishing() as they
/// search, or in beginAlone() when they found a path at the same moment. The finishing racer
/// spreads its edge checks' robots and its decentralized layer over all of the plan's threads,
/// and a racer that kept searching or finishing beside it would take one of their cores. The
/// waiters go on when it ends (its path failed and the race continues) or as soon as
/// `stopRequested` (it succeeded, the deadline passed, or the caller cancelled).
class FinishingGate {
 public:
  void end() {
    {
      std::lock_guard lock(mutex_);  // a waiter between its test and its wait must not miss this
      finishing_.fetch_sub(1, std::memory_order_acq_rel);
    }
    finished_.notify_all();
  }
  /// Waits until no racer finishes, then begins finishing (end() when done); false, without
  /// beginning, once `stopRequested`.
  bool beginAlone(const std::function<bool()>& stopRequested) {
    std::unique_lock lock(mutex_);
    while (finishing_.load(std::memory_order_acquire) > 0) {
      if (stopRequested()) return false;
      finished_.wait_for(lock, std::chrono::milliseconds(2));
    }
    if (stopRequested()) return false;
    finishing_.fetch_add(1, std::memory_order_acq_rel);
    return true;
  }
  /// Returns the seconds it blocked (0 when no racer is finishing).
  double waitWhileFinishing(const std::function<bool()>& stopRequested) {
    if (finishing_.load(std::memory_order_acquire) == 0) return 0.0;
    const auto t0 = std::chrono::steady_clock::now();
    std::unique_lock lock(mutex_);
    // Polled as well, because the deadline and the caller's cancel flag do not notify.
    while (finishing_.load(std::memory_order_acquire) > 0 && !stopRequested()) {
      finished_.wait_for(lock, std::chrono::milliseconds(2));
    }
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }

 private:
  std::atomic<int> finishing_{0};
  std::mutex mutex_;
  std::condition_variable finished_;
};

/// end() on destruction, for a racer that beginAlone() let in.
class FinishingScope {
 public:
  explicit FinishingScope(FinishingGate& gate) : gate_(gate) {}
  ~FinishingScope() { gate_.end(); }
  FinishingScope(const FinishingScope&) = delete;
  FinishingScope& operator=(const FinishingScope&) = delete;

 private:
  FinishingGate& gate_;
};

}  // namespace m3plan::planning::detail
