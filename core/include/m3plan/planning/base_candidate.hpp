#pragma once
/// \file
/// \brief Evaluating one base placement for a grasp: computeIK(t_g, q_b), collisions, metric
/// (the body of Alg. 2's loop), shared by the ASR samplers and redundancy resolution.

#include <string>

#include "m3plan/planning/asr_sampler.hpp"

namespace m3plan::planning {

/// \brief Why a base placement was rejected (or not).
enum class CandidateOutcome { Accepted, NoIk, BelowBar, Collision, BaseTooClose, MetricFailure };

/// \brief The configuration found for a base placement and its score.
struct BaseCandidate {
  CandidateOutcome outcome = CandidateOutcome::NoIk;
  JointVector q;
  redundancy::MetricValue metric;
};

/// \brief For robot `robot` with base (x, y, yaw): arm IK to `grasp` from `armSeed` (size n_a),
/// then the metric, then environment, self and object collision. A configuration whose f_RC,i
/// does not beat `bar` is BelowBar without its collision checks: most IK solutions of Alg. 2 fail
/// the threshold (scene (c): 14 361 of 18 862), and the metric costs a fraction of the checks.
/// A base whose footprint is closer than `minBaseClearance` [m] to a ground obstacle or the
/// workspace edge is BaseTooClose before its IK.
/// Thread-safe; `ws` is the caller's (only robot `robot`'s workspace is touched).
BaseCandidate evaluateBaseCandidate(const PlanningScene& scene, int robot, const Eigen::Vector3d& base,
                                    const Pose& grasp, const Pose& objectPose, const JointVector& armSeed,
                                    const kinematics::IkParams& ik, double bar, double minBaseClearance,
                                    collision::TeamWorkspace& ws);

/// \brief f_RC,i of a configuration whose frames are in ws.robots[robot], with the plugin-safety
/// net: an exception or a value outside [0, 1] (or NaN) is reported as ok = false.
redundancy::MetricValue safeMetric(const PlanningScene& scene, int robot, const JointVector& q, const Pose& objectPose,
                                   const kinematics::KinematicsWorkspace& frames);

}  // namespace m3plan::planning
