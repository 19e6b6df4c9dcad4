#include "m3plan/planning/planning_scene.hpp"

#include <stdexcept>

namespace m3plan::planning {

PlanningScene PlanningScene::create(std::shared_ptr<const world::Problem> problem, const MetricFactory& makeMetric,
                                    const collision::CollisionParams& collisionParams) {
  if (!problem) throw std::invalid_argument("planning scene: no problem");
  auto world = std::make_shared<const collision::CollisionWorld>(problem->environment, collisionParams);
  return create(std::move(problem), std::move(world), makeMetric);
}

PlanningScene PlanningScene::create(std::shared_ptr<const world::Problem> problem,
                                    std::shared_ptr<const collision::CollisionWorld> world, const MetricFactory& makeMetric) {
  if (!problem) throw std::invalid_argument("planning scene: no problem");
  if (!makeMetric) throw std::invalid_argument("planning scene: no metric factory");
  if (!world || &world->environment() != problem->environment.get()) {
    throw std::invalid_argument("planning scene: the collision world is not the problem's environment");
  }
  PlanningScene scene;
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
