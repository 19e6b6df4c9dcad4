// Loading plugin libraries (dlopen) and creating instances through the C descriptor of
// m3plan/plugin/abi.h. Nothing a library does at load or create time may crash the host: every
// descriptor field is checked before it is used, and the factory runs behind the plugin's own
// exception barrier (plugin.hpp) and ours.

#include "m3plan/plugin_host/plugin_registry.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <cstring>
#include <map>
#include <sstream>
#include <system_error>

#include "m3plan/plugin/abi.h"

namespace m3plan::plugin_host {

const char* toString(PluginKind kind) { return kind == PluginKind::Sampler ? "sampler" : "metric"; }

/// One dlopen handle; dlclose when the last registry entry or instance from it goes.
struct PluginRegistry::Library {
  explicit Library(void* h) : handle(h) {}
  ~Library() { dlclose(handle); }
  Library(const Library&) = delete;
  Library& operator=(const Library&) = delete;
  void* handle;
};

/// What creating an instance needs, at the index of its PluginInfo in plugins_.
struct PluginRegistry::Entry {
  std::shared_ptr<const Library> library;
  const m3plan_plugin_descriptor* descriptor = nullptr;
};

PluginRegistry::PluginRegistry() = default;
PluginRegistry::~PluginRegistry() = default;
PluginRegistry::PluginRegistry(const PluginRegistry&) = default;
PluginRegistry& PluginRegistry::operator=(const PluginRegistry&) = default;
PluginRegistry::PluginRegistry(PluginRegistry&&) noexcept = default;
PluginRegistry& PluginRegistry::operator=(PluginRegistry&&) noexcept = default;

namespace {

constexpr std::uint32_t hostCxxAbi() {
#ifdef __GXX_ABI_VERSION
  return __GXX_ABI_VERSION;
#else
  return 0;
#endif
}

bool validName(const char* name) {
  if (name == nullptr || *name == '\0' || std::strlen(name) > 64) return false;
  return std::all_of(name, name + std::strlen(name),
                     [](char c) { return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_'; });
}

/// Why the descriptor cannot be used, or empty.
std::string checkDescriptor(const m3plan_plugin_descriptor* d) {
  if (d == nullptr) return "the entry point returned no descriptor";
  if (d->abi_version != M3PLAN_PLUGIN_ABI_VERSION) {
    return "ABI version " + std::to_string(d->abi_version) + " (this host needs " +
           std::to_string(M3PLAN_PLUGIN_ABI_VERSION) + "): rebuild the plugin against this m3plan";
  }
  if (d->struct_size < sizeof(m3plan_plugin_descriptor)) {
    return "descriptor of " + std::to_string(d->struct_size) + " bytes (expected at least " +
           std::to_string(sizeof(m3plan_plugin_descriptor)) + ")";
  }
  if (d->cxx_abi != 0 && hostCxxAbi() != 0 && d->cxx_abi != hostCxxAbi()) {
    return "C++ ABI " + std::to_string(d->cxx_abi) + " (this host uses " + std::to_string(hostCxxAbi()) +
           "): rebuild the plugin with the host's compiler";
  }
  if (d->kind != M3PLAN_PLUGIN_KIND_SAMPLER && d->kind != M3PLAN_PLUGIN_KIND_METRIC) {
    return "unknown plugin kind " + std::to_string(d->kind);
  }
  if (!validName(d->name)) return "invalid plugin name (expected 1-64 characters of [a-z0-9_])";
  if (d->create == nullptr || d->destroy == nullptr) return "the descriptor has no factory or no destroyer";
  return {};
}

std::string joined(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s.empty() ? "none" : s;
}

}  // namespace

PluginRegistry PluginRegistry::load(const std::vector<std::filesystem::path>& directories, const PluginLog& log) {
  PluginRegistry registry;
  auto say = [&](const std::string& line) {
    if (log) log(line);
  };
  auto reject = [&](const std::filesystem::path& file, const std::string& reason) {
    registry.rejections_.push_back({file, reason});
    say("plugin rejected: " + file.string() + ": " + reason);
  };
  std::vector<std::filesystem::path> visited;
  for (const auto& dir : directories) {
    std::error_code ec;
    if (!std::filesystem::is_directory(dir, ec)) {
      say("plugin directory " + dir.string() + " does not exist; skipped");
      continue;
    }
    const auto canonical = std::filesystem::canonical(dir, ec);
    if (std::find(visited.begin(), visited.end(), canonical) != visited.end()) {
      say("plugin directory " + dir.string() + " is already on the search path; skipped");
      continue;
    }
    visited.push_back(canonical);
    std::vector<std::filesystem::path> files;
    for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
      if (entry.path().extension() == ".so" && entry.is_regular_file(ec)) files.push_back(entry.path());
    }
    std::sort(files.begin(), files.end());
    for (const auto& file : files) {
      dlerror();
      void* handle = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
      if (handle == nullptr) {
        const char* e = dlerror();
        reject(file, std::string("cannot load: ") + (e ? e : "unknown dlopen error"));
        continue;
      }
      auto library = std::make_shared<const Library>(handle);
      void* symbol = dlsym(handle, M3PLAN_PLUGIN_ENTRY_POINT);
      if (symbol == nullptr) {
        reject(file, std::string("no entry point '") + M3PLAN_PLUGIN_ENTRY_POINT + "' (not an m3plan plugin?)");
        continue;
      }
      m3plan_plugin_entry_fn entry = nullptr;
      static_assert(sizeof(entry) == sizeof(symbol));
      std::memcpy(&entry, &symbol, sizeof(entry));  // object pointer to function pointer, as POSIX allows
      const m3plan_plugin_descriptor* descriptor = entry();
      if (const auto problem = checkDescriptor(descriptor); !problem.empty()) {
        reject(file, problem);
        continue;
      }
      const PluginKind kind =
          descriptor->kind == M3PLAN_PLUGIN_KIND_SAMPLER ? PluginKind::Sampler : PluginKind::Metric;
      if (const auto* existing = registry.find(kind, descriptor->name)) {
        reject(file, std::string("duplicate ") + toString(kind) + " '" + descriptor->name + "' (already loaded from " +
                         existing->file.string() + ")");
        continue;
      }
      PluginInfo info{kind, descriptor->name, descriptor->version ? descriptor->version : "",
                      file, descriptor->build_id ? descriptor->build_id : ""};
      registry.plugins_.push_back(std::move(info));
      registry.entries_.push_back({std::move(library), descriptor});
      say(std::string("plugin loaded: ") + toString(kind) + " '" + descriptor->name + "' " +
          (descriptor->version ? descriptor->version : "") + " from " + file.string());
    }
  }
  return registry;
}

const std::vector<PluginInfo>& PluginRegistry::plugins() const { return plugins_; }
const std::vector<PluginRejection>& PluginRegistry::rejections() const { return rejections_; }

std::vector<std::string> PluginRegistry::names(PluginKind kind) const {
  std::vector<std::string> out;
  for (const auto& p : plugins_) {
    if (p.kind == kind) out.push_back(p.name);
  }
  std::sort(out.begin(), out.end());
  return out;
}

const PluginInfo* PluginRegistry::find(PluginKind kind, const std::string& name) const {
  for (const auto& p : plugins_) {
    if (p.kind == kind && p.name == name) return &p;
  }
  return nullptr;
}

void* PluginRegistry::create(PluginKind kind, const std::string& name, const void* context,
                             const std::string& config, std::shared_ptr<const Library>& library,
                             void (*&destroy)(void*)) const {
  const PluginInfo* info = find(kind, name);
  if (info == nullptr) {
    throw PluginError(PluginError::Code::UnknownPlugin, std::string("unknown ") + toString(kind) + " '" + name +
                                                            "' (loaded: " + joined(names(kind)) + ")");
  }
  const Entry& entry = entries_[static_cast<std::size_t>(info - plugins_.data())];
  std::array<char, 1024> error{};
  void* instance = nullptr;
  try {
    instance = entry.descriptor->create(context, config.c_str(), error.data(), error.size());
  } catch (...) {
    // A plugin not built with plugin.hpp's glue let an exception out: contain it here.
    std::strncpy(error.data(), "the factory threw an exception", error.size() - 1);
  }
  if (instance == nullptr) {
    error.back() = '\0';
    throw PluginError(PluginError::Code::FactoryFailed, std::string(toString(kind)) + " '" + name + "' (" +
                                                            info->file.string() + ") refused to start: " +
                                                            (error[0] ? error.data() : "no reason given"));
  }
  library = entry.library;
  destroy = entry.descriptor->destroy;
  return instance;
}

std::shared_ptr<const redundancy::RedundancyMetric> PluginRegistry::createMetric(
    const std::string& name, const redundancy::MetricContext& context, const std::string& config) const {
  std::shared_ptr<const Library> library;
  void (*destroy)(void*) = nullptr;
  auto* metric = static_cast<redundancy::RedundancyMetric*>(
      create(PluginKind::Metric, name, &context, config, library, destroy));
  // The deleter owns the library: it is unloaded only after the last instance is destroyed.
  return std::shared_ptr<const redundancy::RedundancyMetric>(
      metric, [library, destroy](const redundancy::RedundancyMetric* m) {
        destroy(const_cast<redundancy::RedundancyMetric*>(m));
      });
}

std::shared_ptr<const planning::AsrSampler> PluginRegistry::createSampler(const std::string& name,
                                                                          const std::string& config) const {
  std::shared_ptr<const Library> library;
  void (*destroy)(void*) = nullptr;
  auto* sampler = static_cast<planning::AsrSampler*>(create(PluginKind::Sampler, name, nullptr, config, library, destroy));
  return std::shared_ptr<const planning::AsrSampler>(sampler, [library, destroy](const planning::AsrSampler* s) {
    destroy(const_cast<planning::AsrSampler*>(s));
  });
}

std::filesystem::path builtinPluginDirectory() {
  Dl_info info{};
  const auto self = &builtinPluginDirectory;
  void* address = nullptr;
  static_assert(sizeof(address) == sizeof(self));
  std::memcpy(&address, &self, sizeof(address));  // any address inside libm3plan_core
  if (dladdr(address, &info) == 0 || info.dli_fname == nullptr) {
    return {};
  }
  std::error_code ec;
  const auto library = std::filesystem::canonical(info.dli_fname, ec);
  return (ec ? std::filesystem::path(info.dli_fname) : library).parent_path() / "m3plan" / "plugins";
}

std::vector<std::filesystem::path> environmentPluginDirectories() {
  std::vector<std::filesystem::path> out;
  const char* value = std::getenv("M3PLAN_PLUGIN_PATH");
  if (value == nullptr) return out;
  std::stringstream list(value);
  std::string dir;
  while (std::getline(list, dir, ':')) {
    if (!dir.empty()) out.emplace_back(dir);
  }
  return out;
}

std::vector<std::filesystem::path> pluginSearchPath(const std::vector<std::filesystem::path>& configured) {
  std::vector<std::filesystem::path> out{builtinPluginDirectory()};
  out.insert(out.end(), configured.begin(), configured.end());
  const auto env = environmentPluginDirectories();
  out.insert(out.end(), env.begin(), env.end());
  return out;
}

}  // namespace m3plan::plugin_host
