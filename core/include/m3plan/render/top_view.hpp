#pragma once
/// \file
/// \brief Top-view pictures of a problem: obstacles shaded by height, start and goal marked,
/// optionally a planned path.

#include <vector>

#include "m3plan/render/image.hpp"
#include "m3plan/world/problem.hpp"

namespace m3plan::render {

/// \brief What to draw and how large.
struct TopViewOptions {
  /// \brief Pixels per metre. Default 40.
  double pixelsPerMetre = 40.0;
  /// \brief Obstacles whose top is below this height [m] are drawn in the "crossable" colour
  /// (the object may pass over them). Default (−1): the highest allowed object centre minus half
  /// the object's thickness.
  double crossableBelow = -1.0;
};

/// \brief A snapshot of the team to draw: object pose and every robot's configuration.
struct TeamSnapshot {
  Pose object = Pose::Identity();
  std::vector<JointVector> configurations;
};

/// \brief Renders the workspace seen from above: obstacle tops shaded dark (tall) to light
/// (low), crossable ones orange; the start snapshot in blue and the goal object in green; every
/// snapshot of `path` in a lighter tone, the object's centre line in red.
Image renderTopView(const world::Problem& problem, const std::vector<TeamSnapshot>& path = {},
                    const TopViewOptions& options = {});

}  // namespace m3plan::render
