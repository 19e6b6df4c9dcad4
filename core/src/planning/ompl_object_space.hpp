#pragma once
// The object's configuration space C_obj for OMPL: (x, y, z) × (roll, pitch) × yaw, with the
// rotations weighted by the object's half length so that a distance is roughly "how far any point
// of the object moves". Internal to core/planning: OMPL's headers stay out of public ones.

#include <ompl/base/ProjectionEvaluator.h>
#include <ompl/base/StateSampler.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>
#include <ompl/util/RandomNumbers.h>

#include "m3plan/math/pose.hpp"
#include "m3plan/world/pose_bounds.hpp"

namespace m3plan::world {
struct Problem;
}

namespace m3plan::planning::detail {

namespace ob = ompl::base;

struct GuideSlot;

/// The weight of the space's rotations: half the object's longest side [m per rad].
double objectRotationWeight(const world::Problem& problem);

/// Builds the space; yaw is an SO2 (wrapping) when its bounds span a full turn.
std::shared_ptr<ob::CompoundStateSpace> makeObjectStateSpace(const world::PoseBounds& bounds, double rotationWeight);

/// t_obj of a state, and back.
MinimalPose stateToMinimal(const ob::State* state);
Pose stateToPose(const ob::State* state);
void poseToState(const Pose& pose, ob::State* state);

/// Uniform sampling in the bounds with its own seeded generator (reproducible, unlike OMPL's
/// process-wide seed sequence). Near and Gaussian samples scale each coordinate by its
/// subspace's weight, so that `distance` means the same as the space's distance.
class ObjectStateSampler : public ob::StateSampler {
 public:
  ObjectStateSampler(const ob::StateSpace* space, std::uint32_t seed);
  void sampleUniform(ob::State* state) override;
  void sampleUniformNear(ob::State* state, const ob::State* near, double distance) override;
  void sampleGaussian(ob::State* state, const ob::State* mean, double stdDev) override;
  /// Corridor guidance: with probability `bias` a uniform sample is instead a point of the slot's
  /// path (when it has one) moved by up to `spread` (state-space distance) in each coordinate.
  /// Guide samples move by up to `spread` in each position coordinate and `rotationSpread` in
  /// each angle (state-space distance).
  /// Near samples follow the guide with the same probability `bias` (sampleAlongGuide).
  void setGuide(std::shared_ptr<const GuideSlot> guide, double bias, double spread, double rotationSpread);
  /// A heading band: every uniform sample's yaw is the straight start–goal heading at the
  /// sample's progress along the start–goal line (its projection), ± `halfWidth` [rad].
  void setHeadingBand(const MinimalPose& start, const MinimalPose& goal, double halfWidth);

 private:
  void sampleAlongGuide(ob::State* state, const ob::State* near, double distance);
  /// Moves m by up to guideSpread_ in each position coordinate, guideRotationSpread_ in each angle.
  void spreadLikeGuideSample(MinimalPose& m);
  void clampAndWrap(ob::State* state) const;
  ompl::RNG random_;
  MinimalPose lower_, upper_;
  MinimalPose perUnitDistance_;  // coordinate change per unit of state distance
  bool yawWraps_;
  std::shared_ptr<const GuideSlot> guide_;
  double guideBias_ = 0.0, guideSpread_ = 0.0, guideRotationSpread_ = 0.0;
  MinimalPose bandStart_, bandGoal_;
  double bandHalfWidth_ = -1.0;  // < 0: no band
};

/// Projection onto the ground position (x, y), 1 m cells: for KPIECE, STRIDE, ProjEST, SBL, PDST.
class GroundProjection : public ob::ProjectionEvaluator {
 public:
  explicit GroundProjection(const ob::StateSpace* space) : ob::ProjectionEvaluator(space) {}
  unsigned int getDimension() const override { return 2; }
  void defaultCellSizes() override { cellSizes_ = {1.0, 1.0}; }
  void project(const ob::State* state, Eigen::Ref<Eigen::VectorXd> projection) const override;
};

}  // namespace m3plan::planning::detail
