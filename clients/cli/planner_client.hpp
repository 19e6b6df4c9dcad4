#pragma once
/// \file
/// \brief PlannerClient: what the CLI asks of a planner, answered by a server over gRPC
/// (RemotePlanner) or by the same service in process (LocalPlanner, `--local`).

#include <functional>
#include <memory>
#include <stdexcept>
#include <string>

#include "m3plan/v1/planner.pb.h"

namespace m3plan::cli {

/// \brief A call failed: the gRPC code's name and the server's message.
class CallError : public std::runtime_error {
 public:
  CallError(std::string code, const std::string& message)
      : std::runtime_error(code + ": " + message), code_(std::move(code)) {}
  const std::string& code() const { return code_; }

 private:
  std::string code_;
};

/// \brief The planner's RPCs the CLI uses. Every method throws CallError on a non-OK status.
class PlannerClient {
 public:
  virtual ~PlannerClient() = default;
  /// \brief Plans; `progress` (may be empty) receives the stream's progress events.
  virtual v1::PlanObjectPathResponse plan(const v1::PlanObjectPathRequest& request,
                                          const std::function<void(const v1::PlanProgress&)>& progress) = 0;
  virtual v1::ResolveRedundancyResponse resolve(const v1::ResolveRedundancyRequest& request) = 0;
  virtual v1::LoadRobotModelResponse loadRobot(const v1::LoadRobotModelRequest& request) = 0;
  virtual v1::LoadEnvironmentResponse loadEnvironment(const v1::LoadEnvironmentRequest& request) = 0;
  virtual v1::LoadProblemResponse loadProblem(const v1::LoadProblemRequest& request) = 0;
  virtual v1::ListRobotsResponse listRobots() = 0;
  virtual v1::ListEnvironmentsResponse listEnvironments() = 0;
  virtual v1::ListProblemsResponse listProblems() = 0;
  virtual v1::ListPluginsResponse listPlugins() = 0;
  virtual v1::ListPlannersResponse listPlanners() = 0;
  virtual v1::GetServerInfoResponse serverInfo() = 0;
};

/// \brief The gRPC service config of the CLI's channel: calls spread `round_robin` over every
/// address the target resolves to (a headless Kubernetes Service, or a list such as
/// "ipv4:127.0.0.1:50051,127.0.0.1:50052"), and a call a replica refused as UNAVAILABLE (down or
/// draining) is retried on another, up to 4 attempts. Planning calls are stateless, so a retry
/// is safe. docs/deploy.md.
const std::string& channelServiceConfig();

/// \brief How to reach a server: its address and, when the server asks for them, TLS and a token.
struct Connection {
  /// \brief host:port, or any gRPC target (several replicas: see channelServiceConfig).
  std::string address;
  /// \brief > 0: each call's deadline [s].
  double deadlineSeconds = 0.0;
  /// \brief PEM file of the CA that signed the server's certificate; set: TLS.
  std::string tlsCa;
  /// \brief PEM client certificate and key, for a server that requires them (mutual TLS).
  std::string tlsCertificate;
  std::string tlsKey;
  /// \brief Sent with every Planner call as `authorization: Bearer <token>` when not empty.
  std::string token;
};

/// \brief A client of the server `connection` names. Throws std::runtime_error when a TLS file
/// cannot be read.
std::unique_ptr<PlannerClient> connectRemote(const Connection& connection);
/// \brief A plaintext client of `address`; `deadlineSeconds` > 0 bounds each call.
std::unique_ptr<PlannerClient> connectRemote(const std::string& address, double deadlineSeconds);

/// \brief The service in this process, with the built-in plugins and `pluginDirectories`.
std::unique_ptr<PlannerClient> makeLocal(const std::vector<std::string>& pluginDirectories);

/// \brief grpc.health.v1 Check of the server at `address`: "SERVING", "NOT_SERVING", … or the
/// call's error. Returns true when serving.
bool checkHealth(const Connection& connection, std::string& state);

}  // namespace m3plan::cli
