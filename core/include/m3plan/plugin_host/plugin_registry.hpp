#pragma once
/// \file
/// \brief PluginRegistry: loads sampler (fCC) and metric (fRC) plugins from configured
/// directories and creates instances by name. See docs/plugins.md.

#include <filesystem>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "m3plan/planning/asr_sampler.hpp"
#include "m3plan/redundancy/metric_context.hpp"
#include "m3plan/redundancy/redundancy_metric.hpp"

namespace m3plan::plugin_host {

/// \brief What a plugin provides.
enum class PluginKind { Sampler, Metric };

/// \brief "sampler" or "metric".
const char* toString(PluginKind kind);

/// \brief A plugin that loaded.
struct PluginInfo {
  PluginKind kind = PluginKind::Metric;
  std::string name;
  std::string version;
  std::filesystem::path file;
  std::string buildId;
};

/// \brief A library that was refused, and why (missing entry point, ABI mismatch, duplicate…).
struct PluginRejection {
  std::filesystem::path file;
  std::string reason;
};

/// \brief Creating an instance failed.
class PluginError : public std::runtime_error {
 public:
  /// \brief UnknownPlugin: no plugin of that kind and name; FactoryFailed: the plugin refused
  /// the parameters (or could not build an instance).
  enum class Code { UnknownPlugin, FactoryFailed };
  PluginError(Code code, const std::string& message) : std::runtime_error(message), code_(code) {}
  Code code() const { return code_; }

 private:
  Code code_;
};

/// \brief Receives one line per loaded or rejected library.
using PluginLog = std::function<void(const std::string& line)>;

/// \brief The loaded plugins. Immutable after load(); createMetric/createSampler are
/// thread-safe. Every instance keeps its library loaded for as long as it lives, so the registry
/// may be destroyed (or replaced) while instances are in use.
class PluginRegistry {
 public:
  PluginRegistry();
  ~PluginRegistry();
  PluginRegistry(const PluginRegistry&);
  PluginRegistry& operator=(const PluginRegistry&);
  PluginRegistry(PluginRegistry&&) noexcept;
  PluginRegistry& operator=(PluginRegistry&&) noexcept;

  /// \brief Loads every `*.so` of each directory in order (files in name order) with
  /// dlopen(RTLD_NOW | RTLD_LOCAL). A library without the entry point, built for another ABI, or
  /// providing a kind+name already loaded is rejected (logged with its file and the reason); the
  /// others still load. A directory that does not exist is logged and skipped. Never throws on a
  /// bad library.
  static PluginRegistry load(const std::vector<std::filesystem::path>& directories, const PluginLog& log = {});

  /// \brief Every plugin that loaded, in load order.
  const std::vector<PluginInfo>& plugins() const;
  /// \brief Every library that was refused.
  const std::vector<PluginRejection>& rejections() const;
  /// \brief Names of the loaded plugins of one kind, sorted.
  std::vector<std::string> names(PluginKind kind) const;
  /// \brief The plugin of that kind and name, or null.
  const PluginInfo* find(PluginKind kind, const std::string& name) const;

  /// \brief A metric instance for one scene with `config` (YAML/JSON text). Throws PluginError
  /// (UnknownPlugin naming the loaded metrics, or FactoryFailed with the plugin's message).
  std::shared_ptr<const redundancy::RedundancyMetric> createMetric(const std::string& name,
                                                                   const redundancy::MetricContext& context,
                                                                   const std::string& config = {}) const;
  /// \brief A sampler (fCC) instance with `config`. Throws PluginError as createMetric.
  std::shared_ptr<const planning::AsrSampler> createSampler(const std::string& name,
                                                            const std::string& config = {}) const;

 private:
  struct Entry;
  struct Library;
  std::vector<Entry> entries_;
  std::vector<PluginInfo> plugins_;
  std::vector<PluginRejection> rejections_;
  void* create(PluginKind kind, const std::string& name, const void* context, const std::string& config,
               std::shared_ptr<const Library>& library, void (*&destroy)(void*)) const;
};

/// \brief Where the built-in plugins are: `m3plan/plugins` beside libm3plan_core (the build
/// tree's `lib/m3plan/plugins`, or `<prefix>/lib/m3plan/plugins` when installed).
std::filesystem::path builtinPluginDirectory();

/// \brief The directories of the `M3PLAN_PLUGIN_PATH` environment variable (':'-separated;
/// empty entries ignored).
std::vector<std::filesystem::path> environmentPluginDirectories();

/// \brief builtinPluginDirectory(), then `configured` (e.g. from the server config), then
/// environmentPluginDirectories(): the built-ins load first, so a plugin elsewhere cannot take
/// a built-in's name (it is rejected as a duplicate).
std::vector<std::filesystem::path> pluginSearchPath(const std::vector<std::filesystem::path>& configured = {});

}  // namespace m3plan::plugin_host
