#include "m3plan/planning/path_validation.hpp"

#include <cmath>
#include <cstdio>
#include <limits>

#include "../redundancy/parallel_ranges.hpp"
#include "m3plan/collision/state_check.hpp"

namespace m3plan::planning {

PathValidation validateCompositePath(const PlanningScene& scene, const std::vector<Pose>& objectPath,
                                     const std::vector<std::vector<JointVector>>& configurations, double tolerance,
                                     const redundancy::TrackingParams& stepLimits, int threads) {
  PathValidation v;
  const auto& team = *scene.problem->team;
  v.waypoints = static_cast<int>(objectPath.size());
  PathCheck closedChain{"closed_chain", true, 0.0, "m", ""}, collision{"collision", true, 0.0, "count", ""},
      limits{"joint_limits", true, 0.0, "count", ""}, continuity{"continuity", true, 0.0, "rad", ""},
      bounds{"object_bounds", true, 0.0, "count", ""}, clearance{"base_clearance", true, 0.0, "m", ""};
  auto fail = [&](PathCheck& c, const std::string& what) {
    if (c.passed) c.detail = what;
    c.passed = false;
    if (v.firstFailure.empty()) v.firstFailure = what;
  };
  if (objectPath.empty() || configurations.size() != objectPath.size()) {
    v.firstFailure = "the path has " + std::to_string(objectPath.size()) + " object poses and " +
                     std::to_string(configurations.size()) + " configurations";
    return v;
  }
  // Each waypoint is checked on its own, split over threads; the results are then read in order,
  // so that the report (and its first failure) does not depend on the thread count.
  const std::size_t count = objectPath.size();
  std::vector<collision::StateReport> reports(count);
  // Each robot's base clearance at each waypoint (NaN for a configuration without a base).
  const auto robots = static_cast<std::size_t>(team.size());
  std::vector<double> clearances(count * robots, std::numeric_limits<double>::quiet_NaN());
  redundancy::detail::forEachRange(count, threads, [&](std::size_t begin, std::size_t end) {
    collision::TeamWorkspace ws(team);
    for (std::size_t k = begin; k < end; ++k) {
      reports[k] = collision::checkCompositeState(*scene.checker, objectPath[k], configurations[k], tolerance,
                                                  &scene.problem->objectBounds, ws);
      for (int i = 0; i < team.size() && i < static_cast<int>(configurations[k].size()); ++i) {
        const JointVector& q = configurations[k][static_cast<std::size_t>(i)];
        if (q.size() >= kBaseDof) clearances[k * robots + static_cast<std::size_t>(i)] = scene.checker->baseClearance(i, q[0], q[1], q[2]);
      }
    }
  });
  v.minBaseClearance = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < count; ++k) {
    const std::string at = "waypoint " + std::to_string(k) + ": ";
    const auto& report = reports[k];
    v.maxPositionResidual = std::max(v.maxPositionResidual, report.maxPositionResidual);
    v.maxOrientationResidual = std::max(v.maxOrientationResidual, report.maxOrientationResidual);
    for (const auto& issue : report.issues) {
      switch (issue.fault) {
        case collision::StateFault::ClosedChain:
        case collision::StateFault::BadConfiguration: fail(closedChain, at + issue.message); break;
        case collision::StateFault::JointLimits:
          ++v.limitViolations;
          fail(limits, at + issue.message);
          break;
        case collision::StateFault::ObjectOutOfBounds:
        case collision::StateFault::BaseOutOfWorkspace: fail(bounds, at + issue.message); break;
        default:
          ++v.collisions;
          fail(collision, at + issue.message);
      }
    }
    for (int i = 0; i < team.size() && i < static_cast<int>(configurations[k].size()); ++i) {
      const JointVector& q = configurations[k][static_cast<std::size_t>(i)];
      if (q.size() >= kBaseDof) {
        const double d = clearances[k * robots + static_cast<std::size_t>(i)];
        v.minBaseClearance = std::min(v.minBaseClearance, d);
        if (d < stepLimits.minBaseClearance) {
          char buf[200];
          std::snprintf(buf, sizeof buf, "robot '%s': base %.3f m from an obstacle or the workspace edge (minimum %.3f m)",
                        team.members[static_cast<std::size_t>(i)].name.c_str(), d, stepLimits.minBaseClearance);
          fail(clearance, at + buf);
        }
      }
      if (k == 0 || q.size() != configurations[k - 1][static_cast<std::size_t>(i)].size()) continue;
      const JointVector& p = configurations[k - 1][static_cast<std::size_t>(i)];
      const double base = (q.head<2>() - p.head<2>()).norm();
      double joint = std::abs(std::remainder(q[2] - p[2], 2.0 * 3.141592653589793));
      if (q.size() > kBaseDof) joint = std::max(joint, (q.tail(q.size() - kBaseDof) - p.tail(p.size() - kBaseDof)).cwiseAbs().maxCoeff());
      v.maxBaseStep = std::max(v.maxBaseStep, base);
      v.maxJointStep = std::max(v.maxJointStep, joint);
      if (base > stepLimits.maxBaseStep + 1e-9 || joint > stepLimits.maxJointStep + 1e-9) {
        char buf[160];
        std::snprintf(buf, sizeof buf, "robot '%s' jumps between waypoints %zu and %zu (base %.3f m, joint %.3f rad)",
                      team.members[static_cast<std::size_t>(i)].name.c_str(), k - 1, k, base, joint);
        fail(continuity, buf);
      }
    }
  }
  closedChain.worst = v.maxPositionResidual;
  collision.worst = v.collisions;
  limits.worst = v.limitViolations;
  continuity.worst = v.maxJointStep;
  clearance.worst = v.minBaseClearance;
  v.checks = {closedChain, collision, limits, continuity, bounds, clearance};
  v.valid = v.firstFailure.empty();
  return v;
}

}  // namespace m3plan::planning
