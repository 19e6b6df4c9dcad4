#pragma once
// Shipped scenes and small worlds for the world and collision tests. Loading a scene builds its
// octree and distance fields (~0.3 s), so each is loaded once per test executable.

#include <map>
#include <memory>
#include <mutex>

#include "common/test_robots.hpp"
#include "m3plan/collision/scene_collision_checker.hpp"
#include "m3plan/world/problem.hpp"

namespace m3plan::test {

inline std::filesystem::path scenePath(const std::string& name) {
  return sourceDir() / "configs" / "scenes" / (name + ".yaml");
}

/// A shipped scene with its collision checker, loaded once.
struct LoadedScene {
  world::Problem problem;
  std::shared_ptr<const collision::CollisionWorld> world;
  std::shared_ptr<const collision::SceneCollisionChecker> checker;
};

inline const LoadedScene& shippedScene(const std::string& name) {
  static std::mutex mutex;
  static std::map<std::string, std::unique_ptr<LoadedScene>> cache;
  std::lock_guard lock(mutex);
  auto& slot = cache[name];
  if (!slot) {
    slot = std::make_unique<LoadedScene>();
    slot->problem = world::loadProblem(scenePath(name));
    slot->world = std::make_shared<const collision::CollisionWorld>(slot->problem.environment);
    slot->checker = std::make_shared<const collision::SceneCollisionChecker>(slot->world, slot->problem.team,
                                                                           slot->problem.object);
  }
  return *slot;
}

}  // namespace m3plan::test
