// A metric plugin that misbehaves at run time, as configured: mode "throw" throws from
// evaluate(), "nan" returns NaN, "out_of_range" returns 1.5. The host must count each as a
// failed (invalid) sample, never crash.

#include <limits>

#include "m3plan/plugin/plugin.hpp"

namespace {

using namespace m3plan;

class MisbehavingMetric final : public redundancy::RedundancyMetric {
 public:
  explicit MisbehavingMetric(std::string mode) : mode_(std::move(mode)) {}
  std::string name() const override { return "misbehaving"; }
  redundancy::MetricValue evaluate(const redundancy::MetricInput&) const override {
    if (mode_ == "throw") throw std::runtime_error("deliberate failure inside the plugin");
    redundancy::MetricValue v;
    v.value = mode_ == "nan" ? std::numeric_limits<double>::quiet_NaN() : 1.5;
    v.dexterity = v.formation = v.clearance = v.value;
    return v;
  }

 private:
  std::string mode_;
};

std::unique_ptr<redundancy::RedundancyMetric> makeMetric(const redundancy::MetricContext&, config::ParameterMap& config) {
  const std::string mode = config.text("mode", "throw");
  if (mode != "throw" && mode != "nan" && mode != "out_of_range") config.fail("mode", "expected throw, nan or out_of_range");
  return std::make_unique<MisbehavingMetric>(mode);
}

}  // namespace

M3PLAN_METRIC_PLUGIN("misbehaving", "0.0.1", makeMetric)
