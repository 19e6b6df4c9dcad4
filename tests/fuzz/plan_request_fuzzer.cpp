/// \file
/// \brief Fuzzes a serialized PlanObjectPathRequest through the server's PlannerService: field
/// checks, problem lookup and overrides, inline problems with uploaded robots and octrees,
/// plugin choices and their configs, and the planner's set-up. The call is cancelled as soon as
/// planning starts (the search is not what is fuzzed), so every run is short. Only a
/// ServiceError other than INTERNAL may come out, and a response's waypoints must be finite.

#include "service_fixture.hpp"

extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, std::size_t size) {
  using namespace m3plan;
  auto& service = fuzz::fuzzedService();
  v1::PlanObjectPathRequest request;
  if (!request.ParseFromArray(data, static_cast<int>(size))) return 0;  // gRPC refuses it before the service
  server::CallContext context;
  context.cancelled = [] { return true; };
  try {
    const auto response = service.planObjectPath(request, context);
    for (const auto& waypoint : response.object_path()) {
      const auto& p = waypoint.pose().position();
      if (!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z())) {
        fuzz::contractBroken("a response waypoint is not finite");
      }
    }
    fuzz::outcome("answered: status " + v1::PlanStatus_Name(response.status()) + ", " + response.message());
  } catch (const server::ServiceError& e) {
    fuzz::outcome(std::string(server::toString(e.code())) + ": " + e.what());
    fuzz::checkServiceError(e);
  } catch (const std::exception& e) {
    fuzz::contractBroken(std::string("PlanObjectPath threw a non-ServiceError: ") + e.what());
  }
  return 0;
}
