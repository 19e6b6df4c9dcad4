#pragma once
/// \file
/// \brief What the conformance suites run on: a problem file, the plugin directories to load,
/// and the plugin under test. Shared by metric_conformance.hpp and sampler_conformance.hpp.

#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <ostream>
#include <string>
#include <vector>

#include "m3plan/plugin_host/planning_setup.hpp"
#include "m3plan/world/problem.hpp"

namespace m3plan::plugin::conformance {

/// \brief One plugin to check: its name, its parameters, where it is, and the scene to use.
struct PluginUnderTest {
  std::string name;
  std::string config;
  std::vector<std::filesystem::path> directories;  ///< loaded in order (built-ins first)
  std::filesystem::path problemFile;               ///< a problem with an obstacle on the ground
};

inline std::ostream& operator<<(std::ostream& out, const PluginUnderTest& p) { return out << p.name; }

/// \brief The registry and problem of one PluginUnderTest, loaded once per process.
struct ConformanceFixture {
  plugin_host::PluginRegistry registry;
  std::shared_ptr<const world::Problem> problem;
  planning::PlanningScene defaultScene;  ///< with the default metric (for sampler checks)

  static const ConformanceFixture& of(const PluginUnderTest& p) {
    static std::mutex mutex;
    static std::map<std::string, std::unique_ptr<ConformanceFixture>> cache;
    std::lock_guard lock(mutex);
    std::string key = p.problemFile.string();
    for (const auto& d : p.directories) {
      key += '|';
      key += d.string();
    }
    auto& slot = cache[key];
    if (!slot) {
      slot = std::make_unique<ConformanceFixture>();
      slot->registry = plugin_host::PluginRegistry::load(p.directories);
      slot->problem = std::make_shared<const world::Problem>(world::loadProblem(p.problemFile));
      slot->defaultScene = plugin_host::createPlanningScene(slot->registry, slot->problem);
    }
    return *slot;
  }
};

}  // namespace m3plan::plugin::conformance
