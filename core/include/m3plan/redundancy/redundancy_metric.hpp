#pragma once
/// \file
/// \brief RedundancyMetric: the interface of f_RC,i (paper, Eq. (16)–(17)); variants are
/// swappable (and loadable as plugins).

#include <string>

#include "m3plan/kinematics/kinematics_workspace.hpp"
#include "m3plan/math/pose.hpp"
#include "m3plan/redundancy/metric_value.hpp"

namespace m3plan::redundancy {

/// \brief What a metric is evaluated on: robot i of the team at q, holding the object at
/// `objectPose`. `frames` holds computeFrames(q) already (the metric may use the frames or the
/// link poses; it must not recompute them into another workspace).
struct MetricInput {
  int robot = 0;
  const JointVector& q;
  const kinematics::KinematicsWorkspace& frames;
  const Pose& objectPose;
};

/// \brief f_RC,i: a normalised score of robot i's configuration (1 = best). Implementations are
/// immutable after construction and safe to call from many threads at once.
class RedundancyMetric {
 public:
  virtual ~RedundancyMetric() = default;
  /// \brief Name of the variant (e.g. "dexterity_formation_obstacle").
  virtual std::string name() const = 0;
  /// \brief Evaluates f_RC,i; value and factors in [0, 1].
  virtual MetricValue evaluate(const MetricInput& input) const = 0;
};

}  // namespace m3plan::redundancy
