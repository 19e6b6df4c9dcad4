#pragma once
/// \file
/// \brief Time-optimal parameterization of a path through waypoints under velocity and
/// acceleration limits: the path is a C² cubic spline q(s) through the waypoints (s: chord
/// length), and s(t) is the fastest motion from rest to rest with |q̇_j| ≤ v_j and |q̈_j| ≤ a_j
/// (and a speed limit on coordinate pairs), found by reachability analysis on a grid of s
/// (TOPP-RA: Pham & Pham, "A New Approach to Time-Optimal Path Parameterization Based on
/// Reachability Analysis", IEEE T-RO 2018). Kunz & Stilman's algorithm (RSS 2012, MoveIt's)
/// solves the same problem on a path of straight segments with circular blends; docs/timing.md
/// says why this one.

#include <Eigen/Core>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace m3plan::trajectory {

/// \brief Limits of one coordinate (both > 0; units of the coordinate per s and per s²).
struct CoordinateLimits {
  double velocity = 1.0;
  double acceleration = 1.0;
};

/// \brief A speed limit on the vector of two coordinates (a holonomic base's x and y): its norm
/// stays ≤ velocity, and its acceleration's norm ≤ acceleration (within the inscribed octagon:
/// at most 7.6 % below the circle, in the directions between the octagon's corners).
struct PlanarSpeedLimit {
  int x = 0;
  int y = 1;
  double velocity = 1.0;
  double acceleration = 1.0;
};

/// \brief Tunables of the parameterization.
struct TimeOptimalParams {
  /// \brief Grid stages per waypoint interval: the constraints hold exactly at grid points and
  /// between them to the accuracy of the grid. Default 4.
  int stagesPerSegment = 4;
};

/// \brief A path with its time law s(t): positions, velocities and accelerations at any time.
class TimedPath {
 public:
  /// \brief Total time from rest to rest [s].
  double duration() const { return stageTimes_.empty() ? 0.0 : stageTimes_.back(); }
  /// \brief Time of each input waypoint [s] (duplicates of the previous waypoint share its time).
  const std::vector<double>& waypointTimes() const { return waypointTimes_; }
  /// \brief Number of coordinates.
  int dimension() const { return static_cast<int>(coefficients_.empty() ? 0 : coefficients_.front().rows()); }
  /// \brief q(t), q̇(t), q̈(t); t is clamped to [0, duration()].
  void sample(double t, Eigen::VectorXd& q, Eigen::VectorXd& qd, Eigen::VectorXd& qdd) const;
  /// \brief The waypoint interval the path is in at time t, and how far along it (by path
  /// parameter, in [0, 1]): {k, f} means between input waypoints k and k + 1.
  std::pair<std::size_t, double> intervalAt(double t) const;

 private:
  friend TimedPath parameterizeTimeOptimal(const std::vector<Eigen::VectorXd>&, const std::vector<CoordinateLimits>&,
                                           const std::vector<PlanarSpeedLimit>&, const TimeOptimalParams&);
  /// Spline segment k on [knots_[k], knots_[k+1]]: q = c0 + c1 h + c2 h² + c3 h³, h = s − knot.
  std::vector<double> knots_;
  std::vector<Eigen::Matrix<double, Eigen::Dynamic, 4>> coefficients_;
  /// Grid: s, ṡ² and s̈ of each stage, and the time at which each stage starts (one more: the end).
  std::vector<double> gridS_, gridX_, gridU_, stageTimes_;
  std::vector<double> waypointTimes_;
  /// Path parameter of each input waypoint.
  std::vector<double> waypointS_;
  void evaluate(double s, Eigen::VectorXd& q, Eigen::VectorXd& dq, Eigen::VectorXd& ddq) const;
};

/// \brief The time-optimal rest-to-rest motion along the spline through `waypoints` (all of
/// one dimension n ≥ 1; angles already unwrapped), within `limits` (n entries) and `planar`.
/// Throws std::invalid_argument on mismatched sizes, non-positive or non-finite limits.
TimedPath parameterizeTimeOptimal(const std::vector<Eigen::VectorXd>& waypoints, const std::vector<CoordinateLimits>& limits,
                                  const std::vector<PlanarSpeedLimit>& planar = {}, const TimeOptimalParams& params = {});

/// \brief Where the path through `waypoints` — the spline parameterizeTimeOptimal times — passes
/// at each of `fractions` ∈ [0, 1] of each waypoint interval by path parameter (what
/// TimedPath::intervalAt reports): [f][k] for fraction f and interval k, waypoints.size() − 1
/// points per fraction; a zero-length interval gives its waypoint. One spline for all fractions.
/// Lets a caller check the path between waypoints before timing it.
std::vector<std::vector<Eigen::VectorXd>> pointsWithinIntervals(const std::vector<Eigen::VectorXd>& waypoints,
                                                                std::span<const double> fractions);

}  // namespace m3plan::trajectory
