#include "planner_client.hpp"

#include <grpcpp/grpcpp.h>

#include <chrono>
#include <fstream>
#include <sstream>

#include "grpc/health/v1/health.grpc.pb.h"
#include "m3plan/plugin_host/plugin_registry.hpp"
#include "m3plan/v1/planner.grpc.pb.h"
#include "access_control.hpp"
#include "grpc_planner_service.hpp"
#include "planner_service.hpp"
#include "service_error.hpp"

namespace m3plan::cli {
namespace {

void check(const grpc::Status& status) {
  if (!status.ok()) throw CallError(server::codeName(status.error_code()), status.error_message());
}

}  // namespace

const std::string& channelServiceConfig() {
  static const std::string config = R"({
  "loadBalancingConfig": [{"round_robin": {}}],
  "methodConfig": [{
    "name": [{"service": "m3plan.v1.Planner"}],
    "retryPolicy": {
      "maxAttempts": 4,
      "initialBackoff": "0.1s",
      "maxBackoff": "1s",
      "backoffMultiplier": 2,
      "retryableStatusCodes": ["UNAVAILABLE"]
    }
  }]
})";
  return config;
}

namespace {

std::shared_ptr<grpc::Channel> channelTo(const Connection& c) {
  std::shared_ptr<grpc::ChannelCredentials> credentials = grpc::InsecureChannelCredentials();
  if (!c.tlsCa.empty()) {
    grpc::SslCredentialsOptions options;
    options.pem_root_certs = server::readPemFile(c.tlsCa, "--tls-ca");
    if (!c.tlsCertificate.empty()) {
      options.pem_cert_chain = server::readPemFile(c.tlsCertificate, "--tls-cert");
      options.pem_private_key = server::readPemFile(c.tlsKey, "--tls-key");
    }
    credentials = grpc::SslCredentials(options);
  }
  grpc::ChannelArguments args;
  args.SetMaxReceiveMessageSize(-1);
  args.SetMaxSendMessageSize(-1);
  args.SetServiceConfigJSON(channelServiceConfig());
  return grpc::CreateCustomChannel(c.address, credentials, args);
}

class RemotePlanner final : public PlannerClient {
 public:
  explicit RemotePlanner(const Connection& connection)
      : deadline_(connection.deadlineSeconds), token_(connection.token),
        stub_(v1::Planner::NewStub(channelTo(connection))) {}

  template <typename Response, typename Request, typename Call>
  Response unary(const Request& request, Call call) {
    grpc::ClientContext context;
    prepare(context);
    Response response;
    check((stub_.get()->*call)(&context, request, &response));
    return response;
  }

  v1::PlanObjectPathResponse plan(const v1::PlanObjectPathRequest& request,
                                  const std::function<void(const v1::PlanProgress&)>& progress) override {
    grpc::ClientContext context;
    prepare(context);
    auto reader = stub_->PlanObjectPathStream(&context, request);
    v1::PlanObjectPathEvent event;
    v1::PlanObjectPathResponse response;
    bool finished = false;
    while (reader->Read(&event)) {
      if (event.has_progress() && progress) progress(event.progress());
      if (event.has_result()) {
        response = event.result();
        finished = true;
      }
    }
    check(reader->Finish());
    if (!finished) throw CallError("INTERNAL", "the stream ended without a result");
    return response;
  }
  v1::ResolveRedundancyResponse resolve(const v1::ResolveRedundancyRequest& r) override {
    return unary<v1::ResolveRedundancyResponse>(r, &v1::Planner::Stub::ResolveRedundancy);
  }
  v1::LoadRobotModelResponse loadRobot(const v1::LoadRobotModelRequest& r) override {
    return unary<v1::LoadRobotModelResponse>(r, &v1::Planner::Stub::LoadRobotModel);
  }
  v1::LoadEnvironmentResponse loadEnvironment(const v1::LoadEnvironmentRequest& r) override {
    return unary<v1::LoadEnvironmentResponse>(r, &v1::Planner::Stub::LoadEnvironment);
  }
  v1::LoadProblemResponse loadProblem(const v1::LoadProblemRequest& r) override {
    return unary<v1::LoadProblemResponse>(r, &v1::Planner::Stub::LoadProblem);
  }
  v1::ListRobotsResponse listRobots() override {
    return unary<v1::ListRobotsResponse>(v1::ListRobotsRequest{}, &v1::Planner::Stub::ListRobots);
  }
  v1::ListEnvironmentsResponse listEnvironments() override {
    return unary<v1::ListEnvironmentsResponse>(v1::ListEnvironmentsRequest{}, &v1::Planner::Stub::ListEnvironments);
  }
  v1::ListProblemsResponse listProblems() override {
    return unary<v1::ListProblemsResponse>(v1::ListProblemsRequest{}, &v1::Planner::Stub::ListProblems);
  }
  v1::ListPluginsResponse listPlugins() override {
    return unary<v1::ListPluginsResponse>(v1::ListPluginsRequest{}, &v1::Planner::Stub::ListPlugins);
  }
  v1::ListPlannersResponse listPlanners() override {
    return unary<v1::ListPlannersResponse>(v1::ListPlannersRequest{}, &v1::Planner::Stub::ListPlanners);
  }
  v1::GetServerInfoResponse serverInfo() override {
    return unary<v1::GetServerInfoResponse>(v1::GetServerInfoRequest{}, &v1::Planner::Stub::GetServerInfo);
  }

 private:
  void prepare(grpc::ClientContext& context) const {
    if (!token_.empty()) context.AddMetadata("authorization", "Bearer " + token_);
    if (deadline_ > 0) {
      context.set_deadline(std::chrono::system_clock::now() +
                           std::chrono::duration_cast<std::chrono::system_clock::duration>(std::chrono::duration<double>(deadline_)));
    }
  }
  double deadline_;
  std::string token_;
  std::unique_ptr<v1::Planner::Stub> stub_;
};

/// The service in process: the same code the server runs, minus the transport.
class LocalPlanner final : public PlannerClient {
 public:
  explicit LocalPlanner(const std::vector<std::string>& directories)
      : service_(server::ServerConfig{}, plugin_host::PluginRegistry::load(plugin_host::pluginSearchPath(
                                             {directories.begin(), directories.end()}))) {}

  template <typename Call>
  auto run(Call call) -> decltype(call()) {
    try {
      return call();
    } catch (const server::ServiceError& e) {
      throw CallError(server::toString(e.code()), e.what());
    }
  }

  v1::PlanObjectPathResponse plan(const v1::PlanObjectPathRequest& request,
                                  const std::function<void(const v1::PlanProgress&)>& progress) override {
    server::CallContext context;
    context.progress = progress;
    return run([&] { return service_.planObjectPath(request, context); });
  }
  v1::ResolveRedundancyResponse resolve(const v1::ResolveRedundancyRequest& r) override {
    return run([&] { return service_.resolveRedundancy(r); });
  }
  v1::LoadRobotModelResponse loadRobot(const v1::LoadRobotModelRequest& r) override {
    return run([&] { return service_.loadRobotModel(r); });
  }
  v1::LoadEnvironmentResponse loadEnvironment(const v1::LoadEnvironmentRequest& r) override {
    return run([&] { return service_.loadEnvironment(r); });
  }
  v1::LoadProblemResponse loadProblem(const v1::LoadProblemRequest& r) override {
    return run([&] { return service_.loadProblem(r); });
  }
  v1::ListRobotsResponse listRobots() override { return service_.listRobots(); }
  v1::ListEnvironmentsResponse listEnvironments() override { return service_.listEnvironments(); }
  v1::ListProblemsResponse listProblems() override { return service_.listProblems(); }
  v1::ListPluginsResponse listPlugins() override { return service_.listPlugins(); }
  v1::ListPlannersResponse listPlanners() override { return service_.listPlanners(); }
  v1::GetServerInfoResponse serverInfo() override { return service_.serverInfo(); }

 private:
  server::PlannerService service_;
};

}  // namespace

std::unique_ptr<PlannerClient> connectRemote(const Connection& connection) {
  return std::make_unique<RemotePlanner>(connection);
}

std::unique_ptr<PlannerClient> connectRemote(const std::string& address, double deadlineSeconds) {
  Connection connection;
  connection.address = address;
  connection.deadlineSeconds = deadlineSeconds;
  return connectRemote(connection);
}

std::unique_ptr<PlannerClient> makeLocal(const std::vector<std::string>& pluginDirectories) {
  return std::make_unique<LocalPlanner>(pluginDirectories);
}

bool checkHealth(const Connection& connection, std::string& state) {
  auto stub = grpc::health::v1::Health::NewStub(channelTo(connection));
  grpc::ClientContext context;
  const double deadline = connection.deadlineSeconds > 0 ? connection.deadlineSeconds : 5.0;
  context.set_deadline(std::chrono::system_clock::now() +
                       std::chrono::duration_cast<std::chrono::system_clock::duration>(std::chrono::duration<double>(deadline)));
  grpc::health::v1::HealthCheckResponse response;
  const grpc::Status status = stub->Check(&context, grpc::health::v1::HealthCheckRequest{}, &response);
  if (!status.ok()) {
    state = std::string(server::codeName(status.error_code())) + ": " + status.error_message();
    return false;
  }
  state = grpc::health::v1::HealthCheckResponse::ServingStatus_Name(response.status());
  return response.status() == grpc::health::v1::HealthCheckResponse::SERVING;
}

}  // namespace m3plan::cli
