#pragma once
// How finely an object edge is cut: shared by the planner's edge checks, the dense path and the
// corridor guide. Internal to core/planning.

#include <algorithm>
#include <cmath>

#include "m3plan/math/pose.hpp"

namespace m3plan::planning::detail {

/// Steps along an edge so that no base moves more than `resolution` per step: the object's
/// translation, or its rotation times the team's radius, whichever is larger.
inline int edgeSteps(const Pose& a, const Pose& b, double radius, double resolution) {
  const double translation = (b.translation() - a.translation()).norm();
  const double rotation = rotationLog(b.linear() * a.linear().transpose()).norm();
  return std::max(1, static_cast<int>(std::ceil(std::max(translation, radius * rotation) / resolution)));
}

}  // namespace m3plan::planning::detail
