// Faults a service meets in the field: a thousand connections opened and dropped (some mid
// handshake, some with garbage), after which the server still answers health and plans.

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "planner_client.hpp"
#include "server_process.hpp"

namespace m3plan::test {
namespace {

std::string sourcePath(const std::string& relative) { return std::string(M3PLAN_SOURCE_DIR) + "/" + relative; }

/// Opens a TCP connection to 127.0.0.1:port; -1 when it cannot.
int connectTo(int port) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) return -1;
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<std::uint16_t>(port));
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::connect(fd, reinterpret_cast<const sockaddr*>(&address), sizeof address) != 0) {
    ::close(fd);
    return -1;
  }
  return fd;
}

TEST(Faults, AThousandConnectionsOpenedAndDroppedLeaveTheServerServing) {
  ServerProcess server(sourcePath("tests/data/server-test.yaml"));
  const int port = std::stoi(server.address().substr(server.address().rfind(':') + 1));
  // The HTTP/2 client preface, cut short; garbage; and nothing at all.
  const std::string preface = "PRI * HTTP/2.0\r\n\r\nSM\r\n\r\n";
  const std::string garbage(512, '\x7f');
  int opened = 0;
  for (int batch = 0; batch < 10; ++batch) {
    std::vector<int> sockets;
    for (int k = 0; k < 100; ++k) {
      const int fd = connectTo(port);
      if (fd < 0) continue;
      ++opened;
      const std::string& bytes = k % 3 == 0 ? preface : k % 3 == 1 ? garbage : std::string();
      if (!bytes.empty()) (void)::send(fd, bytes.data(), k % 3 == 0 ? bytes.size() / 2 : bytes.size(), MSG_NOSIGNAL);
      sockets.push_back(fd);
    }
    for (const int fd : sockets) ::close(fd);  // dropped without a goodbye
  }
  EXPECT_EQ(opened, 1000);
  std::string state;
  cli::Connection connection;
  connection.address = server.address();
  connection.deadlineSeconds = 10;
  EXPECT_TRUE(cli::checkHealth(connection, state)) << state;
  connection.deadlineSeconds = 60;
  v1::PlanObjectPathRequest request;
  request.set_problem_id("b");
  request.set_time_limit_s(30);
  request.set_threads(1);
  EXPECT_EQ(cli::connectRemote(connection)->plan(request, {}).status(), v1::PLAN_STATUS_SOLVED);
  EXPECT_EQ(server.stop(SIGTERM), 0) << "log: " << server.logFile();
}

}  // namespace
}  // namespace m3plan::test
