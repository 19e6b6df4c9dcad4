#include "m3plan/kinematics/jacobian.hpp"

#include <cmath>

#include "m3plan/kinematics/forward_kinematics.hpp"

namespace m3plan::kinematics {

void geometricJacobianFromFrames(const model::RobotModel& model, const KinematicsWorkspace& ws,
                                 RobotJacobian& jacobian) {
  const int n = model.armDof();
  jacobian.resize(6, kBaseDof + n);
  const Eigen::Vector3d tip = ws.tip.translation();
  // Base: x and y translate the whole robot; yaw rotates it about the world z through the base.
  jacobian.col(0) << 1, 0, 0, 0, 0, 0;
  jacobian.col(1) << 0, 1, 0, 0, 0, 0;
  const Eigen::Vector3d r = tip - ws.framePosition[0];
  jacobian.col(2) << -r.y(), r.x(), 0, 0, 0, 1;
  const auto& joints = model.armJoints();
  for (int k = 0; k < n; ++k) {
    const auto f = static_cast<std::size_t>(k + 1);
    const Eigen::Vector3d axis = ws.frameRotation[f] * joints[static_cast<std::size_t>(k)].axis;
    jacobian.template block<3, 1>(0, kBaseDof + k) = axis.cross(tip - ws.framePosition[f]);
    jacobian.template block<3, 1>(3, kBaseDof + k) = axis;
  }
}

void geometricJacobian(const model::RobotModel& model, const JointVector& q, KinematicsWorkspace& ws,
                       RobotJacobian& jacobian) {
  computeFrames(model, q, ws);
  geometricJacobianFromFrames(model, ws, jacobian);
}

bool analyticJacobian(const model::RobotModel& model, const JointVector& q, KinematicsWorkspace& ws,
                      RobotJacobian& jacobian) {
  geometricJacobian(model, q, ws, jacobian);
  const Eigen::Vector3d rpy = rpyFromRotation(ws.tip.linear());
  if (std::abs(std::cos(rpy[1])) < 1e-9) return false;
  // Eq. (app_7): ω = B(α) α̇, so α̇ = B(α)⁻¹ ω.
  const Eigen::Matrix3d bInverse = rpyRateToAngularVelocity(rpy).inverse();
  const int cols = static_cast<int>(jacobian.cols());
  for (int c = 0; c < cols; ++c) {
    const Eigen::Vector3d omega = jacobian.template block<3, 1>(3, c);
    jacobian.template block<3, 1>(3, c) = bInverse * omega;
  }
  return true;
}

double manipulabilityFromJacobian(const RobotJacobian& jacobian) {
  const auto arm = jacobian.rightCols(jacobian.cols() - kBaseDof);
  // Yoshikawa's measure needs the smaller Gram matrix: J Jᵀ (6×6) for n_a ≥ 6, else Jᵀ J.
  double det = 0.0;
  if (arm.cols() == 6) {
    // Square arm: μ = |det J_a|, without squaring the conditioning through J Jᵀ.
    const Eigen::Matrix<double, 6, 6> square = arm;
    return std::abs(square.determinant());
  }
  if (arm.cols() > 6) {
    const Eigen::Matrix<double, 6, 6> jjt = arm * arm.transpose();
    det = jjt.determinant();
  } else {
    const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, 6> jtj = arm.transpose() * arm;
    det = jtj.determinant();
  }
  return det > 0.0 ? std::sqrt(det) : 0.0;
}

double manipulability(const model::RobotModel& model, const JointVector& q, KinematicsWorkspace& ws) {
  RobotJacobian jacobian;
  geometricJacobian(model, q, ws, jacobian);
  return manipulabilityFromJacobian(jacobian);
}

}  // namespace m3plan::kinematics
