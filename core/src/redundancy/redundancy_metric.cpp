#include "m3plan/redundancy/redundancy_metric.hpp"

namespace m3plan::redundancy {

// Out of line: the vtable and type info live in libm3plan_core only, so plugins loaded with
// RTLD_LOCAL share them with the host (dynamic_cast, sanitizer type checks).
RedundancyMetric::~RedundancyMetric() = default;

}  // namespace m3plan::redundancy
