#include "m3plan/planning/planning_scene.hpp"

#include "m3plan/redundancy/dexterity_formation_obstacle_metric.hpp"

namespace m3plan::planning {

PlanningScene PlanningScene::create(std::shared_ptr<const world::Problem> problem,
                                    std::shared_ptr<const redundancy::RedundancyMetric> metric,
                                    const collision::CollisionParams& collisionParams) {
  PlanningScene scene;
  auto world = std::make_shared<const collision::CollisionWorld>(problem->environment, collisionParams);
  scene.checker = std::make_shared<const collision::SceneCollisionChecker>(world, problem->team, problem->object);
  if (!metric) {
    metric = std::make_shared<const redundancy::DexterityFormationObstacleMetric>(
        scene.checker, redundancy::NominalFormation::fromConfiguration(*problem->team, problem->startObjectPose,
                                                                       problem->startConfigurations));
  }
  scene.metric = std::move(metric);
  scene.problem = std::move(problem);
  return scene;
}

}  // namespace m3plan::planning
