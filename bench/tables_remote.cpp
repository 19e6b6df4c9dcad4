#include "tables_remote.hpp"

#include <chrono>

#include "scene_upload.hpp"

namespace m3plan::bench {
namespace {

/// The in-process records' status names (planning::toString) for the wire's statuses.
const char* statusName(v1::PlanStatus status) {
  switch (status) {
    case v1::PLAN_STATUS_SOLVED: return "exact_solution";
    case v1::PLAN_STATUS_TIMEOUT: return "timeout";
    case v1::PLAN_STATUS_NOT_FOLLOWABLE: return "not_followable";
    case v1::PLAN_STATUS_INVALID_START: return "invalid_start";
    case v1::PLAN_STATUS_INVALID_GOAL: return "invalid_goal";
    case v1::PLAN_STATUS_CANCELLED: return "cancelled";
    default: return "unknown";
  }
}

}  // namespace

v1::InlineProblem remoteScene(const std::filesystem::path& scene) { return cli::selfContainedScene(scene); }

nlohmann::json planRemotely(cli::PlannerClient& client, const v1::InlineProblem& problem, const TableCell& cell,
                            std::uint64_t seed, int threads) {
  v1::PlanObjectPathRequest request;
  *request.mutable_inline_problem() = problem;
  request.set_planner(cell.planner);
  request.set_time_limit_s(cell.timeLimit);
  request.set_seed(seed);
  request.set_threads(threads);
  const bool decoupled = cell.framework.rfind("decoupled", 0) == 0;
  const bool composite = cell.framework == "pj" || cell.framework == "at" || cell.framework == "tb";
  request.set_framework(composite ? cell.framework : decoupled ? "decoupled" : "schf");
  if (cell.threshold >= 0.0) request.set_threshold(cell.threshold);
  if (cell.framework == "schf_paper") {
    request.mutable_sampler()->set_name("semi_coupled");
    request.mutable_sampler()->set_config("ik_closed_form: false\n");
    request.mutable_tuning()->set_guide_bias(0.0);
    request.mutable_tuning()->set_resolver_motion_penalty(0.0);  // the paper's Eq. (13),
    request.mutable_tuning()->set_resolver_optimization_stride(1);  // at every waypoint
  }
  if (cell.framework == "decoupled") request.mutable_tuning()->set_max_object_paths(1);
  nlohmann::json record;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    const auto r = client.plan(request, {});
    const auto& t = r.timing();
    const auto& v = r.validation();
    const bool solved = r.status() == v1::PLAN_STATUS_SOLVED;
    record = {{"success", solved && v.valid()},
              {"status", statusName(r.status())},
              {"message", r.message()},
              {"time_s", t.total_s()},
              {"queue_s", t.queue_s()},
              {"guide_s", t.guide_s()},
              {"guide_paths", t.guide_paths_found()},
              {"centralized_s", t.centralized_s()},
              {"simplification_s", t.simplification_s()},
              {"decentralized_s", t.decentralized_s()},
              {"validation_s", t.validation_s()},
              {"validity_checks", t.validity_checks()},
              {"motion_checks", t.motion_checks()},
              {"asr_samples", t.asr_samples()},
              {"ik_calls", t.ik_calls()},
              {"object_paths_found", t.object_paths_found()},
              {"waypoints", r.object_path_size()},
              {"path_length", r.path_length_m()},
              {"rotation", r.path_rotation_rad()},
              {"max_yaw_excursion", r.max_yaw_excursion_rad()},
              {"execution_time_s", r.execution_time_s()},
              {"velocity_limited_time_s", r.velocity_limited_time_s()},
              {"frc_min", r.min_metric()},
              {"frc_p5", r.team_metric_p5()},
              {"frc_median", r.team_metric_median()},
              {"checked_states", r.checked_waypoints_size()},
              {"checked_states_not_above_thres", r.checked_not_above_threshold()},
              {"frc_checked_min", r.checked_metric_min()},
              {"max_closed_chain_residual_m", v.max_position_residual_m()},
              {"min_base_clearance_m", v.min_base_clearance_m()},
              {"max_joint_step_rad", v.max_joint_step_rad()},
              {"host", r.server_host()}};
  } catch (const cli::CallError& e) {
    // The planner's own faults reach the client as errors; they are this run's outcome.
    if (e.code() != "INTERNAL" && e.code() != "INVALID_ARGUMENT") throw;
    record = {{"success", false}, {"status", "planner_error"}, {"message", e.what()},
              {"time_s", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()},
              {"path_length", 0.0}, {"rotation", 0.0}, {"validity_checks", 0}, {"waypoints", 0},
              {"execution_time_s", 0.0}, {"host", ""}};
  }
  return record;
}

}  // namespace m3plan::bench
