#pragma once
/// \file
/// \brief The gRPC adapter: m3plan.v1.Planner over PlannerService. It maps ServiceError codes to
/// grpc::Status, turns the call's deadline and cancellation into the service's CallContext, and
/// logs one line per call.

#include "m3plan/v1/planner.grpc.pb.h"
#include "access_control.hpp"
#include "call_log.hpp"
#include "planner_service.hpp"
#include "service_error.hpp"

namespace m3plan::server {

class GrpcPlannerService final : public v1::Planner::Service {
 public:
  /// \brief `tokens` (may be disabled) decides which calls get through; all three outlive this.
  GrpcPlannerService(PlannerService& service, const CallLog& log, const TokenCheck& tokens)
      : service_(service), log_(log), tokens_(tokens) {}

  grpc::Status PlanObjectPath(grpc::ServerContext* context, const v1::PlanObjectPathRequest* request,
                              v1::PlanObjectPathResponse* response) override;
  grpc::Status PlanObjectPathStream(grpc::ServerContext* context, const v1::PlanObjectPathRequest* request,
                                    grpc::ServerWriter<v1::PlanObjectPathEvent>* writer) override;
  grpc::Status ResolveRedundancy(grpc::ServerContext* context, const v1::ResolveRedundancyRequest* request,
                                 v1::ResolveRedundancyResponse* response) override;
  grpc::Status ResolveRedundancyStream(
      grpc::ServerContext* context,
      grpc::ServerReaderWriter<v1::ResolveRedundancyResponse, v1::ResolveRedundancyRequest>* stream) override;
  grpc::Status LoadRobotModel(grpc::ServerContext* context, const v1::LoadRobotModelRequest* request,
                              v1::LoadRobotModelResponse* response) override;
  grpc::Status LoadEnvironment(grpc::ServerContext* context, const v1::LoadEnvironmentRequest* request,
                               v1::LoadEnvironmentResponse* response) override;
  grpc::Status LoadProblem(grpc::ServerContext* context, const v1::LoadProblemRequest* request,
                           v1::LoadProblemResponse* response) override;
  grpc::Status ListRobots(grpc::ServerContext* context, const v1::ListRobotsRequest* request,
                          v1::ListRobotsResponse* response) override;
  grpc::Status ListEnvironments(grpc::ServerContext* context, const v1::ListEnvironmentsRequest* request,
                                v1::ListEnvironmentsResponse* response) override;
  grpc::Status ListProblems(grpc::ServerContext* context, const v1::ListProblemsRequest* request,
                            v1::ListProblemsResponse* response) override;
  grpc::Status ListPlugins(grpc::ServerContext* context, const v1::ListPluginsRequest* request,
                           v1::ListPluginsResponse* response) override;
  grpc::Status ListPlanners(grpc::ServerContext* context, const v1::ListPlannersRequest* request,
                            v1::ListPlannersResponse* response) override;
  grpc::Status GetServerInfo(grpc::ServerContext* context, const v1::GetServerInfoRequest* request,
                             v1::GetServerInfoResponse* response) override;

 private:
  /// Runs `body`, maps its ServiceError (or any exception: INTERNAL) to a status, logs the call.
  template <typename Body>
  grpc::Status serve(const char* rpc, grpc::ServerContext* context, const std::string& requestId, Body&& body);

  PlannerService& service_;
  const CallLog& log_;
  const TokenCheck& tokens_;
};

/// \brief The service's context of a gRPC call: its cancellation and deadline.
CallContext callContextOf(grpc::ServerContext* context);

/// \brief grpc::StatusCode of an ErrorCode.
grpc::StatusCode toGrpc(ErrorCode code);

/// \brief gRPC's name of a status code ("OK", "INVALID_ARGUMENT", …).
const char* codeName(grpc::StatusCode code);

}  // namespace m3plan::server
