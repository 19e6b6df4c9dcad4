#pragma once
/// \file
/// \brief PlanProgress: what a running plan is doing, published by its threads for an observer
/// (a server streaming progress events) to read at any time.

#include <atomic>

namespace m3plan::planning {

/// \brief The phase a plan is in (the latest any of its racing threads entered).
enum class PlanPhase { Checking, Guide, Centralized, Simplifying, Decentralized, Validating, Done };

/// \brief snake_case name of a phase.
const char* toString(PlanPhase phase);

/// \brief Counters a plan's threads add to while it runs (relaxed atomics: an observer sees
/// recent, not exact, values). Totals over the racing threads.
struct PlanProgress {
  std::atomic<PlanPhase> phase{PlanPhase::Checking};
  std::atomic<long> validityChecks{0};  ///< object states checked (Alg. 1 validChecking)
  std::atomic<long> motionChecks{0};    ///< edges checked
  std::atomic<long> validMotions{0};    ///< edges found valid (bounds the tree vertices added)
  std::atomic<long> validStates{0};     ///< states with a witness for every robot
  std::atomic<int> objectPathsFound{0}; ///< object paths handed to the decentralized layer
  std::atomic<int> guidePathsFound{0};  ///< relaxed guide paths found
};

}  // namespace m3plan::planning
