#pragma once
/// \file
/// \brief `m3plan-bench load-robot`: how long a mesh robot takes to load (meshes read, hulls
/// built), on a generated robot of a given size or on a description file.

#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

namespace m3plan::bench {

/// \brief What the robot-loading benchmark runs.
struct RobotLoadBenchmarkOptions {
  /// \brief A robot description to load; empty: generate a robot of `links` mesh links.
  std::string robotPath;
  /// \brief Generated robot: links with a mesh each (base, 6 arm links, the rest fixed parts).
  int links = 30;
  /// \brief Generated robot: polygon segments of its round meshes (28: about 2 MB in all).
  int segments = 28;
  /// \brief Loads timed after the first.
  int repeats = 20;
};

/// \brief Times the first load in this process (assimp's first use included) and the median of
/// `repeats` more, and reports the mesh bytes and triangles.
nlohmann::json runRobotLoadBenchmark(const RobotLoadBenchmarkOptions& options);

}  // namespace m3plan::bench
