#pragma once
/// \file
/// \brief ObjectMotionPlanner: the centralized layer (paper, Alg. 1) and the decentralized layer
/// after it, end to end: object path with OMPL under fCC, robot trajectories by Eq. (13),
/// validation.

#include <atomic>
#include <memory>
#include <string>
#include <vector>

#include "m3plan/planning/asr_sampler.hpp"
#include "m3plan/planning/plan_params.hpp"
#include "m3plan/planning/plan_progress.hpp"
#include "m3plan/planning/plan_result.hpp"
#include "m3plan/planning/transport_planner.hpp"

namespace m3plan::planning {

/// \brief Plans cooperative transports on one scene with one compatibility condition. The
/// planner is immutable; every plan() call owns its planner instances and workspaces, so one
/// planner may serve concurrent calls.
class ObjectMotionPlanner : public TransportPlanner {
 public:
  ObjectMotionPlanner(PlanningScene scene, std::shared_ptr<const AsrSampler> sampler);

  /// \brief Alg. 1 with the sampler's fCC, then the decentralized layer and the end-to-end
  /// validation. Validity of an object state: object collision-free and, for every robot, the
  /// ASR non-empty. Edges: object collision at `edgeResolution`, and every robot follows its
  /// witness along the edge by warm-started IK (no jumps, no collision, closed chain). Several
  /// instances race when `threads` > 1; the first validated path wins. `cancel` (may be null) is
  /// polled by every long loop; once it is set, or the time limit has passed, the call returns
  /// within a few milliseconds. `progress` (may be null) receives the running counters.
  PlanResult plan(const PlanParams& params, const std::atomic<bool>* cancel = nullptr,
                  PlanProgress* progress = nullptr) const override;

  /// \brief The scene.
  const PlanningScene& scene() const override { return scene_; }

 private:
  PlanningScene scene_;
  std::shared_ptr<const AsrSampler> sampler_;
};

/// \brief Names of the OMPL geometric planners plan() accepts.
std::vector<std::string> availablePlanners();

}  // namespace m3plan::planning
