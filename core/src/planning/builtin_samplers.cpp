#include "m3plan/planning/builtin_samplers.hpp"

#include <stdexcept>

#include "m3plan/planning/centralized_sampler.hpp"
#include "m3plan/planning/decoupled_sampler.hpp"
#include "m3plan/planning/semi_coupled_sampler.hpp"

namespace m3plan::planning {

std::vector<std::string> builtinSamplerNames() { return {"semi_coupled", "decoupled", "centralized"}; }

std::shared_ptr<const AsrSampler> makeBuiltinSampler(const std::string& name, const AsrParams& params) {
  if (name == "semi_coupled" || name == "schf") return std::make_shared<const SemiCoupledSampler>(params);
  if (name == "decoupled") return std::make_shared<const DecoupledSampler>();
  if (name == "centralized") return std::make_shared<const CentralizedSampler>(params);
  throw std::invalid_argument("unknown sampler '" + name + "' (available: semi_coupled, decoupled, centralized)");
}

}  // namespace m3plan::planning
