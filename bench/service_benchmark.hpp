#pragma once
/// \file
/// \brief Benchmarks of the planning service: ResolveRedundancy in process and over gRPC
/// (`resolve`), and PlanObjectPath under concurrent clients with the server's memory (`serve`).

#include <nlohmann/json.hpp>
#include <string>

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

}  // namespace m3plan::bench
