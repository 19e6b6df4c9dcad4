#include "start_check.hpp"

#include <algorithm>
#include <sstream>

#include "m3plan/collision/state_check.hpp"

namespace m3plan::planning::detail {

std::string startRefusal(const PlanningScene& scene, const PlanParams& params) {
  const auto& problem = *scene.problem;
  collision::TeamWorkspace ws(*problem.team);
  const auto report = collision::checkCompositeState(*scene.checker, problem.startObjectPose, problem.startConfigurations,
                                                     params.closedChainTolerance, &problem.objectBounds, ws);
  if (!report.valid()) return report.summary();
  const double minClearance = params.resolver.tracking.minBaseClearance;
  for (int i = 0; i < problem.team->size(); ++i) {
    const JointVector& q = problem.startConfigurations[static_cast<std::size_t>(i)];
    if (const double d = scene.checker->baseClearance(i, q[0], q[1], q[2]); d < minClearance) {
      std::ostringstream why;
      why.precision(3);
      why << "robot '" << problem.team->members[static_cast<std::size_t>(i)].name << "': the base is " << std::fixed
          << std::max(d, 0.0) << " m from an obstacle or the workspace edge at the start, closer than min_base_clearance ("
          << minClearance << " m)";
      return why.str();
    }
  }
  return "";
}

}  // namespace m3plan::planning::detail
