#pragma once
/// \file
/// \brief Where each part of the composite configuration c = (q_1 … q_n, t_obj) sits in one real
/// vector (paper, Table II): robot i's coordinates (x, y, yaw, q_a) in order, then the object's
/// t = (x, y, z, roll, pitch, yaw).

#include <vector>

#include <Eigen/Core>

#include "m3plan/math/pose.hpp"
#include "m3plan/model/team.hpp"

namespace m3plan::baselines {

/// \brief The offsets of c's parts for one team; immutable.
class CompositeLayout {
 public:
  explicit CompositeLayout(const model::Team& team);
  /// \brief dim(C_M³) = Σ (n_a,i + n_b,i) + 6.
  int dimension() const { return dimension_; }
  /// \brief Number of robots n.
  int robots() const { return static_cast<int>(offsets_.size()); }
  /// \brief Index of robot i's first coordinate.
  int robotOffset(int i) const { return offsets_[static_cast<std::size_t>(i)]; }
  /// \brief Robot i's number of coordinates (3 + n_a,i).
  int robotDof(int i) const { return dofs_[static_cast<std::size_t>(i)]; }
  /// \brief Index of t_obj's first coordinate (the last six).
  int objectOffset() const { return dimension_ - 6; }
  /// \brief c from the object pose and every robot's configuration (team order).
  Eigen::VectorXd pack(const Pose& objectPose, const std::vector<JointVector>& configurations) const;
  /// \brief Robot i's configuration in c.
  JointVector robotConfiguration(const Eigen::Ref<const Eigen::VectorXd>& c, int i) const;
  /// \brief Every robot's configuration in c.
  std::vector<JointVector> configurations(const Eigen::Ref<const Eigen::VectorXd>& c) const;
  /// \brief π(c) = t_obj as a pose.
  Pose objectPose(const Eigen::Ref<const Eigen::VectorXd>& c) const;

 private:
  std::vector<int> offsets_, dofs_;
  int dimension_ = 6;
};

}  // namespace m3plan::baselines
