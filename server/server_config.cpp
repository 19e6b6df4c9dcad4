#include "server_config.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <set>
#include <stdexcept>

namespace m3plan::server {
namespace {

/// Strict reads: every key is known, every value has its type; messages name file and key.
class ConfigReader {
 public:
  explicit ConfigReader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& what) const { throw std::runtime_error(file_ + ": " + what); }

  void onlyKeys(const YAML::Node& node, const std::string& where, const std::set<std::string>& keys) const {
    if (!node.IsMap()) fail("'" + where + "' must be a mapping");
    for (const auto& entry : node) {
      const auto key = entry.first.as<std::string>();
      if (!keys.count(key)) {
        std::string known;
        for (const auto& k : keys) known += (known.empty() ? "" : ", ") + k;
        fail("unknown key '" + (where.empty() ? key : where + "." + key) + "' (known: " + known + ")");
      }
    }
  }

  template <typename T>
  void read(const YAML::Node& node, const std::string& key, const std::string& where, T& value) const {
    if (!node[key]) return;
    try {
      value = node[key].as<T>();
    } catch (const YAML::Exception&) {
      fail("'" + (where.empty() ? key : where + "." + key) + "' has the wrong type");
    }
  }

  void readPaths(const YAML::Node& node, const std::string& key, const std::string& where,
                 const std::filesystem::path& base, std::vector<std::filesystem::path>& out) const {
    std::vector<std::string> items;
    read(node, key, where, items);
    for (const auto& item : items) out.push_back(resolved(base, item));
  }

  void readPath(const YAML::Node& node, const std::string& key, const std::string& where,
                const std::filesystem::path& base, std::filesystem::path& out) const {
    std::string item;
    read(node, key, where, item);
    if (!item.empty()) out = resolved(base, item);
  }

  static std::filesystem::path resolved(const std::filesystem::path& base, const std::filesystem::path& p) {
    return p.is_relative() ? (base / p).lexically_normal() : p;
  }

 private:
  std::string file_;
};

}  // namespace

std::string ServerConfig::validate() const {
  if (listen.empty()) return "listen must not be empty";
  if (workerThreads < 1 || workerThreads > 1024) return "workers.grpc_threads must be in [1, 1024]";
  if (defaultPlanThreads < 0 || defaultPlanThreads > 256) return "workers.plan_threads must be in [0, 256]";
  if (!(drainGraceSeconds >= 0.0) || !std::isfinite(drainGraceSeconds)) return "drain_grace_s must be ≥ 0";
  static const std::set<std::string> levels{"trace", "debug", "info", "warn", "error", "off"};
  if (!levels.count(logLevel)) return "log.level must be one of trace, debug, info, warn, error, off";
  if (logFormat != "text" && logFormat != "json") return "log.format must be text or json";
  const auto& l = limits;
  if (!(l.maxPlanningTime > 0.0) || !std::isfinite(l.maxPlanningTime)) return "limits.max_planning_time_s must be > 0";
  if (l.maxConcurrentPlans < 1) return "limits.max_concurrent_plans must be ≥ 1";
  if (l.maxConcurrentResolves < 1) return "limits.max_concurrent_resolves must be ≥ 1";
  if (l.maxResolveStreams < 0) return "limits.max_resolve_streams must be ≥ 0";
  if (l.maxConcurrentPlans + l.maxResolveStreams + 2 > workerThreads) {
    return "workers.grpc_threads must exceed limits.max_concurrent_plans + limits.max_resolve_streams by 2 (threads "
           "left for other calls)";
  }
  if (l.maxMessageBytes < 1024 || l.maxMessageBytes > (2ll << 30) - 1) {
    return "limits.max_message_bytes must be in [1024, 2^31 - 1]";
  }
  if (l.maxRobots < 1) return "limits.max_robots must be ≥ 1";
  if (l.maxWaypoints < 2) return "limits.max_waypoints must be ≥ 2";
  if (l.maxOctreeBytes < 1) return "limits.max_octree_bytes must be ≥ 1";
  if (l.maxOctreeNodes < 1) return "limits.max_octree_nodes must be ≥ 1";
  if (l.maxThreadsPerPlan < 0 || l.maxThreadsPerPlan > 256) return "limits.max_threads_per_plan must be in [0, 256]";
  if (l.maxLoadedModels < 1) return "limits.max_loaded_models must be ≥ 1";
  if (l.sceneCacheSize < 1) return "limits.scene_cache_size must be ≥ 1";
  if (tls.certificate.empty() != tls.privateKey.empty()) return "tls needs both certificate and private_key";
  if (!tls.clientCa.empty() && tls.certificate.empty()) return "tls.client_ca needs tls.certificate and tls.private_key";
  return {};
}

ServerConfig loadServerConfig(const std::filesystem::path& path) {
  const ConfigReader r(path.string());
  YAML::Node root;
  try {
    root = YAML::LoadFile(path.string());
  } catch (const YAML::BadFile&) {
    r.fail("cannot open the server config");
  } catch (const YAML::Exception& e) {
    r.fail("malformed YAML at line " + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  ServerConfig c;
  if (root.IsNull()) return c;
  const auto base = path.parent_path();
  try {
    r.onlyKeys(root, "", {"listen", "preload", "plugins", "workers", "drain_grace_s", "log", "limits", "tls", "auth"});
    r.read(root, "listen", "", c.listen);
    r.read(root, "drain_grace_s", "", c.drainGraceSeconds);
    if (const auto preload = root["preload"]) {
      r.onlyKeys(preload, "preload", {"robots", "problems"});
      r.readPaths(preload, "robots", "preload", base, c.preloadRobots);
      r.readPaths(preload, "problems", "preload", base, c.preloadProblems);
    }
    if (const auto plugins = root["plugins"]) {
      r.onlyKeys(plugins, "plugins", {"directories"});
      r.readPaths(plugins, "directories", "plugins", base, c.pluginDirectories);
    }
    if (const auto workers = root["workers"]) {
      r.onlyKeys(workers, "workers", {"grpc_threads", "plan_threads"});
      r.read(workers, "grpc_threads", "workers", c.workerThreads);
      r.read(workers, "plan_threads", "workers", c.defaultPlanThreads);
    }
    if (const auto tls = root["tls"]) {
      r.onlyKeys(tls, "tls", {"certificate", "private_key", "client_ca"});
      r.readPath(tls, "certificate", "tls", base, c.tls.certificate);
      r.readPath(tls, "private_key", "tls", base, c.tls.privateKey);
      r.readPath(tls, "client_ca", "tls", base, c.tls.clientCa);
    }
    if (const auto auth = root["auth"]) {
      r.onlyKeys(auth, "auth", {"tokens_file", "tokens_env"});
      r.readPath(auth, "tokens_file", "auth", base, c.auth.tokensFile);
      r.read(auth, "tokens_env", "auth", c.auth.tokensEnv);
    }
    if (const auto log = root["log"]) {
      r.onlyKeys(log, "log", {"level", "format"});
      r.read(log, "level", "log", c.logLevel);
      r.read(log, "format", "log", c.logFormat);
    }
    if (const auto limits = root["limits"]) {
      r.onlyKeys(limits, "limits",
                 {"max_planning_time_s", "max_concurrent_plans", "max_concurrent_resolves", "max_resolve_streams",
                  "max_message_bytes",
                  "max_robots", "max_waypoints", "max_octree_bytes", "max_octree_nodes", "max_threads_per_plan", "max_loaded_models",
                  "scene_cache_size"});
      auto& l = c.limits;
      r.read(limits, "max_planning_time_s", "limits", l.maxPlanningTime);
      r.read(limits, "max_concurrent_plans", "limits", l.maxConcurrentPlans);
      r.read(limits, "max_concurrent_resolves", "limits", l.maxConcurrentResolves);
      r.read(limits, "max_resolve_streams", "limits", l.maxResolveStreams);
      r.read(limits, "max_message_bytes", "limits", l.maxMessageBytes);
      r.read(limits, "max_robots", "limits", l.maxRobots);
      r.read(limits, "max_waypoints", "limits", l.maxWaypoints);
      r.read(limits, "max_octree_bytes", "limits", l.maxOctreeBytes);
      r.read(limits, "max_octree_nodes", "limits", l.maxOctreeNodes);
      r.read(limits, "max_threads_per_plan", "limits", l.maxThreadsPerPlan);
      r.read(limits, "max_loaded_models", "limits", l.maxLoadedModels);
      r.read(limits, "scene_cache_size", "limits", l.sceneCacheSize);
    }
  } catch (const YAML::Exception& e) {
    r.fail("malformed value at line " + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  if (const auto error = c.validate(); !error.empty()) r.fail(error);
  return c;
}

}  // namespace m3plan::server
