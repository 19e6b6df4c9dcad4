#pragma once
/// \file
/// \brief `m3plan-bench scaling`: how SCHF and PJ grow with the team size (the paper's Appendix
/// C: O(n) for SCHF's per-robot projections, O(n³) for the centralized one). A corridor problem
/// is generated for each n — one long bar, UR5- and iiwa-class robots alternating along both
/// sides — and the time per validity check and per plan is measured for both frameworks, with the
/// exponent of a log–log fit.

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace m3plan::bench {

/// \brief What `scaling` measures.
struct ScalingOptions {
  std::vector<int> robots = {2, 3, 4, 6, 8};
  /// \brief Validity checks timed per framework and n.
  int checks = 200;
  /// \brief Plans per framework and n (0: checks only).
  int plans = 3;
  /// \brief Time limit of each plan [s].
  double planTime = 30.0;
  /// \brief The robot descriptions (ur5_omni.yaml, iiwa14_omni.yaml).
  std::string robotsDir = "configs/robots";
  /// \brief One JSON line per framework and n (scripts/plot_tables.py --scaling); empty = none.
  std::string outFile;
  std::uint64_t seed = 1;
};

/// \brief Runs it; the summary carries the rows and the fitted exponents.
nlohmann::json runScalingBenchmark(const ScalingOptions& options);

}  // namespace m3plan::bench
