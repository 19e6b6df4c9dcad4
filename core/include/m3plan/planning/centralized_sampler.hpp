#pragma once
/// \file
/// \brief fCC := argmax f_RC,i — the fully centralized framework of the paper's Sec. III-A:
/// every sample is optimised (all maxSample base samples are evaluated, the best witness kept).

#include "m3plan/planning/asr_sampler.hpp"

namespace m3plan::planning {

/// \brief Evaluates every base sample and returns the best valid one (f_RC,i > thres).
class CentralizedSampler final : public AsrSampler {
 public:
  explicit CentralizedSampler(AsrParams params = {});
  std::string name() const override { return "centralized"; }
  bool checksRobots() const override { return true; }
  double threshold() const override { return params_.threshold; }
  AsrResult sample(const PlanningScene& scene, const AsrQuery& query, collision::TeamWorkspace& ws) const override;

 private:
  AsrParams params_;
};

}  // namespace m3plan::planning
