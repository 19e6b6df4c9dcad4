#include "m3plan/planning/base_candidate.hpp"

#include <cmath>

#include "m3plan/kinematics/arm_reach.hpp"
#include "m3plan/kinematics/closed_form_ik.hpp"
#include "m3plan/kinematics/forward_kinematics.hpp"

namespace m3plan::planning {

redundancy::MetricValue safeMetric(const PlanningScene& scene, int robot, const JointVector& q, const Pose& objectPose,
                                   const kinematics::KinematicsWorkspace& frames) {
  redundancy::MetricValue v;
  try {
    v = scene.metric->evaluate({robot, q, frames, objectPose});
  } catch (...) {
    v.ok = false;
    return v;
  }
  const auto inRange = [](double x) { return std::isfinite(x) && x >= 0.0 && x <= 1.0; };
  v.ok = v.ok && inRange(v.value) && inRange(v.dexterity) && inRange(v.formation) && inRange(v.clearance);
  return v;
}

BaseCandidate evaluateBaseCandidate(const PlanningScene& scene, int robot, const Eigen::Vector3d& base,
                                    const Pose& grasp, const Pose& objectPose, const JointVector& armSeed,
                                    const kinematics::IkParams& ik, double bar, double minBaseClearance,
                                    collision::TeamWorkspace& ws) {
  BaseCandidate c;
  const auto& model = *scene.problem->team->members[static_cast<std::size_t>(robot)].robot;
  auto& kws = ws.robots[static_cast<std::size_t>(robot)];
  JointVector seed(model.dof());
  seed << base, armSeed;
  // Most bases Alg. 2 samples that fail IK hold the grasp out of the arm's reach: refusing them
  // from the link lengths saves the solver's attempts (same outcome, IK could not succeed).
  if (!kinematics::armMayReach(model, base, grasp, ik.tolerance)) {
    c.q = seed;
    c.outcome = CandidateOutcome::NoIk;
    return c;
  }
  if (minBaseClearance > 0.0 && scene.checker->baseClearance(robot, base.x(), base.y(), base.z(), minBaseClearance) < minBaseClearance) {
    c.q = seed;
    c.outcome = CandidateOutcome::BaseTooClose;
    return c;
  }
  const auto r = kinematics::solveBaseFixedIk(model, grasp, seed, ik, kws);
  c.q = r.q;
  if (r.status != kinematics::IkStatus::Solved) {
    c.outcome = CandidateOutcome::NoIk;
    return c;
  }
  kinematics::computeLinkPoses(model, c.q, kws);
  c.metric = safeMetric(scene, robot, c.q, objectPose, kws);
  if (!c.metric.ok) {
    c.outcome = CandidateOutcome::MetricFailure;
    return c;
  }
  if (!(c.metric.value > bar)) {
    c.outcome = CandidateOutcome::BelowBar;
    return c;
  }
  const auto& checker = *scene.checker;
  if (checker.robotEnvironmentContact(robot, kws.linkPoses) || checker.selfContact(robot, kws.linkPoses) ||
      checker.robotObjectContact(robot, kws.linkPoses, objectPose)) {
    c.outcome = CandidateOutcome::Collision;
    return c;
  }
  c.outcome = CandidateOutcome::Accepted;
  return c;
}

}  // namespace m3plan::planning
