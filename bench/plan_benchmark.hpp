#pragma once
/// \file
/// \brief `m3plan-bench plan`: repeated planning runs on a scene, one JSON report.

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "m3plan/baselines/constrained_composite_planner.hpp"
#include "m3plan/planning/plan_result.hpp"

namespace m3plan::bench {

/// \brief What the planning benchmark runs.
struct PlanBenchmarkOptions {
  std::string scenePath;
  std::string framework = "schf";   ///< schf (semi_coupled), decoupled, centralized; pj, at, tb (baselines)
  std::string sampler;              ///< sampler plugin; empty = the framework's
  std::string samplerConfig;        ///< its parameters (YAML/JSON text)
  std::string metric = "dexterity_formation_obstacle";  ///< metric plugin
  std::string metricConfig;         ///< its parameters
  std::vector<std::string> pluginDirs;  ///< extra plugin directories (after the built-ins)
  std::string planner = "RRTConnect";
  int runs = 10;
  double timeLimit = 30.0;          ///< per run [s]
  std::uint64_t seed = 1;           ///< run k uses seed + k
  int threads = 0;                  ///< 0 = all hardware threads
  double range = 0.0;               ///< planner extension range; 0 = PlanParams' default
  double guideBias = -1.0;          ///< corridor guidance bias; < 0 = PlanParams' default
  double guideSpread = 0.0;         ///< guide spread; 0 = PlanParams' default
  double guideRotationSpread = 0.0; ///< guide spread of the angles; 0 = PlanParams' default
  int guideCandidates = 0;          ///< relaxed paths per guide; 0 = PlanParams' default
  int guideCentringSmoothing = -1;  ///< centring average window; < 0 = PlanParams' default
  double guideCentringYawStep = -1; ///< centring turn step [rad]; < 0 = PlanParams' default
  double guideTime = -1.0;          ///< guide time [s]; < 0 = PlanParams' default
  long guideRefresh = -1;           ///< checks before a new guide; < 0 = PlanParams' default
  double threshold = -1.0;          ///< thres of Eq. (15) added to the sampler's parameters; < 0: none
  bool strictThreshold = false;     ///< PlanParams::strictThreshold
  double optimizeTime = 0.0;        ///< PlanParams::optimizeTime [s]
  double controlPeriod = 0.0;       ///< PlanParams::controlPeriod [s]; > 0 reports the resampled residual
  double minBaseClearance = -1.0;   ///< [m]; < 0 = the default
  double repositionReach = -1.0;    ///< ResolverParams::repositionReach [m]; < 0 = the default
  double motionPenalty = -1.0;      ///< ResolverParams::motionPenalty; < 0 = the default (0 in paper mode)
  int optimizationStride = 0;       ///< ResolverParams::optimizationStride; 0 = the default (1 in paper mode)
  /// SCHF as the paper ran it against the centralized baselines: iterative IK only
  /// (`ik_closed_form: false` for samplers that check robots) and no corridor guide (guide bias 0).
  bool paperMode = false;
  int maxObjectPaths = 0;           ///< PlanParams::maxObjectPaths (1 = the paper's decoupled framework)
  /// PJ / AT / TB: the constrained spaces' parameters (range, delta, …; the method is the framework's).
  baselines::ConstrainedParams composite;
};

/// \brief One plan's record: success (solved and validated), status, message, time_s and its
/// breakdown, counters, and the plan's quality (the per-run fields of runPlanBenchmark).
nlohmann::json runRecord(const planning::PlanResult& result);

/// \brief Runs the benchmark: `runs` (per run: success (validated), status, time_s and its
/// breakdown, and the plan's quality: path_length, rotation, max_yaw_excursion,
/// execution_time_s, frc_min / frc_p5 / frc_median over waypoints of min_i f_RC,i) and `summary`
/// (runs, success, median_time_s, …, the medians of each quality field over the successful runs
/// as median_<field>, and min_frc_min).
nlohmann::json runPlanBenchmark(const PlanBenchmarkOptions& options);

}  // namespace m3plan::bench
