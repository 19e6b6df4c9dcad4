#pragma once
/// \file
/// \brief The built-in compatibility conditions by name.

#include <memory>
#include <string>
#include <vector>

#include "m3plan/planning/asr_sampler.hpp"

namespace m3plan::planning {

/// \brief "semi_coupled" (alias "schf"), "decoupled" or "centralized" with `params`; throws
/// std::invalid_argument naming the valid ones for any other name.
std::shared_ptr<const AsrSampler> makeBuiltinSampler(const std::string& name, const AsrParams& params = {});

/// \brief The names makeBuiltinSampler accepts (without aliases).
std::vector<std::string> builtinSamplerNames();

}  // namespace m3plan::planning
