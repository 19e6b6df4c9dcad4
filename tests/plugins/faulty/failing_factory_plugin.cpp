// A metric plugin whose factory always refuses: creating it fails with the plugin's message.

#include "m3plan/plugin/plugin.hpp"

namespace {

std::unique_ptr<m3plan::redundancy::RedundancyMetric> makeMetric(const m3plan::redundancy::MetricContext&,
                                                                 m3plan::config::ParameterMap&) {
  throw std::runtime_error("licence server unreachable (deliberate test failure)");
}

}  // namespace

M3PLAN_METRIC_PLUGIN("failing_factory", "0.0.1", makeMetric)
