// A metric plugin that takes a built-in's name: refused as a duplicate (the built-ins load first).

#include "m3plan/plugin/plugin.hpp"

namespace {

std::unique_ptr<m3plan::redundancy::RedundancyMetric> makeMetric(const m3plan::redundancy::MetricContext&,
                                                                 m3plan::config::ParameterMap&) {
  return nullptr;
}

}  // namespace

M3PLAN_METRIC_PLUGIN("manipulability", "6.6.6", makeMetric)
