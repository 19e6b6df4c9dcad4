#include "m3plan/plugin_host/planning_setup.hpp"

#include <ostream>

namespace m3plan::plugin_host {

PluginRegistry loadPlugins(const std::vector<std::filesystem::path>& configured, std::ostream& log, bool verbose) {
  return PluginRegistry::load(pluginSearchPath(configured), [&log, verbose](const std::string& line) {
    if (verbose || !line.starts_with("plugin loaded")) log << line << '\n';
  });
}

std::string frameworkSampler(const std::string& framework) {
  return framework == "schf" ? kDefaultSampler : framework;
}

planning::PlanningScene createPlanningScene(const PluginRegistry& registry,
                                            std::shared_ptr<const world::Problem> problem,
                                            const PluginChoice& metric,
                                            const collision::CollisionParams& collisionParams) {
  return planning::PlanningScene::create(
      std::move(problem),
      [&](const redundancy::MetricContext& context) { return registry.createMetric(metric.name, context, metric.config); },
      collisionParams);
}

planning::PlanningScene createPlanningScene(const PluginRegistry& registry,
                                            std::shared_ptr<const world::Problem> problem,
                                            std::shared_ptr<const collision::CollisionWorld> world,
                                            const PluginChoice& metric) {
  return planning::PlanningScene::create(
      std::move(problem), std::move(world),
      [&](const redundancy::MetricContext& context) { return registry.createMetric(metric.name, context, metric.config); });
}

}  // namespace m3plan::plugin_host
