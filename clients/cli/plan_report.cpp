#include "plan_report.hpp"

#include <cctype>

#include <google/protobuf/util/json_util.h>

#include <cstdio>
#include <fstream>
#include <ostream>
#include <sstream>

#include "m3plan/render/metric_plot.hpp"
#include "m3plan/render/top_view.hpp"
#include "message_conversion.hpp"
#include "scene_upload.hpp"

namespace m3plan::cli {
namespace {

std::string format(const char* fmt, auto... args) {
  char buffer[512];
  std::snprintf(buffer, sizeof buffer, fmt, args...);
  return buffer;
}

std::string shortStatus(v1::PlanStatus status) {
  std::string name = v1::PlanStatus_Name(status);
  return name.starts_with("PLAN_STATUS_") ? name.substr(12) : name;
}

/// Whether a centralized baseline (PJ, AT, TB) planned: its sampler only gave the goal.
bool centralizedBaseline(const v1::PlanObjectPathResponse& r) {
  const std::string& f = r.framework();
  return f == "pj" || f == "at" || f == "tb";
}

/// What planned: the sampler (SCHF and the hierarchical frameworks), or a centralized baseline
/// with the sampler that gave its goal.
std::string frameworkLabel(const v1::PlanObjectPathResponse& r) {
  if (centralizedBaseline(r)) {
    std::string upper = r.framework();
    for (auto& c : upper) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    return upper + " (goal by " + r.sampler().name() + ")";
  }
  return r.sampler().name();
}

}  // namespace

void printPlanSummary(const v1::PlanObjectPathResponse& r, std::ostream& out) {
  const auto& t = r.timing();
  out << format("status %s: %s\n", shortStatus(r.status()).c_str(), r.message().c_str());
  const bool baseline = centralizedBaseline(r);
  out << format("planner %s, %s %s %s, metric %s %s, threshold %.2f, %d threads, seed %llu\n", r.planner().c_str(),
                baseline ? ("framework " + r.framework() + ", goal sampler").c_str() : "sampler",
                r.sampler().name().c_str(), r.sampler().version().c_str(), r.metric().name().c_str(),
                r.metric().version().c_str(), r.threshold(), r.threads(), static_cast<unsigned long long>(r.seed()));
  out << format("time %.3f s (guide %.3f, centralized %.3f, simplification %.3f, decentralized %.3f, validation %.3f "
                "CPU-s)\n",
                t.total_s(), t.guide_s(), t.centralized_s(), t.simplification_s(), t.decentralized_s(), t.validation_s());
  out << format("work: %lld validity checks, %lld edges, %lld ASR samples, %lld IK calls, %d object paths\n",
                static_cast<long long>(t.validity_checks()), static_cast<long long>(t.motion_checks()),
                static_cast<long long>(t.asr_samples()), static_cast<long long>(t.ik_calls()), t.object_paths_found());
  if (r.status() != v1::PLAN_STATUS_SOLVED) return;
  const int n = r.object_path_size();
  out << format("path: %d waypoints, %.2f m and %.2f rad of object motion (yaw at most %.2f rad off the straight turn)\n", n,
                r.path_length_m(), r.path_rotation_rad(), r.max_yaw_excursion_rad());
  out << format("timing: %.1f s to execute within the velocity and acceleration limits (velocity limits alone: %.1f s)\n",
                r.execution_time_s(), r.velocity_limited_time_s());
  if (r.has_resampled()) {
    const auto& s = r.resampled();
    out << format("resampled every %.3f s: %d samples, closed-chain residual at most %.2e m / %.2e rad\n", s.period_s(),
                  s.object_path_size(), s.max_closed_chain_residual_m(), s.max_closed_chain_residual_rad());
  }
  out << format("  team   min_i f_RC,i min %.3f, 5th percentile %.3f, median %.3f (threshold %.2f)\n", r.min_metric(),
                r.team_metric_p5(), r.team_metric_median(), r.threshold());
  if (r.checked_waypoints_size() > 0) {
    out << format("  at the %d checked states: min_i f_RC,i min %.3f, %d not above the threshold", r.checked_waypoints_size(),
                  r.checked_metric_min(), r.checked_not_above_threshold());
    if (r.repositions() > 0) out << format(" (%d robot moves there while the object waited)", r.repositions());
    out << "\n";
  }
  const v1::RobotMetrics* lowest = nullptr;
  for (const auto& m : r.metrics()) {
    out << format("  %-6s f_RC min %.3f, 5th percentile %.3f, median %.3f\n", m.robot().c_str(), m.min(), m.p5(),
                  m.median());
    if (!lowest || m.min() < lowest->min()) lowest = &m;
  }
  // The threshold binds at the checked states (Alg. 1); between them a robot may pass lower, which
  // a user reading "validated" would not expect.
  if (lowest && !(lowest->min() > r.threshold())) {
    out << format("  note: robot '%s' passes f_RC %.3f on the way, not above the threshold %.2f "
                  "(it binds at checked states; --strict-threshold holds it at every waypoint)\n",
                  lowest->robot().c_str(), lowest->min(), r.threshold());
  }
  const auto& v = r.validation();
  out << format("validation: %s; closed-chain residual %.2e m / %.2e rad, min base clearance %.3f m, max joint step "
                "%.3f rad, max base step %.3f m, %d limit violations, %d collisions\n",
                v.valid() ? "passed" : v.first_failure().c_str(), v.max_position_residual_m(),
                v.max_orientation_residual_rad(), v.min_base_clearance_m(), v.max_joint_step_rad(), v.max_base_step_m(),
                v.limit_violations(), v.collisions());
}

std::string progressLine(const v1::PlanProgress& p) {
  std::string phase = v1::PlanPhase_Name(p.phase());
  if (phase.starts_with("PLAN_PHASE_")) phase = phase.substr(11);
  return format("%-14s %5.1f / %.0f s  %8lld checks  %7lld edges  %6lld valid states  %d paths", phase.c_str(),
                p.elapsed_s(), p.time_limit_s(), static_cast<long long>(p.validity_checks()),
                static_cast<long long>(p.motion_checks()), static_cast<long long>(p.valid_states()),
                p.object_paths_found());
}

void writeJson(const google::protobuf::Message& message, const std::filesystem::path& path) {
  std::string json;
  google::protobuf::util::JsonPrintOptions options;
  options.add_whitespace = true;
  options.always_print_primitive_fields = true;
  const auto status = google::protobuf::util::MessageToJsonString(message, &json, options);
  if (!status.ok()) throw std::runtime_error("cannot convert to JSON: " + std::string(status.message()));
  std::ofstream out(path);
  if (!(out << json)) throw std::runtime_error(path.string() + ": cannot write");
}

void readJson(const std::filesystem::path& path, google::protobuf::Message& message) {
  const auto status = google::protobuf::util::JsonStringToMessage(readFile(path), &message);
  if (!status.ok()) throw std::runtime_error(path.string() + ": " + std::string(status.message()));
}

void renderPlan(const world::Problem& problem, const v1::PlanObjectPathResponse& response,
                const std::filesystem::path& picture) {
  std::vector<render::TeamSnapshot> snapshots;
  if (response.status() == v1::PLAN_STATUS_SOLVED) {
    const auto path = server::readCompositePath(response, problem);
    for (std::size_t k = 0; k < path.objectPath.size(); ++k) snapshots.push_back({path.objectPath[k], path.configurations[k]});
  }
  render::TopViewOptions options;
  options.subtitle = shortStatus(response.status()) + ", " + response.planner() + " with " + frameworkLabel(response);
  if (response.status() == v1::PLAN_STATUS_SOLVED) {
    options.subtitle += format(": %.1f m and %.1f rad of object motion, %d waypoints, min f_RC %.3f, planned in %.2f s",
                               response.path_length_m(), response.path_rotation_rad(), response.object_path_size(),
                               response.min_metric(), response.timing().total_s());
  } else {
    options.subtitle += format(" after %.2f s: ", response.timing().total_s()) + response.message();  // no path to describe
  }
  render::drawTopView(problem, snapshots, picture, options);
}

void plotPlanMetrics(const v1::PlanObjectPathResponse& response, const std::filesystem::path& picture) {
  if (response.status() != v1::PLAN_STATUS_SOLVED) throw std::runtime_error("no plan to plot: " + shortStatus(response.status()));
  std::vector<double> times;
  for (const auto& w : response.object_path()) times.push_back(w.time_from_start_s());
  std::vector<render::MetricSeries> series;
  for (const auto& m : response.metrics()) {
    render::MetricSeries s;
    s.robot = m.robot();
    for (const auto& v : m.waypoints()) s.values.push_back({v.value(), v.dexterity(), v.formation(), v.clearance(), v.ok()});
    series.push_back(std::move(s));
  }
  render::plotMetrics(times, series, response.threshold(), picture,
                      "f_RC and its factors per robot (" + frameworkLabel(response) + ", metric " + response.metric().name() +
                          ")");
}

}  // namespace m3plan::cli
