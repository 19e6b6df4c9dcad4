#pragma once
// OMPL planners and the path simplifier with their own reproducible random generators (their
// rng_ is protected; OMPL's default seeds come from one process-wide sequence). Internal to
// core/planning.

#include <cstdint>

#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathSimplifier.h>

namespace m3plan::planning::detail {

/// An OMPL planner seeded on construction.
template <typename Planner>
class Seeded : public Planner {
 public:
  Seeded(const ompl::base::SpaceInformationPtr& si, std::uint32_t seed) : Planner(si) { this->rng_.setLocalSeed(seed); }
};

/// The path simplifier's shortcuts are random too: same treatment.
class SeededSimplifier : public ompl::geometric::PathSimplifier {
 public:
  SeededSimplifier(const ompl::base::SpaceInformationPtr& si, std::uint32_t seed) : ompl::geometric::PathSimplifier(si) {
    rng_.setLocalSeed(seed);
  }
};

}  // namespace m3plan::planning::detail
