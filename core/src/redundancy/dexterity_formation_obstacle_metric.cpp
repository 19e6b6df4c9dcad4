#include "m3plan/redundancy/dexterity_formation_obstacle_metric.hpp"

#include <cmath>
#include <random>
#include <stdexcept>

#include "m3plan/kinematics/jacobian.hpp"

namespace m3plan::redundancy {

std::string DexterityFormationObstacleParams::validate() const {
  if (!(formationPositionSigma > 0.0)) return "metric.formation_position_sigma must be > 0";
  if (!(formationYawSigma > 0.0)) return "metric.formation_yaw_sigma must be > 0";
  if (!(safeClearance > 0.0)) return "metric.safe_clearance must be > 0";
  if (manipulabilitySamples < 100) return "metric.manipulability_samples must be ≥ 100";
  return {};
}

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

DexterityFormationObstacleMetric::DexterityFormationObstacleMetric(
    std::shared_ptr<const collision::SceneCollisionChecker> checker, NominalFormation formation,
    DexterityFormationObstacleParams params)
    : checker_(std::move(checker)), formation_(std::move(formation)), params_(params) {
  if (const auto error = params_.validate(); !error.empty()) throw std::invalid_argument(error);
  const auto& team = checker_->team();
  if (static_cast<int>(formation_.offsets.size()) != team.size()) {
    throw std::invalid_argument("metric: the formation has " + std::to_string(formation_.offsets.size()) +
                                " robots, the team " + std::to_string(team.size()));
  }
  // One estimate per distinct model (teams often repeat a robot).
  for (const auto& member : team.members) {
    double mu = 0.0;
    for (std::size_t j = 0; j < maxManipulability_.size(); ++j) {
      if (team.members[j].robot == member.robot) mu = maxManipulability_[j];
    }
    maxManipulability_.push_back(mu > 0.0 ? mu : estimateMaxManipulability(*member.robot, params_.manipulabilitySamples));
  }
}

std::string DexterityFormationObstacleMetric::name() const {
  if (params_.useDexterity && params_.useFormation && params_.useClearance) return "dexterity_formation_obstacle";
  std::string n;
  if (params_.useDexterity) n += "dexterity";
  if (params_.useFormation) n += std::string(n.empty() ? "" : "_") + "formation";
  if (params_.useClearance) n += std::string(n.empty() ? "" : "_") + "obstacle";
  return n.empty() ? "constant" : n;
}

MetricValue DexterityFormationObstacleMetric::evaluate(const MetricInput& in) const {
  MetricValue v;
  const auto i = static_cast<std::size_t>(in.robot);
  const auto& robot = *checker_->team().members[i].robot;

  v.dexterity = 1.0;
  if (params_.useDexterity) {
    RobotJacobian jacobian;
    kinematics::geometricJacobianFromFrames(robot, in.frames, jacobian);
    v.dexterity = std::clamp(kinematics::manipulabilityFromJacobian(jacobian) / maxManipulability_[i], 0.0, 1.0);
  }
  const Eigen::Vector3d base = in.q.head<3>();
  v.formation = formationFactor(in.robot, base, in.objectPose);
  v.clearance = clearanceFactor(in.robot, base);
  v.value = v.dexterity * v.formation * v.clearance;
  v.ok = std::isfinite(v.value);
  return v;
}

double DexterityFormationObstacleMetric::formationFactor(int robot, const Eigen::Vector3d& base,
                                                         const Pose& objectPose) const {
  if (!params_.useFormation) return 1.0;
  const Eigen::Vector3d rel =
      NominalFormation::relativeBase(checker_->team().graspInWorld(robot, objectPose), base.x(), base.y(), base.z());
  const Eigen::Vector3d d = rel - formation_.offsets[static_cast<std::size_t>(robot)];
  const double yaw = std::remainder(d.z(), 2.0 * 3.141592653589793);
  const double e = d.head<2>().squaredNorm() / (params_.formationPositionSigma * params_.formationPositionSigma) +
                   yaw * yaw / (params_.formationYawSigma * params_.formationYawSigma);
  return std::exp(-0.5 * e);
}

double DexterityFormationObstacleMetric::clearanceFactor(int robot, const Eigen::Vector3d& base) const {
  if (!params_.useClearance) return 1.0;
  return std::clamp(checker_->baseClearance(robot, base.x(), base.y(), base.z()) / params_.safeClearance, 0.0, 1.0);
}

double DexterityFormationObstacleMetric::baseUpperBound(const BaseBoundInput& in) const {
  const double f = formationFactor(in.robot, in.base, in.objectPose);
  return f > 0.0 ? f * clearanceFactor(in.robot, in.base) : 0.0;
}

}  // namespace m3plan::redundancy
