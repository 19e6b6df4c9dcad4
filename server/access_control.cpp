#include "access_control.hpp"

#include <openssl/crypto.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <grpcpp/security/server_credentials.h>

namespace m3plan::server {
namespace {

std::string trimmed(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return {};
  return s.substr(first, s.find_last_not_of(" \t\r\n") - first + 1);
}

/// Equal without an early exit, so the time taken does not tell how much of a guess was right.
bool sameSecret(const std::string& a, const std::string& b) {
  return a.size() == b.size() && CRYPTO_memcmp(a.data(), b.data(), a.size()) == 0;
}

}  // namespace

std::string readPemFile(const std::filesystem::path& path, const std::string& what) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  if (!in || text.str().empty()) throw std::runtime_error(what + " " + path.string() + ": cannot read");
  return text.str();
}

std::shared_ptr<grpc::ServerCredentials> serverCredentials(const TlsConfig& tls) {
  if (tls.certificate.empty()) return grpc::InsecureServerCredentials();
  grpc::SslServerCredentialsOptions options(tls.clientCa.empty()
                                                ? GRPC_SSL_DONT_REQUEST_CLIENT_CERTIFICATE
                                                : GRPC_SSL_REQUEST_AND_REQUIRE_CLIENT_CERTIFICATE_AND_VERIFY);
  options.pem_key_cert_pairs.push_back(
      {readPemFile(tls.privateKey, "tls.private_key"), readPemFile(tls.certificate, "tls.certificate")});
  if (!tls.clientCa.empty()) options.pem_root_certs = readPemFile(tls.clientCa, "tls.client_ca");
  return grpc::SslServerCredentials(options);
}

TokenCheck TokenCheck::load(const AuthConfig& auth) {
  TokenCheck check;
  if (!auth.tokensFile.empty()) {
    std::ifstream in(auth.tokensFile);
    if (!in) throw std::runtime_error("auth.tokens_file " + auth.tokensFile.string() + ": cannot read");
    for (std::string line; std::getline(in, line);) {
      const std::string token = trimmed(line.substr(0, line.find('#')));
      if (!token.empty()) check.tokens_.push_back(token);
    }
    if (check.tokens_.empty()) throw std::runtime_error("auth.tokens_file " + auth.tokensFile.string() + ": no token in it");
  }
  if (!auth.tokensEnv.empty()) {
    const char* value = std::getenv(auth.tokensEnv.c_str());
    std::stringstream list(value ? value : "");
    const std::size_t before = check.tokens_.size();
    for (std::string item; std::getline(list, item, ',');) {
      if (const std::string token = trimmed(item); !token.empty()) check.tokens_.push_back(token);
    }
    if (check.tokens_.size() == before) {
      throw std::runtime_error("auth.tokens_env: the environment variable " + auth.tokensEnv + " holds no token");
    }
  }
  return check;
}

std::optional<std::string> TokenCheck::refusal(const grpc::ServerContext& context) const {
  if (tokens_.empty()) return std::nullopt;
  const auto& metadata = context.client_metadata();
  const auto header = metadata.find("authorization");
  if (header == metadata.end()) return "this server needs a bearer token: metadata 'authorization: Bearer <token>'";
  const std::string value(header->second.data(), header->second.size());
  constexpr std::string_view kScheme = "Bearer ";
  if (!value.starts_with(kScheme)) return "the 'authorization' metadata must be 'Bearer <token>'";
  const std::string presented = value.substr(kScheme.size());
  bool known = false;
  for (const auto& token : tokens_) known = sameSecret(presented, token) || known;  // no early exit either
  if (!known) return "the bearer token is not valid";
  return std::nullopt;
}

}  // namespace m3plan::server
