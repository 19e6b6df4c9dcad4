#include "m3plan/baselines/composite_layout.hpp"

namespace m3plan::baselines {

CompositeLayout::CompositeLayout(const model::Team& team) {
  int offset = 0;
  for (const auto& m : team.members) {
    offsets_.push_back(offset);
    dofs_.push_back(m.robot->dof());
    offset += m.robot->dof();
  }
  dimension_ = offset + 6;
}

Eigen::VectorXd CompositeLayout::pack(const Pose& objectPose, const std::vector<JointVector>& configurations) const {
  Eigen::VectorXd c(dimension_);
  for (int i = 0; i < robots(); ++i) c.segment(robotOffset(i), robotDof(i)) = configurations[static_cast<std::size_t>(i)];
  c.tail<6>() = toMinimalPose(objectPose);
  return c;
}

JointVector CompositeLayout::robotConfiguration(const Eigen::Ref<const Eigen::VectorXd>& c, int i) const {
  return c.segment(robotOffset(i), robotDof(i));
}

std::vector<JointVector> CompositeLayout::configurations(const Eigen::Ref<const Eigen::VectorXd>& c) const {
  std::vector<JointVector> out;
  out.reserve(static_cast<std::size_t>(robots()));
  for (int i = 0; i < robots(); ++i) out.push_back(robotConfiguration(c, i));
  return out;
}

Pose CompositeLayout::objectPose(const Eigen::Ref<const Eigen::VectorXd>& c) const {
  return fromMinimalPose(c.tail<6>());
}

}  // namespace m3plan::baselines
