// The planning server end to end: a real m3plan-server process on a free loopback port, called
// over gRPC like a fleet manager would.

#include <gmock/gmock.h>
#include <grpcpp/generic/generic_stub.h>
#include <grpcpp/grpcpp.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <iostream>
#include <sstream>
#include <thread>

#include "grpc/health/v1/health.grpc.pb.h"
#include "m3plan/v1/planner.grpc.pb.h"
#include "server_process.hpp"

namespace m3plan::test {
namespace {

using ::testing::HasSubstr;
using Clock = std::chrono::steady_clock;

std::string sourcePath(const std::string& relative) { return std::string(M3PLAN_SOURCE_DIR) + "/" + relative; }

/// `text` with every `from` replaced by `to`.
std::string replaceAll(std::string text, const std::string& from, const std::string& to) {
  for (auto pos = text.find(from); pos != std::string::npos; pos = text.find(from, pos + to.size())) {
    text.replace(pos, from.size(), to);
  }
  return text;
}

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class Client {
 public:
  explicit Client(const std::string& address)
      : channel_(grpc::CreateChannel(address, grpc::InsecureChannelCredentials())),
        planner_(v1::Planner::NewStub(channel_)), health_(grpc::health::v1::Health::NewStub(channel_)) {}

  v1::Planner::Stub& planner() { return *planner_; }

  std::string health() {
    grpc::ClientContext context;
    context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(5));
    grpc::health::v1::HealthCheckResponse response;
    const auto status = health_->Check(&context, {}, &response);
    if (!status.ok()) return "error " + status.error_message();
    return grpc::health::v1::HealthCheckResponse::ServingStatus_Name(response.status());
  }

  grpc::Status plan(const v1::PlanObjectPathRequest& request, v1::PlanObjectPathResponse& response,
                    double deadlineSeconds = 120) {
    grpc::ClientContext context;
    context.set_deadline(std::chrono::system_clock::now() +
                         std::chrono::milliseconds(static_cast<long>(deadlineSeconds * 1000)));
    return planner_->PlanObjectPath(&context, request, &response);
  }

  /// The loaded problem of that name, if any.
  std::optional<v1::ProblemInfo> problem(const std::string& name) {
    grpc::ClientContext context;
    v1::ListProblemsResponse response;
    EXPECT_TRUE(planner_->ListProblems(&context, {}, &response).ok());
    for (const auto& p : response.problems()) {
      if (p.name() == name) return p;
    }
    return std::nullopt;
  }

  v1::GetServerInfoResponse info() {
    grpc::ClientContext context;
    v1::GetServerInfoResponse response;
    EXPECT_TRUE(planner_->GetServerInfo(&context, {}, &response).ok());
    return response;
  }

 private:
  std::shared_ptr<grpc::Channel> channel_;
  std::unique_ptr<v1::Planner::Stub> planner_;
  std::unique_ptr<grpc::health::v1::Health::Stub> health_;
};

v1::PlanObjectPathRequest planRequest(const std::string& problem, double time = 30, std::uint64_t seed = 1) {
  v1::PlanObjectPathRequest request;
  request.set_problem_id(problem);
  request.set_time_limit_s(time);
  request.set_seed(seed);
  request.set_threads(1);
  return request;
}

/// Adds a query for robot `robot` of `plan`: hold the object where it is at waypoint `waypoint`,
/// warm-started from its configuration at waypoint `from` (none when `from` < 0).
v1::ResolveQuery* addQuery(v1::ResolveRedundancyRequest& request, const v1::PlanObjectPathResponse& plan, int robot,
                           int waypoint, int from) {
  const auto& t = plan.trajectories(robot);
  auto* q = request.add_queries();
  q->set_robot(t.robot());
  *q->mutable_object_pose() = plan.object_path(waypoint).pose();
  if (from >= 0) *q->mutable_current()->mutable_values() = t.points(from).positions();
  return q;
}

/// An environment of primitives: a 10 m × 10 m × 3 m hall at 0.1 m, its obstacles to be added.
v1::LoadEnvironmentRequest hall(const std::string& name) {
  v1::LoadEnvironmentRequest request;
  auto* source = request.mutable_source();
  source->set_name(name);
  source->mutable_workspace()->mutable_max()->set_x(10);
  source->mutable_workspace()->mutable_max()->set_y(10);
  source->mutable_workspace()->mutable_max()->set_z(3);
  source->mutable_primitives()->set_resolution_m(0.1);
  return request;
}

/// A plan that runs until its time limit: the decoupled framework on the trap keeps finding
/// object paths the robots cannot follow.
v1::PlanObjectPathRequest longPlan(double time) {
  auto request = planRequest("decoupled_trap", time);
  request.set_framework("decoupled");
  return request;
}

class ServerTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { server_ = new ServerProcess(sourcePath("tests/data/server-test.yaml")); }
  static void TearDownTestSuite() {
    if (!server_) return;  // it did not start: SetUpTestSuite reported why
    EXPECT_EQ(server_->stop(SIGTERM), 0) << "log: " << server_->logFile();
    delete server_;
    server_ = nullptr;
  }
  void TearDown() override {
    // Whatever a test sent, the server is still serving.
    EXPECT_EQ(client().health(), "SERVING");
  }
  static Client& client() {
    static Client c(server_->address());
    return c;
  }
  static ServerProcess* server_;
};
ServerProcess* ServerTest::server_ = nullptr;

void expectError(const grpc::Status& status, grpc::StatusCode code, const std::string& text) {
  EXPECT_EQ(status.error_code(), code) << status.error_message();
  EXPECT_THAT(status.error_message(), HasSubstr(text));
}

TEST_F(ServerTest, ListsWhatItPreloaded) {
  {
    grpc::ClientContext context;
    v1::ListProblemsResponse response;
    ASSERT_TRUE(client().planner().ListProblems(&context, {}, &response).ok());
    std::vector<std::string> names;
    for (const auto& p : response.problems()) names.push_back(p.name());
    EXPECT_THAT(names, ::testing::UnorderedElementsAre("a", "b", "decoupled_trap"));
    for (const auto& p : response.problems()) {
      EXPECT_THAT(p.id(), ::testing::StartsWith("problem-"));
      for (const auto& m : p.team()) EXPECT_THAT(m.robot_id(), ::testing::StartsWith("robot-"));
    }
  }
  {
    grpc::ClientContext context;
    v1::ListRobotsResponse response;
    ASSERT_TRUE(client().planner().ListRobots(&context, {}, &response).ok());
    ASSERT_EQ(response.robots_size(), 2);
    for (const auto& r : response.robots()) EXPECT_EQ(r.coordinate_names_size(), r.dof());
  }
  {
    grpc::ClientContext context;
    v1::ListPluginsResponse response;
    ASSERT_TRUE(client().planner().ListPlugins(&context, {}, &response).ok());
    EXPECT_EQ(response.plugins_size(), 7);
    EXPECT_EQ(response.refused_size(), 0);
  }
  {
    grpc::ClientContext context;
    v1::ListPlannersResponse response;
    ASSERT_TRUE(client().planner().ListPlanners(&context, {}, &response).ok());
    EXPECT_THAT(response.planners(), ::testing::Contains("RRTConnect"));
    EXPECT_THAT(response.frameworks(), ::testing::Contains("decoupled"));
    EXPECT_THAT(response.frameworks(), ::testing::IsSupersetOf({"schf", "pj", "at", "tb"}));
  }
  {
    grpc::ClientContext context;
    v1::ListEnvironmentsResponse response;
    ASSERT_TRUE(client().planner().ListEnvironments(&context, {}, &response).ok());
  }
  const auto info = client().info();
  EXPECT_EQ(info.server().name(), "m3plan-server");
  EXPECT_FALSE(info.planner_library().version().empty());
  EXPECT_EQ(info.limits().max_concurrent_plans(), 4);
  EXPECT_GT(info.uptime_s(), 0.0);
}

TEST_F(ServerTest, PlansAPreloadedSceneAndReportsEverything) {
  auto request = planRequest("b");
  request.set_request_id("plan-b-1");
  v1::PlanObjectPathResponse r;
  ASSERT_TRUE(client().plan(request, r).ok());
  ASSERT_EQ(r.status(), v1::PLAN_STATUS_SOLVED) << r.message();
  EXPECT_EQ(r.request_id(), "plan-b-1");
  EXPECT_TRUE(r.validation().valid());
  EXPECT_LE(r.validation().max_position_residual_m(), 0.005);
  ASSERT_EQ(r.trajectories_size(), 2);
  ASSERT_EQ(r.metrics_size(), 2);
  const int n = r.object_path_size();
  EXPECT_GT(n, 2);
  for (const auto& t : r.trajectories()) {
    ASSERT_EQ(t.points_size(), n);
    EXPECT_EQ(t.joint_names_size(), 9);  // ur5_omni: x, y, yaw + 6 joints
    EXPECT_EQ(t.points(0).positions_size(), 9);
    EXPECT_EQ(t.points(0).velocities_size(), 9);
    for (int k = 1; k < n; ++k) EXPECT_GE(t.points(k).time_from_start_s(), t.points(k - 1).time_from_start_s());
  }
  for (const auto& m : r.metrics()) {
    EXPECT_EQ(m.waypoints_size(), n);
    EXPECT_LE(m.min(), m.p5());
    EXPECT_LE(m.p5(), m.median());
  }
  EXPECT_NEAR(r.threshold(), 0.4, 1e-12);
  EXPECT_EQ(r.sampler().name(), "semi_coupled");
  EXPECT_FALSE(r.sampler().version().empty());
  EXPECT_EQ(r.metric().name(), "dexterity_formation_obstacle");
  EXPECT_FALSE(r.server().version().empty());
  EXPECT_GT(r.timing().validity_checks(), 0);
  EXPECT_GT(r.path_length_m(), 5.0);
}

TEST_F(ServerTest, StreamsProgressThenTheResult) {
  grpc::ClientContext context;
  auto reader = client().planner().PlanObjectPathStream(&context, longPlan(1.5));
  v1::PlanObjectPathEvent event;
  int progress = 0, results = 0;
  double lastElapsed = -1;
  while (reader->Read(&event)) {
    if (event.has_progress()) {
      EXPECT_EQ(results, 0) << "progress after the result";
      EXPECT_GE(event.progress().elapsed_s(), lastElapsed);
      lastElapsed = event.progress().elapsed_s();
      EXPECT_NEAR(event.progress().time_limit_s(), 1.5, 1e-9);
      ++progress;
    }
    if (event.has_result()) ++results;
  }
  ASSERT_TRUE(reader->Finish().ok());
  EXPECT_EQ(results, 1);
  EXPECT_GE(progress, 6);  // 5 Hz for 1.5 s
  EXPECT_EQ(event.result().status(), v1::PLAN_STATUS_NOT_FOLLOWABLE);
}

TEST_F(ServerTest, ADeadlineStopsAPlanInTime) {
  v1::PlanObjectPathResponse r;
  const auto t0 = Clock::now();
  const auto status = client().plan(longPlan(10), r, 1.0);
  const double took = std::chrono::duration<double>(Clock::now() - t0).count();
  EXPECT_LT(took, 1.05);
  if (status.ok()) {
    EXPECT_NE(r.status(), v1::PLAN_STATUS_SOLVED);
  } else {
    EXPECT_EQ(status.error_code(), grpc::StatusCode::DEADLINE_EXCEEDED);
  }
}

TEST_F(ServerTest, AOneMillisecondDeadlineIsDeadlineExceededAndTheServerCarriesOn) {
  for (int k = 0; k < 20; ++k) {
    v1::PlanObjectPathResponse r;
    const auto status = client().plan(planRequest("b"), r, 0.001);
    EXPECT_EQ(status.error_code(), grpc::StatusCode::DEADLINE_EXCEEDED) << status.error_message();
  }
  EXPECT_EQ(client().health(), "SERVING");
  EXPECT_EQ(client().info().active_plans(), 0);
  v1::PlanObjectPathResponse r;
  ASSERT_TRUE(client().plan(planRequest("b"), r).ok());
  EXPECT_EQ(r.status(), v1::PLAN_STATUS_SOLVED);
}

TEST_F(ServerTest, ClientCancellationStopsThePlan) {
  grpc::ClientContext context;
  v1::PlanObjectPathResponse r;
  Clock::time_point cancelledAt;
  std::thread cancel([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    cancelledAt = Clock::now();
    context.TryCancel();
  });
  const auto t0 = Clock::now();
  const auto status = client().planner().PlanObjectPath(&context, longPlan(20), &r);
  cancel.join();
  EXPECT_EQ(status.error_code(), grpc::StatusCode::CANCELLED);
  // The call and the server's plan end soon after the cancellation, not at the plan's 20 s limit.
  // The latency is recorded (8 ms measured, docs/server.md); the bounds are loose so that a
  // sanitizer build on a loaded machine (where 1 s and 0.5 s once failed) does not fail the test.
  EXPECT_LT(std::chrono::duration<double>(Clock::now() - t0).count(), 5.0);
  const auto until = Clock::now() + std::chrono::seconds(5);
  while (client().info().active_plans() > 0 && Clock::now() < until) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  EXPECT_EQ(client().info().active_plans(), 0);
  const double stopMs = std::chrono::duration<double, std::milli>(Clock::now() - cancelledAt).count();
  RecordProperty("plan_stopped_after_cancel_ms", std::to_string(stopMs));
  std::cout << "plan stopped " << stopMs << " ms after the cancellation\n";
}

TEST_F(ServerTest, RefusesPlansPastTheConcurrencyLimit) {
  std::vector<std::thread> running;
  std::atomic<int> ok{0};
  for (int k = 0; k < 4; ++k) {
    running.emplace_back([&] {
      v1::PlanObjectPathResponse r;
      if (client().plan(longPlan(2.0), r).ok()) ++ok;
    });
  }
  const auto until = Clock::now() + std::chrono::seconds(2);
  while (client().info().active_plans() < 4 && Clock::now() < until) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ASSERT_EQ(client().info().active_plans(), 4);
  v1::PlanObjectPathResponse r;
  const auto t0 = Clock::now();
  expectError(client().plan(longPlan(2.0), r), grpc::StatusCode::RESOURCE_EXHAUSTED, "max_concurrent_plans");
  EXPECT_LT(std::chrono::duration<double>(Clock::now() - t0).count(), 0.2);  // at once, not queued
  for (auto& t : running) t.join();
  EXPECT_EQ(ok, 4);
}

TEST_F(ServerTest, ServesConcurrentPlansAndResolves) {
  // A plan of b, to resolve along.
  v1::PlanObjectPathResponse base;
  ASSERT_TRUE(client().plan(planRequest("b"), base).ok());
  ASSERT_EQ(base.status(), v1::PLAN_STATUS_SOLVED);
  std::atomic<int> failures{0}, resolves{0};
  std::vector<std::thread> threads;
  for (int k = 0; k < 4; ++k) {
    threads.emplace_back([&, k] {
      v1::PlanObjectPathResponse r;
      const auto status = client().plan(planRequest("b", 30, 10 + static_cast<std::uint64_t>(k)), r);
      if (!status.ok() || r.status() != v1::PLAN_STATUS_SOLVED) ++failures;
    });
  }
  for (int k = 0; k < 4; ++k) {
    threads.emplace_back([&, k] {
      for (int call = 0; call < 500; ++call) {
        const int w = (call + 1) % (base.object_path_size() - 1) + 1;
        v1::ResolveRedundancyRequest request;
        request.set_problem_id("b");
        addQuery(request, base, k % 2, w, w - 1);
        grpc::ClientContext context;
        v1::ResolveRedundancyResponse response;
        const auto status = client().planner().ResolveRedundancy(&context, request, &response);
        if (!status.ok() || response.results(0).status() != v1::RESOLVE_STATUS_OK) ++failures;
        ++resolves;
      }
    });
  }
  for (auto& t : threads) t.join();
  EXPECT_EQ(failures, 0);
  EXPECT_EQ(resolves, 2000);
}

TEST_F(ServerTest, ResolvesOneRobotABatchAndAStream) {
  v1::PlanObjectPathResponse plan;
  ASSERT_TRUE(client().plan(planRequest("a"), plan).ok());
  ASSERT_EQ(plan.status(), v1::PLAN_STATUS_SOLVED);
  v1::ResolveRedundancyRequest request;
  request.set_problem_id("a");
  for (int i = 0; i < plan.trajectories_size(); ++i) addQuery(request, plan, i, 1, 0);
  grpc::ClientContext context;
  v1::ResolveRedundancyResponse batch;
  ASSERT_TRUE(client().planner().ResolveRedundancy(&context, request, &batch).ok());
  ASSERT_EQ(batch.results_size(), 2);
  for (const auto& r : batch.results()) {
    EXPECT_EQ(r.status(), v1::RESOLVE_STATUS_OK) << r.message();
    EXPECT_LE(r.position_residual_m(), 1e-4);
    EXPECT_LE(r.orientation_residual_rad(), 1e-4);
    EXPECT_GT(r.metric().value(), 0.0);
  }
  // The stream keeps each robot's last answer as its next warm start: after the first message,
  // `current` may be left out.
  grpc::ClientContext streamContext;
  auto stream = client().planner().ResolveRedundancyStream(&streamContext);
  for (int w = 1; w < std::min(plan.object_path_size(), 40); ++w) {
    v1::ResolveRedundancyRequest message;
    message.set_problem_id("a");
    addQuery(message, plan, 0, w, w == 1 ? 0 : -1);
    ASSERT_TRUE(stream->Write(message));
    v1::ResolveRedundancyResponse response;
    ASSERT_TRUE(stream->Read(&response));
    ASSERT_EQ(response.results(0).status(), v1::RESOLVE_STATUS_OK) << "waypoint " << w << ": " << response.results(0).message();
    EXPECT_LE(response.results(0).position_residual_m(), 1e-4);
  }
  stream->WritesDone();
  EXPECT_TRUE(stream->Finish().ok());
}

TEST_F(ServerTest, TheMotionPenaltyReachesTheResolver) {
  v1::PlanObjectPathResponse plan;
  ASSERT_TRUE(client().plan(planRequest("a"), plan).ok());
  ASSERT_EQ(plan.status(), v1::PLAN_STATUS_SOLVED);
  // Each robot from each of the plan's first waypoints to 10 waypoints further on: Nelder–Mead
  // runs where tracking loses f_RC, and there a heavy penalty keeps other bases than none.
  const auto resolve = [&](double penalty) {
    v1::ResolveRedundancyRequest request;
    request.set_problem_id("a");
    request.set_max_evaluations(60);
    request.set_motion_penalty(penalty);
    for (int w = 0; w + 10 < std::min(plan.object_path_size(), 200); w += 10) {
      for (int i = 0; i < plan.trajectories_size(); ++i) addQuery(request, plan, i, w + 10, w);
    }
    grpc::ClientContext context;
    v1::ResolveRedundancyResponse response;
    EXPECT_TRUE(client().planner().ResolveRedundancy(&context, request, &response).ok());
    return response;
  };
  const auto free = resolve(0.0), penalised = resolve(5.0);
  ASSERT_EQ(free.results_size(), penalised.results_size());
  int optimised = 0, differ = 0;
  for (int k = 0; k < free.results_size(); ++k) {
    EXPECT_EQ(free.results(k).status(), penalised.results(k).status());
    if (free.results(k).status() != v1::RESOLVE_STATUS_OK || free.results(k).evaluations() == 0) continue;
    ++optimised;
    differ += free.results(k).configuration().values(0) != penalised.results(k).configuration().values(0) ||
              free.results(k).configuration().values(1) != penalised.results(k).configuration().values(1);
  }
  ASSERT_GT(optimised, 0);
  EXPECT_GT(differ, 0);
}

TEST_F(ServerTest, ADynamicObstacleIsAvoidedAndCountedInB) {
  v1::PlanObjectPathResponse plan;
  ASSERT_TRUE(client().plan(planRequest("b"), plan).ok());
  ASSERT_EQ(plan.status(), v1::PLAN_STATUS_SOLVED);
  const auto& q0 = plan.trajectories(0).points(0).positions();
  v1::ResolveRedundancyRequest request;
  request.set_problem_id("b");
  addQuery(request, plan, 0, 0, 0);
  request.set_max_evaluations(60);
  grpc::ClientContext c1;
  v1::ResolveRedundancyResponse free;
  ASSERT_TRUE(client().planner().ResolveRedundancy(&c1, request, &free).ok());
  EXPECT_FALSE(free.results(0).has_dynamic_clearance_m());
  // A pedestrian half a metre beside the base: B and f_RC drop, the answer keeps clear of it.
  auto* pedestrian = request.add_obstacles();
  pedestrian->mutable_position()->set_x(q0[0] + 0.9);
  pedestrian->mutable_position()->set_y(q0[1]);
  pedestrian->mutable_position()->set_z(0.9);
  pedestrian->set_radius_m(0.3);
  grpc::ClientContext c2;
  v1::ResolveRedundancyResponse crowded;
  ASSERT_TRUE(client().planner().ResolveRedundancy(&c2, request, &crowded).ok());
  const auto& r = crowded.results(0);
  ASSERT_EQ(r.status(), v1::RESOLVE_STATUS_OK) << r.message();
  ASSERT_TRUE(r.has_dynamic_clearance_m());
  EXPECT_GT(r.dynamic_clearance_m(), 0.0);
  EXPECT_LT(r.metric().clearance(), free.results(0).metric().clearance());
  EXPECT_LE(r.position_residual_m(), 1e-4);
}

TEST_F(ServerTest, ANominalBaseSetsTheFormationForF) {
  v1::PlanObjectPathResponse plan;
  ASSERT_TRUE(client().plan(planRequest("b"), plan).ok());
  ASSERT_EQ(plan.status(), v1::PLAN_STATUS_SOLVED);
  const auto& q0 = plan.trajectories(0).points(0).positions();
  v1::ResolveRedundancyRequest request;
  request.set_problem_id("b");
  request.set_max_evaluations(60);
  auto* q = addQuery(request, plan, 0, 0, 0);
  grpc::ClientContext c1;
  v1::ResolveRedundancyResponse atStart;
  ASSERT_TRUE(client().planner().ResolveRedundancy(&c1, request, &atStart).ok());
  ASSERT_EQ(atStart.results(0).status(), v1::RESOLVE_STATUS_OK);
  // The formation now wants this base 0.6 m to the side: F drops and the base moves towards it.
  q->mutable_nominal_base()->set_x_m(q0[0]);
  q->mutable_nominal_base()->set_y_m(q0[1] + 0.6);
  q->mutable_nominal_base()->set_yaw_rad(q0[2]);
  grpc::ClientContext c2;
  v1::ResolveRedundancyResponse moved;
  ASSERT_TRUE(client().planner().ResolveRedundancy(&c2, request, &moved).ok());
  const auto& r = moved.results(0);
  ASSERT_EQ(r.status(), v1::RESOLVE_STATUS_OK) << r.message();
  EXPECT_LT(r.metric().formation(), atStart.results(0).metric().formation());
  EXPECT_GT(r.configuration().values(1), atStart.results(0).configuration().values(1));
  EXPECT_LE(r.position_residual_m(), 1e-4);
}

TEST_F(ServerTest, AStandaloneRobotResolvesInALoadedEnvironment) {
  auto env = hall("empty hall");
  auto* pillar = env.mutable_source()->mutable_primitives()->add_obstacles();
  pillar->set_height_m(2.0);
  pillar->mutable_cylinder()->set_center_x_m(8);
  pillar->mutable_cylinder()->set_center_y_m(8);
  pillar->mutable_cylinder()->set_radius_m(0.3);
  grpc::ClientContext c1;
  v1::LoadEnvironmentResponse loaded;
  ASSERT_TRUE(client().planner().LoadEnvironment(&c1, env, &loaded).ok());
  // The robot where problem b starts its r1, moved into the empty hall: hold its tip where it is,
  // then 5 cm further along x.
  const auto b = client().problem("b");
  ASSERT_TRUE(b);
  v1::JointPositions start = b->team(0).start();
  ASSERT_EQ(start.values_size(), 9);
  start.set_values(0, 4.0);
  start.set_values(1, 5.0);
  v1::ResolveRedundancyRequest request;
  request.mutable_standalone()->set_robot_id("ur5_omni");
  request.mutable_standalone()->set_environment_id(loaded.environment_id());
  auto* q = request.add_queries();
  *q->mutable_current() = start;
  // The tip target: where r1's tip is at problem b's start (object pose · grasp), moved with
  // the base shift and 5 cm further along x. The standalone robot holds its object at the tip.
  const auto& grasp = b->team(0).grasp();
  const auto& object = b->start();
  const Eigen::Quaterniond qo(object.orientation().w(), object.orientation().x(), object.orientation().y(),
                              object.orientation().z());
  const Eigen::Quaterniond qg(grasp.orientation().w(), grasp.orientation().x(), grasp.orientation().y(),
                              grasp.orientation().z());
  const Eigen::Vector3d tip = Eigen::Vector3d(object.position().x(), object.position().y(), object.position().z()) +
                              qo * Eigen::Vector3d(grasp.position().x(), grasp.position().y(), grasp.position().z());
  const Eigen::Quaterniond tipRotation = qo * qg;
  const double dx = 4.0 - b->team(0).start().values(0), dy = 5.0 - b->team(0).start().values(1);
  auto* target = q->mutable_grasp_pose();
  target->mutable_position()->set_x(tip.x() + dx + 0.05);
  target->mutable_position()->set_y(tip.y() + dy);
  target->mutable_position()->set_z(tip.z());
  target->mutable_orientation()->set_x(tipRotation.x());
  target->mutable_orientation()->set_y(tipRotation.y());
  target->mutable_orientation()->set_z(tipRotation.z());
  target->mutable_orientation()->set_w(tipRotation.w());
  grpc::ClientContext c3;
  v1::ResolveRedundancyResponse first;
  ASSERT_TRUE(client().planner().ResolveRedundancy(&c3, request, &first).ok());
  const auto& r = first.results(0);
  ASSERT_EQ(r.status(), v1::RESOLVE_STATUS_OK) << r.message();
  EXPECT_EQ(r.robot(), "ur5_omni");
  EXPECT_LE(r.position_residual_m(), 1e-4);
  EXPECT_GT(r.metric().value(), 0.0);
  // Unknown robot or environment: NOT_FOUND naming it.
  request.mutable_standalone()->set_environment_id("atlantis");
  grpc::ClientContext c4;
  v1::ResolveRedundancyResponse none;
  expectError(client().planner().ResolveRedundancy(&c4, request, &none), grpc::StatusCode::NOT_FOUND,
              "unknown environment 'atlantis'");
}

TEST_F(ServerTest, ReflectionListsThePlannerService) {
  // grpc.reflection.v1alpha without its .proto (Debian ships none): a ServerReflectionRequest with
  // list_services = "" is field 7, length 0; the answer names the services in plain bytes.
  auto channel = grpc::CreateChannel(server_->address(), grpc::InsecureChannelCredentials());
  grpc::GenericStub stub(channel);
  grpc::ClientContext context;
  context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(5));
  grpc::CompletionQueue cq;
  auto call = stub.PrepareCall(&context, "/grpc.reflection.v1alpha.ServerReflection/ServerReflectionInfo", &cq);
  void* tag = nullptr;
  bool ok = false;
  const auto step = [&](int expected) {
    EXPECT_TRUE(cq.Next(&tag, &ok));
    EXPECT_EQ(tag, reinterpret_cast<void*>(expected));
    return ok;
  };
  call->StartCall(reinterpret_cast<void*>(1));
  ASSERT_TRUE(step(1));
  const char request[] = {0x3a, 0x00};
  grpc::Slice slice(request, sizeof request);
  call->Write(grpc::ByteBuffer(&slice, 1), reinterpret_cast<void*>(2));
  ASSERT_TRUE(step(2));
  grpc::ByteBuffer reply;
  call->Read(&reply, reinterpret_cast<void*>(3));
  ASSERT_TRUE(step(3));
  std::vector<grpc::Slice> slices;
  ASSERT_TRUE(reply.Dump(&slices).ok());
  std::string bytes;
  for (const auto& s : slices) bytes.append(reinterpret_cast<const char*>(s.begin()), s.size());
  EXPECT_THAT(bytes, HasSubstr("m3plan.v1.Planner"));
  EXPECT_THAT(bytes, HasSubstr("grpc.health.v1.Health"));
  call->WritesDone(reinterpret_cast<void*>(4));
  step(4);
  grpc::Status status;
  call->Finish(&status, reinterpret_cast<void*>(5));
  step(5);
  EXPECT_TRUE(status.ok()) << status.error_message();
}

// ---------------------------------------------------------------------------------------------
TEST_F(ServerTest, PlansWithACentralizedBaseline) {
  // The trap's team carried 2 m along the open side of the hall: AT follows the manifold straight.
  auto request = planRequest("decoupled_trap", 30);
  request.set_framework("at");
  auto* goal = request.mutable_goal_object_pose();
  goal->mutable_position()->set_x(5.0);
  goal->mutable_position()->set_y(4.5);
  goal->mutable_position()->set_z(1.0);
  goal->mutable_orientation()->set_z(std::sqrt(0.5));
  goal->mutable_orientation()->set_w(std::sqrt(0.5));
  v1::PlanObjectPathResponse r;
  ASSERT_TRUE(client().plan(request, r).ok());
  ASSERT_EQ(r.status(), v1::PLAN_STATUS_SOLVED) << r.message();
  EXPECT_EQ(r.framework(), "at");
  EXPECT_TRUE(r.validation().valid());
  EXPECT_NEAR(r.path_length_m(), 2.0, 0.05);
  EXPECT_FALSE(r.server_host().empty());  // which replica planned (the tables harness records it)
  // A baseline needs a sampler that returns configurations for its goal.
  request.mutable_sampler()->set_name("decoupled");
  expectError(client().plan(request, r), grpc::StatusCode::INVALID_ARGUMENT, "framework 'at'");
}

TEST_F(ServerTest, TheSingleAttemptDecoupledFrameworkIsATuning) {
  auto request = longPlan(20.0);
  request.mutable_tuning()->set_max_object_paths(1);  // the paper's Table IV: one object path
  v1::PlanObjectPathResponse r;
  ASSERT_TRUE(client().plan(request, r).ok());
  EXPECT_EQ(r.status(), v1::PLAN_STATUS_NOT_FOLLOWABLE) << r.message();
  EXPECT_EQ(r.timing().object_paths_found(), 1);
  EXPECT_LT(r.timing().total_s(), 10.0);
  request.mutable_tuning()->set_max_object_paths(-1);
  expectError(client().plan(request, r), grpc::StatusCode::INVALID_ARGUMENT, "max_object_paths");
}

// Bad input: the right code, a message naming the field, and the server keeps serving.

TEST_F(ServerTest, UnknownNamesAreNotFoundAndListTheKnownOnes) {
  v1::PlanObjectPathResponse r;
  expectError(client().plan(planRequest("nowhere"), r), grpc::StatusCode::NOT_FOUND, "unknown problem 'nowhere' (known: ");
  auto request = planRequest("b");
  request.set_planner("RRTSharpest");
  expectError(client().plan(request, r), grpc::StatusCode::NOT_FOUND, "unknown planner 'RRTSharpest' (known: ");
  request = planRequest("b");
  request.mutable_metric()->set_name("happiness");
  expectError(client().plan(request, r), grpc::StatusCode::NOT_FOUND, "unknown metric 'happiness'");
  request = planRequest("b");
  request.set_framework("telepathy");
  expectError(client().plan(request, r), grpc::StatusCode::NOT_FOUND, "unknown sampler 'telepathy'");
  // A problem naming a robot nobody loaded.
  request = planRequest("");
  request.mutable_inline_problem()->set_problem_yaml(
      replaceAll(readFile(sourcePath("configs/scenes/b.yaml")), "../robots/ur5_omni.yaml", "ghost_bot"));
  expectError(client().plan(request, r), grpc::StatusCode::NOT_FOUND, "unknown robot 'ghost_bot' (known: ");
  // Paths to files the server has (absolute, traversing, a symlink's) are names like any other:
  // the server reads no file a request names.
  const std::string robotFile = sourcePath("configs/robots/ur5_omni.yaml");
  const auto link = std::filesystem::temp_directory_path() / ("m3plan-link-" + std::to_string(::getpid()) + ".yaml");
  std::filesystem::remove(link);
  std::filesystem::create_symlink(robotFile, link);
  for (const std::string& path : {robotFile, sourcePath("configs/scenes/../robots/ur5_omni.yaml"), link.string()}) {
    request = planRequest("");
    request.mutable_inline_problem()->set_problem_yaml(
        replaceAll(readFile(sourcePath("configs/scenes/b.yaml")), "../robots/ur5_omni.yaml", path));
    expectError(client().plan(request, r), grpc::StatusCode::NOT_FOUND, "unknown robot '" + path + "'");
  }
  std::filesystem::remove(link);
  std::string yaml = readFile(sourcePath("configs/scenes/b.yaml"));
  const auto environment = yaml.find("environment:"), object = yaml.find("object:");
  yaml.replace(environment, object - environment,
               "environment:\n  workspace: {min: [0, 0, 0], max: [25, 15, 3]}\n  file: /etc/passwd\n");
  request = planRequest("");
  request.mutable_inline_problem()->set_problem_yaml(yaml);
  (*request.mutable_inline_problem()->mutable_references())["../robots/ur5_omni.yaml"] = "ur5_omni";
  expectError(client().plan(request, r), grpc::StatusCode::NOT_FOUND, "unknown environment '/etc/passwd'");
  v1::ResolveRedundancyRequest resolve;
  resolve.set_problem_id("b");
  resolve.add_queries()->set_robot("r9");
  grpc::ClientContext context;
  v1::ResolveRedundancyResponse response;
  expectError(client().planner().ResolveRedundancy(&context, resolve, &response), grpc::StatusCode::NOT_FOUND,
              "no robot 'r9' (team: r1, r2)");
}

TEST_F(ServerTest, MalformedValuesAreInvalidArgumentsNamingTheField) {
  v1::PlanObjectPathResponse r;
  auto request = planRequest("b");
  request.mutable_goal_object_pose()->mutable_position()->set_x(std::nan(""));
  expectError(client().plan(request, r), grpc::StatusCode::INVALID_ARGUMENT, "goal_object_pose.position.x");
  request = planRequest("b");
  request.mutable_goal_object_pose()->mutable_orientation()->set_w(2.0);
  expectError(client().plan(request, r), grpc::StatusCode::INVALID_ARGUMENT, "goal_object_pose.orientation: not a unit quaternion");
  // A start configuration one value short.
  const auto b = client().problem("b");
  ASSERT_TRUE(b);
  request = planRequest("b");
  *request.mutable_start_object_pose() = b->start();
  for (const auto& m : b->team()) *request.add_start_configurations() = m.start();
  request.mutable_start_configurations(1)->mutable_values()->RemoveLast();
  expectError(client().plan(request, r), grpc::StatusCode::INVALID_ARGUMENT,
              "start_configurations[1]: 8 values, robot 'r2' (ur5_omni) has 9 coordinates");
  request = planRequest("b");
  request.set_threshold(1.5);
  expectError(client().plan(request, r), grpc::StatusCode::INVALID_ARGUMENT, "threshold: must be within [0, 1]");
  request = planRequest("b");
  request.mutable_sampler()->set_name("semi_coupled");
  request.mutable_sampler()->set_config("max_samples: many");
  expectError(client().plan(request, r), grpc::StatusCode::INVALID_ARGUMENT, "max_samples");
  request = planRequest("b");
  request.mutable_bounds()->add_lower(0.0);
  expectError(client().plan(request, r), grpc::StatusCode::INVALID_ARGUMENT, "bounds: needs 6 lower and 6 upper values");
  request = planRequest("b");
  request.mutable_tuning()->set_resolver_motion_penalty(-0.1);
  expectError(client().plan(request, r), grpc::StatusCode::INVALID_ARGUMENT, "resolver_motion_penalty");
  request = planRequest("b");
  request.mutable_tuning()->set_resolver_optimization_stride(101);
  expectError(client().plan(request, r), grpc::StatusCode::INVALID_ARGUMENT, "resolver_optimization_stride: must be within [1, 100]");
  // ResolveRedundancy's own.
  v1::ResolveRedundancyRequest resolve;
  resolve.set_problem_id("b");
  auto* query = resolve.add_queries();
  query->set_robot("r1");
  *query->mutable_object_pose() = b->start();
  *query->mutable_current() = b->team(0).start();
  resolve.set_motion_penalty(std::nan(""));
  grpc::ClientContext context;
  v1::ResolveRedundancyResponse resolved;
  expectError(client().planner().ResolveRedundancy(&context, resolve, &resolved), grpc::StatusCode::INVALID_ARGUMENT,
              "motion_penalty: must be within [0, 100]");
}

TEST_F(ServerTest, BrokenModelsAreRefusedWithTheParsersMessage) {
  v1::LoadRobotModelRequest robot;
  robot.mutable_source()->set_description_yaml(readFile(sourcePath("configs/robots/ur5_omni.yaml")));
  robot.mutable_source()->set_urdf_xml("<robot name='broken'><link name='a'></robot>");
  grpc::ClientContext c1;
  v1::LoadRobotModelResponse loaded;
  expectError(client().planner().LoadRobotModel(&c1, robot, &loaded), grpc::StatusCode::INVALID_ARGUMENT, "URDF");
  v1::LoadEnvironmentRequest env;
  env.mutable_source()->set_octree("# Octomap OcTree binary file\nid OcTree\nsize 100\nres 0.05\ndata\n\x01");
  grpc::ClientContext c2;
  v1::LoadEnvironmentResponse envLoaded;
  expectError(client().planner().LoadEnvironment(&c2, env, &envLoaded), grpc::StatusCode::INVALID_ARGUMENT,
              "invalid octree file");
  v1::LoadProblemRequest problem;
  problem.mutable_problem()->set_problem_yaml("name: x\nteam: [[[");
  grpc::ClientContext c3;
  v1::LoadProblemResponse problemLoaded;
  expectError(client().planner().LoadProblem(&c3, problem, &problemLoaded), grpc::StatusCode::INVALID_ARGUMENT, "YAML");
}

TEST_F(ServerTest, OversizedRequestsAreResourceExhausted) {
  v1::PlanObjectPathResponse r;
  auto request = planRequest("b", 1e6);
  expectError(client().plan(request, r), grpc::StatusCode::RESOURCE_EXHAUSTED, "max_planning_time_s");
  request = planRequest("b");
  request.set_threads(64);
  expectError(client().plan(request, r), grpc::StatusCode::RESOURCE_EXHAUSTED, "max_threads_per_plan");
  // Scene (b)'s goal is 19 m from its start: at 1 mm per waypoint a plan needs 19 000 waypoints,
  // past max_waypoints (10 000 here): refused before planning.
  request = planRequest("b");
  request.mutable_tuning()->set_edge_resolution_m(0.001);
  const auto before = Clock::now();
  expectError(client().plan(request, r), grpc::StatusCode::RESOURCE_EXHAUSTED, "limits.max_waypoints");
  EXPECT_LT(Clock::now() - before, std::chrono::seconds(2));
  // Past max_message_bytes (8 MiB in the test config): gRPC refuses it before the service runs.
  v1::LoadEnvironmentRequest env;
  env.mutable_source()->set_octree(std::string(9u << 20, 'x'));
  grpc::ClientContext context;
  v1::LoadEnvironmentResponse loaded;
  EXPECT_EQ(client().planner().LoadEnvironment(&context, env, &loaded).error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED);
  // A team of nine (the limit is eight).
  std::string yaml = readFile(sourcePath("configs/scenes/b.yaml"));
  const auto team = yaml.find("team:");
  const auto end = yaml.find("\nstart:", team);
  ASSERT_NE(end, std::string::npos);
  std::string members = yaml.substr(team + 5, end - team - 5);
  std::string many;
  for (int k = 0; k < 5; ++k) many += replaceAll(members, "name: r", "name: k" + std::to_string(k) + "r");
  yaml = yaml.substr(0, team + 5) + many + yaml.substr(end);
  v1::LoadProblemRequest problem;
  problem.mutable_problem()->set_problem_yaml(yaml);
  (*problem.mutable_problem()->mutable_references())["../robots/ur5_omni.yaml"] = "ur5_omni";
  grpc::ClientContext c2;
  v1::LoadProblemResponse problemLoaded;
  expectError(client().planner().LoadProblem(&c2, problem, &problemLoaded), grpc::StatusCode::RESOURCE_EXHAUSTED,
              "10 robots, the server allows 8 (limits.max_robots)");
  // A small file declaring a huge tree (limits.max_octree_nodes is 1 000 000 here): refused from
  // its header, before OctoMap allocates anything.
  env.mutable_source()->set_octree("# Octomap OcTree binary file\nid OcTree\nsize 50000000\nres 0.05\ndata\n" +
                                   std::string(64, '\xff'));
  grpc::ClientContext c3;
  const auto t0 = Clock::now();
  expectError(client().planner().LoadEnvironment(&c3, env, &loaded), grpc::StatusCode::INVALID_ARGUMENT,
              "too large: header declares 50000000 nodes, the limit is 1000000");
  EXPECT_LT(Clock::now() - t0, std::chrono::seconds(1));
}

TEST_F(ServerTest, AnUnreachableGoalIsAPlanningStatusNotAnError) {
  auto request = planRequest("b");
  request.mutable_goal_object_pose()->mutable_position()->set_x(12.5);
  request.mutable_goal_object_pose()->mutable_position()->set_y(7.5);
  request.mutable_goal_object_pose()->mutable_position()->set_z(2.9);  // above the reach of every arm
  request.mutable_bounds()->CopyFrom(v1::PoseBounds{});
  for (double v : {0.5, 0.5, 0.5, -0.25, -0.25, -3.1416}) request.mutable_bounds()->add_lower(v);
  for (double v : {24.5, 14.5, 3.0, 0.25, 0.25, 3.1416}) request.mutable_bounds()->add_upper(v);
  v1::PlanObjectPathResponse r;
  ASSERT_TRUE(client().plan(request, r).ok());
  EXPECT_EQ(r.status(), v1::PLAN_STATUS_INVALID_GOAL);
  EXPECT_THAT(r.message(), HasSubstr("robot 'r"));
}

TEST_F(ServerTest, LoadingTheSameBytesTwiceIsANoOp) {
  v1::LoadRobotModelRequest robot;
  robot.mutable_source()->set_description_yaml(readFile(sourcePath("configs/robots/ur5_omni.yaml")));
  robot.mutable_source()->set_urdf_xml(readFile(sourcePath("configs/robots/ur5_omni.urdf")));
  grpc::ClientContext c1;
  v1::LoadRobotModelResponse first;
  ASSERT_TRUE(client().planner().LoadRobotModel(&c1, robot, &first).ok());
  EXPECT_TRUE(first.already_loaded());  // preloaded from the same files
  // An environment of primitives, twice.
  auto env = hall("two boxes");
  auto* box = env.mutable_source()->mutable_primitives()->add_obstacles();
  box->set_height_m(1.0);
  box->mutable_box()->set_center_x_m(5);
  box->mutable_box()->set_center_y_m(5);
  box->mutable_box()->set_size_x_m(1);
  box->mutable_box()->set_size_y_m(2);
  grpc::ClientContext c2, c3;
  v1::LoadEnvironmentResponse e1, e2;
  ASSERT_TRUE(client().planner().LoadEnvironment(&c2, env, &e1).ok());
  ASSERT_TRUE(client().planner().LoadEnvironment(&c3, env, &e2).ok());
  EXPECT_EQ(e1.environment_id(), e2.environment_id());
  EXPECT_TRUE(e2.already_loaded());
  EXPECT_GT(e1.environment().occupied_voxels(), 0);
}

/// The shipped mesh robot as a remote client uploads it: description, URDF, and every mesh and the
/// SRDF by the reference the URDF and description write.
v1::LoadRobotModelRequest meshRobotUpload() {
  v1::LoadRobotModelRequest robot;
  auto* source = robot.mutable_source();
  source->set_description_yaml(readFile(sourcePath("configs/robots/ur5_omni_mesh.yaml")));
  source->set_urdf_xml(readFile(sourcePath("configs/robots/ur5_omni_mesh/urdf/ur5_omni_mesh.urdf")));
  for (const auto& entry : std::filesystem::directory_iterator(sourcePath("configs/robots/ur5_omni_mesh/meshes"))) {
    (*source->mutable_files())["package://ur5_omni_mesh/meshes/" + entry.path().filename().string()] =
        readFile(entry.path().string());
  }
  (*source->mutable_files())["package://ur5_omni_mesh/config/ur5_omni_mesh.srdf"] =
      readFile(sourcePath("configs/robots/ur5_omni_mesh/config/ur5_omni_mesh.srdf"));
  return robot;
}

TEST_F(ServerTest, AMeshRobotUploadedWithItsFilesLoadsAndPlans) {
  auto robot = meshRobotUpload();
  ASSERT_EQ(robot.source().files_size(), 14);
  grpc::ClientContext c1;
  v1::LoadRobotModelResponse loaded;
  const auto status = client().planner().LoadRobotModel(&c1, robot, &loaded);
  ASSERT_TRUE(status.ok()) << status.error_message();
  EXPECT_EQ(loaded.robot().name(), "ur5_omni_mesh");
  // Scene (b) carried by two of them: the problem's robot references name the uploaded model.
  v1::PlanObjectPathRequest request = planRequest("");
  auto* problem = request.mutable_inline_problem();
  problem->set_problem_yaml(readFile(sourcePath("configs/scenes/b.yaml")));
  (*problem->mutable_references())["../robots/ur5_omni.yaml"] = loaded.robot_id();
  v1::PlanObjectPathResponse plan;
  ASSERT_TRUE(client().plan(request, plan).ok());
  EXPECT_EQ(plan.status(), v1::PLAN_STATUS_SOLVED) << plan.message();
  EXPECT_GT(plan.object_path_size(), 1);

  // A mesh left out: refused, naming the link and the reference; the server reads no file itself.
  robot.mutable_source()->mutable_files()->erase("package://ur5_omni_mesh/meshes/forearm_link_0.stl");
  grpc::ClientContext c2;
  expectError(client().planner().LoadRobotModel(&c2, robot, &loaded), grpc::StatusCode::INVALID_ARGUMENT,
              "link 'forearm_link' mesh 'package://ur5_omni_mesh/meshes/forearm_link_0.stl': "
              "'package://ur5_omni_mesh/meshes/forearm_link_0.stl' is not among the files uploaded");
  // A file that is not a mesh.
  robot = meshRobotUpload();
  (*robot.mutable_source()->mutable_files())["package://ur5_omni_mesh/meshes/gripper_0.stl"] = "solid nothing";
  grpc::ClientContext c3;
  expectError(client().planner().LoadRobotModel(&c3, robot, &loaded), grpc::StatusCode::INVALID_ARGUMENT,
              "link 'gripper' mesh 'package://ur5_omni_mesh/meshes/gripper_0.stl'");
}

TEST_F(ServerTest, APlanThatRanLogsItsRequestId) {
  auto request = planRequest("a");
  request.set_request_id("look-for-me-42");
  v1::PlanObjectPathResponse r;
  ASSERT_TRUE(client().plan(request, r).ok());
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  const std::string log = readFile(server_->logFile());
  // JSON lines (the test config's log format), in protobuf's JSON mapping.
  EXPECT_THAT(log, HasSubstr("\"request_id\":\"look-for-me-42\""));
  EXPECT_THAT(log, HasSubstr("\"rpc\":\"PlanObjectPath\""));
}

// ---------------------------------------------------------------------------------------------
// Shutdown.

TEST(ServerShutdown, SigtermDrainsAndExitsZero) {
  ServerProcess server(sourcePath("tests/data/server-test.yaml"));
  Client client(server.address());
  ASSERT_EQ(client.health(), "SERVING");
  std::atomic<bool> finished{false};
  grpc::Status planStatus;
  v1::PlanObjectPathResponse r;
  std::thread plan([&] {
    planStatus = client.plan(longPlan(1.5), r);
    finished = true;
  });
  const auto until = Clock::now() + std::chrono::seconds(2);
  while (client.info().active_plans() < 1 && Clock::now() < until) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ::kill(server.pid(), SIGTERM);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  // Draining: not serving, new calls refused, the running plan goes on.
  EXPECT_EQ(client.health(), "NOT_SERVING");
  v1::PlanObjectPathResponse refused;
  expectError(client.plan(planRequest("a"), refused), grpc::StatusCode::UNAVAILABLE, "shutting down");
  EXPECT_FALSE(finished);
  EXPECT_EQ(server.waitExit(std::chrono::seconds(10)), 0);
  plan.join();
  EXPECT_TRUE(planStatus.ok()) << planStatus.error_message();
  EXPECT_EQ(r.status(), v1::PLAN_STATUS_NOT_FOLLOWABLE);  // it ran to its time limit
}

}  // namespace
}  // namespace m3plan::test
