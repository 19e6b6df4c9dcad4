#pragma once
/// \file
/// \brief Benchmarks of the planning service: ResolveRedundancy in process and over gRPC
/// (`resolve`), and PlanObjectPath under concurrent clients with the server's memory (`serve`).

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace m3plan::bench {

/// \brief `m3plan-bench resolve`.
struct ResolveBenchmarkOptions {
  std::string scenePath;  ///< problem file: planned once, then resolved along its path
  std::string server;     ///< a running server; empty = one started in this process on loopback
  int threads = 4;
  int calls = 5000;       ///< per mode, over all threads
  std::uint64_t seed = 1;
};

/// \brief `in_process` and `grpc`: p50_ms, p99_ms, calls_per_s of one-robot resolves at
/// consecutive waypoints of a plan of the scene (each call a real tracking step).
nlohmann::json runResolveBenchmark(const ResolveBenchmarkOptions& options);

/// \brief `m3plan-bench serve`.
struct ServeBenchmarkOptions {
  std::string scenePath;
  std::string server;  ///< empty = a server started in this process on loopback
  int clients = 4;
  int plans = 40;      ///< over all clients
  double timeLimit = 30.0;
  int threads = 1;     ///< racing planner threads per plan
};

/// \brief Plans/s and p50/p99 latency of PlanObjectPath over gRPC under `clients` concurrent
/// callers, the server's RSS before, after 20 plans and at the end, and the transport's overhead:
/// the same plans (same seeds, one at a time) over gRPC and in process, median difference.
nlohmann::json runServeBenchmark(const ServeBenchmarkOptions& options);

/// \brief What `m3plan-bench soak` runs: clients mixing plans and resolves against one server.
struct SoakBenchmarkOptions {
  std::vector<std::string> scenePaths;  ///< planned at random (configs/scenes/a–f)
  std::string server;  ///< empty = a server started in this process on loopback
  int clients = 16;
  double seconds = 600.0;  ///< how long the clients run
  double planTimeLimit = 10.0;
  std::uint64_t seed = 1;
};

/// \brief Each client loops: 25 % plans (a random scene and seed, one thread), 5 % plans with a
/// 1 ms deadline, 5 % plans cancelled after 20–300 ms, 65 % resolves along a plan of the first
/// scene. Outcomes the API promises (any PlanStatus, DEADLINE_EXCEEDED for 1 ms, CANCELLED for a
/// cancel, RESOURCE_EXHAUSTED at the plan limit) are expected; anything else is an unexpected
/// error. Reports counts and p50/p99 latencies per kind and per outcome, and the server's RSS
/// over time (growth after the first fifth, the warm-up).
nlohmann::json runSoakBenchmark(const SoakBenchmarkOptions& options);

}  // namespace m3plan::bench
