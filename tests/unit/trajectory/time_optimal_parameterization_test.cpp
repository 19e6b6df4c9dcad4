// The time-optimal parameterization against closed-form answers, and its limits checked by
// finite differences of its own output.

#include <gtest/gtest.h>

#include <cmath>

#include "m3plan/trajectory/time_optimal_parameterization.hpp"

namespace m3plan::trajectory {
namespace {

std::vector<Eigen::VectorXd> line(int points, const Eigen::VectorXd& from, const Eigen::VectorXd& to) {
  std::vector<Eigen::VectorXd> w;
  for (int k = 0; k < points; ++k) w.push_back(from + (to - from) * (static_cast<double>(k) / (points - 1)));
  return w;
}

TEST(TimeOptimal, AStraightLineIsBangCoastBang) {
  // 10 m at 1 m/s and 0.5 m/s²: 2 s up (1 m), 8 s at full speed, 2 s down: 12 s.
  const auto path = parameterizeTimeOptimal(line(201, Eigen::VectorXd::Zero(1), Eigen::VectorXd::Constant(1, 10.0)),
                                            {{1.0, 0.5}});
  EXPECT_NEAR(path.duration(), 12.0, 0.05);
  Eigen::VectorXd q, qd, qdd;
  path.sample(6.0, q, qd, qdd);
  EXPECT_NEAR(q[0], 5.0, 0.02);
  EXPECT_NEAR(qd[0], 1.0, 1e-3);
  path.sample(1.0, q, qd, qdd);
  EXPECT_NEAR(qd[0], 0.5, 0.02);
  EXPECT_NEAR(qdd[0], 0.5, 0.02);
  path.sample(path.duration(), q, qd, qdd);
  EXPECT_NEAR(q[0], 10.0, 1e-9);
  EXPECT_NEAR(qd[0], 0.0, 1e-9);
}

TEST(TimeOptimal, AShortLineNeverReachesFullSpeed) {
  // 1 m at 0.5 m/s²: triangular, 2·√(2 · 0.5 / 0.5) = 2√2 s, peak 0.71 m/s < 1 m/s.
  const auto path = parameterizeTimeOptimal(line(41, Eigen::VectorXd::Zero(1), Eigen::VectorXd::Ones(1)), {{1.0, 0.5}});
  EXPECT_NEAR(path.duration(), 2.0 * std::sqrt(2.0), 0.02);
}

TEST(TimeOptimal, TheSlowestCoordinateSetsThePace) {
  Eigen::VectorXd to(2);
  to << 4.0, 1.0;  // the second is 4× shorter but 8× slower
  const auto path = parameterizeTimeOptimal(line(81, Eigen::VectorXd::Zero(2), to), {{1.0, 10.0}, {0.125, 10.0}});
  EXPECT_NEAR(path.duration(), 8.0, 0.1);  // 1 rad at 0.125 rad/s (accelerations nearly free)
}

TEST(TimeOptimal, APlanarSpeedLimitBoundsTheNorm) {
  Eigen::VectorXd to(2);
  to << 3.0, 4.0;  // 5 m diagonally
  const auto path = parameterizeTimeOptimal(line(101, Eigen::VectorXd::Zero(2), to), {{10.0, 100.0}, {10.0, 100.0}},
                                            {{0, 1, 1.0, 100.0}});
  EXPECT_NEAR(path.duration(), 5.0, 0.05);
}

TEST(TimeOptimal, APlanarAccelerationLimitBoundsTheNorm) {
  Eigen::VectorXd to(2);
  to << 3.0, 4.0;  // 5 m diagonally, speed limits out of reach: accelerate half way, brake half way
  const auto path = parameterizeTimeOptimal(line(201, Eigen::VectorXd::Zero(2), to), {{100.0, 100.0}, {100.0, 100.0}},
                                            {{0, 1, 100.0, 1.0}});
  EXPECT_GE(path.duration(), 2.0 * std::sqrt(5.0) - 0.01);  // ‖a‖ ≤ 1: at least 4.47 s
  EXPECT_LE(path.duration(), 2.0 * std::sqrt(5.0 / std::cos(3.141592653589793 / 8.0)) + 0.02);  // octagon: ≤ 7.6 % less
}

TEST(TimeOptimal, FiniteDifferencesOfACurvedPathStayWithinTheLimits) {
  std::vector<Eigen::VectorXd> w;
  for (int k = 0; k <= 60; ++k) {
    Eigen::VectorXd p(3);
    const double a = 0.1 * k;
    p << std::cos(a), std::sin(a), 0.3 * a;  // a helix
    w.push_back(p);
  }
  const std::vector<CoordinateLimits> limits{{0.8, 1.0}, {0.5, 2.0}, {0.3, 0.7}};
  const auto path = parameterizeTimeOptimal(w, limits);
  const double dt = 0.01;
  Eigen::VectorXd q0, q1, q2, qd, qdd;
  double worstV = 0.0, worstA = 0.0;
  for (double t = 0.0; t + 2 * dt <= path.duration(); t += dt) {
    path.sample(t, q0, qd, qdd);
    path.sample(t + dt, q1, qd, qdd);
    path.sample(t + 2 * dt, q2, qd, qdd);
    for (int j = 0; j < 3; ++j) {
      worstV = std::max(worstV, std::abs(q1[j] - q0[j]) / dt / limits[static_cast<std::size_t>(j)].velocity);
      worstA = std::max(worstA, std::abs(q2[j] - 2 * q1[j] + q0[j]) / (dt * dt) / limits[static_cast<std::size_t>(j)].acceleration);
    }
  }
  EXPECT_LE(worstV, 1.01);
  EXPECT_LE(worstA, 1.01);
  EXPECT_GT(worstV, 0.9);  // time-optimal: some limit is reached
  // Waypoint times increase and the path passes through every waypoint at its time.
  for (std::size_t k = 0; k < w.size(); ++k) {
    path.sample(path.waypointTimes()[k], q0, qd, qdd);
    EXPECT_LT((q0 - w[k]).norm(), 1e-9) << k;
    if (k > 0) {
      EXPECT_GT(path.waypointTimes()[k], path.waypointTimes()[k - 1]);
    }
  }
}

TEST(TimeOptimal, RepeatedWaypointsShareTheirTime) {
  auto w = line(11, Eigen::VectorXd::Zero(1), Eigen::VectorXd::Ones(1));
  w.insert(w.begin() + 5, w[5]);
  const auto path = parameterizeTimeOptimal(w, {{1.0, 1.0}});
  ASSERT_EQ(path.waypointTimes().size(), w.size());
  EXPECT_DOUBLE_EQ(path.waypointTimes()[5], path.waypointTimes()[6]);
  const auto still = parameterizeTimeOptimal({w[0], w[0]}, {{1.0, 1.0}});
  EXPECT_EQ(still.duration(), 0.0);
}

TEST(TimeOptimal, BadInputIsRefused) {
  const auto w = line(3, Eigen::VectorXd::Zero(2), Eigen::VectorXd::Ones(2));
  EXPECT_THROW(parameterizeTimeOptimal(w, {{1.0, 1.0}}), std::invalid_argument);              // 1 limit, 2 coordinates
  EXPECT_THROW(parameterizeTimeOptimal(w, {{1.0, 1.0}, {0.0, 1.0}}), std::invalid_argument);  // zero velocity
  EXPECT_THROW(parameterizeTimeOptimal({}, {}), std::invalid_argument);
  auto bad = w;
  bad[1][0] = std::nan("");
  EXPECT_THROW(parameterizeTimeOptimal(bad, {{1.0, 1.0}, {1.0, 1.0}}), std::invalid_argument);
}

}  // namespace
}  // namespace m3plan::trajectory
