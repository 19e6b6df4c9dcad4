#include "grpc_planner_service.hpp"

#include <chrono>

#include "service_error.hpp"

namespace m3plan::server {

using Clock = std::chrono::steady_clock;

grpc::StatusCode toGrpc(ErrorCode code) {
  switch (code) {
    case ErrorCode::InvalidArgument: return grpc::StatusCode::INVALID_ARGUMENT;
    case ErrorCode::NotFound: return grpc::StatusCode::NOT_FOUND;
    case ErrorCode::FailedPrecondition: return grpc::StatusCode::FAILED_PRECONDITION;
    case ErrorCode::ResourceExhausted: return grpc::StatusCode::RESOURCE_EXHAUSTED;
    case ErrorCode::Unavailable: return grpc::StatusCode::UNAVAILABLE;
    case ErrorCode::Cancelled: return grpc::StatusCode::CANCELLED;
    case ErrorCode::DeadlineExceeded: return grpc::StatusCode::DEADLINE_EXCEEDED;
    case ErrorCode::Internal: return grpc::StatusCode::INTERNAL;
  }
  return grpc::StatusCode::UNKNOWN;
}

const char* codeName(grpc::StatusCode code) {
  switch (code) {
    case grpc::StatusCode::OK: return "OK";
    case grpc::StatusCode::CANCELLED: return "CANCELLED";
    case grpc::StatusCode::INVALID_ARGUMENT: return "INVALID_ARGUMENT";
    case grpc::StatusCode::DEADLINE_EXCEEDED: return "DEADLINE_EXCEEDED";
    case grpc::StatusCode::NOT_FOUND: return "NOT_FOUND";
    case grpc::StatusCode::FAILED_PRECONDITION: return "FAILED_PRECONDITION";
    case grpc::StatusCode::RESOURCE_EXHAUSTED: return "RESOURCE_EXHAUSTED";
    case grpc::StatusCode::UNAVAILABLE: return "UNAVAILABLE";
    case grpc::StatusCode::INTERNAL: return "INTERNAL";
    case grpc::StatusCode::UNKNOWN: return "UNKNOWN";
    case grpc::StatusCode::ALREADY_EXISTS: return "ALREADY_EXISTS";
    case grpc::StatusCode::PERMISSION_DENIED: return "PERMISSION_DENIED";
    case grpc::StatusCode::UNAUTHENTICATED: return "UNAUTHENTICATED";
    case grpc::StatusCode::ABORTED: return "ABORTED";
    case grpc::StatusCode::OUT_OF_RANGE: return "OUT_OF_RANGE";
    case grpc::StatusCode::UNIMPLEMENTED: return "UNIMPLEMENTED";
    case grpc::StatusCode::DATA_LOSS: return "DATA_LOSS";
    default: return "UNKNOWN";
  }
}

CallContext callContextOf(grpc::ServerContext* context) {
  CallContext call;
  call.cancelled = [context] { return context->IsCancelled(); };
  const auto deadline = context->deadline();
  const auto left = deadline - std::chrono::system_clock::now();
  if (left < std::chrono::hours(24 * 365)) {
    call.deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(left);
  }
  return call;
}

template <typename Body>
grpc::Status GrpcPlannerService::serve(const char* rpc, grpc::ServerContext* context, const std::string& requestId,
                                       Body&& body) {
  const auto t0 = Clock::now();
  CallRecord record;
  record.rpc = rpc;
  record.requestId = requestId;
  record.peer = context->peer();
  grpc::Status status;
  try {
    if (const auto refused = tokens_.refusal(*context)) {
      status = grpc::Status(grpc::StatusCode::UNAUTHENTICATED, *refused);
    } else {
      record.planStatus = body();
    }
  } catch (const ServiceError& e) {
    status = grpc::Status(toGrpc(e.code()), e.what());
  } catch (const std::exception& e) {
    status = grpc::Status(grpc::StatusCode::INTERNAL, std::string("internal error: ") + e.what());
  }
  if (status.ok() && context->IsCancelled()) status = grpc::Status(grpc::StatusCode::CANCELLED, "cancelled by the client");
  record.code = codeName(status.error_code());
  record.message = status.error_message();
  record.durationMs = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
  log_.call(record);
  return status;
}

grpc::Status GrpcPlannerService::PlanObjectPath(grpc::ServerContext* context, const v1::PlanObjectPathRequest* request,
                                                v1::PlanObjectPathResponse* response) {
  return serve("PlanObjectPath", context, request->request_id(), [&] {
    *response = service_.planObjectPath(*request, callContextOf(context));
    return v1::PlanStatus_Name(response->status());
  });
}

grpc::Status GrpcPlannerService::PlanObjectPathStream(grpc::ServerContext* context,
                                                      const v1::PlanObjectPathRequest* request,
                                                      grpc::ServerWriter<v1::PlanObjectPathEvent>* writer) {
  return serve("PlanObjectPathStream", context, request->request_id(), [&] {
    CallContext call = callContextOf(context);
    call.progress = [writer](const v1::PlanProgress& progress) {
      v1::PlanObjectPathEvent event;
      *event.mutable_progress() = progress;
      writer->Write(event);  // a client that went away is noticed through IsCancelled
    };
    v1::PlanObjectPathEvent last;
    *last.mutable_result() = service_.planObjectPath(*request, call);
    writer->Write(last);
    return v1::PlanStatus_Name(last.result().status());
  });
}

grpc::Status GrpcPlannerService::ResolveRedundancy(grpc::ServerContext* context,
                                                   const v1::ResolveRedundancyRequest* request,
                                                   v1::ResolveRedundancyResponse* response) {
  return serve("ResolveRedundancy", context, request->request_id(), [&] {
    *response = service_.resolveRedundancy(*request);
    return std::string{};
  });
}

grpc::Status GrpcPlannerService::ResolveRedundancyStream(
    grpc::ServerContext* context,
    grpc::ServerReaderWriter<v1::ResolveRedundancyResponse, v1::ResolveRedundancyRequest>* stream) {
  return serve("ResolveRedundancyStream", context, "", [&] {
    const auto session = service_.openResolveStream();
    v1::ResolveRedundancyRequest request;
    while (stream->Read(&request)) stream->Write(service_.resolveRedundancy(request, session.get()));
    return std::string{};
  });
}

grpc::Status GrpcPlannerService::LoadRobotModel(grpc::ServerContext* context, const v1::LoadRobotModelRequest* request,
                                                v1::LoadRobotModelResponse* response) {
  return serve("LoadRobotModel", context, "", [&] {
    *response = service_.loadRobotModel(*request);
    return std::string{};
  });
}

grpc::Status GrpcPlannerService::LoadEnvironment(grpc::ServerContext* context, const v1::LoadEnvironmentRequest* request,
                                                 v1::LoadEnvironmentResponse* response) {
  return serve("LoadEnvironment", context, "", [&] {
    *response = service_.loadEnvironment(*request);
    return std::string{};
  });
}

grpc::Status GrpcPlannerService::LoadProblem(grpc::ServerContext* context, const v1::LoadProblemRequest* request,
                                             v1::LoadProblemResponse* response) {
  return serve("LoadProblem", context, "", [&] {
    *response = service_.loadProblem(*request);
    return std::string{};
  });
}

grpc::Status GrpcPlannerService::ListRobots(grpc::ServerContext* context, const v1::ListRobotsRequest*,
                                            v1::ListRobotsResponse* response) {
  return serve("ListRobots", context, "", [&] {
    *response = service_.listRobots();
    return std::string{};
  });
}

grpc::Status GrpcPlannerService::ListEnvironments(grpc::ServerContext* context, const v1::ListEnvironmentsRequest*,
                                                  v1::ListEnvironmentsResponse* response) {
  return serve("ListEnvironments", context, "", [&] {
    *response = service_.listEnvironments();
    return std::string{};
  });
}

grpc::Status GrpcPlannerService::ListProblems(grpc::ServerContext* context, const v1::ListProblemsRequest*,
                                              v1::ListProblemsResponse* response) {
  return serve("ListProblems", context, "", [&] {
    *response = service_.listProblems();
    return std::string{};
  });
}

grpc::Status GrpcPlannerService::ListPlugins(grpc::ServerContext* context, const v1::ListPluginsRequest*,
                                             v1::ListPluginsResponse* response) {
  return serve("ListPlugins", context, "", [&] {
    *response = service_.listPlugins();
    return std::string{};
  });
}

grpc::Status GrpcPlannerService::ListPlanners(grpc::ServerContext* context, const v1::ListPlannersRequest*,
                                              v1::ListPlannersResponse* response) {
  return serve("ListPlanners", context, "", [&] {
    *response = service_.listPlanners();
    return std::string{};
  });
}

grpc::Status GrpcPlannerService::GetServerInfo(grpc::ServerContext* context, const v1::GetServerInfoRequest*,
                                               v1::GetServerInfoResponse* response) {
  return serve("GetServerInfo", context, "", [&] {
    *response = service_.serverInfo();
    return std::string{};
  });
}

}  // namespace m3plan::server
