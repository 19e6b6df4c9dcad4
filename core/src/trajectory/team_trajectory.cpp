#include "m3plan/trajectory/team_trajectory.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "m3plan/kinematics/forward_kinematics.hpp"

namespace m3plan::trajectory {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

/// Where robot i's coordinates start in the composite vector.
std::vector<Eigen::Index> offsetsOf(const model::Team& team) {
  std::vector<Eigen::Index> start;
  Eigen::Index next = 0;
  for (const auto& m : team.members) {
    start.push_back(next);
    next += m.robot->dof();
  }
  start.push_back(next);
  return start;
}

/// Coordinates that are angles and may wrap: every base yaw and continuous arm joint.
std::vector<bool> wrappingCoordinates(const model::Team& team) {
  std::vector<bool> wraps;
  for (const auto& m : team.members) {
    wraps.insert(wraps.end(), {false, false, true});
    for (const auto& j : m.robot->armJoints()) wraps.push_back(j.continuous);
  }
  return wraps;
}

/// The composite path (robots' coordinates concatenated), each angle unwrapped against the
/// previous waypoint (a continuous joint stepping from π − ε to −π + ε moves 2ε, not 2π − 2ε);
/// offsets[k]: what unwrapping added at waypoint k.
std::vector<Eigen::VectorXd> compositePath(const model::Team& team, const std::vector<std::vector<JointVector>>& configurations,
                                           std::vector<Eigen::VectorXd>& offsets) {
  if (configurations.empty()) throw std::invalid_argument("team timing: no waypoints");
  const auto start = offsetsOf(team);
  const Eigen::Index n = start.back();
  const auto wraps = wrappingCoordinates(team);
  std::vector<Eigen::VectorXd> composite;
  composite.reserve(configurations.size());  // no reallocation: see parameterizeTimeOptimal's points
  offsets.clear();
  offsets.reserve(configurations.size());
  for (std::size_t k = 0; k < configurations.size(); ++k) {
    if (configurations[k].size() != team.members.size()) throw std::invalid_argument("team timing: a waypoint lacks robots");
    Eigen::VectorXd c(n);
    for (std::size_t i = 0; i < team.members.size(); ++i) {
      const JointVector& q = configurations[k][i];
      if (q.size() != team.members[i].robot->dof()) throw std::invalid_argument("team timing: wrong configuration size");
      c.segment(start[i], q.size()) = q;
    }
    Eigen::VectorXd offset = Eigen::VectorXd::Zero(n);
    if (k > 0) {
      for (Eigen::Index j = 0; j < n; ++j) {
        if (!wraps[static_cast<std::size_t>(j)]) continue;
        const double unwrapped = composite.back()[j] + std::remainder(c[j] - composite.back()[j], kTwoPi);
        offset[j] = unwrapped - c[j];
        c[j] = unwrapped;
      }
    }
    composite.push_back(std::move(c));
    offsets.push_back(std::move(offset));
  }
  return composite;
}

}  // namespace

std::string TeamTimingParams::validate() const {
  if (!(velocityScale > 0.0 && velocityScale <= 1.0)) return "velocity_scale must be in (0, 1]";
  if (!(accelerationScale > 0.0 && accelerationScale <= 1.0)) return "acceleration_scale must be in (0, 1]";
  if (grid.stagesPerSegment < 1 || grid.stagesPerSegment > 64) return "stages_per_segment must be in [1, 64]";
  return {};
}

TeamTiming timeTeamPath(const model::Team& team, const std::vector<std::vector<JointVector>>& configurations,
                        const TeamTimingParams& params) {
  if (const auto error = params.validate(); !error.empty()) throw std::invalid_argument("team timing: " + error);
  if (configurations.empty()) throw std::invalid_argument("team timing: no waypoints");
  const auto start = offsetsOf(team);
  TeamTiming timing;
  const std::vector<Eigen::VectorXd> composite = compositePath(team, configurations, timing.offsets);
  std::vector<CoordinateLimits> limits;
  std::vector<PlanarSpeedLimit> planar;
  const double vs = params.velocityScale, as = params.accelerationScale;
  for (std::size_t i = 0; i < team.members.size(); ++i) {
    const auto& robot = *team.members[i].robot;
    const double v = vs * robot.maxLinearVelocity(), a = as * robot.maxLinearAcceleration();
    limits.push_back({v, a});
    limits.push_back({v, a});
    limits.push_back({vs * robot.maxAngularVelocity(), as * robot.maxAngularAcceleration()});
    for (const auto& j : robot.armJoints()) limits.push_back({vs * j.maxVelocity, as * j.maxAcceleration});
    planar.push_back({static_cast<int>(start[i]), static_cast<int>(start[i] + 1), v, a});
  }
  auto path = std::make_shared<TimedPath>(parameterizeTimeOptimal(composite, limits, planar, params.grid));
  timing.times = path->waypointTimes();
  // q̇ and q̈ at each waypoint's time (at a repeated waypoint: at its first occurrence's time).
  Eigen::VectorXd q, qd, qdd;
  for (std::size_t k = 0; k < configurations.size(); ++k) {
    path->sample(timing.times[k], q, qd, qdd);
    std::vector<JointVector> velocities, accelerations;
    for (std::size_t i = 0; i < team.members.size(); ++i) {
      const Eigen::Index dof = team.members[i].robot->dof();
      velocities.push_back(qd.segment(start[i], dof));
      accelerations.push_back(qdd.segment(start[i], dof));
    }
    timing.velocities.push_back(std::move(velocities));
    timing.accelerations.push_back(std::move(accelerations));
  }
  timing.path = std::move(path);
  return timing;
}

ResampledTrajectory resampleTeamPath(const model::Team& team, const TeamTiming& timing, const std::vector<Pose>& objectPath,
                                     double period) {
  if (!timing.path) throw std::invalid_argument("resampling: the path has no timing");
  if (!(period > 0.0) || !std::isfinite(period)) throw std::invalid_argument("resampling: the period must be > 0 s");
  const double duration = timing.path->duration();
  const double count = std::floor(duration / period) + 2.0;
  if (count > 2e5) {
    throw std::invalid_argument("resampling every " + std::to_string(period) + " s would give " +
                                std::to_string(static_cast<long long>(count)) + " samples, more than 200000: a longer period is needed");
  }
  if (objectPath.size() != timing.times.size()) throw std::invalid_argument("resampling: one object pose per waypoint needed");
  const auto start = offsetsOf(team);
  ResampledTrajectory out;
  out.period = period;
  std::vector<kinematics::KinematicsWorkspace> workspaces;
  for (const auto& m : team.members) workspaces.emplace_back(*m.robot);
  Eigen::VectorXd q, qd, qdd;
  for (std::size_t sample = 0;; ++sample) {
    const double t = std::min(duration, static_cast<double>(sample) * period);
    timing.path->sample(t, q, qd, qdd);
    const auto [k, fraction] = timing.path->intervalAt(t);
    const Pose object = objectPath.size() > 1 ? interpolatePose(objectPath[k], objectPath[k + 1], fraction) : objectPath.front();
    // Back to the waypoints' convention for wrapped angles (exact at the waypoints themselves).
    q -= timing.offsets[fraction >= 1.0 && k + 1 < timing.offsets.size() ? k + 1 : k];
    std::vector<JointVector> positions, velocities, accelerations;
    for (std::size_t i = 0; i < team.members.size(); ++i) {
      const auto& robot = *team.members[i].robot;
      const Eigen::Index dof = robot.dof();
      positions.push_back(q.segment(start[i], dof));
      velocities.push_back(qd.segment(start[i], dof));
      accelerations.push_back(qdd.segment(start[i], dof));
      const Pose& tip = kinematics::endEffectorPose(robot, positions.back(), workspaces[i]);
      const Vector6 error = poseError(team.graspInWorld(static_cast<int>(i), object), tip);
      out.maxPositionResidual = std::max(out.maxPositionResidual, error.head<3>().norm());
      out.maxOrientationResidual = std::max(out.maxOrientationResidual, error.tail<3>().norm());
    }
    out.times.push_back(t);
    out.objectPoses.push_back(object);
    out.positions.push_back(std::move(positions));
    out.velocities.push_back(std::move(velocities));
    out.accelerations.push_back(std::move(accelerations));
    if (t >= duration) break;
  }
  return out;
}

std::vector<std::vector<std::vector<JointVector>>> teamPointsWithinIntervals(
    const model::Team& team, const std::vector<std::vector<JointVector>>& configurations, std::span<const double> fractions) {
  std::vector<Eigen::VectorXd> offsets;
  const std::vector<Eigen::VectorXd> composite = compositePath(team, configurations, offsets);
  const auto start = offsetsOf(team);
  const auto points = pointsWithinIntervals(composite, fractions);
  std::vector<std::vector<std::vector<JointVector>>> out(points.size());
  for (std::size_t f = 0; f < points.size(); ++f) {
    out[f].reserve(points[f].size());
    for (std::size_t k = 0; k < points[f].size(); ++k) {
      const Eigen::VectorXd q = points[f][k] - offsets[k];  // back to waypoint k's convention for wrapped angles
      std::vector<JointVector> robots;
      for (std::size_t i = 0; i < team.members.size(); ++i) robots.push_back(q.segment(start[i], team.members[i].robot->dof()));
      out[f].push_back(std::move(robots));
    }
  }
  return out;
}

}  // namespace m3plan::trajectory
