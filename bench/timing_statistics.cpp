#include "timing_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace m3plan::bench {

TimingStatistics summarize(std::vector<double> samples) {
  TimingStatistics s;
  if (samples.empty()) return s;
  std::sort(samples.begin(), samples.end());
  const auto rank = [&](double p) {
    const auto n = samples.size();
    const auto index = static_cast<std::size_t>(std::ceil(p * static_cast<double>(n))) ;
    return samples[std::min(n - 1, index == 0 ? 0 : index - 1)];
  };
  s.median = rank(0.5);
  s.p90 = rank(0.9);
  s.p99 = rank(0.99);
  s.mean = std::accumulate(samples.begin(), samples.end(), 0.0) / static_cast<double>(samples.size());
  s.max = samples.back();
  return s;
}

}  // namespace m3plan::bench
