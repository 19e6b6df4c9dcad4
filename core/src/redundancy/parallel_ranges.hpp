#pragma once
// Splitting independent per-interval work of the path post-processing (and the path validation's
// per-waypoint checks) over a few threads. Internal to core.

#include <algorithm>
#include <cstddef>
#include <exception>
#include <thread>
#include <vector>

namespace m3plan::redundancy::detail {

/// Calls work(begin, end) on `threads` contiguous pieces of [0, count), each on its own thread
/// (the first on the caller's); with one thread, or little to split, on the caller's alone. The
/// first exception a piece throws is rethrown once all have ended. `work` must only write what
/// belongs to its own indices.
template <class Work>
void forEachRange(std::size_t count, int threads, const Work& work) {
  const std::size_t pieces = std::clamp<std::size_t>(static_cast<std::size_t>(std::max(threads, 1)), 1, std::max<std::size_t>(count / 16, 1));
  if (pieces <= 1) {
    work(std::size_t{0}, count);
    return;
  }
  std::vector<std::exception_ptr> errors(pieces);
  const auto run = [&](std::size_t piece) {
    try {
      work(count * piece / pieces, count * (piece + 1) / pieces);
    } catch (...) {
      errors[piece] = std::current_exception();
    }
  };
  std::vector<std::thread> helpers;
  helpers.reserve(pieces - 1);
  for (std::size_t piece = 1; piece < pieces; ++piece) helpers.emplace_back(run, piece);
  run(0);
  for (auto& h : helpers) h.join();
  for (const auto& e : errors) {
    if (e) std::rethrow_exception(e);
  }
}

}  // namespace m3plan::redundancy::detail
