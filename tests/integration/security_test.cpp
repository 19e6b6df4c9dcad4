// TLS, mutual TLS and bearer tokens against a real m3plan-server, through the CLI's own client
// (cli::Connection): certificates made at test time with openssl (make_test_certs.sh).

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "planner_client.hpp"
#include "server_process.hpp"

namespace m3plan::test {
namespace {

using ::testing::HasSubstr;

std::string sourcePath(const std::string& relative) { return std::string(M3PLAN_SOURCE_DIR) + "/" + relative; }

/// Certificates and configs in a fresh directory; the test config's preloads, plus `extra`.
class SecureServers : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("m3plan-tls-" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir_);
    const std::string command = sourcePath("tests/integration/make_test_certs.sh") + " " + dir_.string();
    ASSERT_EQ(std::system(command.c_str()), 0) << "openssl could not make the test certificates";
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::string file(const std::string& name) const { return (dir_ / name).string(); }

  /// A server config with `extra` YAML appended (tls/auth sections).
  std::string config(const std::string& name, const std::string& extra) const {
    const std::string path = file(name);
    std::ofstream out(path);
    out << "listen: 127.0.0.1:0\npreload:\n  problems: [" << sourcePath("configs/scenes/b.yaml") << "]\n" << extra;
    return path;
  }

  cli::Connection connection(const ServerProcess& server) const {
    cli::Connection c;
    c.address = server.address();
    c.deadlineSeconds = 30;
    return c;
  }

  static std::string listProblems(const cli::Connection& c) {
    try {
      cli::connectRemote(c)->listProblems();
      return "OK";
    } catch (const cli::CallError& e) {
      return e.what();
    }
  }

  std::filesystem::path dir_;
};

TEST_F(SecureServers, TlsWithTokensRefusesCallsWithoutAValidTokenAndKeepsHealthOpen) {
  {
    std::ofstream(file("tokens.txt")) << "# fleet manager\nfile-token-1\n\n  file-token-2  # the CLI\n";
  }
  ::setenv("M3PLAN_TEST_TOKENS", "env-token-a, env-token-b", 1);
  ServerProcess server(config("tls.yaml", "tls:\n  certificate: server.crt\n  private_key: server.key\n"
                                          "auth:\n  tokens_file: tokens.txt\n  tokens_env: M3PLAN_TEST_TOKENS\n"));
  auto c = connection(server);
  c.tlsCa = file("ca.crt");
  // Health answers without a token (probes), over TLS.
  std::string state;
  EXPECT_TRUE(cli::checkHealth(c, state)) << state;
  // No token, a wrong one, then each configured one.
  EXPECT_THAT(listProblems(c), HasSubstr("UNAUTHENTICATED: this server needs a bearer token"));
  c.token = "file-token-3";
  EXPECT_THAT(listProblems(c), HasSubstr("UNAUTHENTICATED: the bearer token is not valid"));
  for (const char* token : {"file-token-1", "file-token-2", "env-token-a", "env-token-b"}) {
    c.token = token;
    EXPECT_EQ(listProblems(c), "OK") << token;
  }
  // A plaintext client cannot talk to a TLS port.
  auto plain = connection(server);
  plain.token = "file-token-1";
  plain.deadlineSeconds = 5;
  EXPECT_THAT(listProblems(plain), HasSubstr("UNAVAILABLE"));
  // A client that does not trust the server's CA cannot either.
  auto distrustful = c;
  distrustful.tlsCa = file("stranger.crt");
  distrustful.deadlineSeconds = 5;
  EXPECT_THAT(listProblems(distrustful), HasSubstr("UNAVAILABLE"));
  ::unsetenv("M3PLAN_TEST_TOKENS");
}

TEST_F(SecureServers, MutualTlsNeedsAClientCertificateSignedByTheConfiguredCa) {
  ServerProcess server(config("mtls.yaml", "tls:\n  certificate: server.crt\n  private_key: server.key\n"
                                           "  client_ca: ca.crt\n"));
  auto c = connection(server);
  c.tlsCa = file("ca.crt");
  c.deadlineSeconds = 5;
  EXPECT_THAT(listProblems(c), HasSubstr("UNAVAILABLE"));  // no client certificate
  c.tlsCertificate = file("stranger.crt");
  c.tlsKey = file("stranger.key");
  EXPECT_THAT(listProblems(c), HasSubstr("UNAVAILABLE"));  // one the CA did not sign
  c.tlsCertificate = file("client.crt");
  c.tlsKey = file("client.key");
  EXPECT_EQ(listProblems(c), "OK");
}

TEST_F(SecureServers, BadSecurityConfigsStopTheServerAtStartUp) {
  EXPECT_THROW(ServerProcess(config("nokey.yaml", "tls:\n  certificate: server.crt\n")), std::runtime_error);
  EXPECT_THROW(ServerProcess(config("nofile.yaml", "tls:\n  certificate: none.crt\n  private_key: server.key\n")),
               std::runtime_error);
  ::unsetenv("M3PLAN_TEST_NO_TOKENS");
  EXPECT_THROW(ServerProcess(config("noenv.yaml", "auth:\n  tokens_env: M3PLAN_TEST_NO_TOKENS\n")), std::runtime_error);
}

}  // namespace
}  // namespace m3plan::test
