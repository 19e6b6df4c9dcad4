#include "m3plan/plugin_host/planning_setup.hpp"

#include <ostream>

#include "m3plan/planning/object_motion_planner.hpp"

namespace m3plan::plugin_host {

PluginRegistry loadPlugins(const std::vector<std::filesystem::path>& configured, std::ostream& log, bool verbose) {
  return PluginRegistry::load(pluginSearchPath(configured), [&log, verbose](const std::string& line) {
    if (verbose || !line.starts_with("plugin loaded")) log << line << '\n';
  });
}

std::string frameworkSampler(const std::string& framework) {
  if (framework == "virtual") return "virtual_structure";
  return framework == "schf" || baselines::constrainedMethodOf(framework) ? kDefaultSampler : framework;
}

std::vector<std::string> compositeFrameworks() {
  std::vector<std::string> names;
  for (auto m : {baselines::ConstrainedMethod::Projection, baselines::ConstrainedMethod::Atlas,
                 baselines::ConstrainedMethod::TangentBundle}) {
    names.emplace_back(baselines::frameworkName(m));
  }
  return names;
}

std::unique_ptr<planning::TransportPlanner> createTransportPlanner(planning::PlanningScene scene, const std::string& framework,
                                                                   std::shared_ptr<const planning::AsrSampler> sampler,
                                                                   const baselines::ConstrainedParams& composite) {
  if (const auto method = baselines::constrainedMethodOf(framework)) {
    baselines::ConstrainedParams params = composite;
    params.method = *method;
    return std::make_unique<baselines::ConstrainedCompositePlanner>(std::move(scene), std::move(sampler), params);
  }
  return std::make_unique<planning::ObjectMotionPlanner>(std::move(scene), std::move(sampler));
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
