// A minimal metric plugin to copy: f_RC,i = μ · L^e, with L the arm's joint-limit margin
// (1 with every joint mid-range, 0 with one at a limit) and e the `exponent` parameter. Rename the metric, change evaluate(),
// keep the factory and the macro. See docs/plugins.md.

#include <algorithm>
#include <cmath>

#include "m3plan/plugin/plugin.hpp"

namespace {

using namespace m3plan;

class JointLimitMarginMetric final : public redundancy::RedundancyMetric {
 public:
  JointLimitMarginMetric(const redundancy::MetricContext& context, double exponent)
      : context_(context), scale_(context.checker->team(), redundancy::DexterityScale::kDefaultSamples), exponent_(exponent) {}

  std::string name() const override { return "joint_limit_margin"; }

  redundancy::MetricValue evaluate(const redundancy::MetricInput& in) const override {
    const auto& robot = *context_.checker->team().members[static_cast<std::size_t>(in.robot)].robot;
    double margin = 1.0;
    for (int j = 0; j < robot.armDof(); ++j) {
      const auto& joint = robot.armJoints()[static_cast<std::size_t>(j)];
      if (joint.continuous || !(joint.upper > joint.lower)) continue;
      const double q = in.q[kBaseDof + j];
      // 4 (q − lo)(hi − q) / (hi − lo)²: a parabola, 1 mid-range and 0 at either limit.
      const double m = 4.0 * (q - joint.lower) * (joint.upper - q) / ((joint.upper - joint.lower) * (joint.upper - joint.lower));
      margin = std::min(margin, std::clamp(m, 0.0, 1.0));
    }
    redundancy::MetricValue v;
    v.dexterity = scale_.dexterity(in.robot, in.frames);
    v.formation = 1.0;  // not used by this metric
    v.clearance = 1.0;  // not used by this metric
    v.value = v.dexterity * std::pow(margin, exponent_);
    return v;
  }

 private:
  redundancy::MetricContext context_;
  redundancy::DexterityScale scale_;
  double exponent_;
};

// The factory: read the parameters (any key not read here is refused), validate, build.
std::unique_ptr<redundancy::RedundancyMetric> makeMetric(const redundancy::MetricContext& context,
                                                         config::ParameterMap& config) {
  const double exponent = config.number("exponent", 0.5);
  if (!(exponent > 0.0)) config.fail("exponent", "must be > 0");
  return std::make_unique<JointLimitMarginMetric>(context, exponent);
}

}  // namespace

M3PLAN_METRIC_PLUGIN("joint_limit_margin", "0.1.0", makeMetric)
