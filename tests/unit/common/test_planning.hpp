#pragma once
// Planning scenes for the redundancy and planning tests, built once per executable.

#include <map>
#include <memory>
#include <mutex>

#include "common/test_scenes.hpp"
#include "m3plan/planning/planning_scene.hpp"

namespace m3plan::test {

inline const planning::PlanningScene& planningScene(const std::filesystem::path& path) {
  static std::mutex mutex;
  static std::map<std::string, std::unique_ptr<planning::PlanningScene>> cache;
  std::lock_guard lock(mutex);
  auto& slot = cache[path.string()];
  if (!slot) {
    auto problem = std::make_shared<const world::Problem>(world::loadProblem(path));
    slot = std::make_unique<planning::PlanningScene>(planning::PlanningScene::create(problem));
  }
  return *slot;
}

inline const planning::PlanningScene& shippedPlanningScene(const std::string& name) {
  return planningScene(scenePath(name));
}

inline std::filesystem::path testDataPath(const std::string& file) { return sourceDir() / "tests" / "data" / file; }

}  // namespace m3plan::test
