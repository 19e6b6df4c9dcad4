#pragma once
/// \file
/// \brief The redundancy metric along a plan, per robot against time: μ, F, B and f_RC with the
/// threshold (the paper's Fig. 9 and 11). PNG or SVG (Cairo).

#include <filesystem>
#include <string>
#include <vector>

#include "m3plan/redundancy/metric_value.hpp"

namespace m3plan::render {

/// \brief One robot's metric along the plan.
struct MetricSeries {
  std::string robot;
  std::vector<redundancy::MetricValue> values;  ///< one per time
};

/// \brief One panel per robot (stacked), each with μ, F, B and f_RC against `times` [s] and the
/// threshold dashed. Throws std::runtime_error when the file cannot be written.
void plotMetrics(const std::vector<double>& times, const std::vector<MetricSeries>& robots, double threshold,
                 const std::filesystem::path& file, const std::string& title = {});

}  // namespace m3plan::render
