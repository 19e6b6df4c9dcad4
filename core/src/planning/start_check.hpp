#pragma once
// The start's checks every framework makes before it plans (Alg. 1: the start must be a valid
// composite configuration): the full composite check and every base's clearance. Internal to core.

#include <string>

#include "m3plan/planning/plan_params.hpp"
#include "m3plan/planning/planning_scene.hpp"

namespace m3plan::planning::detail {

/// Why the problem's start cannot be planned from (InvalidStart's message), or empty.
std::string startRefusal(const PlanningScene& scene, const PlanParams& params);

}  // namespace m3plan::planning::detail
