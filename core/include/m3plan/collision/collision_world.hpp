#pragma once
/// \file
/// \brief CollisionWorld: the environment prepared for collision queries, built once and shared.

#include <memory>

#include "m3plan/collision/collision_params.hpp"
#include "m3plan/collision/distance_grid.hpp"
#include "m3plan/world/environment.hpp"

namespace m3plan::collision {

/// \brief Opaque holder of the FCL octree geometry (keeps FCL out of this header).
struct FclOctree;

/// \brief An Environment with what queries need precomputed: the FCL octree, a 3-D distance
/// field of occupied voxels (to skip exact checks far from obstacles) and a 2-D distance field of
/// ground obstacles (for base clearance). Immutable and safe to share across threads.
class CollisionWorld {
 public:
  /// \brief Builds the fields (linear time in the grid size; ~0.5 s for 25 m × 15 m × 3 m at 5 cm).
  explicit CollisionWorld(std::shared_ptr<const world::Environment> environment, const CollisionParams& params = {});
  ~CollisionWorld();
  CollisionWorld(const CollisionWorld&) = delete;
  CollisionWorld& operator=(const CollisionWorld&) = delete;

  /// \brief The environment this world was built from.
  const world::Environment& environment() const { return *environment_; }
  /// \brief Shared pointer to it.
  const std::shared_ptr<const world::Environment>& environmentPtr() const { return environment_; }
  /// \brief Distance from a point to the nearest occupied voxel centre [m] (conservative use: see
  /// SceneCollisionChecker).
  const DistanceGrid& obstacleField() const { return obstacleField_; }
  /// \brief True when the 3-D field's cells are the octree's voxels (its cell is the octree's
  /// resolution, not coarser for the cell budget): then an occupied cell is an occupied voxel.
  bool obstacleCellsAreVoxels() const { return obstacleCellsAreVoxels_; }
  /// \brief Distance in the ground plane to the nearest ground obstacle or the workspace edge [m].
  const DistanceGrid& groundField() const { return groundField_; }
  /// \brief The FCL octree (for the collision layer's own sources).
  const FclOctree& fclOctree() const { return *octree_; }
  /// \brief Parameters it was built with.
  const CollisionParams& params() const { return params_; }

 private:
  std::shared_ptr<const world::Environment> environment_;
  CollisionParams params_;
  std::unique_ptr<FclOctree> octree_;
  DistanceGrid obstacleField_;
  bool obstacleCellsAreVoxels_ = false;
  DistanceGrid groundField_;
};

}  // namespace m3plan::collision
