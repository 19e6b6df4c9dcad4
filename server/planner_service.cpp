#include "planner_service.hpp"

#include <unistd.h>

#include <ompl/config.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <thread>

#include "m3plan/collision/dynamic_obstacle.hpp"
#include "m3plan/collision/state_check.hpp"
#include "m3plan/kinematics/forward_kinematics.hpp"
#include "m3plan/model/object_model.hpp"
#include "m3plan/planning/object_motion_planner.hpp"
#include "m3plan/plugin_host/planning_setup.hpp"
#include "m3plan/redundancy/nominal_formation.hpp"
#include "m3plan/redundancy/redundancy_resolver.hpp"
#include "m3plan/version.hpp"
#include "m3plan_build_commit.hpp"
#include "message_conversion.hpp"
#include "service_error.hpp"

namespace m3plan::server {

using Clock = std::chrono::steady_clock;

const char* toString(ErrorCode code) {
  switch (code) {
    case ErrorCode::InvalidArgument: return "INVALID_ARGUMENT";
    case ErrorCode::NotFound: return "NOT_FOUND";
    case ErrorCode::FailedPrecondition: return "FAILED_PRECONDITION";
    case ErrorCode::ResourceExhausted: return "RESOURCE_EXHAUSTED";
    case ErrorCode::Unavailable: return "UNAVAILABLE";
    case ErrorCode::Cancelled: return "CANCELLED";
    case ErrorCode::DeadlineExceeded: return "DEADLINE_EXCEEDED";
    case ErrorCode::Internal: return "INTERNAL";
  }
  return "UNKNOWN";
}

std::string serverVersion() { return M3PLAN_VERSION_STRING; }

std::int64_t residentBytes() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);) {
    if (line.rfind("VmRSS:", 0) == 0) return std::stoll(line.substr(6)) * 1024;  // "VmRSS:   1234 kB"
  }
  return 0;
}
std::string serverBuildId() { return std::string(M3PLAN_GIT_COMMIT) + ", gcc " + __VERSION__; }

namespace {

[[noreturn]] void fail(ErrorCode code, const std::string& message) { throw ServiceError(code, message); }

/// Holds one unit of a bounded counter for as long as it lives.
class CounterSlot {
 public:
  CounterSlot(std::atomic<int>& counter, int limit, const std::string& what) : counter_(counter) {
    if (counter_.fetch_add(1) >= limit) {
      counter_.fetch_sub(1);
      fail(ErrorCode::ResourceExhausted, what);
    }
  }
  ~CounterSlot() { counter_.fetch_sub(1); }
  CounterSlot(const CounterSlot&) = delete;
  CounterSlot& operator=(const CounterSlot&) = delete;

 private:
  std::atomic<int>& counter_;
};

/// Time the answer needs to reach a client before its deadline [s].
constexpr double kAnswerMargin = 0.02;

double secondsUntil(Clock::time_point t) { return std::chrono::duration<double>(t - Clock::now()).count(); }

/// A number as people write it: 120, 0.05, 1e+06.
std::string number(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

std::string hostName() {
  char name[256] = {};
  return gethostname(name, sizeof name - 1) == 0 ? std::string(name) : std::string();
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

/// The sampler's configuration with the request's threshold added.
std::string samplerConfig(const std::string& config, const std::optional<double>& threshold) {
  if (!threshold) return config;
  YAML::Node node;
  try {
    node = config.empty() ? YAML::Node(YAML::NodeType::Map) : YAML::Load(config);
  } catch (const YAML::Exception& e) {
    fail(ErrorCode::InvalidArgument, "sampler.config: malformed YAML/JSON: " + e.msg);
  }
  if (node.IsNull()) node = YAML::Node(YAML::NodeType::Map);
  if (!node.IsMap()) fail(ErrorCode::InvalidArgument, "sampler.config: must be a mapping");
  if (node["threshold"]) fail(ErrorCode::InvalidArgument, "threshold: set both in the request and in sampler.config");
  node["threshold"] = *threshold;
  YAML::Emitter out;
  out << YAML::Flow << node;
  return out.c_str();
}

v1::ComponentVersion pluginVersion(const plugin_host::PluginRegistry& registry, plugin_host::PluginKind kind,
                                   const std::string& name) {
  v1::ComponentVersion v;
  v.set_name(name);
  if (const auto* info = registry.find(kind, name)) {
    v.set_version(info->version);
    v.set_build_id(info->buildId);
  }
  return v;
}

v1::ComponentVersion serverComponent() {
  v1::ComponentVersion v;
  v.set_name("m3plan-server");
  v.set_version(serverVersion());
  v.set_build_id(serverBuildId());
  return v;
}

v1::ComponentVersion omplComponent() {
  v1::ComponentVersion v;
  v.set_name("ompl");
  // Debian's OMPL leaves OMPL_VERSION empty; the numeric parts are set.
  v.set_version(std::to_string(OMPL_MAJOR_VERSION) + "." + std::to_string(OMPL_MINOR_VERSION) + "." +
                std::to_string(OMPL_PATCH_VERSION));
  return v;
}

/// A plugin error as the service's error: an unknown name is NOT_FOUND (the registry's message
/// lists the loaded ones), refused parameters are INVALID_ARGUMENT.
[[noreturn]] void pluginFailure(const plugin_host::PluginError& e, const std::string& field) {
  fail(e.code() == plugin_host::PluginError::Code::UnknownPlugin ? ErrorCode::NotFound : ErrorCode::InvalidArgument,
       field + ": " + e.what());
}

}  // namespace

ResolveSession::ResolveSession(std::atomic<int>& open, int limit) : open_(open) {
  if (open_.fetch_add(1) >= limit) {
    open_.fetch_sub(1);
    fail(ErrorCode::ResourceExhausted, "the server has " + std::to_string(limit) +
                                           " resolve streams open, its limit (limits.max_resolve_streams)");
  }
}

ResolveSession::~ResolveSession() { open_.fetch_sub(1); }

struct PlannerService::SceneEntry {
  planning::PlanningScene scene;
  std::string metricName;
};

PlannerService::PlannerService(ServerConfig config, plugin_host::PluginRegistry registry)
    : config_(std::move(config)), registry_(std::move(registry)),
      store_(StoreLimits{config_.limits.maxLoadedModels, config_.limits.maxRobots}), started_(Clock::now()) {}

PlannerService::~PlannerService() = default;

std::vector<std::string> PlannerService::preload() {
  std::vector<std::string> lines;
  for (const auto& file : config_.preloadRobots) {
    const auto loaded = store_.loadRobotFile(file, true);
    lines.push_back("robot " + loaded.entry->model->name() + " (" + loaded.entry->id + ") from " + file.string());
  }
  for (const auto& file : config_.preloadProblems) {
    const auto loaded = store_.loadProblemFile(file, true);
    lines.push_back("problem " + loaded.entry->problem()->name + " (" + loaded.entry->id() + ") from " + file.string());
  }
  return lines;
}

void PlannerService::admit() const {
  if (draining_) fail(ErrorCode::Unavailable, "the server is shutting down");
}

void PlannerService::beginDrain() { draining_ = true; }
void PlannerService::cancelAll() { cancelAll_ = true; }

std::string PlannerService::metricOf(const v1::PluginChoice& metric) const {
  const std::string name = metric.name().empty() ? plugin_host::kDefaultMetric : metric.name();
  if (!registry_.find(plugin_host::PluginKind::Metric, name)) {
    fail(ErrorCode::NotFound, "metric.name: unknown metric '" + name + "' (known: " +
                                  joined(registry_.names(plugin_host::PluginKind::Metric)) + ")");
  }
  return name;
}

void PlannerService::setListenAddress(const std::string& address) {
  std::lock_guard lock(sceneMutex_);
  listenAddress_ = address;
}

std::unique_ptr<ResolveSession> PlannerService::openResolveStream() {
  admit();
  return std::make_unique<ResolveSession>(activeStreams_, config_.limits.maxResolveStreams);
}

int PlannerService::planThreads(int requested) const {
  const int cores = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  const int limit = config_.limits.maxThreadsPerPlan > 0 ? config_.limits.maxThreadsPerPlan : cores;
  if (requested < 0) fail(ErrorCode::InvalidArgument, "threads: must be ≥ 0");
  if (requested > limit) {
    fail(ErrorCode::ResourceExhausted, "threads: " + std::to_string(requested) + ", the server allows " +
                                           std::to_string(limit) + " per plan (limits.max_threads_per_plan)");
  }
  if (requested > 0) return requested;
  return std::min(limit, config_.defaultPlanThreads > 0 ? config_.defaultPlanThreads : cores);
}

std::shared_ptr<const StoredProblem> PlannerService::problemOf(const std::string& reference) const {
  if (reference.empty()) fail(ErrorCode::InvalidArgument, "problem_id: required");
  std::shared_ptr<const StoredProblem> problem;
  try {
    problem = store_.findProblem(reference);
  } catch (const ServiceError& e) {
    fail(e.code(), std::string("problem_id: ") + e.what());
  }
  if (!problem) fail(ErrorCode::NotFound, "problem_id: unknown problem '" + reference + "' (" + store_.knownProblems() + ")");
  return problem;
}

Loaded<StoredProblem> PlannerService::loadInline(const v1::InlineProblem& problem, const std::string& field) {
  if (problem.problem_yaml().empty()) fail(ErrorCode::InvalidArgument, field + ".problem_yaml: required");
  ProblemSource source;
  source.yaml = problem.problem_yaml();
  source.sourceName = field;
  for (const auto& [ref, id] : problem.references()) source.references[ref] = id;
  for (const auto& [ref, robot] : problem.robots()) {
    const std::string where = field + ".robots[\"" + ref + "\"]";
    source.references[ref] = store_.loadRobot(readRobotSource(robot, where), where).entry->id;
  }
  for (const auto& [ref, environment] : problem.environments()) {
    const std::string where = field + ".environments[\"" + ref + "\"]";
    const auto build = readEnvironmentSource(environment, where, config_.limits.maxOctreeBytes, config_.limits.maxOctreeNodes);
    source.references[ref] =
        store_.loadEnvironment(build.contentKey, environment.name().empty() ? ref : environment.name(), build.build, where)
            .entry->id;
  }
  return store_.loadProblem(source);
}

std::shared_ptr<const PlannerService::SceneEntry> PlannerService::cachedScene(
    const std::string& problemKey, std::shared_ptr<const world::Problem> problem,
    std::shared_ptr<const collision::CollisionWorld> world, const v1::PluginChoice& metric) {
  const std::string name = metric.name().empty() ? plugin_host::kDefaultMetric : metric.name();
  const std::string key = problemKey + '\n' + name + '\n' + metric.config();
  {
    std::lock_guard lock(sceneMutex_);
    if (auto it = scenes_.find(key); it != scenes_.end()) {
      it->second.first = ++sceneClock_;
      return it->second.second;
    }
  }
  auto entry = std::make_shared<SceneEntry>();
  entry->metricName = name;
  try {
    entry->scene = plugin_host::createPlanningScene(registry_, std::move(problem), std::move(world), {name, metric.config()});
  } catch (const plugin_host::PluginError& e) {
    pluginFailure(e, "metric");
  }
  std::lock_guard lock(sceneMutex_);
  while (static_cast<int>(scenes_.size()) >= config_.limits.sceneCacheSize) {
    auto oldest = scenes_.begin();
    for (auto it = scenes_.begin(); it != scenes_.end(); ++it) {
      if (it->second.first < oldest->second.first) oldest = it;
    }
    scenes_.erase(oldest);
  }
  scenes_[key] = {++sceneClock_, entry};
  return entry;
}

v1::PlanObjectPathResponse PlannerService::planObjectPath(const v1::PlanObjectPathRequest& request,
                                                          const CallContext& context) {
  const auto received = Clock::now();
  admit();
  const auto& limits = config_.limits;
  // Parameters first: a bad request costs nothing.
  planning::PlanParams params;
  params.planner = request.planner().empty() ? "RRTConnect" : request.planner();
  {
    const auto planners = planning::availablePlanners();
    if (std::find(planners.begin(), planners.end(), params.planner) == planners.end()) {
      fail(ErrorCode::NotFound, "planner: unknown planner '" + params.planner + "' (known: " + joined(planners) + ")");
    }
  }
  const double requested = request.time_limit_s();
  if (!std::isfinite(requested) || requested < 0) fail(ErrorCode::InvalidArgument, "time_limit_s: must be ≥ 0");
  params.timeLimit = requested > 0 ? requested : 10.0;
  if (params.timeLimit > limits.maxPlanningTime) {
    fail(ErrorCode::ResourceExhausted, "time_limit_s: " + number(params.timeLimit) + " s, the server allows " +
                                           number(limits.maxPlanningTime) + " s (limits.max_planning_time_s)");
  }
  params.seed = request.seed() == 0 ? 1 : request.seed();
  params.threads = planThreads(request.threads());
  if (request.has_threshold() && !(request.threshold() >= 0.0 && request.threshold() <= 1.0)) {
    fail(ErrorCode::InvalidArgument, "threshold: must be within [0, 1]");
  }
  const auto& tuning = request.tuning();
  const auto check = [](bool ok, const std::string& field, const std::string& rule) {
    if (!ok) fail(ErrorCode::InvalidArgument, "tuning." + field + ": must be " + rule);
  };
  check(std::isfinite(tuning.range()) && tuning.range() >= 0.0 && tuning.range() <= 100.0, "range", "within [0, 100] (0 = default)");
  check(std::isfinite(tuning.edge_resolution_m()) && tuning.edge_resolution_m() >= 0.0 && tuning.edge_resolution_m() <= 1.0,
        "edge_resolution_m", "within (0, 1] m (0 = default)");
  check(!tuning.has_guide_bias() || (tuning.guide_bias() >= 0.0 && tuning.guide_bias() <= 1.0), "guide_bias", "within [0, 1]");
  check(std::isfinite(tuning.closed_chain_tolerance()) && tuning.closed_chain_tolerance() >= 0.0 &&
            tuning.closed_chain_tolerance() <= 0.1,
        "closed_chain_tolerance", "within (0, 0.1] (0 = default)");
  check(tuning.resolver_max_evaluations() >= 0 && tuning.resolver_max_evaluations() <= 100000, "resolver_max_evaluations",
        "within [0, 100000] (0 = default)");
  if (tuning.range() != 0.0) params.range = tuning.range();
  if (tuning.edge_resolution_m() != 0.0) params.edgeResolution = tuning.edge_resolution_m();
  if (tuning.has_guide_bias()) params.guideBias = tuning.guide_bias();
  if (tuning.has_simplify()) params.simplify = tuning.simplify();
  if (tuning.closed_chain_tolerance() != 0.0) params.closedChainTolerance = tuning.closed_chain_tolerance();
  if (tuning.resolver_max_evaluations() != 0) params.resolver.maxEvaluations = tuning.resolver_max_evaluations();
  check(!tuning.has_resolver_motion_penalty() ||
            (std::isfinite(tuning.resolver_motion_penalty()) && tuning.resolver_motion_penalty() >= 0.0 &&
             tuning.resolver_motion_penalty() <= 100.0),
        "resolver_motion_penalty", "within [0, 100]");
  if (tuning.has_resolver_motion_penalty()) params.resolver.motionPenalty = tuning.resolver_motion_penalty();
  check(tuning.resolver_optimization_stride() >= 0 && tuning.resolver_optimization_stride() <= 100,
        "resolver_optimization_stride", "within [1, 100] (0 = default)");
  if (tuning.resolver_optimization_stride() != 0) params.resolver.optimizationStride = tuning.resolver_optimization_stride();
  check(!tuning.has_min_base_clearance_m() ||
            (std::isfinite(tuning.min_base_clearance_m()) && tuning.min_base_clearance_m() >= 0.0 && tuning.min_base_clearance_m() <= 10.0),
        "min_base_clearance_m", "within [0, 10] m");
  if (tuning.has_min_base_clearance_m()) params.resolver.tracking.minBaseClearance = tuning.min_base_clearance_m();
  if (tuning.has_strict_threshold()) params.strictThreshold = tuning.strict_threshold();
  check(std::isfinite(tuning.control_period_s()) && (tuning.control_period_s() == 0.0 ||
                                                     (tuning.control_period_s() >= 0.001 && tuning.control_period_s() <= 1.0)),
        "control_period_s", "0 or within [0.001, 1] s");
  params.controlPeriod = tuning.control_period_s();
  check(!tuning.has_velocity_scale() || (tuning.velocity_scale() > 0.0 && tuning.velocity_scale() <= 1.0), "velocity_scale",
        "within (0, 1]");
  check(!tuning.has_acceleration_scale() || (tuning.acceleration_scale() > 0.0 && tuning.acceleration_scale() <= 1.0),
        "acceleration_scale", "within (0, 1]");
  if (tuning.has_velocity_scale()) params.resolver.velocityScale = tuning.velocity_scale();
  if (tuning.has_acceleration_scale()) params.resolver.accelerationScale = tuning.acceleration_scale();
  check(std::isfinite(tuning.optimize_time_s()) && tuning.optimize_time_s() >= 0.0 && tuning.optimize_time_s() <= 600.0,
        "optimize_time_s", "within [0, 600] s");
  params.optimizeTime = tuning.optimize_time_s();
  check(tuning.max_object_paths() >= 0 && tuning.max_object_paths() <= 1000, "max_object_paths", "within [0, 1000]");
  params.maxObjectPaths = tuning.max_object_paths();
  if (const auto error = params.validate(); !error.empty()) fail(ErrorCode::InvalidArgument, "tuning: " + error);
  const std::string framework = request.framework().empty() ? "schf" : request.framework();
  // The fully centralized baselines (pj, at, tb) take the sampler for their goal configuration.
  const std::string samplerName =
      plugin_host::frameworkSampler(!request.sampler().name().empty() ? request.sampler().name() : framework);
  if (!registry_.find(plugin_host::PluginKind::Sampler, samplerName)) {
    fail(ErrorCode::NotFound, std::string(request.sampler().name().empty() ? "framework" : "sampler.name") +
                                  ": unknown sampler '" + samplerName + "' (known: schf, " +
                                  joined(plugin_host::compositeFrameworks()) + ", virtual, " +
                                  joined(registry_.names(plugin_host::PluginKind::Sampler)) + ")");
  }
  const std::string metricName = metricOf(request.metric());
  std::optional<double> threshold;
  if (request.has_threshold()) threshold = request.threshold();
  std::shared_ptr<const planning::AsrSampler> sampler;
  try {
    sampler = registry_.createSampler(samplerName, samplerConfig(request.sampler().config(), threshold));
  } catch (const plugin_host::PluginError& e) {
    pluginFailure(e, "sampler");
  }

  // The client's deadline bounds the planning time (the answer must reach it before it
  // expires); one that leaves no time is refused before anything is loaded.
  const auto deadlineCapped = [&] {
    if (!context.deadline) return params.timeLimit;
    const double left = secondsUntil(*context.deadline) - kAnswerMargin;
    if (left <= 0.0) fail(ErrorCode::DeadlineExceeded, "the call's deadline leaves no time to plan");
    return std::min(params.timeLimit, left);
  };
  const double queuedLimit = deadlineCapped();
  // A loaded problem is looked up before admission (an unknown one is NOT_FOUND whatever the
  // load); an inline one is loaded inside it (rasterising its obstacles is work).
  std::shared_ptr<const StoredProblem> stored;
  if (!request.has_inline_problem()) stored = problemOf(request.problem_id());
  const CounterSlot slot(activePlans_, limits.maxConcurrentPlans,
                         "the server is running " + std::to_string(limits.maxConcurrentPlans) +
                             " plans, its limit (limits.max_concurrent_plans); retry later");
  if (context.progress) {
    v1::PlanProgress queued;
    queued.set_phase(v1::PLAN_PHASE_QUEUED);
    queued.set_time_limit_s(queuedLimit);
    queued.set_request_id(request.request_id());
    context.progress(queued);
  }
  if (request.has_inline_problem()) stored = loadInline(request.inline_problem(), "inline_problem").entry;
  // Overrides of the start, goal and bounds make a problem of their own on the same world.
  const auto& base = *stored->problem();
  const bool overridden = request.has_start_object_pose() || request.start_configurations_size() > 0 ||
                          request.has_goal_object_pose() || request.has_bounds();
  std::shared_ptr<const world::Problem> problem = stored->problem();
  if (overridden) {
    auto copy = std::make_shared<world::Problem>(base);
    if (request.has_start_object_pose() != (request.start_configurations_size() > 0)) {
      fail(ErrorCode::InvalidArgument, "start_object_pose and start_configurations: give both or neither");
    }
    if (request.has_start_object_pose()) {
      copy->startObjectPose = readPose(request.start_object_pose(), "start_object_pose");
      if (request.start_configurations_size() != base.team->size()) {
        fail(ErrorCode::InvalidArgument, "start_configurations: " + std::to_string(request.start_configurations_size()) +
                                             " configurations, the team has " + std::to_string(base.team->size()) + " robots");
      }
      for (int i = 0; i < base.team->size(); ++i) {
        const auto& m = base.team->members[static_cast<std::size_t>(i)];
        copy->startConfigurations[static_cast<std::size_t>(i)] = readConfiguration(
            request.start_configurations(i), *m.robot, m.name, "start_configurations[" + std::to_string(i) + "]");
      }
    }
    if (request.has_goal_object_pose()) copy->goalObjectPose = readPose(request.goal_object_pose(), "goal_object_pose");
    if (request.has_bounds()) copy->objectBounds = readBounds(request.bounds(), "bounds");
    // A start or goal outside the bounds is the planner's InvalidStart / InvalidGoal.
    problem = std::move(copy);
  }
  // Every waypoint is at most edge_resolution_m from the next (in translation), so the straight
  // line from start to goal bounds the count from below: refuse a request that must exceed the
  // limit before planning it.
  {
    const double straight = (problem->goalObjectPose.translation() - problem->startObjectPose.translation()).norm();
    const double fewest = std::ceil(straight / params.edgeResolution) + 1.0;
    if (fewest > static_cast<double>(limits.maxWaypoints)) {
      fail(ErrorCode::ResourceExhausted, "the goal is " + number(straight) + " m from the start: at edge_resolution_m " +
                                             number(params.edgeResolution) + " a plan has at least " + number(fewest) +
                                             " waypoints, the server returns at most " + std::to_string(limits.maxWaypoints) +
                                             " (limits.max_waypoints; a coarser tuning.edge_resolution_m helps)");
    }
  }
  planning::PlanningScene scene;
  if (overridden) {
    try {
      scene = plugin_host::createPlanningScene(registry_, problem, stored->collisionWorld(),
                                               {metricName, request.metric().config()});
    } catch (const plugin_host::PluginError& e) {
      pluginFailure(e, "metric");
    }
  } else {
    v1::PluginChoice metric = request.metric();
    metric.set_name(metricName);
    scene = cachedScene(stored->id(), stored->problem(), stored->collisionWorld(), metric)->scene;
  }

  // Loading and the scene took time: cap again.
  const auto now = Clock::now();
  params.timeLimit = deadlineCapped();
  std::unique_ptr<planning::TransportPlanner> planner;
  try {
    planner = plugin_host::createTransportPlanner(scene, framework, sampler);
  } catch (const std::invalid_argument& e) {
    fail(ErrorCode::InvalidArgument, "framework '" + framework + "': " + e.what());  // e.g. pj with the decoupled sampler
  }
  std::atomic<bool> cancel{false};
  planning::PlanProgress progress;
  planning::PlanResult result;
  std::atomic<bool> done{false};
  std::thread worker([&] {
    result = planner->plan(params, &cancel, &progress);
    done = true;
  });
  auto nextReport = now;
  while (!done.load()) {
    if (!cancel && ((context.cancelled && context.cancelled()) || cancelAll_)) cancel = true;
    if (context.progress && Clock::now() >= nextReport) {
      v1::PlanProgress event;
      event.set_phase(toMessage(progress.phase.load()));
      event.set_elapsed_s(std::chrono::duration<double>(Clock::now() - now).count());
      event.set_time_limit_s(params.timeLimit);
      event.set_validity_checks(progress.validityChecks.load());
      event.set_motion_checks(progress.motionChecks.load());
      event.set_valid_motions(progress.validMotions.load());
      event.set_valid_states(progress.validStates.load());
      event.set_object_paths_found(progress.objectPathsFound.load());
      event.set_guide_paths_found(progress.guidePathsFound.load());
      event.set_request_id(request.request_id());
      context.progress(event);
      nextReport += std::chrono::milliseconds(200);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  worker.join();
  ++plansServed_;

  if (static_cast<std::int64_t>(result.objectPath.size()) > limits.maxWaypoints) {
    fail(ErrorCode::ResourceExhausted, "the plan has " + std::to_string(result.objectPath.size()) +
                                           " waypoints, the server returns at most " + std::to_string(limits.maxWaypoints) +
                                           " (limits.max_waypoints; a coarser tuning.edge_resolution_m helps)");
  }
  if (result.resampled && static_cast<std::int64_t>(result.resampled->times.size()) > limits.maxWaypoints) {
    fail(ErrorCode::ResourceExhausted, "the trajectory resampled every " + number(result.resampled->period) + " s has " +
                                           std::to_string(result.resampled->times.size()) +
                                           " samples, the server returns at most " + std::to_string(limits.maxWaypoints) +
                                           " (limits.max_waypoints; a longer tuning.control_period_s helps)");
  }
  if (result.status == planning::PlanStatus::InvalidParameters) fail(ErrorCode::InvalidArgument, result.message);
  if (result.status == planning::PlanStatus::PlannerError) fail(ErrorCode::Internal, result.message);
  if (result.status == planning::PlanStatus::Cancelled) {
    result.message = cancelAll_ ? "cancelled: the server is shutting down" : "cancelled by the client";
  }
  v1::PlanObjectPathResponse response;
  writePlanResult(result, &response);
  response.set_request_id(request.request_id());
  response.set_problem_id(stored->id());
  response.set_threshold(sampler->threshold());
  response.mutable_timing()->set_queue_s(std::chrono::duration<double>(now - received).count());
  *response.mutable_server() = serverComponent();
  response.set_server_host(hostName());
  *response.mutable_planner_library() = omplComponent();
  *response.mutable_sampler() = pluginVersion(registry_, plugin_host::PluginKind::Sampler, samplerName);
  *response.mutable_metric() = pluginVersion(registry_, plugin_host::PluginKind::Metric, metricName);
  return response;
}

v1::ResolveRedundancyResponse PlannerService::resolveRedundancy(const v1::ResolveRedundancyRequest& request,
                                                                ResolveSession* session) {
  admit();
  const CounterSlot slot(activeResolves_, config_.limits.maxConcurrentResolves,
                         "the server is running " + std::to_string(config_.limits.maxConcurrentResolves) +
                             " resolves, its limit (limits.max_concurrent_resolves)");
  if (request.queries_size() == 0) fail(ErrorCode::InvalidArgument, "queries: at least one robot");
  redundancy::ResolverParams params;
  if (request.max_evaluations() < 0 || request.max_evaluations() > 100000) {
    fail(ErrorCode::InvalidArgument, "max_evaluations: must be within [0, 100000]");
  }
  if (request.max_evaluations() > 0) params.maxEvaluations = request.max_evaluations();
  if (!(request.time_budget_s() >= 0.0 && request.time_budget_s() <= 10.0)) {
    fail(ErrorCode::InvalidArgument, "time_budget_s: must be within [0, 10] s");
  }
  params.timeBudget = request.time_budget_s();
  if (request.has_motion_penalty()) {
    if (!(std::isfinite(request.motion_penalty()) && request.motion_penalty() >= 0.0 && request.motion_penalty() <= 100.0)) {
      fail(ErrorCode::InvalidArgument, "motion_penalty: must be within [0, 100]");
    }
    params.motionPenalty = request.motion_penalty();
  }
  if (request.dynamic_safe_distance_m() != 0.0) params.dynamicSafeDistance = request.dynamic_safe_distance_m();
  if (!(params.dynamicSafeDistance > 0.0) || !std::isfinite(params.dynamicSafeDistance)) {
    fail(ErrorCode::InvalidArgument, "dynamic_safe_distance_m: must be > 0");
  }
  constexpr int kMaxDynamicObstacles = 1000;
  if (request.obstacles_size() > kMaxDynamicObstacles) {
    fail(ErrorCode::ResourceExhausted, "obstacles: " + std::to_string(request.obstacles_size()) + ", at most " +
                                           std::to_string(kMaxDynamicObstacles) + " per call");
  }
  std::vector<collision::DynamicObstacle> obstacles;
  for (int k = 0; k < request.obstacles_size(); ++k) {
    const auto& o = request.obstacles(k);
    const std::string field = "obstacles[" + std::to_string(k) + "]";
    const Eigen::Vector3d centre(o.position().x(), o.position().y(), o.position().z());
    if (!centre.allFinite()) fail(ErrorCode::InvalidArgument, field + ".position: must be finite");
    if (!(o.radius_m() >= 0.0) || !std::isfinite(o.radius_m())) fail(ErrorCode::InvalidArgument, field + ".radius_m: must be ≥ 0");
    obstacles.push_back({centre, o.radius_m()});
  }

  // The robots' world: a problem's, or a standalone robot's made for this call.
  std::string worldKey;
  std::shared_ptr<const world::Problem> base;
  std::shared_ptr<const collision::CollisionWorld> collisionWorld;
  const bool standalone = request.has_standalone();
  if (standalone) {
    const auto& s = request.standalone();
    std::shared_ptr<const StoredRobot> robot;
    std::shared_ptr<const StoredEnvironment> env;
    try {
      robot = store_.findRobot(s.robot_id());
      env = store_.findEnvironment(s.environment_id());
    } catch (const ServiceError& e) {
      fail(e.code(), std::string("standalone: ") + e.what());
    }
    if (!robot) fail(ErrorCode::NotFound, "standalone.robot_id: unknown robot '" + s.robot_id() + "' (" + store_.knownRobots() + ")");
    if (!env) {
      fail(ErrorCode::NotFound, "standalone.environment_id: unknown environment '" + s.environment_id() + "' (" +
                                    store_.knownEnvironments() + ")");
    }
    Eigen::Vector3d size(0.05, 0.05, 0.05);
    if (s.has_object_size()) size = Eigen::Vector3d(s.object_size().x(), s.object_size().y(), s.object_size().z());
    if (!size.allFinite() || !(size.array() > 0.0).all() || (size.array() > model::ObjectModel::kMaxExtent).any()) {
      fail(ErrorCode::InvalidArgument, "standalone.object_size: must be within (0, " +
                                           number(model::ObjectModel::kMaxExtent) + "] m in every dimension");
    }
    auto p = std::make_shared<world::Problem>();
    p->name = "standalone " + robot->model->name();
    p->environment = env->environment;
    auto team = std::make_shared<model::Team>();
    team->members.push_back({robot->model->name(), robot->model, Pose::Identity()});
    p->team = std::move(team);
    auto object = std::make_shared<model::ObjectModel>();
    object->name = "held object";
    object->size = size;
    p->object = std::move(object);
    p->startConfigurations = {robot->model->neutralConfiguration()};
    base = std::move(p);
    collisionWorld = env->collisionWorld();
    std::ostringstream key;
    key.precision(17);
    key << "standalone\n" << robot->id << '\n' << env->id << '\n' << size.transpose();
    worldKey = key.str();
  } else {
    if (request.problem_id().empty()) fail(ErrorCode::InvalidArgument, "problem_id or standalone: required");
    const auto stored = problemOf(request.problem_id());
    worldKey = stored->id();
    base = stored->problem();
    collisionWorld = stored->collisionWorld();
  }
  if (session && session->problemId != worldKey) {
    session->problemId = worldKey;
    session->lastConfiguration.clear();
  }

  // The queries, and the formation they ask for (nominal_base, or a standalone robot where it stands).
  struct Query {
    int robot = 0;
    Pose objectPose;
    JointVector current;
  };
  const auto& team = *base->team;
  std::vector<Query> queries;
  std::map<int, Eigen::Vector3d> nominal;  // robot → base offset from its grasp (NominalFormation)
  for (int k = 0; k < request.queries_size(); ++k) {
    const auto& query = request.queries(k);
    const std::string field = "queries[" + std::to_string(k) + "]";
    Query q;
    if (!standalone) {
      q.robot = -1;
      std::vector<std::string> members;
      for (int i = 0; i < team.size(); ++i) {
        members.push_back(team.members[static_cast<std::size_t>(i)].name);
        if (members.back() == query.robot()) q.robot = i;
      }
      if (q.robot < 0) {
        fail(ErrorCode::NotFound, field + ".robot: problem '" + base->name + "' has no robot '" + query.robot() +
                                      "' (team: " + joined(members) + ")");
      }
    }
    const auto& member = team.members[static_cast<std::size_t>(q.robot)];
    if (query.has_object_pose()) {
      q.objectPose = readPose(query.object_pose(), field + ".object_pose");
    } else if (query.has_grasp_pose()) {
      q.objectPose = readPose(query.grasp_pose(), field + ".grasp_pose") * member.grasp.inverse();
    } else {
      fail(ErrorCode::InvalidArgument, field + ": needs object_pose or grasp_pose");
    }
    if (query.has_current()) {
      q.current = readConfiguration(query.current(), *member.robot, member.name, field + ".current");
    } else if (session && session->lastConfiguration.count(member.name)) {
      q.current = session->lastConfiguration.at(member.name);
    } else {
      fail(ErrorCode::InvalidArgument, field + ".current: required (no earlier answer for '" + member.name + "' on this call)");
    }
    const Pose grasp = team.graspInWorld(q.robot, q.objectPose);
    std::optional<Eigen::Vector3d> offset;
    if (query.has_nominal_base()) {
      const auto& b = query.nominal_base();
      if (!std::isfinite(b.x_m()) || !std::isfinite(b.y_m()) || !std::isfinite(b.yaw_rad())) {
        fail(ErrorCode::InvalidArgument, field + ".nominal_base: must be finite");
      }
      offset = redundancy::NominalFormation::relativeBase(grasp, b.x_m(), b.y_m(), b.yaw_rad());
    } else if (standalone) {
      offset = redundancy::NominalFormation::relativeBase(grasp, q.current[0], q.current[1], q.current[2]);
    }
    if (offset) {
      const auto it = nominal.find(q.robot);
      if (it == nominal.end()) {
        nominal[q.robot] = *offset;
      } else if (query.has_nominal_base() && !it->second.isApprox(*offset, 1e-9)) {
        fail(ErrorCode::InvalidArgument, field + ".nominal_base: robot '" + member.name +
                                             "' is asked for twice with different nominal bases");
      }  // a standalone robot's implicit formation is its first query's
    }
    queries.push_back(std::move(q));
  }
  // A formation of its own: the start bases moved so that NominalFormation finds these offsets
  // (the metric's F and the tracking's re-centring both read the formation from the start).
  std::shared_ptr<const world::Problem> problem = base;
  if (!nominal.empty()) {
    // Offsets are relative to the grasp, so the start object pose they are laid out at does not
    // matter: a formation held while the object moves keeps its scene.
    auto copy = std::make_shared<world::Problem>(*base);
    std::ostringstream key;
    key << std::fixed;
    key.precision(4);  // 0.1 mm and 0.1 mrad: a control loop holding a formation reuses its scene
    for (const auto& [i, offset] : nominal) {
      const Pose grasp = team.graspInWorld(i, copy->startObjectPose);
      auto& q = copy->startConfigurations[static_cast<std::size_t>(i)];
      q.head<3>() = redundancy::NominalFormation::absoluteBase(grasp, offset);
      key << '\n' << i << ' ' << offset.transpose();
    }
    worldKey += key.str();
    problem = std::move(copy);
  }
  v1::PluginChoice metric = request.metric();
  metric.set_name(metricOf(metric));
  const auto entry = cachedScene(worldKey, problem, collisionWorld, metric);
  const auto& scene = entry->scene;
  collision::TeamWorkspace ws(team);
  v1::ResolveRedundancyResponse response;
  response.set_request_id(request.request_id());
  for (const auto& query : queries) {
    const int robot = query.robot;
    const auto& member = team.members[static_cast<std::size_t>(robot)];
    const Pose& objectPose = query.objectPose;
    const JointVector& current = query.current;
    const auto t0 = Clock::now();
    auto& kws = ws.robots[static_cast<std::size_t>(robot)];
    // Where the robot holds the object now: the start of the tracking step.
    const Pose previousObjectPose = kinematics::endEffectorPose(*member.robot, current, kws) * member.grasp.inverse();
    const auto resolved =
        redundancy::resolveRedundancy(scene, robot, current, previousObjectPose, objectPose, params, ws, obstacles);
    auto* out = response.add_results();
    out->set_robot(member.name);
    out->set_evaluations(resolved.evaluations);
    const JointVector& q = resolved.ok ? resolved.q : current;
    writeConfiguration(q, out->mutable_configuration());
    if (resolved.ok) {
      out->set_status(v1::RESOLVE_STATUS_OK);
      writeMetric(resolved.metric, out->mutable_metric());
      if (session) session->lastConfiguration[member.name] = resolved.q;
    } else {
      out->set_status(resolved.reason == "the metric failed" ? v1::RESOLVE_STATUS_METRIC_FAILED
                                                               : v1::RESOLVE_STATUS_TRACKING_FAILED);
      out->set_message("robot '" + member.name + "': " + resolved.reason);
    }
    const Vector6 residual = poseError(team.graspInWorld(robot, objectPose), kinematics::endEffectorPose(*member.robot, q, kws));
    out->set_position_residual_m(residual.head<3>().norm());
    out->set_orientation_residual_rad(residual.tail<3>().norm());
    if (!obstacles.empty()) {
      out->set_dynamic_clearance_m(collision::footprintDistance(*member.robot, q.head<3>(), obstacles));
    }
    out->set_time_s(std::chrono::duration<double>(Clock::now() - t0).count());
  }
  return response;
}

v1::LoadRobotModelResponse PlannerService::loadRobotModel(const v1::LoadRobotModelRequest& request) {
  admit();
  const auto loaded = store_.loadRobot(readRobotSource(request.source(), "source"), "source");
  v1::LoadRobotModelResponse response;
  response.set_robot_id(loaded.entry->id);
  response.set_already_loaded(loaded.alreadyLoaded);
  writeRobotInfo(*loaded.entry, response.mutable_robot());
  return response;
}

v1::LoadEnvironmentResponse PlannerService::loadEnvironment(const v1::LoadEnvironmentRequest& request) {
  admit();
  if (!request.has_source()) fail(ErrorCode::InvalidArgument, "source: required");
  const auto build = readEnvironmentSource(request.source(), "source", config_.limits.maxOctreeBytes, config_.limits.maxOctreeNodes);
  const auto loaded = store_.loadEnvironment(build.contentKey, request.source().name(), build.build, "source");
  v1::LoadEnvironmentResponse response;
  response.set_environment_id(loaded.entry->id);
  response.set_already_loaded(loaded.alreadyLoaded);
  writeEnvironmentInfo(*loaded.entry, response.mutable_environment());
  return response;
}

v1::LoadProblemResponse PlannerService::loadProblem(const v1::LoadProblemRequest& request) {
  admit();
  const auto loaded = loadInline(request.problem(), "problem");
  v1::LoadProblemResponse response;
  response.set_problem_id(loaded.entry->id());
  response.set_already_loaded(loaded.alreadyLoaded);
  writeProblemInfo(*loaded.entry, response.mutable_problem());
  return response;
}

v1::ListRobotsResponse PlannerService::listRobots() const {
  v1::ListRobotsResponse response;
  for (const auto& r : store_.robots()) writeRobotInfo(*r, response.add_robots());
  return response;
}

v1::ListEnvironmentsResponse PlannerService::listEnvironments() const {
  v1::ListEnvironmentsResponse response;
  for (const auto& e : store_.environments()) writeEnvironmentInfo(*e, response.add_environments());
  return response;
}

v1::ListProblemsResponse PlannerService::listProblems() const {
  v1::ListProblemsResponse response;
  for (const auto& p : store_.problems()) writeProblemInfo(*p, response.add_problems());
  return response;
}

v1::ListPluginsResponse PlannerService::listPlugins() const {
  v1::ListPluginsResponse response;
  for (const auto& p : registry_.plugins()) {
    auto* out = response.add_plugins();
    out->set_kind(p.kind == plugin_host::PluginKind::Sampler ? v1::PLUGIN_KIND_SAMPLER : v1::PLUGIN_KIND_METRIC);
    out->set_name(p.name);
    out->set_version(p.version);
    out->set_build_id(p.buildId);
    out->set_file(p.file.string());
  }
  for (const auto& r : registry_.rejections()) {
    auto* out = response.add_refused();
    out->set_file(r.file.string());
    out->set_reason(r.reason);
  }
  return response;
}

v1::ListPlannersResponse PlannerService::listPlanners() const {
  v1::ListPlannersResponse response;
  for (const auto& name : planning::availablePlanners()) response.add_planners(name);
  response.set_default_planner("RRTConnect");
  response.add_frameworks("schf");
  for (const auto& name : plugin_host::compositeFrameworks()) response.add_frameworks(name);
  response.add_frameworks("virtual");  // the virtual_structure sampler, as "schf" is semi_coupled
  for (const auto& name : registry_.names(plugin_host::PluginKind::Sampler)) response.add_frameworks(name);
  return response;
}

v1::GetServerInfoResponse PlannerService::serverInfo() const {
  v1::GetServerInfoResponse response;
  *response.mutable_server() = serverComponent();
  *response.mutable_planner_library() = omplComponent();
  const auto& l = config_.limits;
  auto* limits = response.mutable_limits();
  limits->set_max_planning_time_s(l.maxPlanningTime);
  limits->set_max_concurrent_plans(l.maxConcurrentPlans);
  limits->set_max_message_bytes(l.maxMessageBytes);
  limits->set_max_robots(l.maxRobots);
  limits->set_max_waypoints(l.maxWaypoints);
  limits->set_max_octree_bytes(l.maxOctreeBytes);
  limits->set_max_octree_nodes(l.maxOctreeNodes);
  limits->set_max_threads_per_plan(l.maxThreadsPerPlan > 0 ? l.maxThreadsPerPlan
                                                            : static_cast<int>(std::thread::hardware_concurrency()));
  limits->set_max_loaded_models(l.maxLoadedModels);
  limits->set_max_concurrent_resolves(l.maxConcurrentResolves);
  limits->set_max_resolve_streams(l.maxResolveStreams);
  limits->set_scene_cache_size(l.sceneCacheSize);
  response.set_uptime_s(std::chrono::duration<double>(Clock::now() - started_).count());
  response.set_active_plans(activePlans_.load());
  response.set_plans_served(plansServed_.load());
  {
    std::lock_guard lock(sceneMutex_);
    response.set_listen_address(listenAddress_.empty() ? config_.listen : listenAddress_);
  }
  response.set_rss_bytes(residentBytes());
  response.set_loaded_models(store_.size());
  return response;
}

}  // namespace m3plan::server
