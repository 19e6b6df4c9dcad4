#include "m3plan/redundancy/path_smoothing.hpp"

#include <cmath>
#include <numbers>

#include "m3plan/collision/state_check.hpp"
#include "m3plan/kinematics/forward_kinematics.hpp"
#include "m3plan/planning/base_candidate.hpp"

namespace m3plan::redundancy {

std::string SmoothingParams::validate() const {
  if (passes < 0 || passes > 100) return "smoothing.passes must be in [0, 100]";
  if (!(blend > 0.0 && blend <= 1.0)) return "smoothing.blend must be in (0, 1]";
  if (!(metricFloor >= 0.0 && metricFloor <= 1.0)) return "smoothing.metric_floor must be in [0, 1]";
  return {};
}

long smoothJointPaths(const planning::PlanningScene& scene, const std::vector<Pose>& objectPath,
                      std::vector<std::vector<JointVector>>& configurations, std::vector<std::vector<MetricValue>>& metrics,
                      const TrackingParams& tracking, const SmoothingParams& params, const std::atomic<bool>* cancel) {
  const auto& team = *scene.problem->team;
  const std::size_t waypoints = configurations.size();
  if (waypoints < 3 || params.passes == 0) return 0;
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  collision::TeamWorkspace ws(team);
  long kept = 0;
  for (int pass = 0; pass < params.passes; ++pass) {
    for (int i = 0; i < team.size(); ++i) {
      const auto index = static_cast<std::size_t>(i);
      const auto& model = *team.members[index].robot;
      auto& kws = ws.robots[index];
      for (std::size_t k = 1; k + 1 < waypoints; ++k) {
        if (cancel && cancel->load(std::memory_order_relaxed)) return kept;
        const JointVector& before = configurations[k - 1][index];
        const JointVector& after = configurations[k + 1][index];
        const JointVector& current = configurations[k][index];
        // The neighbours' mean (yaw through the shorter turn), and the base part of the way to it.
        JointVector seed = 0.5 * (before + after);
        seed[2] = before[2] + 0.5 * std::remainder(after[2] - before[2], kTwoPi);
        Eigen::Vector3d base = current.head<3>() + params.blend * (seed.head<3>() - current.head<3>());
        base[2] = current[2] + params.blend * std::remainder(seed[2] - current[2], kTwoPi);
        seed.head<3>() = base;
        const Pose& objectPose = objectPath[k];
        const auto ik = kinematics::solveIk(model, team.graspInWorld(i, objectPose), seed, kinematics::IkMode::BaseFixed,
                                            tracking.ik, kws);
        if (ik.status != kinematics::IkStatus::Solved) continue;
        const JointVector& q = ik.q;
        if (!withinStepLimits(before, q, tracking) || !withinStepLimits(q, after, tracking)) continue;
        // Only a change that straightens the path: its second difference must shrink.
        const auto bend = [&](const JointVector& middle) {
          JointVector d = before + after - 2.0 * middle;
          d[2] = std::remainder(after[2] - middle[2], kTwoPi) - std::remainder(middle[2] - before[2], kTwoPi);
          return d.squaredNorm();
        };
        if (!(bend(q) < bend(current))) continue;
        if (!baseClearEnough(scene, i, q, tracking)) continue;
        kinematics::computeFrames(model, q, kws);
        const MetricValue m = planning::safeMetric(scene, i, q, objectPose, kws);
        const MetricValue& old = metrics[k][index];
        if (!m.ok || m.value < std::min(old.value, params.metricFloor)) continue;
        if (!robotFree(scene, i, q, objectPose, ws)) continue;
        std::vector<JointVector> atWaypoint = configurations[k];
        atWaypoint[index] = q;
        if (collision::firstRobotPairContact(*scene.checker, atWaypoint, ws)) continue;
        configurations[k][index] = q;
        metrics[k][index] = m;
        ++kept;
      }
    }
  }
  return kept;
}

}  // namespace m3plan::redundancy
