#pragma once
/// \file
/// \brief Tunables of the collision layer.

#include <cstddef>
#include <string>

namespace m3plan::collision {

/// \brief Parameters of CollisionWorld; defaults are the ones the benchmarks report.
struct CollisionParams {
  /// \brief Occupied voxels whose bottom is below this height are ground obstacles for the base
  /// clearance field [m]. Default 0.8 (above every shipped base, below a carried object raised
  /// over a low obstacle's top only when the obstacle itself is lower).
  double groundObstacleHeight = 0.8;
  /// \brief Budget of the 3-D distance field used to skip exact checks far from obstacles, and of
  /// the 2-D ground field [cells]; when the workspace needs more, cells are made coarser. Default
  /// 40 million (160 MB).
  std::size_t maxDistanceFieldCells = 40'000'000;
  /// \brief Margin around the workspace (sideways and up) covered by the 3-D distance field [m].
  /// Default 0.5.
  double distanceFieldMargin = 0.5;

  /// \brief Skip exact FCL checks far from obstacles using the 3-D field. Default true; false
  /// only to measure what the prefilter saves (answers are identical).
  bool distanceFieldPrefilter = true;

  /// \brief Empty when valid, else a message naming the bad field.
  std::string validate() const;
};

}  // namespace m3plan::collision
