// Metric plugin "manipulability": f_RC,i = μ alone (arm manipulability over its maximum). The
// base may go anywhere its collision checks allow: no formation, no clearance preference. F and
// B are reported as 1 (not used).

#include "m3plan/plugin/plugin.hpp"

namespace {

using namespace m3plan;

class ManipulabilityMetric final : public redundancy::RedundancyMetric {
 public:
  ManipulabilityMetric(const redundancy::MetricContext& context, int samples)
      : context_(context), scale_(context.checker->team(), samples) {}

  std::string name() const override { return "manipulability"; }

  redundancy::MetricValue evaluate(const redundancy::MetricInput& in) const override {
    redundancy::MetricValue v;
    v.dexterity = scale_.dexterity(in.robot, in.frames);
    v.formation = 1.0;
    v.clearance = 1.0;
    v.value = v.dexterity;
    return v;
  }

 private:
  redundancy::MetricContext context_;  // keeps the team DexterityScale refers to alive
  redundancy::DexterityScale scale_;
};

std::unique_ptr<redundancy::RedundancyMetric> makeMetric(const redundancy::MetricContext& context,
                                                         config::ParameterMap& config) {
  const int samples = redundancy::DexterityScale::readSamples(config);
  return std::make_unique<ManipulabilityMetric>(context, samples);
}

}  // namespace

M3PLAN_METRIC_PLUGIN("manipulability", "1.0.0", makeMetric)
