#include "m3plan/model/robot_model.hpp"

#include <cmath>
#include <numbers>

#include "m3plan/model/model_error.hpp"

namespace m3plan::model {
namespace {

double wrapAngle(double a) {
  // Into [−π, π).
  a = std::fmod(a + std::numbers::pi, 2.0 * std::numbers::pi);
  if (a < 0.0) a += 2.0 * std::numbers::pi;
  return a - std::numbers::pi;
}

}  // namespace

RobotModel::RobotModel(Parts parts) : parts_(std::move(parts)) {
  const std::string who = "robot '" + parts_.name + "': ";
  if (parts_.armJoints.empty()) throw ModelError(who + "the arm has no movable joint");
  if (armDof() > kMaxArmJoints) {
    throw ModelError(who + "the arm has " + std::to_string(armDof()) + " joints; at most " +
                     std::to_string(kMaxArmJoints) + " are supported");
  }
  if (parts_.neutral.size() != armDof()) throw ModelError(who + "neutral configuration has the wrong size");
  if (parts_.baseJointNames.empty()) throw ModelError(who + "no base joint");
  for (const auto& link : parts_.links) {
    if (link.frame < 0 || link.frame > armDof()) throw ModelError(who + "link '" + link.name + "' has no frame");
  }
  if (parts_.baseJointNames.size() == 1) {
    const auto& planar = parts_.baseJointNames.front();
    coordinateNames_ = {planar + "/x", planar + "/y", planar + "/theta"};
  } else {
    coordinateNames_ = parts_.baseJointNames;
  }
  for (const auto& joint : parts_.armJoints) coordinateNames_.push_back(joint.name);
}

int RobotModel::linkIndex(const std::string& linkName) const {
  for (std::size_t i = 0; i < parts_.links.size(); ++i) {
    if (parts_.links[i].name == linkName) return static_cast<int>(i);
  }
  return -1;
}

bool RobotModel::withinLimits(const JointVector& q, double tolerance) const {
  if (q.size() != dof()) return false;
  for (int k = 0; k < armDof(); ++k) {
    const auto& joint = parts_.armJoints[static_cast<std::size_t>(k)];
    const double v = q[kBaseDof + k];
    if (!std::isfinite(v)) return false;
    if (!joint.continuous && (v < joint.lower - tolerance || v > joint.upper + tolerance)) return false;
  }
  return q.head<kBaseDof>().allFinite();
}

void RobotModel::enforceLimits(JointVector& q) const {
  for (int k = 0; k < armDof(); ++k) {
    const auto& joint = parts_.armJoints[static_cast<std::size_t>(k)];
    double& v = q[kBaseDof + k];
    v = joint.continuous ? wrapAngle(v) : std::clamp(v, joint.lower, joint.upper);
  }
}

void RobotModel::randomizeArm(JointVector& q, std::mt19937_64& rng) const {
  for (int k = 0; k < armDof(); ++k) {
    const auto& joint = parts_.armJoints[static_cast<std::size_t>(k)];
    q[kBaseDof + k] = std::uniform_real_distribution<double>(joint.lower, joint.upper)(rng);
  }
}

JointVector RobotModel::neutralConfiguration(double x, double y, double yaw) const {
  JointVector q(dof());
  q << x, y, yaw, parts_.neutral;
  return q;
}

}  // namespace m3plan::model
