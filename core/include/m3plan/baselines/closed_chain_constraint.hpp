#pragma once
/// \file
/// \brief The closed-chain constraint f_C³(c) = E − G = 0 (paper, Eq. (5)) over the composite
/// configuration and its Jacobian J_C³ (Appendix B, Eq. (app_9)), for the fully centralized
/// baselines.
///
/// Per robot the six rows are the tip's position error p_e,i − p_g,i and its orientation error
/// φ_i = log(R_e,i R_g,iᵀ) (a rotation vector in the world frame). The paper subtracts
/// roll-pitch-yaw angles instead; those jump by 2π at ±π and lose a degree of freedom at pitch
/// ±π/2 — where a grasp whose x axis points down sits — so the difference would not be a smooth
/// function there. Both vanish exactly when every tip holds its grasp. The Jacobian is the exact
/// derivative of these rows: robot columns are J_i(q_i) (Eq. (app_5)) with the rotation rows
/// mapped by J_l⁻¹(φ_i), the inverse left Jacobian of SO(3); object columns are −W_i (Eq.
/// (app_8)) with the grasp's offset from the object's origin in the skew term and ω_g = ω_obj
/// = B(α_obj) α̇_obj.

#include <vector>

#include <Eigen/Core>

#include "m3plan/baselines/composite_layout.hpp"
#include "m3plan/kinematics/kinematics_workspace.hpp"
#include "m3plan/model/team.hpp"

namespace m3plan::baselines {

/// \brief f_C³ and J_C³ of one team. Holds per-robot kinematics workspaces: one instance per
/// thread.
class ClosedChainFunction {
 public:
  explicit ClosedChainFunction(const model::Team& team);
  /// \brief Rows 6n: the constraint's co-dimension.
  int rows() const { return 6 * layout_.robots(); }
  const CompositeLayout& layout() const { return layout_; }
  /// \brief f_C³(c) into `out` (size rows()).
  void value(const Eigen::Ref<const Eigen::VectorXd>& c, Eigen::Ref<Eigen::VectorXd> out);
  /// \brief J_C³(c) into `out` (rows() × layout().dimension()).
  void jacobian(const Eigen::Ref<const Eigen::VectorXd>& c, Eigen::Ref<Eigen::MatrixXd> out);
  /// \brief The paper's projection (Appendix A, Alg. app): c ← c − J_C³⁺(c) f_C³(c) until
  /// ‖f_C³(c)‖ ≤ tolerance, at most `maxIterations` times (the minimum-norm step of OMPL's
  /// Newton projection). True when it converged.
  bool project(Eigen::Ref<Eigen::VectorXd> c, double tolerance, int maxIterations);

 private:
  const model::Team& team_;
  CompositeLayout layout_;
  std::vector<kinematics::KinematicsWorkspace> workspaces_;
};

}  // namespace m3plan::baselines
