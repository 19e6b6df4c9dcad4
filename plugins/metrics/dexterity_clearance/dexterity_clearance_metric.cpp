// Metric plugin "dexterity_clearance": f_RC,i = μ · B, the paper's metric without the formation
// factor. For teams that may re-form around the object (any base placement that keeps the arm
// dexterous and the base away from obstacles is as good as the start's), e.g. when the start
// formation is a poor fit for a narrow passage.

#include "m3plan/plugin/plugin.hpp"

namespace {

using namespace m3plan;

class DexterityClearanceMetric final : public redundancy::RedundancyMetric {
 public:
  DexterityClearanceMetric(const redundancy::MetricContext& context, int samples, double safeClearance)
      : context_(context), scale_(context.checker->team(), samples), safeClearance_(safeClearance) {}

  std::string name() const override { return "dexterity_clearance"; }

  redundancy::MetricValue evaluate(const redundancy::MetricInput& in) const override {
    redundancy::MetricValue v;
    v.dexterity = scale_.dexterity(in.robot, in.frames);
    v.formation = 1.0;
    v.clearance = redundancy::clearanceFactor(context_, in.robot, in.q.head<3>(), safeClearance_);
    v.value = v.dexterity * v.clearance;
    return v;
  }

  /// B: μ ≤ 1 whatever the arm does.
  double baseUpperBound(const redundancy::BaseBoundInput& in) const override {
    return redundancy::clearanceFactor(context_, in.robot, in.base, safeClearance_);
  }

 private:
  redundancy::MetricContext context_;
  redundancy::DexterityScale scale_;
  double safeClearance_;
};

std::unique_ptr<redundancy::RedundancyMetric> makeMetric(const redundancy::MetricContext& context,
                                                         config::ParameterMap& config) {
  const int samples = redundancy::DexterityScale::readSamples(config);
  const double safe = config.number("safe_clearance", 0.5);
  if (!(safe > 0.0)) config.fail("safe_clearance", "must be > 0");
  return std::make_unique<DexterityClearanceMetric>(context, samples, safe);
}

}  // namespace

M3PLAN_METRIC_PLUGIN("dexterity_clearance", "1.0.0", makeMetric)
