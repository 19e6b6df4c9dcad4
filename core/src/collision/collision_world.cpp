#include "m3plan/collision/collision_world.hpp"

#include <octomap/OcTree.h>

#include <cmath>

#include "fcl_geometry.hpp"

namespace m3plan::collision {

std::string CollisionParams::validate() const {
  if (!(groundObstacleHeight > 0.0) || !std::isfinite(groundObstacleHeight)) {
    return "collision.ground_obstacle_height must be > 0";
  }
  if (maxDistanceFieldCells < 1000) return "collision.max_distance_field_cells must be ≥ 1000";
  if (!(distanceFieldMargin >= 0.0) || !std::isfinite(distanceFieldMargin)) {
    return "collision.distance_field_margin must be ≥ 0";
  }
  return {};
}

namespace {

/// Grid over `box` with cells of size `cell` aligned to multiples of `cell` (so octree voxels
/// map onto cells exactly when cell = resolution).
struct GridFrame {
  Eigen::Vector3d origin;
  Eigen::Vector3i dims;
  double cell;
};

GridFrame alignedGrid(const Eigen::AlignedBox3d& box, double cell, bool flat) {
  GridFrame g;
  g.cell = cell;
  const Eigen::Vector3d lo = (box.min() / cell).array().floor() * cell;
  const Eigen::Vector3d hi = (box.max() / cell).array().ceil() * cell;
  g.origin = lo;
  g.dims = ((hi - lo) / cell).array().round().cast<int>().max(1);
  if (flat) g.dims.z() = 1;
  return g;
}

/// Marks every grid cell that overlaps an occupied leaf (a pruned leaf may span many cells) and,
/// when zLimit is set, only leaves whose bottom is below it.
std::vector<std::uint8_t> rasterize(const octomap::OcTree& tree, const GridFrame& g, bool flat, double zLimit) {
  std::vector<std::uint8_t> occupied(static_cast<std::size_t>(g.dims.x()) * g.dims.y() * g.dims.z(), 0);
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    if (!tree.isNodeOccupied(*it)) continue;
    const double half = 0.5 * it.getSize();
    const Eigen::Vector3d c(it.getX(), it.getY(), it.getZ());
    if (flat && c.z() - half >= zLimit) continue;
    Eigen::Vector3i lo = ((c.array() - half - g.origin.array()) / g.cell + 1e-9).floor().cast<int>();
    Eigen::Vector3i hi = ((c.array() + half - g.origin.array()) / g.cell - 1e-9).floor().cast<int>();
    if (flat) lo.z() = hi.z() = 0;
    lo = lo.cwiseMax(0);
    hi = hi.cwiseMin(g.dims - Eigen::Vector3i::Ones());
    for (int k = lo.z(); k <= hi.z(); ++k)
      for (int j = lo.y(); j <= hi.y(); ++j)
        for (int i = lo.x(); i <= hi.x(); ++i)
          occupied[(static_cast<std::size_t>(k) * g.dims.y() + j) * g.dims.x() + i] = 1;
  }
  return occupied;
}

}  // namespace

CollisionWorld::CollisionWorld(std::shared_ptr<const world::Environment> environment, const CollisionParams& params)
    : environment_(std::move(environment)), params_(params), octree_(std::make_unique<FclOctree>()) {
  if (const auto error = params_.validate(); !error.empty()) throw std::invalid_argument(error);
  const auto& tree = *environment_->octree();
  octree_->tree = std::make_shared<fcl::OcTree<double>>(environment_->octree());

  // 3-D field over the workspace plus a margin; coarser than the octree only if over budget.
  Eigen::AlignedBox3d box = environment_->workspace();
  // Nothing is below the workspace floor, so the margin extends sideways and up only.
  box.min().head<2>().array() -= params_.distanceFieldMargin;
  box.max().array() += params_.distanceFieldMargin;
  double cell = environment_->resolution();
  const Eigen::Vector3d extent = box.sizes();
  while (extent.prod() / (cell * cell * cell) > static_cast<double>(params_.maxDistanceFieldCells)) cell *= 2.0;
  const GridFrame g3 = alignedGrid(box, cell, false);
  obstacleField_ = DistanceGrid(g3.origin, g3.cell, g3.dims, rasterize(tree, g3, false, 0.0));
  obstacleCellsAreVoxels_ = cell == environment_->resolution();  // octree voxels sit on multiples of it too

  // 2-D field of ground obstacles over the workspace itself: its edge counts as an obstacle.
  // Same cell budget (a small octree file can span a huge area at a fine resolution).
  const Eigen::Vector2d area = environment_->workspace().sizes().head<2>();
  double groundCell = environment_->resolution();
  while (area.prod() / (groundCell * groundCell) > static_cast<double>(params_.maxDistanceFieldCells)) groundCell *= 2.0;
  const GridFrame g2 = alignedGrid(environment_->workspace(), groundCell, true);
  groundField_ = DistanceGrid(g2.origin, g2.cell, g2.dims, rasterize(tree, g2, true, params_.groundObstacleHeight));
}

CollisionWorld::~CollisionWorld() = default;

}  // namespace m3plan::collision
