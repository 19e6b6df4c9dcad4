#pragma once
// Partial shortcuts of an object path (OMPL ≥ 1.6 has them as partialShortcutPath; Debian 12's
// OMPL 1.5 does not): between two vertices only the rotation — or only the translation — is
// replaced by its straight interpolation, the other part kept. A full shortcut fails wherever the
// straight translation meets an obstacle; straightening the rotation alone along the same ground
// track mostly does not, and it is what removes the swings of a sampled path (the object turning
// back and forth, or a whole turn round). A changed stretch is checked as one motion: the robots
// must follow it. Also a sweep that removes the detours random vertex reduction left. Internal to
// core/planning.

#include <cstdint>
#include <functional>
#include <vector>

#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>

namespace m3plan::planning::detail {

/// \brief Parameters of shortcutPartially.
struct PartialShortcutParams {
  /// Attempts per vertex of the path. Default 1.
  double attemptsPerVertex = 1.0;
  /// Consecutive attempts without a gain that end the pass. Default 30.
  int maxFutileAttempts = 30;
};

/// \brief Adds vertices on the edges of `path` so that none is longer than `maxSegment`
/// (state-space distance), which lets partial shortcuts change the rotation along the track.
void subdividePath(ompl::geometric::PathGeometric& path, const ompl::base::SpaceInformation& si, double maxSegment);

/// \brief Whether the robots can follow a stretch of consecutive states as one motion.
using StretchCheck = std::function<bool(const std::vector<const ompl::base::State*>&)>;

/// \brief Straightens the translation, the tilt or the yaw (one subspace of the compound space
/// position × tilt × yaw) along random stretches of `path` (subdivide it first), keeping a
/// change only when its stretch's length in state-space distance decreases and `check` accepts
/// the new stretch. Returns whether the path changed. Deterministic for a seed.
bool shortcutPartially(ompl::geometric::PathGeometric& path, const ompl::base::SpaceInformation& si, const StretchCheck& check,
                       std::uint32_t seed, const PartialShortcutParams& params = {});

/// \brief Removes, in order from the start, every vertex that is a detour — its two edges longer
/// than the direct one by more than `minGain` (state-space distance) — and whose neighbours
/// `si.checkMotion` joins directly. OMPL's reduceVertices tries random pairs and may leave one
/// (the object running past a spot and back); this visits each vertex once, or again after its
/// successor was removed. Vertices in line stay (they are checked states). Returns how many were
/// removed. Deterministic.
std::size_t removeDetourVertices(ompl::geometric::PathGeometric& path, const ompl::base::SpaceInformation& si, double minGain);

}  // namespace m3plan::planning::detail
