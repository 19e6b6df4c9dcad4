#pragma once
/// \file
/// \brief fCC := f_RC,i > thres — the semi-coupled hierarchical framework (SCHF, Alg. 2).

#include "m3plan/planning/asr_sampler.hpp"

namespace m3plan::planning {

/// \brief isASREmpty of Alg. 2: base samples in the reach region of the grasp, first witness
/// with a collision-free IK solution and f_RC,i > thres wins.
class SemiCoupledSampler final : public AsrSampler {
 public:
  explicit SemiCoupledSampler(AsrParams params = {});
  std::string name() const override { return "semi_coupled"; }
  bool checksRobots() const override { return true; }
  double threshold() const override { return params_.threshold; }
  AsrResult sample(const PlanningScene& scene, const AsrQuery& query, collision::TeamWorkspace& ws) const override;

 private:
  AsrParams params_;
};

}  // namespace m3plan::planning
