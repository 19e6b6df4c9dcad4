#pragma once
// AT and TB reproducible by seed. OMPL 1.5's AtlasStateSampler draws from a private generator
// seeded from the process-wide sequence, and the atlas picks charts from another (protected) one:
// two runs with one --seed differed, and a long-running server could never repeat a run. Here the
// atlas's generator is seeded on construction and its samplers are ours, seeded in turn. Internal
// to core/baselines.

#include <cstdint>

#include <ompl/base/StateSampler.h>
#include <ompl/base/spaces/constraint/AtlasStateSpace.h>
#include <ompl/base/spaces/constraint/TangentBundleStateSpace.h>

namespace m3plan::baselines::detail {

/// Samples an atlas (or tangent bundle) as OMPL 1.5's AtlasStateSampler does — uniform: a chart
/// drawn by the atlas, a point uniform in the ball of radius ρ_s in its tangent space, kept if it
/// lies in the chart's polytope and ψ projects it onto the manifold; near / Gaussian: offsets in
/// the chart of the given state — from a generator seeded here.
class SeededAtlasSampler : public ompl::base::StateSampler {
 public:
  SeededAtlasSampler(const ompl::base::AtlasStateSpace* atlas, std::uint32_t seed);

  void sampleUniform(ompl::base::State* state) override;
  void sampleUniformNear(ompl::base::State* state, const ompl::base::State* near, double distance) override;
  void sampleGaussian(ompl::base::State* state, const ompl::base::State* mean, double stdDev) override;

 private:
  /// A near or Gaussian sample: `draw` (chart coordinates of `of` → candidate coordinates) until
  /// ψ projects one onto the manifold, in the chart of `of` (made if need be); `of` itself when
  /// none does; a uniform sample when no chart can be made there.
  template <typename Draw>
  void sampleInChartOf(ompl::base::State* state, const ompl::base::State* of, const Draw& draw);
  /// After a near or Gaussian sample drawn in `chart`: the chart the state belongs to (a new one
  /// where it left the chart's polytope), its neighbours' polytopes extended where it is near a border.
  void settle(ompl::base::AtlasStateSpace::StateType& state, ompl::base::AtlasChart* chart) const;

  const ompl::base::AtlasStateSpace* atlas_;
};

/// AtlasStateSpace or TangentBundleStateSpace whose chart picks and samplers are seeded: every
/// sampler allocated gets its own stream, derived from `seed` and the allocation's number.
template <typename ChartedSpace>
class SeededChartedSpace : public ChartedSpace {
 public:
  SeededChartedSpace(const ompl::base::StateSpacePtr& ambient, const ompl::base::ConstraintPtr& constraint,
                     std::uint32_t seed)
      : ChartedSpace(ambient, constraint), seed_(seed) {
    this->rng_.setLocalSeed(seed);
  }

  ompl::base::StateSamplerPtr allocDefaultStateSampler() const override { return allocSeeded(); }
  ompl::base::StateSamplerPtr allocStateSampler() const override { return allocSeeded(); }

 private:
  ompl::base::StateSamplerPtr allocSeeded() const {
    return std::make_shared<SeededAtlasSampler>(this, seed_ * 2654435761U + ++samplers_);
  }

  std::uint32_t seed_;
  mutable std::uint32_t samplers_ = 0;  // allocated during setup, on the instance's thread
};

using SeededAtlasStateSpace = SeededChartedSpace<ompl::base::AtlasStateSpace>;
using SeededTangentBundleStateSpace = SeededChartedSpace<ompl::base::TangentBundleStateSpace>;

}  // namespace m3plan::baselines::detail
