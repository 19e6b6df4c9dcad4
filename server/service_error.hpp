#pragma once
/// \file
/// \brief ServiceError: why a request cannot run, with the transport-neutral code the gRPC adapter
/// maps one to one onto a grpc::StatusCode. Planning outcomes are not errors: they travel as a
/// PlanStatus in an OK response.

#include <stdexcept>
#include <string>

namespace m3plan::server {

/// \brief The subset of gRPC's codes the service uses (same meanings and names).
enum class ErrorCode { InvalidArgument, NotFound, FailedPrecondition, ResourceExhausted, Unavailable, Cancelled,
                       DeadlineExceeded, Internal };

/// \brief "INVALID_ARGUMENT", "NOT_FOUND", … (gRPC's names).
const char* toString(ErrorCode code);

/// \brief A request that cannot run; the message names the field or the missing thing.
class ServiceError : public std::runtime_error {
 public:
  ServiceError(ErrorCode code, const std::string& message) : std::runtime_error(message), code_(code) {}
  ErrorCode code() const { return code_; }

 private:
  ErrorCode code_;
};

}  // namespace m3plan::server
