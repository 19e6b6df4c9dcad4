#pragma once
/// \file
/// \brief PlannerService: the service logic, from request message to response message. The gRPC
/// adapter, the CLI's `--local` mode and the tests all call it, so there is one path from request
/// to response. Errors are ServiceError (see service_error.hpp); planning outcomes are statuses.

#include <atomic>
#include <chrono>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "m3plan/plugin_host/plugin_registry.hpp"
#include "m3plan/v1/planner.pb.h"
#include "model_store.hpp"
#include "server_config.hpp"

namespace m3plan::server {

/// \brief What a call brings besides its request: how to tell it was cancelled, its deadline,
/// and where progress goes (streams).
struct CallContext {
  /// \brief True once the client has gone away or cancelled (polled every few milliseconds).
  std::function<bool()> cancelled;
  /// \brief The client's deadline, if it set one.
  std::optional<std::chrono::steady_clock::time_point> deadline;
  /// \brief Receives progress every 200 ms while a plan runs (PlanObjectPathStream).
  std::function<void(const v1::PlanProgress&)> progress;
};

/// \brief A ResolveRedundancyStream's memory: each robot's last answer, the next warm start. It
/// holds one of the server's `max_resolve_streams` slots for as long as it lives.
class ResolveSession {
 public:
  /// \brief Takes a slot of `open` (throws ServiceError(RESOURCE_EXHAUSTED) past `limit`).
  ResolveSession(std::atomic<int>& open, int limit);
  ~ResolveSession();
  ResolveSession(const ResolveSession&) = delete;
  ResolveSession& operator=(const ResolveSession&) = delete;

  std::string problemId;
  std::map<std::string, JointVector> lastConfiguration;

 private:
  std::atomic<int>& open_;
};

/// \brief The planning service over a model store and a plugin registry.
class PlannerService {
 public:
  PlannerService(ServerConfig config, plugin_host::PluginRegistry registry);
  ~PlannerService();

  /// \brief Loads the configured robots and problems; throws ServiceError naming the file.
  /// Returns one line per loaded entry for the log.
  std::vector<std::string> preload();

  v1::PlanObjectPathResponse planObjectPath(const v1::PlanObjectPathRequest& request, const CallContext& context);
  /// \brief A ResolveRedundancyStream's session (UNAVAILABLE while draining, RESOURCE_EXHAUSTED
  /// past limits.max_resolve_streams).
  std::unique_ptr<ResolveSession> openResolveStream();
  /// \brief `session` (may be null) keeps warm starts across the messages of a stream.
  v1::ResolveRedundancyResponse resolveRedundancy(const v1::ResolveRedundancyRequest& request,
                                                  ResolveSession* session = nullptr);
  v1::LoadRobotModelResponse loadRobotModel(const v1::LoadRobotModelRequest& request);
  v1::LoadEnvironmentResponse loadEnvironment(const v1::LoadEnvironmentRequest& request);
  v1::LoadProblemResponse loadProblem(const v1::LoadProblemRequest& request);
  v1::ListRobotsResponse listRobots() const;
  v1::ListEnvironmentsResponse listEnvironments() const;
  v1::ListProblemsResponse listProblems() const;
  v1::ListPluginsResponse listPlugins() const;
  v1::ListPlannersResponse listPlanners() const;
  v1::GetServerInfoResponse serverInfo() const;

  /// \brief New calls are refused with UNAVAILABLE from now on; running ones go on.
  void beginDrain();
  /// \brief Running plans stop now and return CANCELLED.
  void cancelAll();
  bool draining() const { return draining_.load(); }
  int activePlans() const { return activePlans_.load(); }
  const ServerConfig& config() const { return config_; }
  /// \brief Refuses a call with UNAVAILABLE while draining.
  void admit() const;
  /// \brief The address the server listens on (with the port it bound), for GetServerInfo.
  void setListenAddress(const std::string& address);

 private:
  struct SceneEntry;
  std::shared_ptr<const StoredProblem> problemOf(const std::string& reference) const;
  Loaded<StoredProblem> loadInline(const v1::InlineProblem& problem, const std::string& field);
  /// \brief The metric plugin a choice names (empty: the default); NOT_FOUND listing the loaded ones.
  std::string metricOf(const v1::PluginChoice& metric) const;
  /// \brief The planning scene of `problem` on `world` with a metric, cached (bounded) under
  /// `key`, which must identify the problem's content (e.g. its ID).
  std::shared_ptr<const SceneEntry> cachedScene(const std::string& key, std::shared_ptr<const world::Problem> problem,
                                                std::shared_ptr<const collision::CollisionWorld> world,
                                                const v1::PluginChoice& metric);
  int planThreads(int requested) const;

  ServerConfig config_;
  plugin_host::PluginRegistry registry_;
  ModelStore store_;
  std::chrono::steady_clock::time_point started_;
  std::atomic<bool> draining_{false};
  std::atomic<bool> cancelAll_{false};
  std::atomic<int> activePlans_{0};
  std::atomic<int> activeResolves_{0};
  std::atomic<int> activeStreams_{0};
  std::string listenAddress_;  // under sceneMutex_
  std::atomic<long> plansServed_{0};
  mutable std::mutex sceneMutex_;
  std::map<std::string, std::pair<std::uint64_t, std::shared_ptr<const SceneEntry>>> scenes_;
  std::uint64_t sceneClock_ = 0;
};

/// \brief The server's version (project version and the git commit it was built from).
std::string serverVersion();
std::string serverBuildId();
/// \brief This process's resident memory (VmRSS) [bytes]; 0 where /proc is not there.
std::int64_t residentBytes();

}  // namespace m3plan::server
