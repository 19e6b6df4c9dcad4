#include "m3plan/baselines/closed_chain_constraint.hpp"

#include <cmath>

#include <Eigen/QR>

#include "m3plan/kinematics/forward_kinematics.hpp"
#include "m3plan/kinematics/jacobian.hpp"

namespace m3plan::baselines {
namespace {

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d s;
  s << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return s;
}

/// J_l⁻¹(φ): φ̇ = J_l⁻¹(φ) ω for R = exp(φ^) turning at the world-frame rate ω.
Eigen::Matrix3d inverseLeftJacobian(const Eigen::Vector3d& phi) {
  const double theta = phi.norm();
  const Eigen::Matrix3d s = skew(phi);
  // The φ̂² coefficient 1/θ² − (1 + cos θ)/(2θ sin θ) tends to 1/12 as θ → 0.
  const double k = theta < 1e-5 ? 1.0 / 12.0 : 1.0 / (theta * theta) - (1.0 + std::cos(theta)) / (2.0 * theta * std::sin(theta));
  return Eigen::Matrix3d::Identity() - 0.5 * s + k * s * s;
}

}  // namespace

ClosedChainFunction::ClosedChainFunction(const model::Team& team) : team_(team), layout_(team) {
  workspaces_.reserve(team.members.size());
  for (const auto& m : team.members) workspaces_.emplace_back(*m.robot);
}

void ClosedChainFunction::value(const Eigen::Ref<const Eigen::VectorXd>& c, Eigen::Ref<Eigen::VectorXd> out) {
  const Pose object = layout_.objectPose(c);
  for (int i = 0; i < layout_.robots(); ++i) {
    const auto& model = *team_.members[static_cast<std::size_t>(i)].robot;
    const Pose& tip = kinematics::endEffectorPose(model, layout_.robotConfiguration(c, i), workspaces_[static_cast<std::size_t>(i)]);
    const Pose grasp = team_.graspInWorld(i, object);
    out.segment<3>(6 * i) = tip.translation() - grasp.translation();
    out.segment<3>(6 * i + 3) = rotationLog(tip.linear() * grasp.linear().transpose());
  }
}

void ClosedChainFunction::jacobian(const Eigen::Ref<const Eigen::VectorXd>& c, Eigen::Ref<Eigen::MatrixXd> out) {
  out.setZero();
  const Pose object = layout_.objectPose(c);
  // ω_obj = B(α_obj) α̇_obj (Eq. (app_7)).
  const Eigen::Matrix3d rateToOmega = rpyRateToAngularVelocity(c.tail<3>());
  const int o = layout_.objectOffset();
  RobotJacobian robotJacobian;
  for (int i = 0; i < layout_.robots(); ++i) {
    const auto& model = *team_.members[static_cast<std::size_t>(i)].robot;
    auto& ws = workspaces_[static_cast<std::size_t>(i)];
    kinematics::computeFrames(model, layout_.robotConfiguration(c, i), ws);
    kinematics::geometricJacobianFromFrames(model, ws, robotJacobian);
    const Pose grasp = team_.graspInWorld(i, object);
    const Eigen::Matrix3d rotationError = ws.tip.linear() * grasp.linear().transpose();
    const Eigen::Matrix3d toRate = inverseLeftJacobian(rotationLog(rotationError));
    const int r = 6 * i, q = layout_.robotOffset(i), dof = layout_.robotDof(i);
    // ∂E/∂q_i = J_i(q_i) (Eq. (app_5)), its angular rows turned into rates of φ_i.
    out.block(r, q, 3, dof) = robotJacobian.topRows<3>();
    out.block(r + 3, q, 3, dof) = toRate * robotJacobian.bottomRows<3>();
    // −∂G/∂t_obj (Eq. (app_8)): p_g = p_obj + d with d the grasp's offset in the world, so
    // ṗ_g = ṗ_obj − S(d) ω_obj; the grasp turns with the object, ω_g = ω_obj.
    const Eigen::Vector3d offset = grasp.translation() - object.translation();
    out.block<3, 3>(r, o) = -Eigen::Matrix3d::Identity();
    out.block<3, 3>(r, o + 3) = skew(offset) * rateToOmega;
    out.block<3, 3>(r + 3, o + 3) = -toRate * rotationError * rateToOmega;
  }
}

bool ClosedChainFunction::project(Eigen::Ref<Eigen::VectorXd> c, double tolerance, int maxIterations) {
  // The minimum-norm step J⁺ f of OMPL's SVD, by a complete orthogonal decomposition of a
  // row-major copy: libm3plan_core must not instantiate the decompositions libompl uses on
  // MatrixXd (JacobiSVD and its QR), whose exported copies would replace libompl's own (ELF
  // interposition) — harmless while both are compiled alike, a bad free under ASan, where Eigen
  // allocates with its own alignment.
  using RowMajorMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  Eigen::VectorXd f(rows());
  Eigen::MatrixXd j(rows(), layout_.dimension());
  value(c, f);
  for (int k = 0; k < maxIterations && f.norm() > tolerance; ++k) {
    jacobian(c, j);
    const RowMajorMatrix rowMajor = j;
    c -= rowMajor.completeOrthogonalDecomposition().solve(f);
    value(c, f);
  }
  return f.norm() <= tolerance;
}

}  // namespace m3plan::baselines
