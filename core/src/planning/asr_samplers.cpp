// The robot-checking ASR samplers (Alg. 2): semi-coupled (first witness above thres) and
// centralized (best witness of all samples). Both walk the same sample sequence: the nominal
// formation placement first, then maxSample points of the base region.

#include <cmath>
#include <random>
#include <stdexcept>

#include "m3plan/planning/base_candidate.hpp"
#include "m3plan/planning/centralized_sampler.hpp"
#include "m3plan/planning/mobile_base_region.hpp"
#include "m3plan/planning/semi_coupled_sampler.hpp"
#include "m3plan/redundancy/nominal_formation.hpp"

namespace m3plan::planning {

std::string AsrParams::validate() const {
  if (!(threshold >= 0.0) || !std::isfinite(threshold)) return "asr.threshold must be ≥ 0";
  if (maxSamples < 1) return "asr.max_samples must be ≥ 1";
  if (!(minDistance >= 0.0)) return "asr.min_distance must be ≥ 0";
  if (maxDistance > 0.0 && maxDistance <= minDistance) return "asr.max_distance must exceed asr.min_distance";
  if (!(bearingRange >= 0.0)) return "asr.bearing_range must be ≥ 0";
  if (!(headingRange >= 0.0)) return "asr.heading_range must be ≥ 0";
  if (const auto e = ik.validate(); !e.empty()) return "asr." + e;
  return {};
}

namespace {

/// Walks the samples of one query, calling `visit(candidate)` until it returns false. A base
/// whose metric bound cannot beat `mustBeat()` is rejected before its IK.
template <typename Visit, typename Bar>
void walkSamples(const PlanningScene& scene, const AsrQuery& query, const AsrParams& params,
                 collision::TeamWorkspace& ws, AsrResult& result, Visit&& visit, Bar&& mustBeat) {
  const auto& problem = *scene.problem;
  const auto& robot = *problem.team->members[static_cast<std::size_t>(query.robot)].robot;
  const JointVector& startQ = problem.startConfigurations[static_cast<std::size_t>(query.robot)];
  const JointVector startArm = startQ.tail(robot.armDof());
  const JointVector neutralArm = robot.neutralArmConfiguration();
  int noIk = 0, collision = 0, low = 0;
  auto consider = [&](const Eigen::Vector3d& base, const JointVector& armSeed) {
    ++result.samples;
    double bound = 1.0;
    try {
      bound = scene.metric->baseUpperBound({query.robot, base, query.objectPose});
    } catch (...) {
      bound = 1.0;  // a failing bound only costs the IK it would have saved
    }
    if (!(bound > mustBeat())) {
      ++low;
      return true;
    }
    ++result.ikCalls;
    const BaseCandidate c =
        evaluateBaseCandidate(scene, query.robot, base, query.grasp, query.objectPose, armSeed, params.ik, ws);
    switch (c.outcome) {
      case CandidateOutcome::NoIk: ++noIk; return true;
      case CandidateOutcome::Collision: ++collision; return true;
      case CandidateOutcome::MetricFailure: ++result.metricFailures; return true;
      case CandidateOutcome::Accepted: break;
    }
    if (!(c.metric.value > mustBeat())) {
      ++low;
      return true;
    }
    return visit(c);
  };

  bool more = true;
  if (params.nominalFirst && problem.team->size() > 0) {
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
    const int worst = std::max({noIk, collision, low, result.metricFailures});
    result.reason = worst == 0               ? "no sample"
                    : worst == noIk          ? "no IK solution from any base sample"
                    : worst == collision     ? "every IK solution collides"
                    : worst == low           ? "no configuration above the metric threshold"
                                             : "the metric failed on every sample";
  }
}

}  // namespace

SemiCoupledSampler::SemiCoupledSampler(AsrParams params) : params_(std::move(params)) {
  if (const auto e = params_.validate(); !e.empty()) throw std::invalid_argument(e);
}

AsrResult SemiCoupledSampler::sample(const PlanningScene& scene, const AsrQuery& query,
                                     collision::TeamWorkspace& ws) const {
  AsrResult result;
  walkSamples(
      scene, query, params_, ws, result,
      [&](const BaseCandidate& c) {
        result.nonEmpty = true;
        result.witness = c.q;
        result.metric = c.metric;
        return false;  // Alg. 2: the first witness proves the region non-empty
      },
      [&] { return params_.threshold; });
  return result;
}

CentralizedSampler::CentralizedSampler(AsrParams params) : params_(std::move(params)) {
  if (const auto e = params_.validate(); !e.empty()) throw std::invalid_argument(e);
}

AsrResult CentralizedSampler::sample(const PlanningScene& scene, const AsrQuery& query,
                                     collision::TeamWorkspace& ws) const {
  AsrResult result;
  walkSamples(
      scene, query, params_, ws, result,
      [&](const BaseCandidate& c) {
        result.nonEmpty = true;  // c beat the bar, so it is the best so far
        result.witness = c.q;
        result.metric = c.metric;
        return true;  // argmax: keep looking through every sample
      },
      [&] { return result.nonEmpty ? std::max(params_.threshold, result.metric.value) : params_.threshold; });
  return result;
}

}  // namespace m3plan::planning
