#pragma once
/// \file
/// \brief Who may call: the listening port's credentials (plaintext, TLS, mutual TLS) and the
/// bearer tokens every Planner call must carry when tokens are configured.

#include <grpcpp/security/server_credentials.h>
#include <grpcpp/server_context.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "server_config.hpp"

namespace m3plan::server {

/// \brief A PEM file's content; throws std::runtime_error "<what> <path>: cannot read" when it
/// is missing or empty (`what` names the setting or flag that gave the path).
std::string readPemFile(const std::filesystem::path& path, const std::string& what);

/// \brief gRPC server credentials for `tls`: insecure when no certificate is configured. Throws
/// std::runtime_error naming a PEM file that cannot be read.
std::shared_ptr<grpc::ServerCredentials> serverCredentials(const TlsConfig& tls);

/// \brief The configured bearer tokens (immutable, shared by every call).
class TokenCheck {
 public:
  /// \brief Reads the tokens file and the environment variable of `auth`. Throws
  /// std::runtime_error when the file cannot be read, or a source is configured but holds no token.
  static TokenCheck load(const AuthConfig& auth);

  /// \brief True when calls need a token.
  bool enabled() const { return !tokens_.empty(); }
  /// \brief Number of tokens accepted.
  std::size_t size() const { return tokens_.size(); }
  /// \brief Nothing when the call may proceed; else the UNAUTHENTICATED message (never echoing
  /// what the client sent).
  std::optional<std::string> refusal(const grpc::ServerContext& context) const;

 private:
  std::vector<std::string> tokens_;
};

}  // namespace m3plan::server
