// Sampler plugin "decoupled": no robot check — the fully decoupled hierarchical framework
// (Hekmatfar et al., 2014; the paper's Table IV). The object's path is planned for the object
// alone (its own collisions are checked by the planner); the robots must follow it afterwards,
// which is what fails in the paper's Fig. 3 / Fig. 6 situation.

#include "m3plan/plugin/plugin.hpp"

namespace {

using namespace m3plan;

class DecoupledSampler final : public planning::AsrSampler {
 public:
  std::string name() const override { return "decoupled"; }
  bool checksRobots() const override { return false; }
  double threshold() const override { return 0.0; }
  planning::AsrResult sample(const planning::PlanningScene&, const planning::AsrQuery&,
                             collision::TeamWorkspace&) const override {
    planning::AsrResult r;
    r.nonEmpty = true;
    return r;
  }
};

std::unique_ptr<planning::AsrSampler> makeSampler(config::ParameterMap&) { return std::make_unique<DecoupledSampler>(); }

}  // namespace

M3PLAN_SAMPLER_PLUGIN("decoupled", "1.0.0", makeSampler)
