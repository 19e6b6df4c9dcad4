// Scale-out on loopback: three m3plan-server replicas behind the CLI's own channel (round_robin,
// retries on UNAVAILABLE), one killed with SIGKILL in the middle of 30 plans; and a replica that
// lacks a model another replica got, answering NOT_FOUND naming its ID, after which the CLI sends
// the scene whole.

#include <gmock/gmock.h>
#include <grpcpp/grpcpp.h>
#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "m3plan/v1/planner.grpc.pb.h"
#include "planner_client.hpp"
#include "scene_upload.hpp"
#include "server_process.hpp"

namespace m3plan::test {
namespace {

using ::testing::HasSubstr;

std::string sourcePath(const std::string& relative) { return std::string(M3PLAN_SOURCE_DIR) + "/" + relative; }
std::string config() { return sourcePath("tests/data/server-test.yaml"); }

TEST(Replicas, KillingOneInTheMiddleOfThirtyPlansLosesNone) {
  std::vector<std::unique_ptr<ServerProcess>> replicas;
  std::string target = "ipv4:";
  for (int i = 0; i < 3; ++i) {
    replicas.push_back(std::make_unique<ServerProcess>(config()));
    if (i > 0) target += ',';
    target += replicas.back()->address();
  }
  grpc::ChannelArguments args;
  args.SetServiceConfigJSON(cli::channelServiceConfig());
  const auto channel = grpc::CreateCustomChannel(target, grpc::InsecureChannelCredentials(), args);
  const auto stub = v1::Planner::NewStub(channel);

  constexpr int kPlans = 30, kClients = 3;
  std::atomic<int> started{0}, solved{0}, failed{0};
  std::vector<std::string> errors(kClients);
  std::vector<std::thread> clients;
  for (int c = 0; c < kClients; ++c) {
    clients.emplace_back([&, c] {
      for (int k = started++; k < kPlans; k = started++) {
        v1::PlanObjectPathRequest request;
        request.set_problem_id("b");
        request.set_time_limit_s(30);
        request.set_seed(static_cast<std::uint64_t>(k + 1));
        request.set_threads(1);
        grpc::ClientContext context;
        context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(120));
        v1::PlanObjectPathResponse response;
        const auto status = stub->PlanObjectPath(&context, request, &response);
        if (status.ok() && response.status() == v1::PLAN_STATUS_SOLVED) {
          ++solved;
        } else {
          ++failed;
          errors[static_cast<std::size_t>(c)] = status.ok() ? response.message() : status.error_message();
        }
      }
    });
  }
  while (solved + failed < kPlans / 3) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  EXPECT_EQ(replicas[1]->stop(SIGKILL), -1);  // killed, not exited
  for (auto& t : clients) t.join();
  EXPECT_EQ(failed.load(), 0) << errors[0] << errors[1] << errors[2];
  EXPECT_EQ(solved.load(), kPlans);
}

TEST(Replicas, AReplicaLackingAnUploadedModelNamesItAndTheSceneIsSentWhole) {
  ServerProcess a(config()), b(config());
  const auto uploadTo = cli::connectRemote(a.address(), 60);
  const auto planOn = cli::connectRemote(b.address(), 120);
  const std::string scene = sourcePath("configs/scenes/c-mesh.yaml");
  v1::PlanObjectPathRequest request;
  *request.mutable_inline_problem() = cli::uploadScene(*uploadTo, scene);  // ur5_omni_mesh only on a
  request.set_time_limit_s(60);
  request.set_threads(1);
  try {
    planOn->plan(request, {});
    FAIL() << "b planned with a model only a has";
  } catch (const cli::CallError& e) {
    EXPECT_EQ(e.code(), "NOT_FOUND");
    EXPECT_THAT(e.what(), HasSubstr("unknown robot 'robot-"));
    EXPECT_TRUE(cli::lacksUploadedModel(e, request.inline_problem())) << e.what();
  }
  *request.mutable_inline_problem() = cli::selfContainedScene(scene);
  const auto response = planOn->plan(request, {});
  EXPECT_EQ(response.status(), v1::PLAN_STATUS_SOLVED) << response.message();
  // Another NOT_FOUND (a problem nobody loaded) is not taken for a missing upload.
  v1::PlanObjectPathRequest unknown;
  unknown.set_problem_id("nowhere");
  try {
    planOn->plan(unknown, {});
    FAIL() << "planned an unknown problem";
  } catch (const cli::CallError& e) {
    EXPECT_FALSE(cli::lacksUploadedModel(e, request.inline_problem()));
  }
}

}  // namespace
}  // namespace m3plan::test
