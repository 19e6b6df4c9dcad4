#pragma once
// Threads kept ready for short pieces of work split by robot. While one racer simplifies its
// object path the others wait (FinishingGate), so their cores are idle; a crew lets the finishing
// racer use them for the edge checks' robot following, hundreds of calls of 0.1–2 ms each, where
// starting threads per call would cost as much as it saves. Internal to core/planning.

#include <atomic>
#include <exception>
#include <functional>
#include <thread>
#include <vector>

namespace m3plan::planning::detail {

class HelperCrew {
 public:
  /// Starts `helpers` threads (none for 0); they sleep until run() gives them work.
  explicit HelperCrew(int helpers);
  ~HelperCrew();
  HelperCrew(const HelperCrew&) = delete;
  HelperCrew& operator=(const HelperCrew&) = delete;

  /// The helpers and the caller.
  int workers() const { return static_cast<int>(threads_.size()) + 1; }

  /// Calls work(w) for every w < workers(), work(0) on the caller's thread, and returns once all
  /// have returned; the first exception one threw is rethrown then. Not reentrant; one caller.
  void run(const std::function<void(int)>& work);

  /// While a shift lasts the helpers wait for work spinning, not asleep: waking a sleeping thread
  /// took ~70 µs here, as long as a whole edge's following. Begin one only while the crew's cores
  /// are otherwise idle — the planner's while the other racers sleep at the finishing gate, so
  /// that a plan keeps within its threads when plans share the machine — and end it when they
  /// are wanted again (the helpers then sleep).
  void beginShift();
  void endShift();

 private:
  void serve(int worker);

  std::vector<std::thread> threads_;
  const std::function<void(int)>* job_ = nullptr;
  std::vector<std::exception_ptr> errors_;
  std::atomic<unsigned> generation_{0};  ///< counts run() calls; a helper works once per count
  std::atomic<int> busy_{0};             ///< helpers still working on the current run
  std::atomic<bool> quit_{false};
  std::atomic<bool> onShift_{false};
};

}  // namespace m3plan::planning::detail
