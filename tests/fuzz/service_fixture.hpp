#pragma once
/// \file
/// \brief The planning service the request fuzzers call: the server's own PlannerService with the
/// built-in plugins, shipped scene (a), its robots and a small octree world ("room") loaded, and
/// limits that keep one input from taking the fuzzer's memory or time (the limits' checks are
/// fuzzed, not their values). The seed generator builds its requests against the same service.

#include <google/protobuf/stubs/logging.h>
#include <memory>

#include "fuzz_input.hpp"
#include "fuzz_worlds.hpp"
#include "m3plan/plugin_host/plugin_registry.hpp"
#include "message_conversion.hpp"
#include "planner_service.hpp"
#include "service_error.hpp"

namespace m3plan::fuzz {

/// \brief The room's workspace [m]: scene (a)'s team fits at its start.
inline Eigen::AlignedBox3d roomWorkspace() { return {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(8, 15, 3)}; }

/// \brief A `.bt` file: one pillar in the room at 0.1 m.
inline std::string roomOctree() {
  return binaryOctree(*world::buildEnvironment({cylinder(5.0, 7.5, 0.5, 2.0)}, 0.1, roomWorkspace(), "room"));
}

inline v1::EnvironmentSource roomSource() {
  v1::EnvironmentSource source;
  source.set_octree(roomOctree());
  server::writeBox(roomWorkspace(), source.mutable_workspace());
  source.set_name("room");
  return source;
}

inline server::PlannerService& fuzzedService() {
  static const std::unique_ptr<server::PlannerService> service = [] {
    // Parsing fuzzed bytes makes protobuf log every invalid UTF-8 string: noise, not findings.
    google::protobuf::SetLogHandler(nullptr);
    server::ServerConfig config;
    const auto root = sourceDirectory();
    config.preloadRobots = {root / "configs/robots/ur5_omni.yaml", root / "configs/robots/iiwa14_omni.yaml"};
    config.preloadProblems = {root / "configs/scenes/a.yaml"};
    config.limits.maxPlanningTime = 60.0;  // plans are cancelled as they start
    config.limits.maxThreadsPerPlan = 1;
    config.limits.maxLoadedModels = 32;
    config.limits.sceneCacheSize = 4;
    config.limits.maxOctreeNodes = 2'000'000;
    config.limits.maxOctreeBytes = 16 << 20;
    auto made = std::make_unique<server::PlannerService>(
        config, plugin_host::PluginRegistry::load(plugin_host::pluginSearchPath({})));
    made->preload();
    v1::LoadEnvironmentRequest room;
    *room.mutable_source() = roomSource();
    made->loadEnvironment(room);
    return made;
  }();
  return *service;
}

/// \brief A ServiceError is the service's documented answer unless it is INTERNAL: that is
/// what the gRPC adapter makes of an exception nobody expected.
inline void checkServiceError(const server::ServiceError& error) {
  if (error.code() == server::ErrorCode::Internal) contractBroken(std::string("INTERNAL: ") + error.what());
}

}  // namespace m3plan::fuzz
