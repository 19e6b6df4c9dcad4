#pragma once
// Exact test of a box against the occupied cells of a distance grid whose cells are the octree's
// voxels (CollisionWorld::obstacleCellsAreVoxels): what FCL's box-in-octree test answers, without
// its descent from the octree's root (~10 µs a call for scene (f)'s 2.4 m panel near its walls).
// Internal to core/collision.

#include <optional>

#include "m3plan/collision/distance_grid.hpp"
#include "m3plan/math/pose.hpp"

namespace m3plan::collision {

/// Whether the box (centre and axes `pose`, half extents `half`) meets an occupied cell of
/// `grid` (touching counts): blocks of cells are descended from a few around the box, a block
/// skipped when the separating-axis test parts it from the box or when the distance field proves
/// it empty. Empty when the box reaches outside the grid (the caller asks FCL).
std::optional<bool> boxMeetsOccupiedCells(const DistanceGrid& grid, const Pose& pose, const Eigen::Vector3d& half);

}  // namespace m3plan::collision
