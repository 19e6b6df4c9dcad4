#include "ik_benchmark.hpp"

#include <chrono>
#include <optional>
#include <random>

#include "m3plan/kinematics/closed_form_ik.hpp"
#include "m3plan/kinematics/forward_kinematics.hpp"
#include "m3plan/kinematics/jacobian.hpp"
#include "m3plan/model/robot_model.hpp"
#include "timing_statistics.hpp"

namespace m3plan::bench {
namespace {

using Clock = std::chrono::steady_clock;

double microseconds(Clock::duration d) { return std::chrono::duration<double, std::micro>(d).count(); }

nlohmann::json toJson(const TimingStatistics& s) {
  return {{"median_us", s.median}, {"p90_us", s.p90}, {"p99_us", s.p99}, {"mean_us", s.mean}, {"max_us", s.max}};
}

/// FK and Jacobian take well under a microsecond: time a batch per sample and divide, so the
/// clock's own cost (~20 ns) does not dominate.
constexpr int kBatch = 64;

}  // namespace

nlohmann::json runIkBenchmark(const IkBenchmarkOptions& options) {
  const auto model = model::loadRobotModel(options.robotPath);
  kinematics::KinematicsWorkspace ws(*model);
  std::mt19937_64 rng(options.seed);

  std::vector<double> fkTimes, linkFkTimes, jacobianTimes, ikTimes;
  fkTimes.reserve(static_cast<std::size_t>(options.samples));
  linkFkTimes.reserve(fkTimes.capacity());
  jacobianTimes.reserve(fkTimes.capacity());
  ikTimes.reserve(fkTimes.capacity());
  int solved = 0;
  long iterations = 0, attempts = 0, closedFormResults = 0;
  double worstPositionError = 0.0, worstOrientationError = 0.0;
  double sink = 0.0;  // keeps the timed calls observable
  RobotJacobian jacobian;

  const JointVector seed = model->neutralConfiguration();
  for (int i = 0; i < options.samples; ++i) {
    JointVector q = model->neutralConfiguration();
    model->randomizeArm(q, rng);

    auto t0 = Clock::now();
    for (int b = 0; b < kBatch; ++b) {
      q[kBaseDof] += 1e-12;  // defeat hoisting of the loop-invariant call
      sink += kinematics::endEffectorPose(*model, q, ws).translation().x();
    }
    fkTimes.push_back(microseconds(Clock::now() - t0) / kBatch);

    t0 = Clock::now();
    for (int b = 0; b < kBatch; ++b) {
      q[kBaseDof] += 1e-12;
      sink += kinematics::computeLinkPoses(*model, q, ws).back().translation().x();
    }
    linkFkTimes.push_back(microseconds(Clock::now() - t0) / kBatch);

    t0 = Clock::now();
    for (int b = 0; b < kBatch; ++b) {
      q[kBaseDof] += 1e-12;
      kinematics::geometricJacobian(*model, q, ws, jacobian);
      sink += jacobian(0, kBaseDof);
    }
    jacobianTimes.push_back(microseconds(Clock::now() - t0) / kBatch);

    const Pose target = kinematics::endEffectorPose(*model, q, ws);
    t0 = Clock::now();
    std::optional<kinematics::IkResult> closed;
    if (options.closedForm) closed = kinematics::solveIkClosedForm(*model, target, seed, options.ik, ws);
    const auto result = closed ? *closed : kinematics::solveIk(*model, target, seed, options.mode, options.ik, ws);
    ikTimes.push_back(microseconds(Clock::now() - t0));
    closedFormResults += closed ? 1 : 0;
    iterations += result.iterations;
    attempts += result.attempts;

    // Success is re-checked independently of the solver's own claim.
    const Vector6 e = poseError(target, kinematics::endEffectorPose(*model, result.q, ws));
    const bool ok = result.status == kinematics::IkStatus::Solved && model->withinLimits(result.q) &&
                    e.head<3>().norm() <= options.ik.tolerance && e.tail<3>().norm() <= options.ik.tolerance;
    if (ok) {
      ++solved;
      worstPositionError = std::max(worstPositionError, e.head<3>().norm());
      worstOrientationError = std::max(worstOrientationError, e.tail<3>().norm());
    }
  }

  const auto ik = summarize(ikTimes);
  const double n = std::max(1, options.samples);
  nlohmann::json report = {
      {"benchmark", "ik"},
      {"robot", model->name()},
      {"dof", model->dof()},
      {"arm_dof", model->armDof()},
      {"mode", options.mode == kinematics::IkMode::BaseFixed ? "base_fixed" : "whole_body"},
      {"solver", options.closedForm ? "closed_form" : "iterative"},
      {"closed_form_share", static_cast<double>(closedFormResults) / n},
      {"samples", options.samples},
      {"seed", options.seed},
      {"tolerance", options.ik.tolerance},
      {"success_rate", solved / n},
      {"median_us", ik.median},
      {"p99_us", ik.p99},
      {"mean_us", ik.mean},
      {"max_us", ik.max},
      {"mean_iterations", static_cast<double>(iterations) / n},
      {"mean_attempts", static_cast<double>(attempts) / n},
      {"worst_position_error_m", worstPositionError},
      {"worst_orientation_error_rad", worstOrientationError},
      {"fk_median_us", summarize(fkTimes).median},
      {"link_fk_median_us", summarize(linkFkTimes).median},
      {"jacobian_median_us", summarize(jacobianTimes).median},
      {"ik_time", toJson(ik)},
  };
  volatile double observed = sink;  // the timed results are used, so the calls cannot be elided
  (void)observed;
  return report;
}

}  // namespace m3plan::bench
