#pragma once
/// \file
/// \brief Top-view pictures of a problem: obstacles shaded by height, start and goal marked,
/// optionally a planned path; with labels, a legend and a scale bar. PNG or SVG (Cairo).

#include <filesystem>
#include <string>
#include <vector>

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
  /// \brief A line under the title (e.g. the plan's status and length); empty for none.
  std::string subtitle;
};

/// \brief A snapshot of the team to draw: object pose and every robot's configuration.
struct TeamSnapshot {
  Pose object = Pose::Identity();
  std::vector<JointVector> configurations;
};

/// \brief Draws the workspace seen from above to `file` (.svg: SVG, else PNG): obstacle tops
/// shaded dark (tall) to light (low), crossable ones orange, overhangs violet; the start team in
/// blue with the robots' names, the goal object in green; every snapshot of `path` faintly and
/// the object's centre line in red. Throws std::runtime_error when the file cannot be written.
void drawTopView(const world::Problem& problem, const std::vector<TeamSnapshot>& path, const std::filesystem::path& file,
                 const TopViewOptions& options = {});

}  // namespace m3plan::render
