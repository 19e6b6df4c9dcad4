#pragma once
/// \file
/// \brief Jacobians of a mobile manipulator (paper, Eq. (2) and Appendix B) and manipulability.

#include "m3plan/kinematics/kinematics_workspace.hpp"

namespace m3plan::kinematics {

/// \brief Geometric Jacobian J(q), 6×(3+n_a): ξ_e = (v, ω) = J q̇ with v the tip's linear velocity
/// and ω its angular velocity, both in the world frame. Columns follow q = (x, y, yaw, q_a).
void geometricJacobian(const model::RobotModel& model, const JointVector& q, KinematicsWorkspace& ws,
                       RobotJacobian& jacobian);

/// \brief Geometric Jacobian from frames already in `ws` (after computeFrames with the same q).
void geometricJacobianFromFrames(const model::RobotModel& model, const KinematicsWorkspace& ws,
                                 RobotJacobian& jacobian);

/// \brief Analytic Jacobian J_A(q), 6×(3+n_a): ṫ_e = J_A q̇ with t = (p, α), α = roll-pitch-yaw
/// (Eq. (2) and Eq. (app_7): J_A = diag(I, B(α)⁻¹) J). Returns false (and leaves `jacobian`
/// unspecified) at the representation singularity |cos(pitch)| < 1e-9.
bool analyticJacobian(const model::RobotModel& model, const JointVector& q, KinematicsWorkspace& ws,
                      RobotJacobian& jacobian);

/// \brief Arm manipulability μ = sqrt(det(J_a J_aᵀ)) (Yoshikawa), J_a the 6×n_a arm columns of
/// the geometric Jacobian; 0 at a singularity.
double manipulability(const model::RobotModel& model, const JointVector& q, KinematicsWorkspace& ws);

/// \brief μ from the arm columns (3..) of an already computed geometric Jacobian.
double manipulabilityFromJacobian(const RobotJacobian& jacobian);

}  // namespace m3plan::kinematics
