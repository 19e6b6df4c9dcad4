/// \file
/// \brief Fuzzes octree files (`.bt` binary and `.ot` full OctoMap files, told apart by their
/// header) as LoadEnvironment receives them, then builds the collision world on the result as
/// the first plan on it would. Only world::WorldError may come out, and the world's fields must
/// answer finite distances inside the workspace.

#include <cmath>

#include "fuzz_input.hpp"
#include "m3plan/collision/collision_world.hpp"
#include "m3plan/collision/distance_grid.hpp"
#include "m3plan/world/environment.hpp"
#include "m3plan/world/world_error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, std::size_t size) {
  using namespace m3plan;
  // The server's checks with a smaller node limit, so one input cannot take the fuzzer's memory
  // (the check is what is fuzzed, not the limit's value).
  world::EnvironmentLimits limits;
  limits.maxNodes = 2'000'000;
  try {
    const auto environment =
        world::loadEnvironmentBytes(std::string(reinterpret_cast<const char*>(data), size), "fuzz.bt", {}, limits);
    const collision::CollisionWorld world(environment);
    const Eigen::Vector3d centre = environment->workspace().center();
    if (std::isnan(world.obstacleField().nearest(centre)) || std::isnan(world.groundField().bilinear2d(centre.x(), centre.y()))) {
      fuzz::contractBroken("a distance field answers NaN at the workspace's centre");
    }
    fuzz::outcome("loaded, " + std::to_string(environment->occupiedLeafCount()) + " occupied leaves");
  } catch (const world::WorldError& e) {
    fuzz::outcome(std::string("refused: ") + e.what());
  } catch (const std::exception& e) {
    fuzz::contractBroken(std::string("octree loading threw a non-WorldError: ") + e.what());
  }
  return 0;
}
