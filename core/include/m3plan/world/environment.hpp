#pragma once
/// \file
/// \brief Environment: the static world as an OctoMap octree plus the region robots work in.

#include <Eigen/Geometry>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "m3plan/world/obstacle_primitive.hpp"

namespace octomap {
class OcTree;
}

namespace m3plan::world {

/// \brief Limits on what an environment file may contain (protects a server from hostile or
/// broken input). Defaults fit any realistic building-scale map.
struct EnvironmentLimits {
  /// \brief Largest octree file accepted [bytes]. Default 512 MiB.
  std::uintmax_t maxFileBytes = 512ull << 20;
  /// \brief Largest number of octree nodes accepted. Default 50 million.
  std::uint64_t maxNodes = 50'000'000;
  /// \brief Accepted resolution range [m]. Defaults 0.005 and 5.
  double minResolution = 0.005;
  /// \brief See minResolution.
  double maxResolution = 5.0;
};

/// \brief An immutable environment, shared read-only by every request that uses it.
class Environment {
 public:
  /// \brief Wraps an octree. `workspace` bounds the region robots and object may occupy; when
  /// empty it is the octree's metric bounding box, extended down to z = 0.
  Environment(std::shared_ptr<const octomap::OcTree> octree, Eigen::AlignedBox3d workspace, std::string source);

  /// \brief The occupancy octree (occupied = obstacle; free and unknown = free space).
  const std::shared_ptr<const octomap::OcTree>& octree() const { return octree_; }
  /// \brief Octree resolution [m].
  double resolution() const { return resolution_; }
  /// \brief Region the team may occupy.
  const Eigen::AlignedBox3d& workspace() const { return workspace_; }
  /// \brief Where the environment came from (file path or "primitives of <file>").
  const std::string& source() const { return source_; }
  /// \brief Number of occupied leaf voxels (at any depth).
  std::size_t occupiedLeafCount() const { return occupiedLeaves_; }
  /// \brief True when the voxel containing p is occupied.
  bool isOccupied(const Eigen::Vector3d& p) const;

 private:
  std::shared_ptr<const octomap::OcTree> octree_;
  double resolution_;
  Eigen::AlignedBox3d workspace_;
  std::string source_;
  std::size_t occupiedLeaves_ = 0;
};

/// \brief Reads an OctoMap `.bt` (binary) or `.ot` (full) file. The file's structure is checked
/// before OctoMap parses it, so a corrupt, truncated, empty or oversized file is refused with a
/// WorldError naming the problem instead of crashing or allocating without bound.
std::shared_ptr<const Environment> loadEnvironmentFile(const std::filesystem::path& path,
                                                       const Eigen::AlignedBox3d& workspace = {},
                                                       const EnvironmentLimits& limits = {});

/// \brief Reads the content of an OctoMap `.bt` or `.ot` file held in memory (e.g. received by
/// a server), with the same checks as loadEnvironmentFile. `name` labels it in messages.
std::shared_ptr<const Environment> loadEnvironmentBytes(const std::string& content, const std::string& name,
                                                        const Eigen::AlignedBox3d& workspace = {},
                                                        const EnvironmentLimits& limits = {});

/// \brief Largest number of voxels buildEnvironment visits (the obstacles' clipped boxes).
constexpr double kMaxRasterVoxels = 50'000'000;
/// \brief How far beyond a non-empty workspace obstacles are kept [m] (farther than any arm
/// reaches from a base inside it).
constexpr double kObstacleClipMargin = 3.0;

/// \brief Rasterises primitives into an octree at `resolution` [m]: every voxel whose centre lies
/// inside an obstacle is occupied. Obstacles are clipped to the workspace grown by
/// kObstacleClipMargin (when it is not empty); more than kMaxRasterVoxels to visit is a WorldError.
std::shared_ptr<const Environment> buildEnvironment(const std::vector<ObstaclePrimitive>& obstacles,
                                                    double resolution, const Eigen::AlignedBox3d& workspace,
                                                    const std::string& source);

/// \brief Writes the octree as an OctoMap `.bt` file. Throws WorldError when it cannot.
void writeBinaryOctree(const Environment& environment, const std::filesystem::path& path);

}  // namespace m3plan::world
