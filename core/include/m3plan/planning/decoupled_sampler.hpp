#pragma once
/// \file
/// \brief No robot check — the fully decoupled hierarchical framework (Hekmatfar et al., 2014;
/// paper, Table IV): the object's path is planned for the object alone.

#include "m3plan/planning/asr_sampler.hpp"

namespace m3plan::planning {

/// \brief Accepts every grasp without looking at the robots.
class DecoupledSampler final : public AsrSampler {
 public:
  std::string name() const override { return "decoupled"; }
  bool checksRobots() const override { return false; }
  double threshold() const override { return 0.0; }
  AsrResult sample(const PlanningScene&, const AsrQuery&, collision::TeamWorkspace&) const override {
    AsrResult r;
    r.nonEmpty = true;
    return r;
  }
};

}  // namespace m3plan::planning
