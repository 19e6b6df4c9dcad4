#pragma once
/// \file
/// \brief Bounds of the object's pose t = (x, y, z, roll, pitch, yaw) in the centralized layer.

#include "m3plan/math/pose.hpp"

namespace m3plan::world {

/// \brief Per-coordinate ranges of t_obj^w ([m] for x, y, z; [rad] for roll, pitch, yaw).
struct PoseBounds {
  MinimalPose lower = MinimalPose::Zero();
  MinimalPose upper = MinimalPose::Zero();

  /// \brief True when every coordinate of t is within its range (± tolerance).
  bool contains(const MinimalPose& t, double tolerance = 1e-9) const {
    return ((t - lower).array() >= -tolerance).all() && ((upper - t).array() >= -tolerance).all();
  }
};

}  // namespace m3plan::world
