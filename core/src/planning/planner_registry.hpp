#pragma once
// The OMPL geometric planners selectable by name, seeded (seeded_ompl.hpp), and the helpers
// every planner user in core needs: the SCHF object planner and the composite-space baselines
// pick from the same list. Internal to core.

#include <cstdint>
#include <functional>
#include <map>
#include <string>

#include <ompl/base/Planner.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>

namespace m3plan::planning::detail {

/// How to make a registered planner, seeded.
using PlannerFactory = std::function<ompl::base::PlannerPtr(const ompl::base::SpaceInformationPtr&, std::uint32_t)>;

/// A registered planner: how to make one, and whether it is asymptotically optimal (then
/// PlanParams::optimizeTime lets its search go on improving the path it found).
struct PlannerEntry {
  PlannerFactory make;
  bool optimal = false;
};

/// Every planner by name (availablePlanners() lists the keys).
const std::map<std::string, PlannerEntry>& plannerFactories();

/// Path length in the state space's distance, with informed sampling by rejection: OMPL's direct
/// informed sampler takes only real-vector and SE(2)/SE(3) spaces, not the compound object
/// space, and BIT* asks for one.
class PathLengthWithRejectionSampling : public ompl::base::PathLengthOptimizationObjective {
 public:
  using ompl::base::PathLengthOptimizationObjective::PathLengthOptimizationObjective;
  ompl::base::InformedSamplerPtr allocInformedStateSampler(const ompl::base::ProblemDefinitionPtr& problem,
                                                           unsigned int maxCalls) const override;
};

/// Whether an asymptotically optimal planner has a solution yet, read from its "best cost"
/// progress property (RRT*, PRM*, BIT* publish one; infinite until the first solution).
bool hasFoundSolution(const ompl::base::Planner& planner);

}  // namespace m3plan::planning::detail
