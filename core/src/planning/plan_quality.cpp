#include "m3plan/planning/plan_quality.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace m3plan::planning {

namespace {

/// The q-quantile of sorted values, nearest rank.
double nearestRank(const std::vector<double>& sorted, double q) {
  const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(sorted.size())));
  return sorted[std::min(sorted.size() - 1, rank == 0 ? 0 : rank - 1)];
}

double yawOf(const Pose& pose) { return std::atan2(pose.linear()(1, 0), pose.linear()(0, 0)); }

}  // namespace

WaypointStatistics waypointStatistics(std::vector<double> values) {
  WaypointStatistics s;
  if (values.empty()) return s;
  std::sort(values.begin(), values.end());
  s.min = values.front();
  s.p5 = nearestRank(values, 0.05);
  s.median = nearestRank(values, 0.5);
  return s;
}

PlanQuality measurePlanQuality(const std::vector<Pose>& objectPath, const std::vector<double>& times,
                               const std::vector<std::vector<redundancy::MetricValue>>& metrics,
                               const std::vector<std::size_t>& checkedWaypoints, double threshold) {
  PlanQuality q;
  if (!times.empty()) q.executionSeconds = times.back();
  const std::size_t n = objectPath.size();
  std::vector<double> travelled(n, 0.0), yaw(n, 0.0);
  for (std::size_t k = 0; k < n; ++k) {
    yaw[k] = yawOf(objectPath[k]);
    if (k == 0) continue;
    // Unwrapped: each waypoint's yaw is the previous one plus the shortest turn to it.
    yaw[k] = yaw[k - 1] + std::remainder(yaw[k] - yaw[k - 1], 2.0 * std::numbers::pi);
    const double step = (objectPath[k].translation() - objectPath[k - 1].translation()).norm();
    q.pathLength += step;
    travelled[k] = travelled[k - 1] + step;
    q.rotation += rotationLog(objectPath[k].linear() * objectPath[k - 1].linear().transpose()).norm();
  }
  if (n > 1) {
    const double needed = std::remainder(yawOf(objectPath.back()) - yaw.front(), 2.0 * std::numbers::pi);
    for (std::size_t k = 0; k < n; ++k) {
      // Fraction of the translation done; a turn in place counts by waypoints.
      const double s = q.pathLength > 1e-9 ? travelled[k] / q.pathLength : static_cast<double>(k) / static_cast<double>(n - 1);
      // Headings compared as angles: a path that winds the long way round to the goal's heading
      // is at most π off (opposite), and not off at all where it arrives.
      const double off = std::remainder(yaw[k] - (yaw.front() + s * needed), 2.0 * std::numbers::pi);
      q.maxYawExcursion = std::max(q.maxYawExcursion, std::abs(off));
    }
  }
  std::vector<double> team;
  std::vector<std::vector<double>> robots;
  for (const auto& waypoint : metrics) {
    if (waypoint.empty()) continue;
    double least = 1.0;
    if (robots.size() < waypoint.size()) robots.resize(waypoint.size());
    for (std::size_t i = 0; i < waypoint.size(); ++i) {
      least = std::min(least, waypoint[i].value);
      robots[i].push_back(waypoint[i].value);
    }
    team.push_back(least);
  }
  std::vector<double> checked;
  for (const std::size_t k : checkedWaypoints) {
    if (k >= metrics.size() || metrics[k].empty()) continue;
    double least = 1.0;
    for (const auto& m : metrics[k]) least = std::min(least, m.value);
    checked.push_back(least);
    if (!(least > threshold)) ++q.checkedStatesNotAboveThreshold;
  }
  q.checkedStates = static_cast<int>(checked.size());
  q.checkedStateMetric = waypointStatistics(std::move(checked));
  q.teamMetric = waypointStatistics(std::move(team));
  for (auto& values : robots) q.robotMetric.push_back(waypointStatistics(std::move(values)));
  return q;
}

}  // namespace m3plan::planning
