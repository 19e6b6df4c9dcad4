#pragma once
// Derived seeds (racing instances, retries, shortcuts): a splitmix-style mix of two words, so that
// neighbouring inputs give unrelated streams. Internal to core.

#include <cstdint>

namespace m3plan::planning::detail {

inline std::uint64_t mix(std::uint64_t a, std::uint64_t b) {
  std::uint64_t z = a ^ (b + 0x9e3779b97f4a7c15ULL + (a << 6) + (a >> 2));
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

}  // namespace m3plan::planning::detail
