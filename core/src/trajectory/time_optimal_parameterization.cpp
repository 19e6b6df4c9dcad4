// TOPP-RA on a cubic spline (see the header): a backward pass computes, at each grid point, the
// largest ṡ² from which the end can still be reached at rest (the controllable set's upper end);
// a forward pass then accelerates as hard as the constraints and that set allow.

#include "m3plan/trajectory/time_optimal_parameterization.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace m3plan::trajectory {
namespace {

/// One constraint lo ≤ a·u + b·x ≤ hi on a stage's (u = s̈, x = ṡ²) with a ≠ 0, as the two
/// bounds on u it gives, both affine in x: low + beta·x ≤ u ≤ high + beta·x. (Divided out once:
/// the passes evaluate each bound several times.)
struct BoundPair {
  double low, high, beta;
};

/// A stage's constraints: the bounds on u, and the largest x that those u has no say in allow
/// (with the velocity bound).
struct StageBounds {
  std::vector<BoundPair> pairs;
  double xCap = 0.0;
};

/// Adds lo ≤ a·u + b·x ≤ hi (lo < 0 < hi) to a stage's bounds.
void addConstraint(StageBounds& stage, double a, double b, double lo, double hi) {
  if (std::abs(a) < 1e-12) {
    // u has no say: b·x within [lo, hi], x ≥ 0.
    if (b > 1e-15) stage.xCap = std::min(stage.xCap, hi / b);
    if (b < -1e-15) stage.xCap = std::min(stage.xCap, lo / b);
    return;
  }
  const double inv = 1.0 / a;
  stage.pairs.push_back(a > 0.0 ? BoundPair{lo * inv, hi * inv, -b * inv} : BoundPair{hi * inv, lo * inv, -b * inv});
}

/// The largest u allowed at x ≤ xCap by the stage's bounds and by x + 2Δu ≤ xNext.
double largestU(const StageBounds& stage, double delta, double x, double xNext) {
  double hi = (xNext - x) / (2.0 * delta);
  for (const auto& p : stage.pairs) hi = std::min(hi, p.high + p.beta * x);
  return hi;
}

/// The largest x in [0, xCap] at which some u satisfies the stage's bounds and
/// 0 ≤ x + 2Δu ≤ xNext (x = 0 always does). For each x the allowed u lie between the largest of
/// the lower bounds and the smallest of the upper bounds, each affine in x; their gap g(x) is the
/// minimum of affine functions, so concave. From x = xCap, while g(x) < 0, x moves to the root
/// of the affine function active at x (it lies above g, so the root lies between x* and x): each
/// step activates another pair of bounds, and x* comes in a few steps.
double largestFeasibleX(const StageBounds& stage, double delta, double xNext) {
  double x = std::max(stage.xCap, 0.0);
  const double inv = 1.0 / (2.0 * delta);
  for (int step = 0; step < 200 && x > 0.0; ++step) {
    // Lower bounds: u ≥ −x/(2Δ) and each constraint's; upper: u ≤ (xNext − x)/(2Δ) and each's.
    double lowA = 0.0, lowB = -inv, highA = xNext * inv, highB = -inv;
    double low = lowA + lowB * x, high = highA + highB * x;
    for (const auto& p : stage.pairs) {
      if (const double v = p.low + p.beta * x; v > low) {
        low = v;
        lowA = p.low;
        lowB = p.beta;
      }
      if (const double v = p.high + p.beta * x; v < high) {
        high = v;
        highA = p.high;
        highB = p.beta;
      }
    }
    if (low <= high + 1e-12 * std::max(1.0, std::abs(high))) return x;
    // Root of (highA + highB x) − (lowA + lowB x); it decreases at x (g(x) < 0 ≤ g(0)).
    const double slope = highB - lowB;
    const double root = slope < 0.0 ? (lowA - highA) / slope : 0.0;
    x = std::clamp(root, 0.0, x * (1.0 - 1e-12));
  }
  return std::max(x, 0.0);
}

/// The chord-length cubic Hermite spline through the waypoints that the parameterization times:
/// knots at the cumulative chord length (a waypoint equal to the previous one shares its knot
/// and its time: pointOf maps waypoints to distinct points), finite-difference tangents
/// (Catmull–Rom on uneven knots) — local, so an uneven waypoint does not ripple along the path
/// the way a global spline's does. One point only: a constant segment on [0, 1].
struct HermiteSpline {
  std::vector<double> knots;
  std::vector<Eigen::Matrix<double, Eigen::Dynamic, 4>> coefficients;
  std::vector<std::size_t> pointOf;
  bool singlePoint = false;
};

HermiteSpline hermiteThrough(const std::vector<Eigen::VectorXd>& waypoints) {
  HermiteSpline spline;
  const Eigen::Index n = waypoints.front().size();
  // Reserved: a growing std::vector<VectorXd> reallocates through std::vector's out-of-line
  // _M_realloc_insert, which the dynamic linker may take from libompl (it exports that
  // instantiation); under ASan, Eigen's allocation scheme differs between instrumented and
  // uninstrumented code (__SANITIZE_ADDRESS__ switches Eigen to its own aligned malloc), and an
  // element allocated there and freed here was a heap-buffer-overflow report.
  std::vector<Eigen::VectorXd> points;
  points.reserve(waypoints.size());
  points.push_back(waypoints.front());
  spline.pointOf.assign(waypoints.size(), 0);
  spline.knots.push_back(0.0);
  for (std::size_t k = 1; k < waypoints.size(); ++k) {
    const double chord = (waypoints[k] - points.back()).norm();
    if (chord > 1e-12) {
      points.push_back(waypoints[k]);
      spline.knots.push_back(spline.knots.back() + chord);
    }
    spline.pointOf[k] = points.size() - 1;
  }
  const std::size_t m = points.size() - 1;
  if (m == 0) {
    Eigen::Matrix<double, Eigen::Dynamic, 4> c = Eigen::Matrix<double, Eigen::Dynamic, 4>::Zero(n, 4);
    c.col(0) = points.front();
    spline.coefficients.push_back(c);
    spline.knots.push_back(1.0);
    spline.singlePoint = true;
    return spline;
  }
  std::vector<double> h(m);
  for (std::size_t k = 0; k < m; ++k) h[k] = spline.knots[k + 1] - spline.knots[k];
  std::vector<Eigen::VectorXd> tangents(m + 1);
  tangents[0] = (points[1] - points[0]) / h[0];
  tangents[m] = (points[m] - points[m - 1]) / h[m - 1];
  for (std::size_t k = 1; k < m; ++k) tangents[k] = (points[k + 1] - points[k - 1]) / (h[k - 1] + h[k]);
  spline.coefficients.reserve(m);
  for (std::size_t k = 0; k < m; ++k) {
    Eigen::Matrix<double, Eigen::Dynamic, 4> c(n, 4);
    const Eigen::VectorXd slope = (points[k + 1] - points[k]) / h[k];
    c.col(0) = points[k];
    c.col(1) = tangents[k];
    c.col(2) = (3.0 * slope - 2.0 * tangents[k] - tangents[k + 1]) / h[k];
    c.col(3) = (tangents[k] + tangents[k + 1] - 2.0 * slope) / (h[k] * h[k]);
    spline.coefficients.push_back(std::move(c));
  }
  return spline;
}

}  // namespace

void TimedPath::evaluate(double s, Eigen::VectorXd& q, Eigen::VectorXd& dq, Eigen::VectorXd& ddq) const {
  const auto it = std::upper_bound(knots_.begin(), knots_.end(), s);
  const std::size_t k = std::min<std::size_t>(coefficients_.size() - 1,
                                              static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, it - knots_.begin() - 1)));
  const double h = std::clamp(s - knots_[k], 0.0, knots_[k + 1] - knots_[k]);
  const auto& c = coefficients_[k];
  q = c.col(0) + h * (c.col(1) + h * (c.col(2) + h * c.col(3)));
  dq = c.col(1) + h * (2.0 * c.col(2) + 3.0 * h * c.col(3));
  ddq = 2.0 * c.col(2) + 6.0 * h * c.col(3);
}

void TimedPath::sample(double t, Eigen::VectorXd& q, Eigen::VectorXd& qd, Eigen::VectorXd& qdd) const {
  t = std::clamp(t, 0.0, duration());
  const std::size_t stages = gridU_.size();
  Eigen::VectorXd dq, ddq;
  if (stages == 0) {
    evaluate(knots_.front(), q, dq, ddq);
    qd = Eigen::VectorXd::Zero(q.size());
    qdd = Eigen::VectorXd::Zero(q.size());
    return;
  }
  const auto it = std::upper_bound(stageTimes_.begin(), stageTimes_.end(), t);
  const std::size_t i = std::min(stages - 1, static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, it - stageTimes_.begin() - 1)));
  const double tau = t - stageTimes_[i];
  const double sd0 = std::sqrt(gridX_[i]), u = gridU_[i];
  const double s = std::clamp(gridS_[i] + sd0 * tau + 0.5 * u * tau * tau, gridS_[i], gridS_[i + 1]);
  const double sd = std::max(0.0, sd0 + u * tau);
  evaluate(s, q, dq, ddq);
  qd = dq * sd;
  qdd = ddq * (sd * sd) + dq * u;
}

std::pair<std::size_t, double> TimedPath::intervalAt(double t) const {
  const std::size_t count = waypointS_.size();
  if (count < 2) return {0, 0.0};
  t = std::clamp(t, 0.0, duration());
  double s = gridS_.front();
  if (!gridU_.empty()) {
    const auto it = std::upper_bound(stageTimes_.begin(), stageTimes_.end(), t);
    const std::size_t i = std::min(gridU_.size() - 1, static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, it - stageTimes_.begin() - 1)));
    const double tau = t - stageTimes_[i];
    s = std::clamp(gridS_[i] + std::sqrt(gridX_[i]) * tau + 0.5 * gridU_[i] * tau * tau, gridS_[i], gridS_[i + 1]);
  }
  // The last waypoint whose parameter is ≤ s, but never the last one (an interval needs two).
  const auto it = std::upper_bound(waypointS_.begin(), waypointS_.end(), s);
  std::size_t k = static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, it - waypointS_.begin() - 1));
  k = std::min(k, count - 2);
  const double length = waypointS_[k + 1] - waypointS_[k];
  return {k, length > 0.0 ? std::clamp((s - waypointS_[k]) / length, 0.0, 1.0) : 1.0};
}

TimedPath parameterizeTimeOptimal(const std::vector<Eigen::VectorXd>& waypoints, const std::vector<CoordinateLimits>& limits,
                                  const std::vector<PlanarSpeedLimit>& planar, const TimeOptimalParams& params) {
  if (waypoints.empty()) throw std::invalid_argument("time parameterization: no waypoints");
  const Eigen::Index n = waypoints.front().size();
  if (n < 1 || static_cast<std::size_t>(n) != limits.size()) {
    throw std::invalid_argument("time parameterization: " + std::to_string(limits.size()) + " limits for " +
                                std::to_string(n) + " coordinates");
  }
  for (const auto& w : waypoints) {
    if (w.size() != n || !w.allFinite()) throw std::invalid_argument("time parameterization: waypoints of unequal size or not finite");
  }
  const auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  for (const auto& l : limits) {
    if (!positive(l.velocity) || !positive(l.acceleration)) throw std::invalid_argument("time parameterization: limits must be > 0");
  }
  for (const auto& p : planar) {
    if (p.x < 0 || p.y < 0 || p.x >= n || p.y >= n || !positive(p.velocity) || !positive(p.acceleration)) {
      throw std::invalid_argument("time parameterization: bad planar speed limit");
    }
  }
  if (params.stagesPerSegment < 1 || params.stagesPerSegment > 64) {
    throw std::invalid_argument("time parameterization: stages_per_segment must be in [1, 64]");
  }

  TimedPath path;
  HermiteSpline spline = hermiteThrough(waypoints);
  const std::size_t m = spline.coefficients.size();
  path.knots_ = std::move(spline.knots);
  path.coefficients_ = std::move(spline.coefficients);
  const std::vector<std::size_t>& pointOf = spline.pointOf;
  std::vector<double> h(m);
  for (std::size_t k = 0; k < m; ++k) h[k] = path.knots_[k + 1] - path.knots_[k];
  if (spline.singlePoint) {
    path.gridS_ = {0.0};
    path.gridX_ = {0.0};
    path.stageTimes_ = {0.0};
    path.waypointTimes_.assign(waypoints.size(), 0.0);
    path.waypointS_.assign(waypoints.size(), 0.0);
    return path;
  }

  // The grid, and the velocity bound on ṡ² at each of its points.
  const int perSegment = params.stagesPerSegment;
  const std::size_t stages = m * static_cast<std::size_t>(perSegment);
  std::vector<double> xVelocity(stages + 1);
  std::vector<double> accelerationLimit(static_cast<std::size_t>(n));
  for (Eigen::Index j = 0; j < n; ++j) accelerationLimit[static_cast<std::size_t>(j)] = limits[static_cast<std::size_t>(j)].acceleration;
  for (const auto& p : planar) {
    for (const int j : {p.x, p.y}) {
      auto& a = accelerationLimit[static_cast<std::size_t>(j)];
      a = std::min(a, p.acceleration);
    }
  }
  path.gridS_.resize(stages + 1);
  Eigen::VectorXd q, d1, d2;  // q, q′, q″ at each grid point (q′ bounds ṡ² by the velocity limits)
  for (std::size_t i = 0; i <= stages; ++i) {
    const std::size_t segment = std::min(m - 1, i / static_cast<std::size_t>(perSegment));
    const double fraction = static_cast<double>(i - segment * static_cast<std::size_t>(perSegment)) / perSegment;
    const double s = i == stages ? path.knots_.back() : path.knots_[segment] + fraction * h[segment];
    path.gridS_[i] = s;
    path.evaluate(s, q, d1, d2);
    double bound = std::numeric_limits<double>::infinity();
    for (Eigen::Index j = 0; j < n; ++j) {
      const double rate = std::abs(d1[j]);
      if (rate > 1e-12) bound = std::min(bound, std::pow(limits[static_cast<std::size_t>(j)].velocity / rate, 2));
    }
    for (const auto& p : planar) {
      const double rate = std::hypot(d1[p.x], d1[p.y]);
      if (rate > 1e-12) bound = std::min(bound, std::pow(p.velocity / rate, 2));
    }
    xVelocity[i] = std::isfinite(bound) ? bound : 1e12;
  }

  // Each stage's constraints: the accelerations at five points of the stage, its ends included,
  // with the stage's one s̈ (TOPP-RA's first-order interpolation: x at fraction f of the stage is
  // x + 2fΔu). Within a stage the acceleration is quadratic in s (q″ and ṡ² both linear), so
  // between the points it exceeds them by a fraction of a percent (the 100 Hz finite differences
  // of the tests stay within 1 %). Each point takes q′ and q″ from the stage's own segment: q″
  // jumps at knots (the path is C¹).
  constexpr std::array<double, 5> kFractions{0.0, 0.25, 0.5, 0.75, 1.0};
  // cos 22.5°, and the four directions 45° apart (0°, 45°, 90°, 135°).
  const double kOctagonInradius = std::cos(std::numbers::pi / 8.0);
  constexpr double kHalfRoot2 = 0.5 * std::numbers::sqrt2;
  constexpr std::array<std::pair<double, double>, 4> kOctagonDirections{
      {{1.0, 0.0}, {kHalfRoot2, kHalfRoot2}, {0.0, 1.0}, {-kHalfRoot2, kHalfRoot2}}};
  // q′ and q″ at a stage's points, computed where the stage's constraints are built (twice per
  // stage: cheaper than keeping them for every stage, which page-faulted megabytes per plan).
  Eigen::VectorXd d1f(n), d2f(n);
  const auto constraintsOf = [&](std::size_t i, StageBounds& out) {
    out.pairs.clear();
    out.xCap = xVelocity[i];
    const double delta = path.gridS_[i + 1] - path.gridS_[i];
    const std::size_t segment = i / static_cast<std::size_t>(perSegment);
    const auto& c = path.coefficients_[segment];
    for (std::size_t f = 0; f < kFractions.size(); ++f) {
      const double at = path.gridS_[i] + kFractions[f] * (path.gridS_[i + 1] - path.gridS_[i]) - path.knots_[segment];
      d1f = c.col(1) + at * (2.0 * c.col(2) + 3.0 * at * c.col(3));
      d2f = 2.0 * c.col(2) + 6.0 * at * c.col(3);
      const double reach = 2.0 * kFractions[f] * delta;
      for (Eigen::Index j = 0; j < n; ++j) {
        const double a = accelerationLimit[static_cast<std::size_t>(j)];
        addConstraint(out, d1f[j] + reach * d2f[j], d2f[j], -a, a);
      }
      // A planar acceleration's norm: its projections on four directions 45° apart, each within
      // a·cos 22.5°, keep it inside the octagon inscribed in the circle of radius a.
      for (const auto& p : planar) {
        const double a = p.acceleration * kOctagonInradius;
        for (const auto& direction : kOctagonDirections) {
          const double cx = direction.first, cy = direction.second;  // (not a structured binding: clang 14 cannot capture one)
          const auto along = [&](const auto& v) { return cx * v[p.x] + cy * v[p.y]; };
          addConstraint(out, along(d1f) + reach * along(d2f), along(d2f), -a, a);
        }
      }
    }
  };
  std::vector<double> xMax(stages + 1, 0.0);  // the controllable set's upper ends; 0 at the end (rest)
  StageBounds stage;
  for (std::size_t i = stages; i-- > 0;) {
    constraintsOf(i, stage);
    xMax[i] = largestFeasibleX(stage, path.gridS_[i + 1] - path.gridS_[i], xMax[i + 1]);
  }
  path.gridX_.assign(stages + 1, 0.0);
  path.gridU_.assign(stages, 0.0);
  path.stageTimes_.assign(stages + 1, 0.0);
  for (std::size_t i = 0; i < stages; ++i) {
    constraintsOf(i, stage);
    const double delta = path.gridS_[i + 1] - path.gridS_[i];
    const double x = path.gridX_[i];
    // The largest s̈ allowed (x lies in the controllable set, so the interval is not empty but
    // for round-off; never decelerate past rest).
    const double u = std::max(largestU(stage, delta, x, xMax[i + 1]), -x / (2.0 * delta));
    const double next = std::clamp(x + 2.0 * delta * u, 0.0, xMax[i + 1]);
    path.gridX_[i + 1] = next;
    path.gridU_[i] = (next - x) / (2.0 * delta);
    const double speeds = std::sqrt(x) + std::sqrt(next);
    // Both ends at rest happens only on a degenerate grid; then cross it at the stage's s̈.
    path.stageTimes_[i + 1] = path.stageTimes_[i] + (speeds > 1e-12 ? 2.0 * delta / speeds : std::sqrt(2.0 * delta / 1e-9));
  }
  path.waypointTimes_.resize(waypoints.size());
  path.waypointS_.resize(waypoints.size());
  for (std::size_t k = 0; k < waypoints.size(); ++k) {
    path.waypointTimes_[k] = path.stageTimes_[pointOf[k] * static_cast<std::size_t>(perSegment)];
    path.waypointS_[k] = path.knots_[pointOf[k]];
  }
  return path;
}

std::vector<std::vector<Eigen::VectorXd>> pointsWithinIntervals(const std::vector<Eigen::VectorXd>& waypoints,
                                                                std::span<const double> fractions) {
  std::vector<std::vector<Eigen::VectorXd>> out(fractions.size());
  if (waypoints.size() < 2) return out;
  const HermiteSpline spline = hermiteThrough(waypoints);
  for (std::size_t f = 0; f < fractions.size(); ++f) {
    const double fraction = std::clamp(fractions[f], 0.0, 1.0);
    auto& points = out[f];
    points.reserve(waypoints.size() - 1);
    for (std::size_t k = 0; k + 1 < waypoints.size(); ++k) {
      const std::size_t a = spline.pointOf[k];
      if (spline.pointOf[k + 1] == a) {  // no motion between the two
        points.push_back(waypoints[k]);
        continue;
      }
      const auto& c = spline.coefficients[a];
      const double h = fraction * (spline.knots[a + 1] - spline.knots[a]);
      points.push_back(c.col(0) + h * (c.col(1) + h * (c.col(2) + h * c.col(3))));
    }
  }
  return out;
}

}  // namespace m3plan::trajectory
