#include "m3plan/redundancy/grasp_tracking.hpp"

#include <algorithm>
#include <cmath>

#include "m3plan/kinematics/forward_kinematics.hpp"
#include "m3plan/redundancy/nominal_formation.hpp"

namespace m3plan::redundancy {

std::string TrackingParams::validate() const {
  if (const auto e = ik.validate(); !e.empty()) return "tracking." + e;
  if (!(maxJointStep > 0.0)) return "tracking.max_joint_step must be > 0";
  if (!(maxBaseStep > 0.0)) return "tracking.max_base_step must be > 0";
  if (!(recentering >= 0.0 && recentering <= 1.0)) return "tracking.recentering must be in [0, 1]";
  if (!(minBaseClearance >= 0.0 && minBaseClearance <= 10.0)) return "tracking.min_base_clearance must be in [0, 10] m";
  return {};
}

bool baseClearEnough(const planning::PlanningScene& scene, int robot, const JointVector& q, const TrackingParams& params) {
  return params.minBaseClearance <= 0.0 || scene.checker->baseClearance(robot, q[0], q[1], q[2], params.minBaseClearance) >= params.minBaseClearance;
}

bool withinStepLimits(const JointVector& previous, const JointVector& next, const TrackingParams& params) {
  if ((next.head<2>() - previous.head<2>()).norm() > params.maxBaseStep) return false;
  if (std::abs(std::remainder(next[2] - previous[2], 2.0 * 3.141592653589793)) > params.maxJointStep) return false;
  const auto n = next.size() - kBaseDof;
  return (next.tail(n) - previous.tail(n)).cwiseAbs().maxCoeff() <= params.maxJointStep;
}

bool robotFree(const planning::PlanningScene& scene, int robot, const JointVector& q, const Pose& objectPose,
               collision::TeamWorkspace& ws, std::span<const collision::DynamicObstacle> dynamic) {
  const auto& model = *scene.problem->team->members[static_cast<std::size_t>(robot)].robot;
  auto& kws = ws.robots[static_cast<std::size_t>(robot)];
  kinematics::computeLinkPoses(model, q, kws);
  const auto& checker = *scene.checker;
  for (const auto& o : dynamic) {
    if (checker.robotSphereContact(robot, kws.linkPoses, o.centre, o.radius)) return false;
  }
  return !checker.robotEnvironmentContact(robot, kws.linkPoses) && !checker.selfContact(robot, kws.linkPoses) &&
         !checker.robotObjectContact(robot, kws.linkPoses, objectPose);
}

TrackResult trackGrasp(const planning::PlanningScene& scene, int robot, const JointVector& previous,
                       const Pose& previousGrasp, const Pose& grasp, const Pose& objectPose,
                       const Eigen::Vector3d& nominalOffset, const TrackingParams& params,
                       collision::TeamWorkspace& ws, std::span<const collision::DynamicObstacle> dynamic) {
  TrackResult result;
  const auto& model = *scene.problem->team->members[static_cast<std::size_t>(robot)].robot;
  auto& kws = ws.robots[static_cast<std::size_t>(robot)];
  const Eigen::Vector3d offset = NominalFormation::relativeBase(previousGrasp, previous[0], previous[1], previous[2]);
  Eigen::Vector3d recentred = offset + params.recentering * (nominalOffset - offset);
  recentred.z() = offset.z() + params.recentering * std::remainder(nominalOffset.z() - offset.z(), 2.0 * 3.141592653589793);

  // The reason reported is the furthest any attempt got (IK, step limits, clearance, collision):
  // the last attempt's own reason would hide that the others all hit, say, a person.
  enum class Stage { Ik, Step, Clearance, Collision, DynamicCollision };
  Stage furthest = Stage::Ik;
  const auto reached = [&furthest](Stage s) { furthest = std::max(furthest, s); };
  auto attempt = [&](const JointVector& seed, kinematics::IkMode mode) {
    const auto ik = kinematics::solveIk(model, grasp, seed, mode, params.ik, kws);
    if (ik.status != kinematics::IkStatus::Solved) return false;
    if (!withinStepLimits(previous, ik.q, params)) {
      reached(Stage::Step);
      return false;
    }
    if (!baseClearEnough(scene, robot, ik.q, params)) {
      reached(Stage::Clearance);
      return false;
    }
    if (!robotFree(scene, robot, ik.q, objectPose, ws, dynamic)) {
      // Free of everything static: the dynamic obstacles are in the way.
      reached(!dynamic.empty() && robotFree(scene, robot, ik.q, objectPose, ws, {}) ? Stage::DynamicCollision : Stage::Collision);
      return false;
    }
    result.ok = true;
    result.q = ik.q;
    return true;
  };
  // 1. Carry the base with the grasp, easing back towards the formation; 2. carry it rigidly;
  // 3. let whole-body IK move base and arm together from where they were.
  JointVector seed = previous;
  seed.head<3>() = NominalFormation::absoluteBase(grasp, recentred);
  if (attempt(seed, kinematics::IkMode::BaseFixed)) return result;
  if (params.recentering > 0.0) {
    seed.head<3>() = NominalFormation::absoluteBase(grasp, offset);
    if (attempt(seed, kinematics::IkMode::BaseFixed)) return result;
  }
  if (attempt(previous, kinematics::IkMode::WholeBody)) return result;
  // 4. Blocked in every direction IK prefers: try a few small base moves within the step limit
  //    (deterministic, spread around the carried base).
  const Eigen::Vector3d carried = NominalFormation::absoluteBase(grasp, offset);
  for (int k = 0; k < 8; ++k) {
    const double angle = k * 0.7853981633974483;
    seed.head<3>() = carried + Eigen::Vector3d(0.5 * params.maxBaseStep * std::cos(angle),
                                               0.5 * params.maxBaseStep * std::sin(angle),
                                               (k % 2 ? 0.5 : -0.5) * params.maxJointStep);
    if (attempt(seed, kinematics::IkMode::BaseFixed)) return result;
  }
  switch (furthest) {
    case Stage::Ik: result.reason = "IK lost the grasp"; break;
    case Stage::Step: result.reason = "step too large"; break;
    case Stage::Clearance: result.reason = "base closer than the minimum clearance to an obstacle"; break;
    case Stage::Collision: result.reason = "collision"; break;
    case Stage::DynamicCollision: result.reason = "collision with a dynamic obstacle"; break;
  }
  return result;
}

}  // namespace m3plan::redundancy
