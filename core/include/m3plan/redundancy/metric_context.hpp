#pragma once
/// \file
/// \brief What a redundancy metric is built for: one problem's team, collision checker and
/// nominal formation. Handed to metric factories (and metric plugins).

#include <memory>

#include "m3plan/collision/scene_collision_checker.hpp"
#include "m3plan/redundancy/nominal_formation.hpp"
#include "m3plan/world/problem.hpp"

namespace m3plan::redundancy {

/// \brief The scene a metric instance scores configurations in. Shared, read-only.
struct MetricContext {
  std::shared_ptr<const world::Problem> problem;
  std::shared_ptr<const collision::SceneCollisionChecker> checker;
  /// \brief The team's formation at the problem's start (what F measures against).
  NominalFormation formation;
};

}  // namespace m3plan::redundancy
