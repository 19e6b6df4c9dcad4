#pragma once
/// \file
/// Destruction off the caller's clock. A planner's search graph can take seconds to free: an
/// OMPL atlas of tens of thousands of charts spends most of its destructor listing its charts
/// (OMPL 1.5's NearestNeighborsGNAT::list reserves at every node, which copies quadratically) —
/// 3–4 s after a 30 s search, well past the request's time limit. Planners hand such objects
/// here as they finish; one background thread destroys them in order.

#include <memory>

namespace m3plan::planning {

/// \brief Destroys `object` (drops this reference to it) on the release thread, later. Whatever
/// its destructor touches must be owned by it: hand over shared references to the scene along
/// with the planner objects that use it.
void releaseLater(std::shared_ptr<const void> object);

/// \brief Blocks until everything handed to releaseLater so far is destroyed (a benchmark calls
/// it between runs so that one run's cleanup does not share the machine with the next run).
void waitForReleases();

}  // namespace m3plan::planning
