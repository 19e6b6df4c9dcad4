#include "box_in_grid.hpp"

#include <algorithm>
#include <cmath>

namespace m3plan::collision {
namespace {

/// The box: centre, axes (columns), their absolute values (a hair more, so that nearly parallel
/// edges cannot separate by rounding), half extents.
struct OrientedBox {
  Eigen::Vector3d centre;
  Eigen::Matrix3d axes, absAxes;
  Eigen::Vector3d half;
};

/// Separating-axis test of an axis-aligned cube (centre, half size e) and the box: true when no
/// axis separates them, i.e. they meet or touch (Ericson, Real-Time Collision Detection, §4.4.1,
/// the cube as the first box with the identity as axes).
bool cubeMeetsBox(const Eigen::Vector3d& centre, double e, const OrientedBox& b) {
  const Eigen::Vector3d t = b.centre - centre;
  const Eigen::Matrix3d& r = b.axes;
  const Eigen::Matrix3d& a = b.absAxes;
  const Eigen::Vector3d& h = b.half;
  for (int i = 0; i < 3; ++i) {  // the cube's axes
    if (std::abs(t[i]) > e + a.row(i).dot(h)) return false;
  }
  for (int j = 0; j < 3; ++j) {  // the box's
    if (std::abs(t.dot(r.col(j))) > e * a.col(j).sum() + h[j]) return false;
  }
  for (int i = 0; i < 3; ++i) {  // their cross products
    const int i1 = (i + 1) % 3, i2 = (i + 2) % 3;
    for (int j = 0; j < 3; ++j) {
      const int j1 = (j + 1) % 3, j2 = (j + 2) % 3;
      const double ra = e * (a(i2, j) + a(i1, j));
      const double rb = h[j1] * a(i, j2) + h[j2] * a(i, j1);
      if (std::abs(t[i2] * r(i1, j) - t[i1] * r(i2, j)) > ra + rb) return false;
    }
  }
  return true;
}

class BlockSearch {
 public:
  BlockSearch(const DistanceGrid& grid, const OrientedBox& box) : grid_(grid), box_(box) {}

  /// Whether an occupied cell of the block of size³ cells at (x, y, z) meets the box.
  bool meets(int x, int y, int z, int size) const {
    const Eigen::Vector3i& dims = grid_.dims();
    if (x >= dims.x() || y >= dims.y() || z >= dims.z()) return false;  // beyond the grid: no cells
    const double cell = grid_.cellSize();
    const double halfSize = 0.5 * size * cell;
    const Eigen::Vector3d centre = grid_.origin() + cell * Eigen::Vector3d(x, y, z) + Eigen::Vector3d::Constant(halfSize);
    // Emptiness first (one read), then the separating axes. A cell: occupied or not. A block: the
    // field at a cell by its centre, q — no occupied cell centre is nearer q than that value, and
    // every cell of the block has its centre within √3·halfSize of the block's — farther than
    // |q − centre| + √3·halfSize, the block is empty.
    if (size == 1) return grid_.at(x, y, z) == 0.0 && cubeMeetsBox(centre, halfSize, box_);
    const int h = size / 2;
    const int px = std::min(x + h, dims.x() - 1), py = std::min(y + h, dims.y() - 1), pz = std::min(z + h, dims.z() - 1);
    const Eigen::Vector3d q = grid_.origin() + cell * (Eigen::Vector3d(px, py, pz).array() + 0.5).matrix();
    if (grid_.at(px, py, pz) > (q - centre).norm() + std::sqrt(3.0) * halfSize + 1e-6) return false;
    if (!cubeMeetsBox(centre, halfSize, box_)) return false;
    for (int child = 0; child < 8; ++child) {
      if (meets(x + (child & 1) * h, y + ((child >> 1) & 1) * h, z + ((child >> 2) & 1) * h, h)) return true;
    }
    return false;
  }

 private:
  const DistanceGrid& grid_;
  const OrientedBox& box_;
};

}  // namespace

std::optional<bool> boxMeetsOccupiedCells(const DistanceGrid& grid, const Pose& pose, const Eigen::Vector3d& half) {
  const Eigen::Vector3i& dims = grid.dims();
  if ((dims.array() <= 0).any() || dims.z() == 1) return std::nullopt;  // empty, or a 2-D grid
  OrientedBox box{pose.translation(), pose.linear(), (pose.linear().cwiseAbs().array() + 1e-12).matrix(), half};
  // The cells the box's axis-aligned bounds cover, all inside the grid, else FCL decides.
  const Eigen::Vector3d extent = pose.linear().cwiseAbs() * half;
  const double cell = grid.cellSize();
  const Eigen::Vector3d lowCell = ((box.centre - extent - grid.origin()) / cell).array().floor();
  const Eigen::Vector3d highCell = ((box.centre + extent - grid.origin()) / cell).array().floor();
  if (!lowCell.allFinite() || !highCell.allFinite() || (lowCell.array() < 0.0).any() ||
      (highCell.array() >= dims.cast<double>().array()).any()) {
    return std::nullopt;
  }
  const Eigen::Vector3i low = lowCell.cast<int>(), high = highCell.cast<int>();
  // Blocks of a power of two cells, at least half the widest span: at most 3 per axis.
  const int span = (high - low).maxCoeff() + 1;
  int size = 1;
  while (2 * size < span) size *= 2;
  const BlockSearch search(grid, box);
  for (int z = (low.z() / size) * size; z <= high.z(); z += size) {
    for (int y = (low.y() / size) * size; y <= high.y(); y += size) {
      for (int x = (low.x() / size) * size; x <= high.x(); x += size) {
        if (search.meets(x, y, z, size)) return true;
      }
    }
  }
  return false;
}

}  // namespace m3plan::collision
