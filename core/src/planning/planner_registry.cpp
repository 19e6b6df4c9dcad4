#include "planner_registry.hpp"

#include <cmath>
#include <cstdlib>

#include <ompl/base/samplers/informed/RejectionInfSampler.h>
#include <ompl/datastructures/GreedyKCenters.h>
#include <ompl/datastructures/NearestNeighborsGNAT.h>
#include <ompl/geometric/planners/est/BiEST.h>
#include <ompl/geometric/planners/est/EST.h>
#include <ompl/geometric/planners/est/ProjEST.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/kpiece/BKPIECE1.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/kpiece/LBKPIECE1.h>
#include <ompl/geometric/planners/pdst/PDST.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/LazyRRT.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTsharp.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/geometric/planners/rrt/TRRT.h>
#include <ompl/geometric/planners/sbl/SBL.h>
#include <ompl/geometric/planners/stride/STRIDE.h>

#include "seeded_ompl.hpp"

namespace m3plan::planning::detail {

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

// Pointers to members reach what OMPL keeps protected: the generator of GreedyKCenters and the
// k-centres pivot selector of NearestNeighborsGNAT.
template <typename T>
struct KCentersGenerator : ompl::GreedyKCenters<T> {
  static ompl::RNG& of(ompl::GreedyKCenters<T>& centres) { return centres.*(&KCentersGenerator::rng_); }
};
template <typename T>
struct GnatPivotSelector : ompl::NearestNeighborsGNAT<T> {
  static ompl::GreedyKCenters<T>& of(ompl::NearestNeighborsGNAT<T>& gnat) { return gnat.*(&GnatPivotSelector::pivotSelector_); }
};

/// STRIDE picks the state it grows from by walking its GNAT, whose shape depends on the pivots a
/// k-centres search draws with a generator of its own, seeded from OMPL's process-wide sequence:
/// the same seed gave a different run in another process, or after other runs (scene (a), seed 1:
/// 2 089 and 15 888 validity checks). setup() and clear() build a new tree; its pivots are
/// seeded here from the planner's seed.
class SeededStride : public Seeded<og::STRIDE> {
 public:
  SeededStride(const ob::SpaceInformationPtr& si, std::uint32_t seed) : Seeded<og::STRIDE>(si, seed), seed_(seed) {}
  void setup() override {
    og::STRIDE::setup();
    seedTree();
  }
  void clear() override {
    og::STRIDE::clear();
    seedTree();
  }

 private:
  void seedTree() {
    if (!tree_) return;
    KCentersGenerator<Motion*>::of(GnatPivotSelector<Motion*>::of(*tree_)).setLocalSeed(seed_ + 0x9e3779b9u * ++trees_);
  }
  std::uint32_t seed_;
  std::uint32_t trees_ = 0;
};

}  // namespace

const std::map<std::string, PlannerEntry>& plannerFactories() {
  static const std::map<std::string, PlannerEntry> factories = [] {
    std::map<std::string, PlannerEntry> f;
    auto add = [&f]<typename P>(const char* name, P*, bool optimal = false) {
      f[name] = {[](const ob::SpaceInformationPtr& si, std::uint32_t seed) { return std::make_shared<Seeded<P>>(si, seed); },
                 optimal};
    };
    add("RRT", static_cast<og::RRT*>(nullptr));
    add("RRTConnect", static_cast<og::RRTConnect*>(nullptr));
    add("BKPIECE1", static_cast<og::BKPIECE1*>(nullptr));
    add("KPIECE1", static_cast<og::KPIECE1*>(nullptr));
    add("LBKPIECE1", static_cast<og::LBKPIECE1*>(nullptr));
    add("EST", static_cast<og::EST*>(nullptr));
    add("BiEST", static_cast<og::BiEST*>(nullptr));
    add("ProjEST", static_cast<og::ProjEST*>(nullptr));
    f["STRIDE"] = {[](const ob::SpaceInformationPtr& si, std::uint32_t seed) { return std::make_shared<SeededStride>(si, seed); },
                   false};
    add("PRM", static_cast<og::PRM*>(nullptr));
    add("SBL", static_cast<og::SBL*>(nullptr));
    add("LazyRRT", static_cast<og::LazyRRT*>(nullptr));
    add("TRRT", static_cast<og::TRRT*>(nullptr));
    add("PDST", static_cast<og::PDST*>(nullptr));
    add("RRTstar", static_cast<og::RRTstar*>(nullptr), true);
    add("RRTsharp", static_cast<og::RRTsharp*>(nullptr), true);
    add("PRMstar", static_cast<og::PRMstar*>(nullptr), true);
    // BIT* draws its samples from the state space's sampler, which is seeded here already; its
    // default k-nearest variant is OMPL's "kBITstar".
    f["BITstar"] = {[](const ob::SpaceInformationPtr& si, std::uint32_t) { return std::make_shared<og::BITstar>(si, "kBITstar"); },
                    true};
    return f;
  }();
  return factories;
}

ob::InformedSamplerPtr PathLengthWithRejectionSampling::allocInformedStateSampler(const ob::ProblemDefinitionPtr& problem,
                                                                                  unsigned int maxCalls) const {
  return std::make_shared<ob::RejectionInfSampler>(problem, maxCalls);
}

bool hasFoundSolution(const ob::Planner& planner) {
  for (const auto& [name, property] : planner.getPlannerProgressProperties()) {
    if (name.rfind("best cost", 0) != 0) continue;
    const std::string value = property();
    char* end = nullptr;
    const double cost = std::strtod(value.c_str(), &end);
    return end != value.c_str() && std::isfinite(cost);
  }
  return false;
}

}  // namespace m3plan::planning::detail
