#pragma once
/// \file
/// \brief A necessary condition of computeIK(t_g, q_b) (paper, Alg. 2): whether the arm of a
/// base standing at q_b can reach a target pose at all, from the chain's link lengths alone.

#include "m3plan/math/pose.hpp"
#include "m3plan/model/robot_model.hpp"

namespace m3plan::kinematics {

/// \brief False only when no arm configuration (joint limits ignored) puts the tip within
/// `tolerance` [m and rad, as IkParams::tolerance] of `target` with the base at (x, y, yaw):
/// then BaseFixed IK cannot succeed and need not run. Exact bound, a few hundred flops.
///
/// Why it holds: the second joint's origin moves on a circle about the first joint's axis (the
/// base fixes that circle); the second-to-last joint's origin on a circle about the last joint's
/// axis (the target pose fixes that one); the links between can bridge at most the sum of their
/// lengths (less along a run of parallel axes, whose axial offsets add with their signs). Arms
/// with fewer than three joints always pass.
bool armMayReach(const model::RobotModel& model, const Eigen::Vector3d& base, const Pose& target, double tolerance);

}  // namespace m3plan::kinematics
