#pragma once
/// \file
/// \brief One time law for the whole team: the robots are rigidly coupled through the object, so
/// their composite path (every base and arm) gets a single s(t) — time-optimal under every
/// robot's velocity and acceleration limits — and the team arrives together. Also resampling at
/// a fixed control period with the closed chain measured at every sample.

#include <memory>
#include <span>
#include <string>
#include <vector>

#include "m3plan/math/pose.hpp"
#include "m3plan/model/team.hpp"
#include "m3plan/trajectory/time_optimal_parameterization.hpp"

namespace m3plan::trajectory {

/// \brief Tunables of the team's timing.
struct TeamTimingParams {
  /// \brief Fraction of every velocity limit used, in (0, 1]. Default 1.
  double velocityScale = 1.0;
  /// \brief Fraction of every acceleration limit used, in (0, 1]. Default 1.
  double accelerationScale = 1.0;
  /// \brief Grid of the parameterization (stages per waypoint interval).
  TimeOptimalParams grid;

  /// \brief Empty when valid, else a message naming the bad field.
  std::string validate() const;
};

/// \brief The timed composite path: per waypoint k and robot i, q̇ and q̈ (same coordinate
/// order as the configurations), and the time law for resampling.
struct TeamTiming {
  std::vector<double> times;                              ///< per waypoint [s]
  std::vector<std::vector<JointVector>> velocities;       ///< [k][i]
  std::vector<std::vector<JointVector>> accelerations;    ///< [k][i]
  /// \brief The composite path in time (robots' coordinates concatenated, angles unwrapped).
  std::shared_ptr<const TimedPath> path;
  /// \brief offsets[k]: what unwrapping added to each composite coordinate at waypoint k.
  std::vector<Eigen::VectorXd> offsets;
};

/// \brief Times the team's path configurations[k][i] (robot i at waypoint k) time-optimally:
/// base speed (norm) and yaw rate, arm joint velocities (URDF) and the accelerations of the robot
/// descriptions, scaled. Throws std::invalid_argument on a malformed path or bad params.
TeamTiming timeTeamPath(const model::Team& team, const std::vector<std::vector<JointVector>>& configurations,
                        const TeamTimingParams& params = {});

/// \brief Each robot's configuration where the team's timed path passes at each of `fractions` of
/// each waypoint interval ([f][k][i] for fraction f and the interval from waypoint k to k + 1):
/// the interpolation that timeTeamPath's time law follows, so the closed chain can be checked
/// between waypoints.
std::vector<std::vector<std::vector<JointVector>>> teamPointsWithinIntervals(
    const model::Team& team, const std::vector<std::vector<JointVector>>& configurations, std::span<const double> fractions);

/// \brief The team's trajectory sampled every `period` seconds, from 0 to its end (the end
/// always included), with the closed chain measured at every sample.
struct ResampledTrajectory {
  double period = 0.0;
  std::vector<double> times;
  std::vector<Pose> objectPoses;                          ///< the object between waypoints (interpolated)
  std::vector<std::vector<JointVector>> positions;        ///< [sample][robot]
  std::vector<std::vector<JointVector>> velocities;       ///< [sample][robot]
  std::vector<std::vector<JointVector>> accelerations;    ///< [sample][robot]
  /// \brief Worst closed-chain residual over samples and robots: each tip against its grasp on
  /// the interpolated object pose [m] and [rad].
  double maxPositionResidual = 0.0;
  double maxOrientationResidual = 0.0;
};

/// \brief Samples `timing` every `period` seconds (> 0; at most 200 000 samples, else
/// std::invalid_argument). `objectPath` is the plan's object pose per waypoint.
ResampledTrajectory resampleTeamPath(const model::Team& team, const TeamTiming& timing, const std::vector<Pose>& objectPath,
                                     double period);

}  // namespace m3plan::trajectory
