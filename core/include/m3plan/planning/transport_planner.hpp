#pragma once
/// \file
/// \brief TransportPlanner: what every planning framework offers its callers — SCHF
/// (ObjectMotionPlanner) and the fully centralized baselines (baselines/) — so that the server
/// and the benchmark run any of them the same way.

#include <atomic>

#include "m3plan/planning/plan_params.hpp"
#include "m3plan/planning/plan_progress.hpp"
#include "m3plan/planning/plan_result.hpp"
#include "m3plan/planning/planning_scene.hpp"

namespace m3plan::planning {

/// \brief Plans a cooperative transport on one scene. Immutable: every plan() call owns its
/// planner instances and workspaces, so concurrent calls are safe.
class TransportPlanner {
 public:
  virtual ~TransportPlanner();
  /// \brief A validated composite path from the problem's start to its goal, or a status saying
  /// why not. `cancel` (may be null) ends the call within milliseconds once set; `progress`
  /// (may be null) receives running counters.
  virtual PlanResult plan(const PlanParams& params, const std::atomic<bool>* cancel = nullptr,
                          PlanProgress* progress = nullptr) const = 0;
  /// \brief The scene planned on.
  virtual const PlanningScene& scene() const = 0;
};

}  // namespace m3plan::planning
