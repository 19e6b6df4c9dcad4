#include "helper_crew.hpp"

#include <chrono>

namespace m3plan::planning::detail {
namespace {

using Clock = std::chrono::steady_clock;

void relax() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#elif defined(__aarch64__)
  asm volatile("yield");
#endif
}

/// Waits until `value` differs from `seen`: spinning while `spinning` holds, and for up to
/// `spin` after that (the next call usually comes within tens of microseconds), then asleep, so
/// that an idle crew costs no core.
template <class T>
T awaitChange(const std::atomic<T>& value, T seen, const std::atomic<bool>& spinning, std::chrono::microseconds spin) {
  auto until = Clock::now() + spin;
  for (int n = 0;; ++n) {
    const T now = value.load(std::memory_order_acquire);
    if (now != seen) return now;
    relax();
    if ((n & 255) == 255) {
      const auto t = Clock::now();
      if (spinning.load(std::memory_order_relaxed)) {
        until = t + spin;
      } else if (t > until) {
        break;
      }
    }
  }
  for (;;) {
    value.wait(seen, std::memory_order_acquire);
    const T now = value.load(std::memory_order_acquire);
    if (now != seen) return now;
  }
}

}  // namespace

HelperCrew::HelperCrew(int helpers) : errors_(static_cast<std::size_t>(std::max(helpers, 0)) + 1) {
  threads_.reserve(static_cast<std::size_t>(std::max(helpers, 0)));
  for (int w = 1; w <= helpers; ++w) threads_.emplace_back(&HelperCrew::serve, this, w);
}

HelperCrew::~HelperCrew() {
  quit_.store(true, std::memory_order_release);
  generation_.fetch_add(1, std::memory_order_acq_rel);
  generation_.notify_all();
  for (auto& t : threads_) t.join();
}

void HelperCrew::serve(int worker) {
  unsigned seen = 0;
  for (;;) {
    seen = awaitChange(generation_, seen, onShift_, std::chrono::microseconds(50));
    if (quit_.load(std::memory_order_acquire)) return;
    try {
      (*job_)(worker);
    } catch (...) {
      errors_[static_cast<std::size_t>(worker)] = std::current_exception();
    }
    if (busy_.fetch_sub(1, std::memory_order_acq_rel) == 1) busy_.notify_one();
  }
}

void HelperCrew::beginShift() { onShift_.store(true, std::memory_order_relaxed); }

void HelperCrew::endShift() { onShift_.store(false, std::memory_order_relaxed); }

void HelperCrew::run(const std::function<void(int)>& work) {
  for (auto& e : errors_) e = nullptr;
  if (!threads_.empty()) {
    job_ = &work;
    busy_.store(static_cast<int>(threads_.size()), std::memory_order_relaxed);
    generation_.fetch_add(1, std::memory_order_acq_rel);  // publishes job_ and busy_
    generation_.notify_all();
  }
  try {
    work(0);
  } catch (...) {
    errors_[0] = std::current_exception();
  }
  for (int left = busy_.load(std::memory_order_acquire); left != 0;) {
    left = awaitChange(busy_, left, onShift_, std::chrono::microseconds(50));
  }
  for (const auto& e : errors_) {
    if (e) std::rethrow_exception(e);
  }
}

}  // namespace m3plan::planning::detail
