#pragma once
/// \file
/// \brief PlanningScene: a problem with its collision checker and redundancy metric, shared
/// read-only by every planning call on it.

#include <functional>
#include <memory>

#include "m3plan/collision/scene_collision_checker.hpp"
#include "m3plan/redundancy/metric_context.hpp"
#include "m3plan/redundancy/redundancy_metric.hpp"
#include "m3plan/world/problem.hpp"

namespace m3plan::planning {

/// \brief Builds the metric of a scene from its context (e.g. a metric plugin's factory).
using MetricFactory =
    std::function<std::shared_ptr<const redundancy::RedundancyMetric>(const redundancy::MetricContext& context)>;

/// \brief Immutable bundle of what the planners read.
struct PlanningScene {
  std::shared_ptr<const world::Problem> problem;
  std::shared_ptr<const collision::SceneCollisionChecker> checker;
  std::shared_ptr<const redundancy::RedundancyMetric> metric;

  /// \brief Builds the collision world and checker for `problem`, then the metric with
  /// `makeMetric` (context: the checker and the formation of the problem's start). Throws
  /// std::invalid_argument when the factory returns no metric; the factory's own exceptions
  /// propagate. Plugin users call plugin_host::createPlanningScene instead.
  static PlanningScene create(std::shared_ptr<const world::Problem> problem, const MetricFactory& makeMetric,
                              const collision::CollisionParams& collisionParams = {});

  /// \brief As create(), on a collision world already built for the problem's environment (a
  /// server shares one per environment between the requests that use it). Throws
  /// std::invalid_argument when `world` is null or was built for another environment.
  static PlanningScene create(std::shared_ptr<const world::Problem> problem,
                              std::shared_ptr<const collision::CollisionWorld> world, const MetricFactory& makeMetric);
};

}  // namespace m3plan::planning
