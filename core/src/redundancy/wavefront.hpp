#pragma once
// Running the steps of three nested loops — passes, robots, waypoints — on a few threads with
// the one-thread result, where a step reads its own robot's state and every robot's state at its
// own waypoint. Internal to core/redundancy.

#include <algorithm>
#include <atomic>
#include <exception>
#include <limits>
#include <thread>
#include <utility>
#include <vector>

namespace m3plan::redundancy::detail {

/// Calls step(pass, robot, k) for every pass < passes, robot < robots and k < steps, as the
/// loops `for pass, for robot, for k` would, on up to `threads` threads (robot r on thread
/// r mod threads, each thread taking its steps in that order). A step (p, r, k) may read robot
/// r's state anywhere and any robot's state at k, and write robot r's state at k: it starts only
/// once every robot before r has finished (p, ·, k) and every robot after r has finished
/// (p − 1, ·, k), so that it reads what it would read one step at a time, and the result is the
/// loops' own. `step` returns false to stop every thread (e.g. cancelled); the first exception a
/// step throws stops them too and is rethrown once all have ended.
template <class Step>
void forEachStepInLoopOrder(int passes, int robots, long steps, int threads, const Step& step) {
  if (passes <= 0 || robots <= 0 || steps <= 0) return;
  const int workers = std::clamp(threads, 1, robots);
  if (workers == 1) {
    for (int pass = 0; pass < passes; ++pass) {
      for (int r = 0; r < robots; ++r) {
        for (long k = 0; k < steps; ++k) {
          if (!step(pass, r, k)) return;
        }
      }
    }
    return;
  }
  std::vector<std::atomic<long>> done(static_cast<std::size_t>(robots));  // steps each robot has finished
  for (auto& d : done) d.store(0);
  std::atomic<bool> stop{false};
  std::vector<std::exception_ptr> errors(static_cast<std::size_t>(workers));
  // The first robot that has not finished the steps robot r's step k of pass p needs, and how many
  // it has finished; -1 when none (the step may run).
  const auto blocker = [&](int pass, int r, long k) -> std::pair<int, long> {
    for (int j = 0; j < robots; ++j) {
      if (j == r) continue;
      const long needed = (j < r ? pass : pass - 1) * steps + k + 1;
      if (needed <= 0) continue;
      if (const long finished = done[static_cast<std::size_t>(j)].load(std::memory_order_acquire); finished < needed) return {j, finished};
    }
    return {-1, 0};
  };
  // Stopping wakes every waiting thread: the counts jump past any step.
  const auto stopAll = [&] {
    stop = true;
    for (auto& d : done) {
      d.store(std::numeric_limits<long>::max(), std::memory_order_release);
      d.notify_all();
    }
  };
  const auto work = [&](int worker) {
    try {
      for (int pass = 0; pass < passes; ++pass) {
        for (int r = worker; r < robots; r += workers) {
          for (long k = 0; k < steps; ++k) {
            // Spin a little (the robot ahead is usually a step away), then sleep until its count
            // changes, so that a wait costs no core when plans share the machine.
            for (int spins = 0;; ++spins) {
              if (stop.load(std::memory_order_acquire)) return;
              const auto [j, finished] = blocker(pass, r, k);
              if (j < 0) break;
              if (spins > 64) done[static_cast<std::size_t>(j)].wait(finished, std::memory_order_acquire);
            }
            // A count seen past any step is a stop's (set after `stop`): not a step to take.
            if (stop.load(std::memory_order_acquire)) return;
            if (!step(pass, r, k)) {
              stopAll();
              return;
            }
            // Only this thread counts robot r's steps, but a stop may have set the count past any
            // step meanwhile: that must stay (a waiting thread would else wait for ever).
            auto& mine = done[static_cast<std::size_t>(r)];
            long before = pass * steps + k;
            if (mine.compare_exchange_strong(before, before + 1, std::memory_order_release, std::memory_order_relaxed)) {
              mine.notify_all();
            }
          }
        }
      }
    } catch (...) {
      errors[static_cast<std::size_t>(worker)] = std::current_exception();
      stopAll();
    }
  };
  std::vector<std::thread> helpers;
  helpers.reserve(static_cast<std::size_t>(workers - 1));
  for (int w = 1; w < workers; ++w) helpers.emplace_back(work, w);
  work(0);
  for (auto& h : helpers) h.join();
  for (const auto& e : errors) {
    if (e) std::rethrow_exception(e);
  }
}

}  // namespace m3plan::redundancy::detail
