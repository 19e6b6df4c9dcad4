#pragma once
/// \file
/// \brief Order statistics of measured durations for the benchmark reports.

#include <vector>

namespace m3plan::bench {

/// \brief Median, tail and mean of a set of samples (any unit; the caller's).
struct TimingStatistics {
  double median = 0.0;
  double p90 = 0.0;
  double p99 = 0.0;
  double mean = 0.0;
  double max = 0.0;
};

/// \brief Statistics of `samples` (nearest-rank percentiles); all zero when empty.
TimingStatistics summarize(std::vector<double> samples);

}  // namespace m3plan::bench
