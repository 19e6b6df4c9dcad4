#pragma once
/// \file
/// \brief Euclidean distance grids (2-D and 3-D) built once per environment.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace m3plan::collision {

/// \brief Exact Euclidean distance transform of a boolean grid (Felzenszwalb & Huttenlocher,
/// "Distance transforms of sampled functions", 2012): for every cell, the distance [m] from its
/// centre to the centre of the nearest occupied cell (0 on occupied cells).
class DistanceGrid {
 public:
  /// \brief An empty grid (every query says 0: "unknown, check exactly").
  DistanceGrid() = default;
  /// \brief `occupied` is row-major with x fastest; dims has 2 or 3 entries (z = 1 for 2-D).
  DistanceGrid(Eigen::Vector3d origin, double cellSize, Eigen::Vector3i dims, const std::vector<std::uint8_t>& occupied);

  /// \brief Distance at the cell containing p, capped by p's distance to the grid's boundary
  /// (obstacles outside the grid are unknown to it); 0 outside the grid.
  double nearest(const Eigen::Vector3d& p) const;
  /// \brief nearest(p), and whether p lies inside an occupied cell, at least 1e-6 of a cell from
  /// its faces (so that whatever contains p shares a neighbourhood of p with that cell); false
  /// outside the grid.
  double nearest(const Eigen::Vector3d& p, bool& insideOccupied) const;
  /// \brief Bilinear interpolation in x, y of the z = 0 layer, capped like nearest(); for 2-D grids.
  double bilinear2d(double x, double y) const;

  /// \brief Edge length of a cell [m].
  double cellSize() const { return cell_; }
  /// \brief Corner of the grid [m].
  const Eigen::Vector3d& origin() const { return origin_; }
  /// \brief Cells per axis.
  const Eigen::Vector3i& dims() const { return dims_; }
  /// \brief Raw distance of cell (i, j, k) [m].
  double at(int i, int j, int k) const {
    return static_cast<double>(distance_[static_cast<std::size_t>((static_cast<long>(k) * dims_.y() + j) * dims_.x() + i)]);
  }

 private:
  double boundaryDistance(const Eigen::Vector3d& p) const;

  Eigen::Vector3d origin_ = Eigen::Vector3d::Zero();
  double cell_ = 1.0;
  Eigen::Vector3i dims_ = Eigen::Vector3i::Zero();
  std::vector<float> distance_;
};

}  // namespace m3plan::collision
