#pragma once
/// \file
/// \brief Everything a plugin author needs: the interfaces (the same ones core uses), the
/// configuration reader and one macro that exports a metric or sampler factory through the C
/// ABI of abi.h. The macro's glue keeps exceptions inside the plugin: a factory that throws
/// becomes an error message, and a metric that throws while planning becomes an invalid sample.
///
/// \code
/// std::unique_ptr<m3plan::redundancy::RedundancyMetric> makeMyMetric(
///     const m3plan::redundancy::MetricContext& context, m3plan::config::ParameterMap& config);
/// M3PLAN_METRIC_PLUGIN("my_metric", "1.0.0", makeMyMetric)
/// \endcode

#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>

#include "m3plan/config/parameter_map.hpp"
#include "m3plan/planning/asr_sampler.hpp"
#include "m3plan/planning/asr_search.hpp"
#include "m3plan/plugin/abi.h"
#include "m3plan/redundancy/metric_context.hpp"
#include "m3plan/redundancy/metric_factors.hpp"
#include "m3plan/redundancy/redundancy_metric.hpp"

#include "m3plan/version.hpp"

#ifndef M3PLAN_PLUGIN_BUILD_ID
/// What built the plugin (override with -DM3PLAN_PLUGIN_BUILD_ID="...", e.g. a git hash).
#define M3PLAN_PLUGIN_BUILD_ID "m3plan " M3PLAN_VERSION_STRING ", gcc " __VERSION__
#endif

namespace m3plan::plugin {

/// \brief Factory of a metric plugin: reads its parameters (unread keys are refused after it
/// returns) and builds the metric for one scene. May throw; the glue turns it into an error.
using MetricFactoryFn = std::unique_ptr<redundancy::RedundancyMetric> (*)(const redundancy::MetricContext&,
                                                                          config::ParameterMap&);
/// \brief Factory of a sampler plugin (scene-independent: the scene comes with every query).
using SamplerFactoryFn = std::unique_ptr<planning::AsrSampler> (*)(config::ParameterMap&);

namespace detail {

/// Wraps the plugin's metric so that nothing it throws leaves the library.
class ContainedMetric final : public redundancy::RedundancyMetric {
 public:
  explicit ContainedMetric(std::unique_ptr<redundancy::RedundancyMetric> inner) : inner_(std::move(inner)) {}
  std::string name() const override { return inner_->name(); }
  redundancy::MetricValue evaluate(const redundancy::MetricInput& input) const override {
    try {
      return inner_->evaluate(input);
    } catch (...) {
      redundancy::MetricValue failed;
      failed.ok = false;
      return failed;
    }
  }
  double baseUpperBound(const redundancy::BaseBoundInput& input) const override {
    try {
      return inner_->baseUpperBound(input);
    } catch (...) {
      return 1.0;  // no bound: only costs the IK the bound would have saved
    }
  }

 private:
  std::unique_ptr<redundancy::RedundancyMetric> inner_;
};

/// Wraps the plugin's sampler: an exception becomes an empty region with the reason.
class ContainedSampler final : public planning::AsrSampler {
 public:
  explicit ContainedSampler(std::unique_ptr<planning::AsrSampler> inner) : inner_(std::move(inner)) {}
  std::string name() const override { return inner_->name(); }
  bool checksRobots() const override { return inner_->checksRobots(); }
  double threshold() const override { return inner_->threshold(); }
  planning::AsrResult sample(const planning::PlanningScene& scene, const planning::AsrQuery& query,
                             collision::TeamWorkspace& ws) const override {
    try {
      return inner_->sample(scene, query, ws);
    } catch (const std::exception& e) {
      planning::AsrResult failed;
      failed.reason = std::string("sampler failed: ") + e.what();
      return failed;
    } catch (...) {
      planning::AsrResult failed;
      failed.reason = "sampler failed";
      return failed;
    }
  }
  /// A throwing condition refuses the pose (the planner never sees the exception).
  std::string objectPoseRefusal(const planning::PlanningScene& scene, const Pose& objectPose) const override {
    try {
      return inner_->objectPoseRefusal(scene, objectPose);
    } catch (const std::exception& e) {
      return std::string("sampler failed: ") + e.what();
    } catch (...) {
      return "sampler failed";
    }
  }

 private:
  std::unique_ptr<planning::AsrSampler> inner_;
};

inline void writeError(char* error, std::size_t capacity, const char* message) {
  if (error == nullptr || capacity == 0) return;
  std::strncpy(error, message, capacity - 1);
  error[capacity - 1] = '\0';
}

template <MetricFactoryFn Factory>
void* createMetric(const void* context, const char* configText, char* error, std::size_t capacity) noexcept {
  try {
    if (context == nullptr) throw std::invalid_argument("no metric context");
    auto config = config::ParameterMap::parse(configText ? configText : "", "metric parameters");
    auto metric = Factory(*static_cast<const redundancy::MetricContext*>(context), config);
    config.rejectUnused();
    if (!metric) throw std::runtime_error("the factory returned no metric");
    return static_cast<redundancy::RedundancyMetric*>(new ContainedMetric(std::move(metric)));
  } catch (const std::exception& e) {
    writeError(error, capacity, e.what());
  } catch (...) {
    writeError(error, capacity, "unknown exception in the metric factory");
  }
  return nullptr;
}

template <SamplerFactoryFn Factory>
void* createSampler(const void*, const char* configText, char* error, std::size_t capacity) noexcept {
  try {
    auto config = config::ParameterMap::parse(configText ? configText : "", "sampler parameters");
    auto sampler = Factory(config);
    config.rejectUnused();
    if (!sampler) throw std::runtime_error("the factory returned no sampler");
    return static_cast<planning::AsrSampler*>(new ContainedSampler(std::move(sampler)));
  } catch (const std::exception& e) {
    writeError(error, capacity, e.what());
  } catch (...) {
    writeError(error, capacity, "unknown exception in the sampler factory");
  }
  return nullptr;
}

inline void destroyMetric(void* instance) noexcept { delete static_cast<redundancy::RedundancyMetric*>(instance); }
inline void destroySampler(void* instance) noexcept { delete static_cast<planning::AsrSampler*>(instance); }

constexpr std::uint32_t cxxAbi() {
#ifdef __GXX_ABI_VERSION
  return __GXX_ABI_VERSION;
#else
  return 0;
#endif
}

}  // namespace detail
}  // namespace m3plan::plugin

#define M3PLAN_PLUGIN_EXPORT __attribute__((visibility("default")))

/// \brief Exports a metric plugin named NAME (version VERSION) built by FACTORY (a
/// m3plan::plugin::MetricFactoryFn). Use once per library.
#define M3PLAN_METRIC_PLUGIN(NAME, VERSION, FACTORY)                                                         \
  extern "C" M3PLAN_PLUGIN_EXPORT const m3plan_plugin_descriptor* m3plan_plugin_entry(void) {                \
    static const m3plan_plugin_descriptor descriptor{M3PLAN_PLUGIN_ABI_VERSION,                              \
                                                     sizeof(m3plan_plugin_descriptor),                       \
                                                     m3plan::plugin::detail::cxxAbi(),                       \
                                                     M3PLAN_PLUGIN_KIND_METRIC,                              \
                                                     NAME,                                                   \
                                                     VERSION,                                                \
                                                     M3PLAN_PLUGIN_BUILD_ID,                                 \
                                                     &m3plan::plugin::detail::createMetric<FACTORY>,         \
                                                     &m3plan::plugin::detail::destroyMetric};                \
    return &descriptor;                                                                                      \
  }

/// \brief Exports a sampler (fCC) plugin named NAME built by FACTORY (a
/// m3plan::plugin::SamplerFactoryFn). Use once per library.
#define M3PLAN_SAMPLER_PLUGIN(NAME, VERSION, FACTORY)                                                        \
  extern "C" M3PLAN_PLUGIN_EXPORT const m3plan_plugin_descriptor* m3plan_plugin_entry(void) {                \
    static const m3plan_plugin_descriptor descriptor{M3PLAN_PLUGIN_ABI_VERSION,                              \
                                                     sizeof(m3plan_plugin_descriptor),                       \
                                                     m3plan::plugin::detail::cxxAbi(),                       \
                                                     M3PLAN_PLUGIN_KIND_SAMPLER,                             \
                                                     NAME,                                                   \
                                                     VERSION,                                                \
                                                     M3PLAN_PLUGIN_BUILD_ID,                                 \
                                                     &m3plan::plugin::detail::createSampler<FACTORY>,        \
                                                     &m3plan::plugin::detail::destroySampler};               \
    return &descriptor;                                                                                      \
  }
