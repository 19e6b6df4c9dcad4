#pragma once
/// \file
/// \brief getMobileRobotBounds / sampleMobileRobot of Alg. 2: where a base may stand to hold a
/// grasp, and samples in it.

#include "m3plan/model/robot_model.hpp"
#include "m3plan/planning/asr_sampler.hpp"

namespace m3plan::planning {

/// \brief An annular sector behind the grasp (ground projection), with headings facing it.
class MobileBaseRegion {
 public:
  /// \brief The region of `robot` for `grasp` (world).
  MobileBaseRegion(const model::RobotModel& robot, const Pose& grasp, const AsrParams& params);
  /// \brief The base pose (x, y, yaw) at unit-cube coordinates u ∈ [0, 1)³ (area-uniform in the
  /// sector, uniform in heading).
  Eigen::Vector3d at(const Eigen::Vector3d& u) const;

 private:
  Eigen::Vector2d centre_;
  double behind_ = 0.0;  // bearing straight behind the approach direction
  double minDistance_, maxDistance_, bearingRange_, headingRange_;
};

/// \brief The k-th point of the Halton sequence in bases 2, 3, 5, shifted by `offset` modulo 1
/// (Cranley–Patterson rotation, so that each query gets its own low-discrepancy set).
Eigen::Vector3d haltonPoint(std::uint64_t k, const Eigen::Vector3d& offset);

}  // namespace m3plan::planning
