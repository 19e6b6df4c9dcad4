#pragma once
/// \file
/// \brief Forward kinematics t_e = f_k(q) of a mobile manipulator (paper, Eq. (1)).

#include "m3plan/kinematics/kinematics_workspace.hpp"

namespace m3plan::kinematics {

/// \brief Computes every moving frame and the tip pose for q = (x, y, yaw, q_a) into `ws`.
/// Precondition: q.size() == model.dof().
void computeFrames(const model::RobotModel& model, const JointVector& q, KinematicsWorkspace& ws);

/// \brief End-effector pose f_k(q) in the world (Eq. (1)).
const Pose& endEffectorPose(const model::RobotModel& model, const JointVector& q, KinematicsWorkspace& ws);

/// \brief World poses of every link (for collision checking), in RobotModel::links() order.
const std::vector<Pose>& computeLinkPoses(const model::RobotModel& model, const JointVector& q,
                                          KinematicsWorkspace& ws);

/// \brief Link poses from frames already in `ws` (after computeFrames with the same q).
void linkPosesFromFrames(const model::RobotModel& model, KinematicsWorkspace& ws);

}  // namespace m3plan::kinematics
