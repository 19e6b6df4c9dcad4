#include "m3plan/redundancy/path_smoothing.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "m3plan/collision/state_check.hpp"
#include "m3plan/kinematics/forward_kinematics.hpp"
#include "m3plan/planning/base_candidate.hpp"
#include "wavefront.hpp"

namespace m3plan::redundancy {

std::string SmoothingParams::validate() const {
  if (passes < 0 || passes > 100) return "smoothing.passes must be in [0, 100]";
  if (!(blend > 0.0 && blend <= 1.0)) return "smoothing.blend must be in (0, 1]";
  if (!(metricFloor >= 0.0 && metricFloor <= 1.0)) return "smoothing.metric_floor must be in [0, 1]";
  return {};
}

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

/// One step of the smoothing: robot i at interior waypoint k, against its neighbours' and the
/// other robots' configurations as they are. Returns whether the change was kept.
bool smoothWaypoint(const planning::PlanningScene& scene, const std::vector<Pose>& objectPath,
                    std::vector<std::vector<JointVector>>& configurations, std::vector<std::vector<MetricValue>>& metrics,
                    const TrackingParams& tracking, const SmoothingParams& params, int i, std::size_t k, collision::TeamWorkspace& ws) {
  const auto& team = *scene.problem->team;
  const auto index = static_cast<std::size_t>(i);
  const auto& model = *team.members[index].robot;
  auto& kws = ws.robots[index];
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
  const auto ik = kinematics::solveIk(model, team.graspInWorld(i, objectPose), seed, kinematics::IkMode::BaseFixed, tracking.ik, kws);
  if (ik.status != kinematics::IkStatus::Solved) return false;
  const JointVector& q = ik.q;
  if (!withinStepLimits(before, q, tracking) || !withinStepLimits(q, after, tracking)) return false;
  // Only a change that straightens the path: its second difference must shrink.
  const auto bend = [&](const JointVector& middle) {
    JointVector d = before + after - 2.0 * middle;
    d[2] = std::remainder(after[2] - middle[2], kTwoPi) - std::remainder(middle[2] - before[2], kTwoPi);
    return d.squaredNorm();
  };
  if (!(bend(q) < bend(current))) return false;
  if (!baseClearEnough(scene, i, q, tracking)) return false;
  kinematics::computeFrames(model, q, kws);
  const MetricValue m = planning::safeMetric(scene, i, q, objectPose, kws);
  const MetricValue& old = metrics[k][index];
  if (!m.ok || m.value < std::min(old.value, params.metricFloor)) return false;
  if (!robotFree(scene, i, q, objectPose, ws)) return false;
  std::vector<JointVector> atWaypoint = configurations[k];
  atWaypoint[index] = q;
  if (collision::firstRobotPairContact(*scene.checker, atWaypoint, ws)) return false;
  configurations[k][index] = q;
  metrics[k][index] = m;
  return true;
}

}  // namespace

long smoothJointPaths(const planning::PlanningScene& scene, const std::vector<Pose>& objectPath,
                      std::vector<std::vector<JointVector>>& configurations, std::vector<std::vector<MetricValue>>& metrics,
                      const TrackingParams& tracking, const SmoothingParams& params, int threads, const std::atomic<bool>* cancel) {
  const auto& team = *scene.problem->team;
  const std::size_t waypoints = configurations.size();
  if (waypoints < 3 || params.passes == 0) return 0;
  // A step reads its robot's neighbours and every robot at its waypoint (the pair check), and
  // writes its robot there: the wavefront's contract, so threads change nothing in the result.
  const int workers = std::clamp(threads, 1, team.size());
  std::vector<collision::TeamWorkspace> workspaces;
  workspaces.reserve(static_cast<std::size_t>(workers));
  for (int w = 0; w < workers; ++w) workspaces.emplace_back(team);
  std::atomic<long> kept{0};
  detail::forEachStepInLoopOrder(params.passes, team.size(), static_cast<long>(waypoints) - 2, workers, [&](int, int i, long step) {
    if (cancel && cancel->load(std::memory_order_relaxed)) return false;
    auto& ws = workspaces[static_cast<std::size_t>(i % workers)];  // robot i's steps all run on thread i mod workers
    if (smoothWaypoint(scene, objectPath, configurations, metrics, tracking, params, i, static_cast<std::size_t>(step) + 1, ws)) {
      kept.fetch_add(1, std::memory_order_relaxed);
    }
    return true;
  });
  return kept.load();
}

}  // namespace m3plan::redundancy
