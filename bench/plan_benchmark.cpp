#include "plan_benchmark.hpp"

#include <algorithm>
#include <chrono>
#include <iostream>
#include <map>

#include "m3plan/planning/deferred_release.hpp"
#include "m3plan/plugin_host/planning_setup.hpp"
#include "timing_statistics.hpp"

namespace m3plan::bench {

nlohmann::json runRecord(const planning::PlanResult& r) {
  return {{"success", r.solved() && r.validation.valid},
          {"status", planning::toString(r.status)},
          {"message", r.message},
          {"time_s", r.timing.totalSeconds},
          {"guide_s", r.timing.guideSeconds},
          {"guide_paths", r.timing.guidePathsFound},
          {"centralized_s", r.timing.centralizedSeconds},
          {"simplification_s", r.timing.simplificationSeconds},
          {"decentralized_s", r.timing.decentralizedSeconds},
          {"validation_s", r.timing.validationSeconds},
          {"validity_checks", r.timing.validityChecks},
          {"motion_checks", r.timing.motionChecks},
          {"asr_samples", r.timing.asrSamples},
          {"ik_calls", r.timing.ikCalls},
          {"object_paths_found", r.timing.objectPathsFound},
          {"waypoints", r.objectPath.size()},
          {"path_length", r.quality.pathLength},
          {"rotation", r.quality.rotation},
          {"max_yaw_excursion", r.quality.maxYawExcursion},
          {"execution_time_s", r.quality.executionSeconds},
          {"velocity_limited_time_s", r.quality.velocityLimitedSeconds},
          {"frc_min", r.quality.teamMetric.min},
          {"frc_p5", r.quality.teamMetric.p5},
          {"frc_median", r.quality.teamMetric.median},
          {"checked_states", r.quality.checkedStates},
          {"checked_states_not_above_thres", r.quality.checkedStatesNotAboveThreshold},
          {"repositions", r.repositions},
          {"frc_checked_min", r.quality.checkedStateMetric.min},
          {"max_closed_chain_residual_m", r.validation.maxPositionResidual},
          {"resampled_max_residual_m", r.resampled ? r.resampled->maxPositionResidual : 0.0},
          {"resampled_max_residual_rad", r.resampled ? r.resampled->maxOrientationResidual : 0.0},
          {"min_base_clearance_m", r.validation.minBaseClearance},
          {"max_joint_step_rad", r.validation.maxJointStep}};
}

nlohmann::json runPlanBenchmark(const PlanBenchmarkOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  auto problem = std::make_shared<const world::Problem>(world::loadProblem(options.scenePath));
  const auto registry = plugin_host::loadPlugins({options.pluginDirs.begin(), options.pluginDirs.end()}, std::cerr);
  const std::string samplerName = options.sampler.empty() ? plugin_host::frameworkSampler(options.framework)
                                                          : options.sampler;
  std::string samplerConfig = options.samplerConfig;
  if (options.threshold >= 0.0) {
    samplerConfig = "threshold: " + std::to_string(options.threshold) + "\n" + samplerConfig;
  }
  // The decoupled sampler checks no robot and takes no IK parameters.
  if (options.paperMode && samplerName != "decoupled") samplerConfig = "ik_closed_form: false\n" + samplerConfig;
  const auto planner = plugin_host::createTransportPlanner(
      plugin_host::createPlanningScene(registry, problem, {options.metric, options.metricConfig}), options.framework,
      registry.createSampler(samplerName, samplerConfig), options.composite);
  const double setup = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  nlohmann::json runs = nlohmann::json::array();
  std::vector<double> times, successTimes;
  // Quality of the successful runs, by the names of the per-run fields.
  std::map<std::string, std::vector<double>> quality;
  int successes = 0;
  for (int k = 0; k < options.runs; ++k) {
    planning::PlanParams params;
    params.planner = options.planner;
    params.timeLimit = options.timeLimit;
    params.seed = options.seed + static_cast<std::uint64_t>(k);
    params.threads = options.threads;
    if (options.range > 0.0) params.range = options.range;
    if (options.guideBias >= 0.0) params.guideBias = options.guideBias;
    if (options.paperMode) params.guideBias = 0.0;
    params.maxObjectPaths = options.maxObjectPaths;
    if (options.guideSpread > 0.0) params.guideSpread = options.guideSpread;
    if (options.guideRotationSpread > 0.0) params.guideRotationSpread = options.guideRotationSpread;
    if (options.guideCandidates > 0) params.guideCandidates = options.guideCandidates;
    if (options.guideCentringSmoothing >= 0) params.guideCentringSmoothing = options.guideCentringSmoothing;
    if (options.guideCentringYawStep >= 0.0) params.guideCentringYawStep = options.guideCentringYawStep;
    if (options.guideTime >= 0.0) params.guideTime = options.guideTime;
    if (options.guideRefresh >= 0) params.guideRefreshChecks = options.guideRefresh;
    params.strictThreshold = options.strictThreshold;
    params.optimizeTime = options.optimizeTime;
    params.controlPeriod = options.controlPeriod;
    if (options.minBaseClearance >= 0.0) params.resolver.tracking.minBaseClearance = options.minBaseClearance;
    if (options.repositionReach >= 0.0) params.resolver.repositionReach = options.repositionReach;
    if (options.motionPenalty >= 0.0) params.resolver.motionPenalty = options.motionPenalty;
    if (options.optimizationStride > 0) params.resolver.optimizationStride = options.optimizationStride;
    if (options.paperMode) {
      params.resolver.motionPenalty = 0.0;       // the paper's Eq. (13)
      params.resolver.optimizationStride = 1;    // at every waypoint
    }
    const auto r = planner->plan(params);
    planning::waitForReleases();  // the last run's cleanup off the machine before the next
    const bool ok = r.solved() && r.validation.valid;
    successes += ok;
    times.push_back(r.timing.totalSeconds);
    if (ok) {
      successTimes.push_back(r.timing.totalSeconds);
      const auto& q = r.quality;
      for (const auto& [name, value] : {std::pair{"path_length", q.pathLength}, {"rotation", q.rotation},
                                        {"max_yaw_excursion", q.maxYawExcursion}, {"execution_time_s", q.executionSeconds},
                                        {"velocity_limited_time_s", q.velocityLimitedSeconds},
                                        {"frc_min", q.teamMetric.min}, {"frc_p5", q.teamMetric.p5},
                                        {"frc_median", q.teamMetric.median}, {"frc_checked_min", q.checkedStateMetric.min}}) {
        quality[name].push_back(value);
      }
    }
    nlohmann::json record = {{"run", k}, {"seed", params.seed}};
    record.update(runRecord(r));
    runs.push_back(std::move(record));
  }
  const auto all = summarize(times), solved = summarize(successTimes);
  nlohmann::json qualitySummary = nlohmann::json::object();
  for (const auto& [name, values] : quality) qualitySummary["median_" + name] = summarize(values).median;
  qualitySummary["min_frc_min"] =
      quality.count("frc_min") ? *std::min_element(quality["frc_min"].begin(), quality["frc_min"].end()) : 0.0;
  long checked = 0, notAbove = 0;
  for (const auto& run : runs) {
    if (!run["success"].get<bool>()) continue;
    checked += run["checked_states"].get<long>();
    notAbove += run["checked_states_not_above_thres"].get<long>();
  }
  qualitySummary["checked_states"] = checked;  // over the successful runs
  qualitySummary["checked_states_not_above_thres"] = notAbove;
  nlohmann::json result = {{"benchmark", "plan"},
          {"runs", runs},
          {"summary",
           {{"scene", problem->name},
            {"framework", options.framework},
            {"paper_mode", options.paperMode},
            {"max_object_paths", options.maxObjectPaths},
            {"composite_range", options.composite.range},
            {"composite_delta", options.composite.delta},
            {"planner", options.planner},
            {"threads", options.threads},
            {"time_limit_s", options.timeLimit},
            {"strict_threshold", options.strictThreshold},
            {"optimize_time_s", options.optimizeTime},
            {"control_period_s", options.controlPeriod},
            {"sampler", samplerName},
            {"sampler_config", samplerConfig},
            {"metric", options.metric},
            {"metric_config", options.metricConfig},
            {"runs", options.runs},
            {"success", successes},
            {"median_time_s", all.median},
            {"mean_time_s", all.mean},
            {"median_success_time_s", solved.median},
            {"max_time_s", all.max},
            {"setup_s", setup}}}};
  result["summary"].update(qualitySummary);
  return result;
}

}  // namespace m3plan::bench
