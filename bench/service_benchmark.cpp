#include "service_benchmark.hpp"

#include <grpcpp/grpcpp.h>

#include <atomic>
#include <map>
#include <random>
#include <chrono>
#include <mutex>
#include <thread>

#include "call_log.hpp"
#include "grpc_planner_service.hpp"
#include "m3plan/plugin_host/plugin_registry.hpp"
#include "planner_client.hpp"
#include "planner_service.hpp"
#include "scene_upload.hpp"
#include "service_error.hpp"
#include "timing_statistics.hpp"

namespace m3plan::bench {
namespace {

using Clock = std::chrono::steady_clock;
double ms(Clock::duration d) { return std::chrono::duration<double, std::milli>(d).count(); }

/// A gRPC server on a free loopback port in this process: the same service m3plan-server runs.
class LoopbackServer {
 public:
  explicit LoopbackServer(int maxConcurrentPlans)
      : service_(config(maxConcurrentPlans), plugin_host::PluginRegistry::load(plugin_host::pluginSearchPath())),
        log_("text", "off"), grpcService_(service_, log_, noTokens_) {
    grpc::ServerBuilder builder;
    builder.AddListeningPort("127.0.0.1:0", grpc::InsecureServerCredentials(), &port_);
    builder.RegisterService(&grpcService_);
    server_ = builder.BuildAndStart();
    if (!server_ || port_ == 0) throw std::runtime_error("cannot start a loopback server");
  }
  ~LoopbackServer() { server_->Shutdown(); }
  std::string address() const { return "127.0.0.1:" + std::to_string(port_); }

 private:
  static server::ServerConfig config(int maxConcurrentPlans) {
    server::ServerConfig c;
    c.limits.maxConcurrentPlans = maxConcurrentPlans;
    c.workerThreads = maxConcurrentPlans + 16;
    return c;
  }
  server::PlannerService service_;
  server::CallLog log_;
  server::TokenCheck noTokens_;  // no tokens: the benchmark measures the service
  server::GrpcPlannerService grpcService_;
  std::unique_ptr<grpc::Server> server_;
  int port_ = 0;
};

/// The scene's problem ID on `client`, its robots and octree uploaded as needed.
std::string loadScene(cli::PlannerClient& client, const std::string& scene) {
  v1::LoadProblemRequest request;
  *request.mutable_problem() = cli::uploadScene(client, scene);
  return client.loadProblem(request).problem_id();
}

v1::PlanObjectPathRequest planRequest(const std::string& problem, double timeLimit, int threads, std::uint64_t seed) {
  v1::PlanObjectPathRequest request;
  request.set_problem_id(problem);
  request.set_time_limit_s(timeLimit);
  request.set_threads(threads);
  request.set_seed(seed);
  return request;
}

nlohmann::json latencyReport(std::vector<double> latenciesMs) {
  const auto stats = summarize(std::move(latenciesMs));
  return {{"p50_ms", stats.median}, {"p99_ms", stats.p99}, {"mean_ms", stats.mean}, {"max_ms", stats.max}};
}

/// `calls` resolves spread over `threads`, each a one-robot tracking step along the plan.
nlohmann::json resolveRun(cli::PlannerClient& client, const std::vector<v1::ResolveRedundancyRequest>& requests,
                          int threads, int calls) {
  std::vector<std::vector<double>> latencies(static_cast<std::size_t>(threads));
  std::atomic<int> failures{0};
  const auto t0 = Clock::now();
  std::vector<std::thread> workers;
  for (int t = 0; t < threads; ++t) {
    workers.emplace_back([&, t] {
      auto& mine = latencies[static_cast<std::size_t>(t)];
      for (int k = t; k < calls; k += threads) {
        const auto& request = requests[static_cast<std::size_t>(k) % requests.size()];
        const auto start = Clock::now();
        try {
          if (client.resolve(request).results(0).status() != v1::RESOLVE_STATUS_OK) ++failures;
        } catch (const std::exception&) {
          ++failures;
        }
        mine.push_back(ms(Clock::now() - start));
      }
    });
  }
  for (auto& w : workers) w.join();
  const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
  std::vector<double> all;
  for (const auto& l : latencies) all.insert(all.end(), l.begin(), l.end());
  auto report = latencyReport(all);
  report["calls"] = calls;
  report["calls_per_s"] = calls / wall;
  report["failures"] = failures.load();
  return report;
}

/// `server`, or the address of a loopback server started into `loopback` when it is empty.
std::string serverAddress(const std::string& server, int maxConcurrentPlans, std::unique_ptr<LoopbackServer>& loopback) {
  if (!server.empty()) return server;
  loopback = std::make_unique<LoopbackServer>(maxConcurrentPlans);
  return loopback->address();
}

/// One-robot tracking steps along `plan` on `problem`: robot i from waypoint k − 1 to k, robots
/// in turn.
std::vector<v1::ResolveRedundancyRequest> trackingRequests(const v1::PlanObjectPathResponse& plan,
                                                           const std::string& problem) {
  std::vector<v1::ResolveRedundancyRequest> requests;
  for (int k = 1; k < plan.object_path_size(); ++k) {
    for (const auto& t : plan.trajectories()) {
      v1::ResolveRedundancyRequest request;
      request.set_problem_id(problem);
      auto* q = request.add_queries();
      q->set_robot(t.robot());
      *q->mutable_object_pose() = plan.object_path(k).pose();
      *q->mutable_current()->mutable_values() = t.points(k - 1).positions();
      requests.push_back(std::move(request));
    }
  }
  return requests;
}

}  // namespace

nlohmann::json runResolveBenchmark(const ResolveBenchmarkOptions& o) {
  auto local = cli::makeLocal({});
  std::unique_ptr<LoopbackServer> loopback;
  auto remote = cli::connectRemote(serverAddress(o.server, 2, loopback), 0);
  const std::string localProblem = loadScene(*local, o.scenePath);
  const std::string remoteProblem = loadScene(*remote, o.scenePath);
  // One plan gives the calls.
  const auto plan = local->plan(planRequest(localProblem, 60, 1, o.seed), {});
  if (plan.status() != v1::PLAN_STATUS_SOLVED) throw std::runtime_error("the scene's plan failed: " + plan.message());
  const auto localRequests = trackingRequests(plan, localProblem);
  const auto remoteRequests = trackingRequests(plan, remoteProblem);
  // Warm-up: the scene caches are built by the first call.
  local->resolve(localRequests.front());
  remote->resolve(remoteRequests.front());
  nlohmann::json report;
  report["scene"] = o.scenePath;
  report["threads"] = o.threads;
  report["cores"] = std::thread::hardware_concurrency();
  report["waypoints"] = plan.object_path_size();
  report["robots"] = plan.trajectories_size();
  report["server"] = o.server.empty() ? "in this process, on loopback" : o.server;
  report["in_process"] = resolveRun(*local, localRequests, o.threads, o.calls);
  report["grpc"] = resolveRun(*remote, remoteRequests, o.threads, o.calls);
  return report;
}

nlohmann::json runServeBenchmark(const ServeBenchmarkOptions& o) {
  std::unique_ptr<LoopbackServer> loopback;
  const std::string address = serverAddress(o.server, o.clients, loopback);
  auto remote = cli::connectRemote(address, 0);
  const std::string problem = loadScene(*remote, o.scenePath);
  nlohmann::json report;
  report["scene"] = o.scenePath;
  report["clients"] = o.clients;
  report["plans"] = o.plans;
  report["threads_per_plan"] = o.threads;
  report["server"] = o.server.empty() ? "in this process, on loopback" : o.server;
  report["rss_before_mb"] = static_cast<double>(remote->serverInfo().rss_bytes()) / (1 << 20);

  std::vector<double> latencies;
  std::mutex mutex;
  std::atomic<int> next{0}, solved{0}, failures{0};
  double rssAfter20 = 0.0;
  const auto t0 = Clock::now();
  std::vector<std::thread> clients;
  for (int c = 0; c < o.clients; ++c) {
    clients.emplace_back([&] {
      auto client = cli::connectRemote(address, 0);
      for (int k = next++; k < o.plans; k = next++) {
        const auto start = Clock::now();
        try {
          const auto r = client->plan(planRequest(problem, o.timeLimit, o.threads, 1 + static_cast<std::uint64_t>(k)), {});
          r.status() == v1::PLAN_STATUS_SOLVED ? ++solved : ++failures;
        } catch (const std::exception&) {
          ++failures;
        }
        const double took = ms(Clock::now() - start);
        std::lock_guard lock(mutex);
        latencies.push_back(took);
        if (latencies.size() == 20) rssAfter20 = static_cast<double>(client->serverInfo().rss_bytes()) / (1 << 20);
      }
    });
  }
  for (auto& c : clients) c.join();
  const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
  report["plans_per_s"] = o.plans / wall;
  report["solved"] = solved.load();
  report["failures"] = failures.load();
  report["latency"] = latencyReport(latencies);
  if (o.plans >= 20) report["rss_after_20_mb"] = rssAfter20;
  report["rss_after_mb"] = static_cast<double>(remote->serverInfo().rss_bytes()) / (1 << 20);

  // The transport's cost: the same plans one at a time over gRPC and in process, interleaved.
  auto local = cli::makeLocal({});
  const std::string localProblem = loadScene(*local, o.scenePath);
  local->plan(planRequest(localProblem, o.timeLimit, o.threads, 1), {});  // builds its scene
  std::vector<double> overhead, inProcess;
  for (int k = 0; k < 10; ++k) {
    const std::uint64_t seed = 1 + static_cast<std::uint64_t>(k);
    auto start = Clock::now();
    local->plan(planRequest(localProblem, o.timeLimit, o.threads, seed), {});
    const double here = ms(Clock::now() - start);
    start = Clock::now();
    remote->plan(planRequest(problem, o.timeLimit, o.threads, seed), {});
    const double there = ms(Clock::now() - start);
    inProcess.push_back(here);
    overhead.push_back(there - here);
  }
  report["in_process_p50_ms"] = summarize(inProcess).median;
  report["grpc_overhead_p50_ms"] = summarize(overhead).median;
  return report;
}

nlohmann::json runSoakBenchmark(const SoakBenchmarkOptions& o) {
  std::unique_ptr<LoopbackServer> loopback;
  const std::string address = serverAddress(o.server, 4, loopback);
  auto setup = cli::connectRemote(address, 0);
  std::vector<std::string> problems;
  for (const auto& scene : o.scenePaths) problems.push_back(loadScene(*setup, scene));
  // Resolves track a plan of the first scene.
  const auto plan = setup->plan(planRequest(problems.front(), 60, 1, o.seed), {});
  if (plan.status() != v1::PLAN_STATUS_SOLVED) throw std::runtime_error("the first scene's plan failed: " + plan.message());
  const auto resolves = trackingRequests(plan, problems.front());

  enum Kind { kPlan, kDeadline, kCancel, kResolve, kKinds };
  const char* names[kKinds] = {"plan", "plan_1ms_deadline", "plan_cancelled", "resolve"};
  struct Tally {
    std::vector<double> latencies;
    std::map<std::string, std::vector<double>> byOutcome;  // latencies per outcome
    int unexpected = 0;
  };
  std::vector<Tally> tallies(kKinds);
  std::mutex mutex;
  std::vector<std::string> unexpectedSamples;
  std::vector<std::pair<double, double>> rss;  // seconds, MiB
  const auto t0 = Clock::now();
  const auto until = t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(o.seconds));
  const auto seconds = [&] { return std::chrono::duration<double>(Clock::now() - t0).count(); };
  std::atomic<bool> done{false};
  std::thread sampler([&] {
    auto info = cli::connectRemote(address, 10);
    while (!done) {
      rss.emplace_back(seconds(), static_cast<double>(info->serverInfo().rss_bytes()) / (1 << 20));
      for (int i = 0; i < 50 && !done; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
  });
  std::vector<std::thread> clients;
  for (int c = 0; c < o.clients; ++c) {
    clients.emplace_back([&, c] {
      std::mt19937_64 rng(o.seed * 1000 + static_cast<std::uint64_t>(c));
      grpc::ChannelArguments args;
      args.SetMaxReceiveMessageSize(-1);
      const auto stub = v1::Planner::NewStub(grpc::CreateCustomChannel(address, grpc::InsecureChannelCredentials(), args));
      while (Clock::now() < until) {
        const int draw = std::uniform_int_distribution<int>(0, 99)(rng);
        const Kind kind = draw < 25 ? kPlan : draw < 30 ? kDeadline : draw < 35 ? kCancel : kResolve;
        grpc::ClientContext context;
        grpc::Status status;
        std::string outcome;
        double took = 0.0;
        const auto start = Clock::now();
        if (kind == kResolve) {
          v1::ResolveRedundancyResponse response;
          context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(30));
          status = stub->ResolveRedundancy(&context, resolves[rng() % resolves.size()], &response);
          if (status.ok()) outcome = v1::ResolveStatus_Name(response.results(0).status());
        } else {
          const auto& problem = problems[rng() % problems.size()];
          const auto request = planRequest(problem, o.planTimeLimit, 1, 1 + rng() % 100000);
          context.set_deadline(std::chrono::system_clock::now() +
                               (kind == kDeadline ? std::chrono::milliseconds(1) : std::chrono::seconds(120)));
          std::thread cancel;
          if (kind == kCancel) {
            const auto after = std::chrono::milliseconds(std::uniform_int_distribution<int>(20, 300)(rng));
            cancel = std::thread([&context, after] {
              std::this_thread::sleep_for(after);
              context.TryCancel();
            });
          }
          v1::PlanObjectPathResponse response;
          status = stub->PlanObjectPath(&context, request, &response);
          took = ms(Clock::now() - start);  // before waiting for the canceller to wake
          if (cancel.joinable()) cancel.join();
          if (status.ok()) outcome = v1::PlanStatus_Name(response.status());
        }
        if (kind == kResolve) took = ms(Clock::now() - start);
        if (!status.ok()) outcome = server::codeName(status.error_code());
        const auto code = status.error_code();
        const bool expected = status.ok() || code == grpc::StatusCode::RESOURCE_EXHAUSTED ||
                              (kind == kDeadline && code == grpc::StatusCode::DEADLINE_EXCEEDED) ||
                              (kind == kCancel && code == grpc::StatusCode::CANCELLED);
        {
          std::lock_guard lock(mutex);
          auto& tally = tallies[kind];
          tally.latencies.push_back(took);
          tally.byOutcome[outcome].push_back(took);
          if (!expected) {
            ++tally.unexpected;
            if (unexpectedSamples.size() < 10) {
              unexpectedSamples.push_back(std::string(names[kind]) + ": " + outcome + ": " + status.error_message());
            }
          }
        }
        // A refused plan is retried later, as a fleet manager would (admission has no queue).
        if (code == grpc::StatusCode::RESOURCE_EXHAUSTED) {
          std::this_thread::sleep_for(std::chrono::milliseconds(std::uniform_int_distribution<int>(50, 250)(rng)));
        }
      }
    });
  }
  for (auto& c : clients) c.join();
  done = true;
  sampler.join();

  nlohmann::json report;
  report["benchmark"] = "soak";
  report["server"] = o.server.empty() ? "in this process, on loopback" : o.server;
  report["clients"] = o.clients;
  report["seconds"] = seconds();
  report["scenes"] = o.scenePaths;
  int unexpected = 0;
  for (int k = 0; k < kKinds; ++k) {
    auto entry = latencyReport(tallies[static_cast<std::size_t>(k)].latencies);
    entry["calls"] = tallies[static_cast<std::size_t>(k)].latencies.size();
    for (const auto& [outcome, latencies] : tallies[static_cast<std::size_t>(k)].byOutcome) {
      auto split = latencyReport(latencies);
      split["calls"] = latencies.size();
      entry["outcomes"][outcome] = split;
    }
    entry["unexpected"] = tallies[static_cast<std::size_t>(k)].unexpected;
    unexpected += tallies[static_cast<std::size_t>(k)].unexpected;
    report["latency"][names[k]] = entry;
  }
  report["unexpected_errors"] = unexpected;
  report["unexpected_samples"] = unexpectedSamples;
  // RSS: at the end of the warm-up (the first fifth) and its largest value after it.
  double warm = 0.0, peakAfter = 0.0;
  for (const auto& [t, mib] : rss) {
    if (t <= o.seconds / 5) warm = mib;
    else peakAfter = std::max(peakAfter, mib);
  }
  report["rss_samples"] = rss.size();
  report["rss_first_mb"] = rss.empty() ? 0.0 : rss.front().second;
  report["rss_after_warmup_mb"] = warm;
  report["rss_peak_after_warmup_mb"] = peakAfter;
  report["rss_last_mb"] = rss.empty() ? 0.0 : rss.back().second;
  report["rss_growth_after_warmup"] = warm > 0 ? (peakAfter - warm) / warm : 0.0;
  return report;
}

}  // namespace m3plan::bench
