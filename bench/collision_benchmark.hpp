#pragma once
/// \file
/// \brief `m3plan-bench collision`: speed of the collision queries on a scene.

#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

namespace m3plan::bench {

/// \brief What the collision benchmark runs.
struct CollisionBenchmarkOptions {
  /// \brief Problem file.
  std::string scenePath;
  /// \brief Queries of each kind.
  int samples = 10000;
  /// \brief Seed of the sampler.
  std::uint64_t seed = 1;
};

/// \brief Runs the benchmark: robot (all links vs octree), object vs octree and base clearance,
/// each on uniformly random poses in the workspace (robots: random base and in-limit arm), with
/// and without the distance-field prefilter.
nlohmann::json runCollisionBenchmark(const CollisionBenchmarkOptions& options);

}  // namespace m3plan::bench
