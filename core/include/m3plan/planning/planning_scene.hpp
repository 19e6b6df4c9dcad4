#pragma once
/// \file
/// \brief PlanningScene: a problem with its collision checker and redundancy metric, shared
/// read-only by every planning call on it.

#include <memory>

#include "m3plan/collision/scene_collision_checker.hpp"
#include "m3plan/redundancy/redundancy_metric.hpp"
#include "m3plan/world/problem.hpp"

namespace m3plan::planning {

/// \brief Immutable bundle of what the planners read.
struct PlanningScene {
  std::shared_ptr<const world::Problem> problem;
  std::shared_ptr<const collision::SceneCollisionChecker> checker;
  std::shared_ptr<const redundancy::RedundancyMetric> metric;

  /// \brief Builds the collision world and checker for `problem` and, when `metric` is null, the
  /// default metric (μ·F·B with the formation of the problem's start).
  static PlanningScene create(std::shared_ptr<const world::Problem> problem,
                              std::shared_ptr<const redundancy::RedundancyMetric> metric = nullptr,
                              const collision::CollisionParams& collisionParams = {});
};

}  // namespace m3plan::planning
