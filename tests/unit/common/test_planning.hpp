#pragma once
// Planning scenes for the redundancy and planning tests, built once per executable.

#include <map>
#include <memory>
#include <mutex>

#include "common/test_scenes.hpp"
#include "m3plan/planning/asr_search.hpp"
#include "m3plan/plugin_host/planning_setup.hpp"

namespace m3plan::test {

/// The built-in plugins of this build (<build>/lib/m3plan/plugins), loaded once.
inline const plugin_host::PluginRegistry& builtinPlugins() {
  static const plugin_host::PluginRegistry registry =
      plugin_host::PluginRegistry::load({plugin_host::builtinPluginDirectory()});
  return registry;
}

/// A sampler plugin ("schf" = "semi_coupled") with `params`.
inline std::shared_ptr<const planning::AsrSampler> makeSampler(const std::string& framework,
                                                               const planning::AsrParams& params = {}) {
  const std::string name = plugin_host::frameworkSampler(framework);
  return builtinPlugins().createSampler(name, name == "decoupled" ? "" : planning::formatAsrParams(params));
}

inline const planning::PlanningScene& planningScene(const std::filesystem::path& path) {
  static std::mutex mutex;
  static std::map<std::string, std::unique_ptr<planning::PlanningScene>> cache;
  std::lock_guard lock(mutex);
  auto& slot = cache[path.string()];
  if (!slot) {
    auto problem = std::make_shared<const world::Problem>(world::loadProblem(path));
    slot = std::make_unique<planning::PlanningScene>(plugin_host::createPlanningScene(builtinPlugins(), problem));
  }
  return *slot;
}

inline const planning::PlanningScene& shippedPlanningScene(const std::string& name) {
  return planningScene(scenePath(name));
}

inline std::filesystem::path testDataPath(const std::string& file) { return sourceDir() / "tests" / "data" / file; }

}  // namespace m3plan::test
