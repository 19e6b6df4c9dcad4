#pragma once
/// \file
/// \brief Closed-form computeIK(t_g, q_b) (paper, Alg. 2) for arms of the UR type: six revolute
/// joints whose 2nd, 3rd and 4th axes are parallel and whose last two axes intersect.
///
/// Solved by Paden–Kahan subproblems on the product of exponentials (Murray, Li and Sastry, "A
/// Mathematical Introduction to Robotic Manipulation", 1994, §3.3), with the axes read from the
/// model at q_a = 0, so no DH table is needed. Rotations about the parallel axes keep every
/// point's component along them, which gives joint 1 from the wrist point (where axes 5 and 6
/// meet); the orientation then gives joint 5, the sum of joints 2–4 and joint 6; a planar
/// two-link problem gives joints 2 and 3 (elbow up and down). Up to eight solutions; the one
/// nearest the seed within the joint limits is returned.
///
/// Why: most base placements Alg. 2 samples hold the grasp beyond the arm's reach, and the
/// iterative solver spends its whole budget before it gives up; here an unreachable pose is
/// known after a few dot products, and a reachable one needs no iterations.

#include <optional>

#include "m3plan/kinematics/inverse_kinematics.hpp"

namespace m3plan::kinematics {

/// \brief True when `model`'s arm has the structure solveIkClosedForm solves (see the file).
bool hasClosedFormIk(const model::RobotModel& model);

/// \brief BaseFixed IK in closed form: the base is seed's, the arm joints are solved.
///
/// Returns nothing when the arm is not of the UR type, or the target lies at or near a
/// singularity the closed form leaves undetermined (axis 6 within 4 · tolerance rad of the
/// parallel axes 2–4, or the wrist point on axis 1): the caller then uses solveIk. Otherwise
/// Solved with the in-limit solution nearest the seed (checked by forward kinematics against
/// `params.tolerance`), or NotConverged when none exists.
/// A target within a few tolerances of the workspace's boundary takes the boundary solution and
/// one attempt of solveIk from it, so a pose the tolerance admits is not lost.
std::optional<IkResult> solveIkClosedForm(const model::RobotModel& model, const Pose& target, const JointVector& seed,
                                          const IkParams& params, KinematicsWorkspace& ws);

/// \brief computeIK(t_g, q_b) as the planners call it: solveIkClosedForm where it answers (and
/// params.closedForm), else solveIk in BaseFixed mode from the same seed.
IkResult solveBaseFixedIk(const model::RobotModel& model, const Pose& target, const JointVector& seed,
                          const IkParams& params, KinematicsWorkspace& ws);

}  // namespace m3plan::kinematics
