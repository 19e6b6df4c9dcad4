// m3plan-server: the planning service over gRPC.
//   m3plan-server --config configs/server.yaml [--listen ADDR] [--port-file FILE]
// SIGTERM/SIGINT: health turns NOT_SERVING, new calls get UNAVAILABLE, in-flight calls may finish
// within drain_grace_s, then are cancelled; the process exits 0.

#include <grpcpp/ext/proto_server_reflection_plugin.h>
#include <grpcpp/grpcpp.h>
#include <grpcpp/health_check_service_interface.h>

#include <CLI/CLI.hpp>
#include <csignal>
#include <fstream>
#include <iostream>
#include <thread>

#include "call_log.hpp"
#include "grpc_planner_service.hpp"
#include "m3plan/plugin_host/plugin_registry.hpp"
#include "planner_service.hpp"
#include "server_config.hpp"
#include "service_error.hpp"

namespace {

using namespace m3plan;
using namespace m3plan::server;

/// Waits for SIGTERM or SIGINT (blocked in every thread, taken here by sigwait), then drains.
void drainOnSignal(sigset_t signals, grpc::Server& server, PlannerService& service, const CallLog& log) {
  int signal = 0;
  sigwait(&signals, &signal);
  log.info(std::string("received ") + (signal == SIGTERM ? "SIGTERM" : "SIGINT") + ": draining");
  server.GetHealthCheckService()->SetServingStatus(false);
  service.beginDrain();
  using Clock = std::chrono::steady_clock;
  const auto graceEnd = Clock::now() + std::chrono::duration<double>(service.config().drainGraceSeconds);
  while (service.activePlans() > 0 && Clock::now() < graceEnd) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  if (service.activePlans() > 0) {
    log.warn(std::to_string(service.activePlans()) + " plans still running after the grace period: cancelling them");
    service.cancelAll();
  }
  // Cancelled plans return within milliseconds; streams still open are ended by Shutdown.
  server.Shutdown(std::chrono::system_clock::now() + std::chrono::seconds(2));
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"m3plan-server: cooperative-transportation planning over gRPC (m3plan.v1.Planner)"};
  std::string configPath, listen, portFile;
  app.add_option("--config", configPath, "server configuration YAML (docs/server.md)")->required();
  app.add_option("--listen", listen, "listen address, overrides the config's (port 0 picks a free one)");
  app.add_option("--port-file", portFile, "write the port listened on to this file once serving");
  CLI11_PARSE(app, argc, argv);

  ServerConfig config;
  try {
    config = loadServerConfig(configPath);
  } catch (const std::exception& e) {
    std::cerr << "m3plan-server: " << e.what() << '\n';
    return 1;
  }
  if (!listen.empty()) config.listen = listen;
  const CallLog log(config.logFormat, config.logLevel);

  // Block the stop signals before any thread starts, so that only the drain thread takes them.
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGTERM);
  sigaddset(&signals, SIGINT);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);

  auto registry = plugin_host::PluginRegistry::load(plugin_host::pluginSearchPath(config.pluginDirectories),
                                                    [&log](const std::string& line) { log.info(line); });
  PlannerService service(config, std::move(registry));
  try {
    for (const auto& line : service.preload()) log.info("loaded " + line);
  } catch (const std::exception& e) {
    log.error(std::string("preload failed: ") + e.what());
    return 1;
  }

  std::shared_ptr<grpc::ServerCredentials> credentials;
  TokenCheck tokens;
  try {
    credentials = serverCredentials(config.tls);
    tokens = TokenCheck::load(config.auth);
  } catch (const std::exception& e) {
    log.error(e.what());
    return 1;
  }
  log.info(std::string("transport: ") +
           (config.tls.certificate.empty() ? "plaintext"
            : config.tls.clientCa.empty()  ? "TLS"
                                           : "mutual TLS (client certificates required)") +
           "; " + (tokens.enabled() ? std::to_string(tokens.size()) + " bearer token(s) accepted" : "no tokens required"));
  if (tokens.enabled() && config.tls.certificate.empty()) {
    log.warn("bearer tokens over plaintext can be read on the network: configure tls");
  }

  grpc::EnableDefaultHealthCheckService(true);
  grpc::reflection::InitProtoReflectionServerBuilderPlugin();
  GrpcPlannerService grpcService(service, log, tokens);
  grpc::ServerBuilder builder;
  int port = 0;
  builder.AddListeningPort(config.listen, credentials, &port);
  builder.SetMaxReceiveMessageSize(static_cast<int>(config.limits.maxMessageBytes));
  builder.SetMaxSendMessageSize(static_cast<int>(config.limits.maxMessageBytes));
  grpc::ResourceQuota quota("m3plan-server");
  quota.SetMaxThreads(config.workerThreads);
  builder.SetResourceQuota(quota);
  builder.RegisterService(&grpcService);
  const std::unique_ptr<grpc::Server> server = builder.BuildAndStart();
  if (!server || port == 0) {
    log.error("cannot listen on " + config.listen);
    return 1;
  }
  // The server as a whole ("") and the planner service by name, for probes that ask for it.
  server->GetHealthCheckService()->SetServingStatus(true);
  server->GetHealthCheckService()->SetServingStatus(v1::Planner::service_full_name(), true);
  const std::string bound = config.listen.substr(0, config.listen.rfind(':') + 1) + std::to_string(port);
  service.setListenAddress(bound);
  log.info("m3plan-server " + serverVersion() + " listening on " + bound);
  if (!portFile.empty()) {
    const std::string tmp = portFile + ".tmp";
    std::ofstream(tmp) << port << '\n';
    std::rename(tmp.c_str(), portFile.c_str());
  }
  std::thread drain(drainOnSignal, signals, std::ref(*server), std::ref(service), std::cref(log));
  server->Wait();
  drain.join();
  log.info("stopped");
  return 0;
}
