// Sampler plugin "semi_coupled": fCC := f_RC,i > thres, the semi-coupled hierarchical framework
// (SCHF, Alg. 2 isASREmpty). The first collision-free witness above the threshold proves the
// allowed sampling region non-empty.

#include "m3plan/plugin/plugin.hpp"

namespace {

using namespace m3plan;

class SemiCoupledSampler final : public planning::RobotCheckingSampler {
 public:
  using RobotCheckingSampler::RobotCheckingSampler;
  std::string name() const override { return "semi_coupled"; }

  planning::AsrResult sample(const planning::PlanningScene& scene, const planning::AsrQuery& query,
                             collision::TeamWorkspace& ws) const override {
    return planning::searchAllowedSamplingRegion(
        scene, query, params(), ws,
        [](const planning::BaseCandidate& c, planning::AsrResult& result) {
          result.nonEmpty = true;
          result.witness = c.q;
          result.metric = c.metric;
          return false;  // Alg. 2: the first witness proves the region non-empty
        },
        [this](const planning::AsrResult&) { return params().threshold; });
  }
};

std::unique_ptr<planning::AsrSampler> makeSampler(config::ParameterMap& config) {
  return std::make_unique<SemiCoupledSampler>(planning::readAsrParams(config));
}

}  // namespace

M3PLAN_SAMPLER_PLUGIN("semi_coupled", "1.0.0", makeSampler)
