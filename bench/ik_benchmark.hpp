#pragma once
/// \file
/// \brief `m3plan-bench ik`: FK, Jacobian and IK speed and IK success on reachable poses.

#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "m3plan/kinematics/inverse_kinematics.hpp"

namespace m3plan::bench {

/// \brief What the IK benchmark runs.
struct IkBenchmarkOptions {
  /// \brief Robot description YAML.
  std::string robotPath;
  /// \brief Number of reachable target poses (FK of uniformly random in-limit arm configurations).
  int samples = 10000;
  /// \brief Seed of the target sampler.
  std::uint64_t seed = 1;
  /// \brief Base fixed (the paper's computeIK) or whole-body IK.
  kinematics::IkMode mode = kinematics::IkMode::BaseFixed;
  /// \brief Base fixed only: solveIkClosedForm first, solveIk where it returns nothing (as the ASR
  /// samplers do).
  bool closedForm = false;
  /// \brief Solver parameters (defaults: the library's).
  kinematics::IkParams ik;
};

/// \brief Runs the benchmark and returns its report (see docs/benchmarks.md for the fields).
nlohmann::json runIkBenchmark(const IkBenchmarkOptions& options);

}  // namespace m3plan::bench
