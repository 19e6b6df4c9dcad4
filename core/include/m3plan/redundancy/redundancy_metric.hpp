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

/// \brief Robot i's base at (x, y, yaw) holding the object at `objectPose`, before any IK.
struct BaseBoundInput {
  int robot = 0;
  Eigen::Vector3d base = Eigen::Vector3d::Zero();
  const Pose& objectPose;
  /// \brief What the caller compares the bound with: only a bound above `bar` keeps the base.
  /// A metric may stop refining as soon as a partial bound (still ≥ the true value) is ≤ bar.
  double bar = 0.0;
};

/// \brief f_RC,i: a normalised score of robot i's configuration (1 = best). Implementations are
/// immutable after construction and safe to call from many threads at once. This is the
/// interface metric plugins implement (docs/plugins.md).
class RedundancyMetric {
 public:
  virtual ~RedundancyMetric();
  /// \brief Name of the variant (e.g. "dexterity_formation_obstacle").
  virtual std::string name() const = 0;
  /// \brief Evaluates f_RC,i; value and factors in [0, 1].
  virtual MetricValue evaluate(const MetricInput& input) const = 0;
  /// \brief An upper bound of f_RC,i over every arm configuration with this base (default 1:
  /// no bound). Samplers skip the IK of a base whose bound cannot beat the threshold, so a tight
  /// bound makes Alg. 2 much cheaper; it must never be below the true value. Once a cheap
  /// factor alone proves the bound ≤ input.bar, that factor may be returned (it is still a bound).
  virtual double baseUpperBound(const BaseBoundInput& input) const {
    (void)input;
    return 1.0;
  }
};

}  // namespace m3plan::redundancy
