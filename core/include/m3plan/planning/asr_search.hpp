#pragma once
/// \file
/// \brief The sampling loop of Alg. 2 (isASREmpty), shared by the robot-checking fCC variants:
/// the nominal formation placement first, then maxSample base points of the reach region, each
/// with computeIK(t_g, q_b), collision checks and the metric. A variant decides what to do with
/// each valid candidate (stop at the first — SCHF — or keep the best — centralized).

#include <functional>

#include "m3plan/config/parameter_map.hpp"
#include "m3plan/planning/asr_sampler.hpp"
#include "m3plan/planning/base_candidate.hpp"

namespace m3plan::planning {

/// \brief Called with each collision-free candidate whose f_RC,i beats the bar; returns false to
/// end the search. It fills the result's witness as the variant sees fit.
using AsrCandidateVisitor = std::function<bool(const BaseCandidate& candidate, AsrResult& result)>;
/// \brief The value a candidate's f_RC,i must exceed; may rise during the search (argmax).
using AsrBar = std::function<double(const AsrResult& result)>;

/// \brief Runs the samples of `query` and returns the counts, the witness the visitor kept and,
/// when none was kept, the most frequent reason of rejection. A base whose metric upper bound
/// cannot beat the bar is rejected before its IK. Thread-safe; `ws` is the caller's.
AsrResult searchAllowedSamplingRegion(const PlanningScene& scene, const AsrQuery& query, const AsrParams& params,
                                      collision::TeamWorkspace& ws, const AsrCandidateVisitor& visit,
                                      const AsrBar& bar);

/// \brief Base of the robot-checking fCC variants: holds the AsrParams; a witness must beat
/// params().threshold (validated on construction: std::invalid_argument). Subclasses give name() and sample() (usually searchAllowedSamplingRegion
/// with their own visitor).
class RobotCheckingSampler : public AsrSampler {
 public:
  explicit RobotCheckingSampler(AsrParams params);
  ~RobotCheckingSampler() override;
  bool checksRobots() const final { return true; }
  double threshold() const final { return params_.threshold; }
  const AsrParams& params() const { return params_; }

 private:
  AsrParams params_;
};

/// \brief AsrParams from a configuration: threshold, max_samples, min_distance, max_distance,
/// bearing_range, heading_range, nominal_first, low_discrepancy, ik_max_attempts,
/// ik_max_attempts_non_redundant, ik_max_iterations, ik_tolerance; absent keys keep AsrParams'
/// defaults. Validates the result.
AsrParams readAsrParams(config::ParameterMap& map);

/// \brief The configuration text (YAML) readAsrParams reads back as `params` (every key).
std::string formatAsrParams(const AsrParams& params);

}  // namespace m3plan::planning
