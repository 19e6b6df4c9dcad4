#include "m3plan/kinematics/kinematics_workspace.hpp"

namespace m3plan::kinematics {

KinematicsWorkspace::KinematicsWorkspace(const model::RobotModel& model)
    : linkPoses(model.links().size(), Pose::Identity()) {
  frameRotation.fill(Eigen::Matrix3d::Identity());
  framePosition.fill(Eigen::Vector3d::Zero());
}

}  // namespace m3plan::kinematics
