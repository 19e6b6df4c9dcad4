#pragma once
/// \file
/// \brief Bounds of the object's pose t = (x, y, z, roll, pitch, yaw) in the centralized layer.

#include <cstdio>
#include <string>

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
  /// \brief Which coordinate of t is out of its range, e.g. "z = 0.150 m, not in [0.500, 1.300]";
  /// empty exactly when contains(t, tolerance) (the same comparisons, so the two never disagree
  /// on a coordinate at its bound).
  std::string outside(const MinimalPose& t, double tolerance = 1e-9) const {
    static constexpr const char* kNames[6] = {"x", "y", "z", "roll", "pitch", "yaw"};
    for (int k = 0; k < 6; ++k) {
      if (t[k] - lower[k] >= -tolerance && upper[k] - t[k] >= -tolerance) continue;  // as contains() tests
      char text[120];
      std::snprintf(text, sizeof text, "%s = %.3f %s, not in [%.3f, %.3f]", kNames[k], t[k], k < 3 ? "m" : "rad", lower[k], upper[k]);
      return text;
    }
    return {};
  }
};

}  // namespace m3plan::world
