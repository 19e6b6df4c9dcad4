#pragma once
/// \file
/// \brief Building planning scenes and samplers from plugins chosen by name: the entry points
/// the bench, the command-line tools and the server share.

#include <iosfwd>
#include <memory>
#include <string>

#include "m3plan/baselines/constrained_composite_planner.hpp"
#include "m3plan/planning/planning_scene.hpp"
#include "m3plan/planning/transport_planner.hpp"
#include "m3plan/plugin_host/plugin_registry.hpp"

namespace m3plan::plugin_host {

/// \brief A plugin chosen by name, with its parameters (YAML or JSON text; empty = defaults).
struct PluginChoice {
  std::string name;
  std::string config;
};

/// \brief The default metric: μ · F · B (paper, Eq. (16)).
inline constexpr const char* kDefaultMetric = "dexterity_formation_obstacle";
/// \brief The default fCC: SCHF's f_RC,i > thres (Alg. 2).
inline constexpr const char* kDefaultSampler = "semi_coupled";

/// \brief PluginRegistry::load over pluginSearchPath(configured), writing every refused library
/// and missing directory to `log` (every loaded plugin too when `verbose`). For programs.
PluginRegistry loadPlugins(const std::vector<std::filesystem::path>& configured, std::ostream& log,
                           bool verbose = false);

/// \brief The sampler plugin of a framework's name: "schf" → "semi_coupled"; the fully
/// centralized baselines "pj", "at", "tb" → "semi_coupled" too (it gives their goal
/// configuration); "virtual" → "virtual_structure" (the virtual-structure baseline); the others
/// ("semi_coupled", "decoupled", "centralized", or any plugin's name) are themselves.
std::string frameworkSampler(const std::string& framework);

/// \brief The fully centralized baselines' names: "pj", "at", "tb" (baselines/).
std::vector<std::string> compositeFrameworks();

/// \brief The planner of a framework on `scene`: a ConstrainedCompositePlanner for "pj", "at",
/// "tb" (with `sampler` for the goal configuration and `composite` as its parameters, the method
/// the framework's), else SCHF's ObjectMotionPlanner with `sampler` as its fCC.
std::unique_ptr<planning::TransportPlanner> createTransportPlanner(planning::PlanningScene scene, const std::string& framework,
                                                                   std::shared_ptr<const planning::AsrSampler> sampler,
                                                                   const baselines::ConstrainedParams& composite = {});

/// \brief PlanningScene::create with the metric plugin `metric`. Throws PluginError.
planning::PlanningScene createPlanningScene(const PluginRegistry& registry,
                                            std::shared_ptr<const world::Problem> problem,
                                            const PluginChoice& metric = {kDefaultMetric, ""},
                                            const collision::CollisionParams& collisionParams = {});

/// \brief As above, on a collision world built for the problem's environment (shared).
planning::PlanningScene createPlanningScene(const PluginRegistry& registry,
                                            std::shared_ptr<const world::Problem> problem,
                                            std::shared_ptr<const collision::CollisionWorld> world,
                                            const PluginChoice& metric = {kDefaultMetric, ""});

}  // namespace m3plan::plugin_host
