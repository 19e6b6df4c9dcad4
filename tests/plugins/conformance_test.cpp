// The conformance suites (plugins/include/m3plan/plugin/conformance/) run against every
// built-in plugin and the template.

#include "m3plan/plugin/conformance/metric_conformance.hpp"
#include "m3plan/plugin/conformance/sampler_conformance.hpp"
#include "m3plan/plugin_host/plugin_registry.hpp"

#include <sstream>

namespace m3plan::plugin::conformance {
namespace {

const std::filesystem::path kScene = std::filesystem::path(M3PLAN_SOURCE_DIR) / "configs/scenes/a.yaml";

std::string testName(const ::testing::TestParamInfo<PluginUnderTest>& info) {
  std::ostringstream name;
  name << info.param.name << '_' << info.index;
  return name.str();
}

PluginUnderTest builtin(const std::string& name, const std::string& config = {}) {
  return {name, config, {plugin_host::builtinPluginDirectory()}, kScene};
}

INSTANTIATE_TEST_SUITE_P(
    Builtins, MetricConformance,
    ::testing::Values(builtin("dexterity_formation_obstacle"), builtin("manipulability"),
                      builtin("dexterity_clearance", "safe_clearance: 0.8")),
    testName);

INSTANTIATE_TEST_SUITE_P(Template, MetricConformance,
                         ::testing::Values(PluginUnderTest{"joint_limit_margin",
                                                           "",
                                                           {plugin_host::builtinPluginDirectory(),
                                                            M3PLAN_TEMPLATE_PLUGIN_DIR},
                                                           kScene}),
                         testName);

INSTANTIATE_TEST_SUITE_P(Builtins, SamplerConformance,
                         ::testing::Values(builtin("semi_coupled"), builtin("decoupled"),
                                           builtin("centralized", "max_samples: 60"),
                                           builtin("semi_coupled", "low_discrepancy: true\nthreshold: 0.3")),
                         testName);

}  // namespace
}  // namespace m3plan::plugin::conformance
