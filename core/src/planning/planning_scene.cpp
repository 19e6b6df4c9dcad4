#include "m3plan/planning/planning_scene.hpp"

#include <stdexcept>

namespace m3plan::planning {

PlanningScene PlanningScene::create(std::shared_ptr<const world::Problem> problem, const MetricFactory& makeMetric,
                                    const collision::CollisionParams& collisionParams) {
  if (!problem) throw std::invalid_argument("planning scene: no problem");
  if (!makeMetric) throw std::invalid_argument("planning scene: no metric factory");
  PlanningScene scene;
  auto world = std::make_shared<const collision::CollisionWorld>(problem->environment, collisionParams);
  scene.checker = std::make_shared<const collision::SceneCollisionChecker>(world, problem->team, problem->object);
  redundancy::MetricContext context{problem, scene.checker,
                                    redundancy::NominalFormation::fromConfiguration(
                                        *problem->team, problem->startObjectPose, problem->startConfigurations)};
  scene.metric = makeMetric(context);
  if (!scene.metric) throw std::invalid_argument("planning scene: the metric factory returned no metric");
  scene.problem = std::move(problem);
  return scene;
}

}  // namespace m3plan::planning
