/// \file
/// \brief Fuzzes a serialized ResolveRedundancyRequest through the server's PlannerService: the
/// problem or standalone world, queries (robot names, targets, warm starts, nominal bases),
/// metric choices, budgets and dynamic obstacles, and the decentralized layer's optimisation
/// itself (Eq. (13), Nelder–Mead). Only a ServiceError other than INTERNAL may come out, and an
/// OK result must hold a finite configuration and metric.

#include <cmath>

#include "service_fixture.hpp"

extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, std::size_t size) {
  using namespace m3plan;
  auto& service = fuzz::fuzzedService();
  v1::ResolveRedundancyRequest request;
  if (!request.ParseFromArray(data, static_cast<int>(size))) return 0;
  // Allowed budgets may be long (10 s per robot): cut them so a run stays short. Values outside
  // the allowed ranges pass unchanged, so their refusal is still fuzzed.
  if (request.time_budget_s() > 0.02 && request.time_budget_s() <= 10.0) request.set_time_budget_s(0.02);
  if (request.max_evaluations() > 500 && request.max_evaluations() <= 100000) request.set_max_evaluations(500);
  try {
    const auto response = service.resolveRedundancy(request);
    for (const auto& result : response.results()) {
      if (result.status() != v1::RESOLVE_STATUS_OK) continue;
      for (const double v : result.configuration().values()) {
        if (!std::isfinite(v)) fuzz::contractBroken("an OK resolve result holds a non-finite joint value");
      }
      if (!std::isfinite(result.metric().value())) fuzz::contractBroken("an OK resolve result's f_RC is not finite");
    }
    fuzz::outcome("answered " + std::to_string(response.results_size()) + " results");
  } catch (const server::ServiceError& e) {
    fuzz::outcome(std::string(server::toString(e.code())) + ": " + e.what());
    fuzz::checkServiceError(e);
  } catch (const std::exception& e) {
    fuzz::contractBroken(std::string("ResolveRedundancy threw a non-ServiceError: ") + e.what());
  }
  return 0;
}
