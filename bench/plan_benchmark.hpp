#pragma once
/// \file
/// \brief `m3plan-bench plan`: repeated planning runs on a scene, one JSON report.

#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

namespace m3plan::bench {

/// \brief What the planning benchmark runs.
struct PlanBenchmarkOptions {
  std::string scenePath;
  std::string framework = "schf";   ///< schf (semi_coupled), decoupled, centralized
  std::string planner = "RRTConnect";
  int runs = 10;
  double timeLimit = 30.0;          ///< per run [s]
  std::uint64_t seed = 1;           ///< run k uses seed + k
  int threads = 0;                  ///< 0 = all hardware threads
  double threshold = 0.4;           ///< thres of Eq. (15)
};

/// \brief Runs the benchmark: `runs` (per run: success (validated), time_s, path_length, min_frc,
/// status, timing breakdown) and `summary` (runs, success, median_time_s, …).
nlohmann::json runPlanBenchmark(const PlanBenchmarkOptions& options);

}  // namespace m3plan::bench
