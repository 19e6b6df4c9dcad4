// Sampler plugin "centralized": fCC := argmax f_RC,i, the fully centralized framework of the
// paper's Sec. III-A. Every one of the maxSample base samples is evaluated and the best valid
// witness (f_RC,i > thres) is kept: optimal witnesses, at maxSample times SCHF's cost.

#include <algorithm>

#include "m3plan/plugin/plugin.hpp"

namespace {

using namespace m3plan;

class CentralizedSampler final : public planning::RobotCheckingSampler {
 public:
  using RobotCheckingSampler::RobotCheckingSampler;
  std::string name() const override { return "centralized"; }

  planning::AsrResult sample(const planning::PlanningScene& scene, const planning::AsrQuery& query,
                             collision::TeamWorkspace& ws) const override {
    return planning::searchAllowedSamplingRegion(
        scene, query, params(), ws,
        [](const planning::BaseCandidate& c, planning::AsrResult& result) {
          result.nonEmpty = true;  // c beat the bar, so it is the best so far
          result.witness = c.q;
          result.metric = c.metric;
          return true;  // argmax: keep looking through every sample
        },
        // The bar rises to the best value found, so only better candidates reach the visitor
        // (and bases whose upper bound cannot beat it skip their IK).
        [this](const planning::AsrResult& result) {
          return result.nonEmpty ? std::max(params().threshold, result.metric.value) : params().threshold;
        });
  }
};

std::unique_ptr<planning::AsrSampler> makeSampler(config::ParameterMap& config) {
  return std::make_unique<CentralizedSampler>(planning::readAsrParams(config));
}

}  // namespace

M3PLAN_SAMPLER_PLUGIN("centralized", "1.0.0", makeSampler)
