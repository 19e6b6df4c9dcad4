#pragma once
/// \file
/// \brief ServerConfig: everything `m3plan-server --config FILE` reads (configs/server.yaml,
/// documented in docs/server.md), with its defaults and units, validated in one place.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace m3plan::server {

/// \brief What one request, or the server as a whole, may use.
struct ServerLimits {
  /// \brief Largest time_limit_s a plan may ask for [s]. Default 120.
  double maxPlanningTime = 120.0;
  /// \brief Plans running at once; one more is refused with RESOURCE_EXHAUSTED. Default 2.
  int maxConcurrentPlans = 2;
  /// \brief Resolve calls running at once (unary and stream messages). Default 64.
  int maxConcurrentResolves = 64;
  /// \brief ResolveRedundancyStream calls open at once: each holds a serving thread for its
  /// whole life. Default 8.
  int maxResolveStreams = 8;
  /// \brief Largest message received or sent [bytes]. Default 64 MiB.
  std::int64_t maxMessageBytes = 64ll << 20;
  /// \brief Largest team of a problem. Default 8.
  int maxRobots = 8;
  /// \brief Largest number of waypoints a plan may return. Default 200 000.
  std::int64_t maxWaypoints = 200'000;
  /// \brief Largest octree accepted by LoadEnvironment [bytes]. Default 256 MiB.
  std::int64_t maxOctreeBytes = 256ll << 20;
  /// \brief Largest number of octree nodes LoadEnvironment accepts, read from the file's header
  /// before anything is built (a small file can declare a huge tree). Default 50 million.
  std::int64_t maxOctreeNodes = 50'000'000;
  /// \brief Racing planner threads one plan may use; 0 = the number of cores. Default 0.
  int maxThreadsPerPlan = 0;
  /// \brief Robots + environments + problems that may be loaded at once. Default 512.
  int maxLoadedModels = 512;
  /// \brief Planning scenes (problem + metric) kept for plans and resolves. Default 16.
  int sceneCacheSize = 16;
};

/// \brief Transport security: TLS when `certificate` is set (PEM files; relative paths are
/// relative to the config file), mutual TLS when `clientCa` is also set.
struct TlsConfig {
  /// \brief Server certificate chain (PEM). Empty: plaintext.
  std::filesystem::path certificate;
  /// \brief Its private key (PEM).
  std::filesystem::path privateKey;
  /// \brief CA whose certificates clients must present. Empty: no client certificates.
  std::filesystem::path clientCa;
};

/// \brief Bearer tokens: when any is configured, every Planner call needs the metadata
/// `authorization: Bearer <token>` with one of them (the health service stays open for probes).
struct AuthConfig {
  /// \brief A file of tokens, one per line ('#' starts a comment). Empty: none.
  std::filesystem::path tokensFile;
  /// \brief An environment variable holding comma-separated tokens. Empty: none.
  std::string tokensEnv;
};

/// \brief The server's configuration.
struct ServerConfig {
  /// \brief gRPC listen address. Default "127.0.0.1:50051" (loopback only).
  std::string listen = "127.0.0.1:50051";
  /// \brief Robot descriptions to load at start-up.
  std::vector<std::filesystem::path> preloadRobots;
  /// \brief Problem files to load at start-up (with their robots and environments).
  std::vector<std::filesystem::path> preloadProblems;
  /// \brief Plugin directories searched after the built-ins (then M3PLAN_PLUGIN_PATH).
  std::vector<std::filesystem::path> pluginDirectories;
  /// \brief Threads serving gRPC calls (plans included). Default 16.
  int workerThreads = 16;
  /// \brief Racing planner threads of a plan that asks for 0. Default 0 = the number of cores.
  int defaultPlanThreads = 0;
  /// \brief On SIGTERM/SIGINT, how long in-flight calls may finish before they are cancelled [s].
  /// Default 10.
  double drainGraceSeconds = 10.0;
  /// \brief Log level: trace, debug, info, warn, error, off. Default "info".
  std::string logLevel = "info";
  /// \brief Log format: "text" or "json" (one JSON object per line). Default "text".
  std::string logFormat = "text";
  ServerLimits limits;
  TlsConfig tls;
  AuthConfig auth;

  /// \brief Empty when valid, else a message naming the bad key.
  std::string validate() const;
};

/// \brief Reads a server config file; relative paths are relative to its folder. Throws
/// std::runtime_error naming the file and the key.
ServerConfig loadServerConfig(const std::filesystem::path& path);

}  // namespace m3plan::server
