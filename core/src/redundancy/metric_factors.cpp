#include "m3plan/redundancy/metric_factors.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "m3plan/kinematics/jacobian.hpp"

namespace m3plan::redundancy {

double estimateMaxManipulability(const model::RobotModel& robot, int samples) {
  kinematics::KinematicsWorkspace ws(robot);
  std::mt19937_64 rng(0x6d75);  // fixed: the normalisation must not vary between runs
  double best = 0.0;
  JointVector q = robot.neutralConfiguration();
  for (int s = 0; s < samples; ++s) {
    robot.randomizeArm(q, rng);
    best = std::max(best, kinematics::manipulability(robot, q, ws));
  }
  return best;
}

int DexterityScale::readSamples(config::ParameterMap& config) {
  const int samples = config.integer("manipulability_samples", kDefaultSamples);
  if (samples < 100) config.fail("manipulability_samples", "must be ≥ 100");
  return samples;
}

DexterityScale::DexterityScale(const model::Team& team, int samples) : team_(&team) {
  // One estimate per distinct model (teams often repeat a robot).
  for (std::size_t i = 0; i < team.members.size(); ++i) {
    double mu = 0.0;
    for (std::size_t j = 0; j < i; ++j) {
      if (team.members[j].robot == team.members[i].robot) mu = max_[j];
    }
    max_.push_back(mu > 0.0 ? mu : estimateMaxManipulability(*team.members[i].robot, samples));
  }
}

double DexterityScale::dexterity(int robot, const kinematics::KinematicsWorkspace& frames) const {
  const auto i = static_cast<std::size_t>(robot);
  if (!(max_[i] > 0.0)) return 0.0;
  RobotJacobian jacobian;
  kinematics::geometricJacobianFromFrames(*team_->members[i].robot, frames, jacobian);
  const double mu = kinematics::manipulabilityFromJacobian(jacobian) / max_[i];
  return std::isfinite(mu) ? std::clamp(mu, 0.0, 1.0) : 0.0;
}

double formationFactor(const MetricContext& context, int robot, const Eigen::Vector3d& base, const Pose& objectPose,
                       double positionSigma, double yawSigma) {
  const Eigen::Vector3d rel = NominalFormation::relativeBase(context.checker->team().graspInWorld(robot, objectPose),
                                                             base.x(), base.y(), base.z());
  const Eigen::Vector3d d = rel - context.formation.offsets[static_cast<std::size_t>(robot)];
  const double yaw = std::remainder(d.z(), 2.0 * std::numbers::pi);
  const double e =
      d.head<2>().squaredNorm() / (positionSigma * positionSigma) + yaw * yaw / (yawSigma * yawSigma);
  return std::exp(-0.5 * e);
}

double clearanceFactor(const MetricContext& context, int robot, const Eigen::Vector3d& base, double safeClearance) {
  return std::clamp(context.checker->baseClearance(robot, base.x(), base.y(), base.z(), safeClearance) / safeClearance, 0.0, 1.0);
}

}  // namespace m3plan::redundancy
