// A metric plugin that misbehaves at run time, as configured: mode "throw" throws from
// evaluate(), "nan" returns NaN, "out_of_range" returns 1.5. The host must count each as a
// failed (invalid) sample, never crash. Mode "sleep" blocks every call for `sleep_s` seconds and
// then answers 0.9: a plugin call that outlasts the plan's budget.

#include <chrono>
#include <limits>
#include <thread>

#include "m3plan/plugin/plugin.hpp"

namespace {

using namespace m3plan;

class MisbehavingMetric final : public redundancy::RedundancyMetric {
 public:
  MisbehavingMetric(std::string mode, double sleepSeconds) : mode_(std::move(mode)), sleepSeconds_(sleepSeconds) {}
  std::string name() const override { return "misbehaving"; }
  redundancy::MetricValue evaluate(const redundancy::MetricInput&) const override {
    if (mode_ == "throw") throw std::runtime_error("deliberate failure inside the plugin");
    redundancy::MetricValue v;
    if (mode_ == "sleep") std::this_thread::sleep_for(std::chrono::duration<double>(sleepSeconds_));
    v.value = mode_ == "nan" ? std::numeric_limits<double>::quiet_NaN() : mode_ == "sleep" ? 0.9 : 1.5;
    v.dexterity = v.formation = v.clearance = v.value;
    return v;
  }

 private:
  std::string mode_;
  double sleepSeconds_;
};

std::unique_ptr<redundancy::RedundancyMetric> makeMetric(const redundancy::MetricContext&, config::ParameterMap& config) {
  const std::string mode = config.text("mode", "throw");
  if (mode != "throw" && mode != "nan" && mode != "out_of_range" && mode != "sleep") {
    config.fail("mode", "expected throw, nan, out_of_range or sleep");
  }
  const double sleepSeconds = config.number("sleep_s", 0.5);
  return std::make_unique<MisbehavingMetric>(mode, sleepSeconds);
}

}  // namespace

M3PLAN_METRIC_PLUGIN("misbehaving", "0.0.1", makeMetric)
