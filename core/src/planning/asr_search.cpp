// The sampling loop of Alg. 2 shared by the robot-checking fCC variants, and their parameters.

#include "m3plan/planning/asr_search.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>
#include <stdexcept>

#include "m3plan/planning/mobile_base_region.hpp"
#include "m3plan/redundancy/nominal_formation.hpp"

namespace m3plan::planning {

AsrSampler::~AsrSampler() = default;  // out of line: one vtable, in libm3plan_core (see RedundancyMetric)

std::string AsrSampler::objectPoseRefusal(const PlanningScene&, const Pose&) const { return {}; }

RobotCheckingSampler::RobotCheckingSampler(AsrParams params) : params_(std::move(params)) {
  if (const auto error = params_.validate(); !error.empty()) throw std::invalid_argument(error);
}

RobotCheckingSampler::~RobotCheckingSampler() = default;

std::string AsrParams::validate() const {
  if (!(threshold >= 0.0) || !std::isfinite(threshold)) return "asr.threshold must be ≥ 0";
  if (maxSamples < 1) return "asr.max_samples must be ≥ 1";
  if (!(minDistance >= 0.0)) return "asr.min_distance must be ≥ 0";
  if (maxDistance > 0.0 && maxDistance <= minDistance) return "asr.max_distance must exceed asr.min_distance";
  if (!(bearingRange >= 0.0)) return "asr.bearing_range must be ≥ 0";
  if (!(headingRange >= 0.0)) return "asr.heading_range must be ≥ 0";
  if (const auto e = ik.validate(); !e.empty()) return "asr." + e;
  if (nonRedundantIkAttempts < 1) return "asr.ik_max_attempts_non_redundant must be ≥ 1";
  return {};
}

kinematics::IkParams AsrParams::ikFor(int armJoints) const {
  kinematics::IkParams p = ik;
  if (armJoints <= 6) p.maxAttempts = nonRedundantIkAttempts;
  return p;
}

AsrResult searchAllowedSamplingRegion(const PlanningScene& scene, const AsrQuery& query, const AsrParams& params,
                                      collision::TeamWorkspace& ws, const AsrCandidateVisitor& visit,
                                      const AsrBar& bar) {
  AsrResult result;
  const auto& problem = *scene.problem;
  const auto& robot = *problem.team->members[static_cast<std::size_t>(query.robot)].robot;
  const JointVector& startQ = problem.startConfigurations[static_cast<std::size_t>(query.robot)];
  const JointVector startArm = startQ.tail(robot.armDof());
  const JointVector neutralArm = robot.neutralArmConfiguration();
  const kinematics::IkParams ik = params.ikFor(robot.armDof());
  // low: solved below the bar; bounded: refused before IK, the metric's bound for the base place
  // alone not above it (formation, clearance), which "below the threshold" would misread as a
  // poor arm configuration.
  int noIk = 0, collision = 0, low = 0, bounded = 0, close = 0;
  double bestBelow = -1.0;  // the best f_RC,i of the IK solutions below the bar: how far off the region is
  auto consider = [&](const Eigen::Vector3d& base, const JointVector& armSeed) {
    ++result.samples;
    double bound = 1.0;
    try {
      bound = scene.metric->baseUpperBound({query.robot, base, query.objectPose, bar(result)});
    } catch (...) {
      bound = 1.0;  // a failing bound only costs the IK it would have saved
    }
    if (!(bound > bar(result))) {
      ++bounded;
      return true;
    }
    ++result.ikCalls;
    const BaseCandidate c = evaluateBaseCandidate(scene, query.robot, base, query.grasp, query.objectPose, armSeed, ik,
                                                  bar(result), query.minBaseClearance, ws);
    switch (c.outcome) {
      case CandidateOutcome::NoIk: ++noIk; return true;
      case CandidateOutcome::BelowBar:
        ++low;
        bestBelow = std::max(bestBelow, c.metric.value);
        return true;
      case CandidateOutcome::Collision: ++collision; return true;
      case CandidateOutcome::BaseTooClose: ++close; return true;
      case CandidateOutcome::MetricFailure: ++result.metricFailures; return true;
      case CandidateOutcome::Accepted: break;
    }
    return visit(c, result);
  };

  bool more = true;
  if (query.preferred.size() == robot.dof()) {
    more = consider(query.preferred.head<3>(), query.preferred.tail(robot.armDof()));
  }
  if (more && params.nominalFirst && problem.team->size() > 0) {
    // The formation the team started in, carried to this grasp (the likeliest good placement).
    const Eigen::Vector3d startOffset =
        redundancy::NominalFormation::offsetOf(*problem.team, query.robot, problem.startObjectPose, startQ);
    more = consider(redundancy::NominalFormation::absoluteBase(query.grasp, startOffset), startArm);
  }
  const MobileBaseRegion region(robot, query.grasp, params);
  std::mt19937_64 rng(query.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const Eigen::Vector3d shift(unit(rng), unit(rng), unit(rng));
  for (int k = 0; more && result.samples < params.maxSamples; ++k) {
    const Eigen::Vector3d u = params.lowDiscrepancy ? haltonPoint(static_cast<std::uint64_t>(k), shift)
                                                    : Eigen::Vector3d(unit(rng), unit(rng), unit(rng));
    more = consider(region.at(u), neutralArm);
  }
  if (!result.nonEmpty) {
    const int worst = std::max({noIk, collision, low + bounded, close, result.metricFailures});
    result.reason = worst == 0               ? "no sample"
                    : worst == noIk          ? "no IK solution from any base sample"
                    : worst == collision     ? "every IK solution collides"
                    : worst == close         ? "the bases are too close to obstacles (min_base_clearance)"
                    : worst == low + bounded ? "no configuration above the metric threshold"
                                             : "the metric failed on every sample";
    // The other rejections too: a failing metric plugin must show even where IK fails more often.
    std::ostringstream counts;
    counts << " (" << result.samples << " samples: " << noIk << " without IK, " << collision << " in collision, "
           << low << " solved below the threshold, " << bounded << " whose base place alone cannot beat it, " << close
           << " closer than " << query.minBaseClearance
           << " m to an obstacle, " << result.metricFailures << " metric failures";
    if (bestBelow >= 0.0) {
      counts.precision(3);
      counts << "; the best f_RC " << std::fixed << bestBelow << " against the threshold " << bar(result);
    }
    counts << ')';
    result.reason += counts.str();
  }
  return result;
}

AsrParams readAsrParams(config::ParameterMap& map) {
  AsrParams p;
  p.threshold = map.number("threshold", p.threshold);
  p.maxSamples = map.integer("max_samples", p.maxSamples);
  p.minDistance = map.number("min_distance", p.minDistance);
  p.maxDistance = map.number("max_distance", p.maxDistance);
  p.bearingRange = map.number("bearing_range", p.bearingRange);
  p.headingRange = map.number("heading_range", p.headingRange);
  p.nominalFirst = map.flag("nominal_first", p.nominalFirst);
  p.lowDiscrepancy = map.flag("low_discrepancy", p.lowDiscrepancy);
  p.ik.maxAttempts = map.integer("ik_max_attempts", p.ik.maxAttempts);
  p.nonRedundantIkAttempts = map.integer("ik_max_attempts_non_redundant", p.nonRedundantIkAttempts);
  p.ik.maxIterations = map.integer("ik_max_iterations", p.ik.maxIterations);
  p.ik.tolerance = map.number("ik_tolerance", p.ik.tolerance);
  p.ik.closedForm = map.flag("ik_closed_form", p.ik.closedForm);
  if (const auto error = p.validate(); !error.empty()) map.fail(error);
  return p;
}

std::string formatAsrParams(const AsrParams& p) {
  std::ostringstream out;
  out.precision(17);
  out << std::boolalpha << "threshold: " << p.threshold << "\nmax_samples: " << p.maxSamples
      << "\nmin_distance: " << p.minDistance << "\nmax_distance: " << p.maxDistance
      << "\nbearing_range: " << p.bearingRange << "\nheading_range: " << p.headingRange
      << "\nnominal_first: " << p.nominalFirst << "\nlow_discrepancy: " << p.lowDiscrepancy
      << "\nik_max_attempts: " << p.ik.maxAttempts << "\nik_max_attempts_non_redundant: " << p.nonRedundantIkAttempts
      << "\nik_max_iterations: " << p.ik.maxIterations << "\nik_tolerance: " << p.ik.tolerance
      << "\nik_closed_form: " << p.ik.closedForm << "\n";
  return out.str();
}

}  // namespace m3plan::planning
