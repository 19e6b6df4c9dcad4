#include "m3plan/kinematics/forward_kinematics.hpp"

#include <cmath>

namespace m3plan::kinematics {
namespace {

/// R ← R · Rot(axis, θ) given c = cos θ, s = sin θ; principal axes touch two columns only.
void rotateAboutJointAxis(Eigen::Matrix3d& r, const model::ArmJoint& joint, double c, double s) {
  switch (joint.axisKind) {
    case model::JointAxis::X: {
      s *= joint.axisSign;
      const Eigen::Vector3d c1 = r.col(1), c2 = r.col(2);
      r.col(1) = c * c1 + s * c2;
      r.col(2) = c * c2 - s * c1;
      return;
    }
    case model::JointAxis::Y: {
      s *= joint.axisSign;
      const Eigen::Vector3d c0 = r.col(0), c2 = r.col(2);
      r.col(0) = c * c0 - s * c2;
      r.col(2) = s * c0 + c * c2;
      return;
    }
    case model::JointAxis::Z: {
      s *= joint.axisSign;
      const Eigen::Vector3d c0 = r.col(0), c1 = r.col(1);
      r.col(0) = c * c0 + s * c1;
      r.col(1) = c * c1 - s * c0;
      return;
    }
    case model::JointAxis::General: {
      // Rodrigues: Rot = c I + s [a]× + (1 − c) a aᵀ.
      const Eigen::Vector3d& a = joint.axis;
      Eigen::Matrix3d k;
      k << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
      const Eigen::Matrix3d rot = c * Eigen::Matrix3d::Identity() + s * k + (1.0 - c) * a * a.transpose();
      r = r * rot;
      return;
    }
  }
}

}  // namespace

void computeFrames(const model::RobotModel& model, const JointVector& q, KinematicsWorkspace& ws) {
  // Frame 0: the base link at (x, y) with heading yaw (planar joint semantics: origin · motion).
  const double cy = std::cos(q[2]), sy = std::sin(q[2]);
  Eigen::Matrix3d& r0 = ws.frameRotation[0];
  r0 << cy, -sy, 0.0, sy, cy, 0.0, 0.0, 0.0, 1.0;
  ws.framePosition[0] = model.baseOffset().translation() + Eigen::Vector3d(q[0], q[1], 0.0);

  const auto& joints = model.armJoints();
  const int n = static_cast<int>(joints.size());
  for (int k = 0; k < n; ++k) {
    const model::ArmJoint& joint = joints[static_cast<std::size_t>(k)];
    const Eigen::Matrix3d& parentR = ws.frameRotation[static_cast<std::size_t>(k)];
    const Eigen::Vector3d& parentP = ws.framePosition[static_cast<std::size_t>(k)];
    Eigen::Matrix3d& r = ws.frameRotation[static_cast<std::size_t>(k + 1)];
    ws.framePosition[static_cast<std::size_t>(k + 1)].noalias() = parentP + parentR * joint.origin.translation();
    r.noalias() = parentR * joint.origin.linear();
    const double angle = q[kBaseDof + k];
    rotateAboutJointAxis(r, joint, std::cos(angle), std::sin(angle));
  }
  const Eigen::Matrix3d& rn = ws.frameRotation[static_cast<std::size_t>(n)];
  ws.tip.linear().noalias() = rn * model.tipOffset().linear();
  ws.tip.translation().noalias() = ws.framePosition[static_cast<std::size_t>(n)] + rn * model.tipOffset().translation();
}

const Pose& endEffectorPose(const model::RobotModel& model, const JointVector& q, KinematicsWorkspace& ws) {
  computeFrames(model, q, ws);
  return ws.tip;
}

void linkPosesFromFrames(const model::RobotModel& model, KinematicsWorkspace& ws) {
  const auto& links = model.links();
  for (std::size_t i = 0; i < links.size(); ++i) {
    const auto f = static_cast<std::size_t>(links[i].frame);
    Pose& pose = ws.linkPoses[i];
    pose.linear().noalias() = ws.frameRotation[f] * links[i].offset.linear();
    pose.translation().noalias() = ws.framePosition[f] + ws.frameRotation[f] * links[i].offset.translation();
  }
}

const std::vector<Pose>& computeLinkPoses(const model::RobotModel& model, const JointVector& q,
                                          KinematicsWorkspace& ws) {
  computeFrames(model, q, ws);
  linkPosesFromFrames(model, ws);
  return ws.linkPoses;
}

}  // namespace m3plan::kinematics
