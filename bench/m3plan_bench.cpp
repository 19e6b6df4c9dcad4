// m3plan-bench: the benchmark harness. Each subcommand prints one JSON object (with --json) or a
// short human-readable summary.

#include <CLI/CLI.hpp>
#include <iostream>

#include "collision_benchmark.hpp"
#include "ik_benchmark.hpp"
#include "plan_benchmark.hpp"
#include "robot_load_benchmark.hpp"
#include "scaling_benchmark.hpp"
#include "tables_benchmark.hpp"
#ifdef M3PLAN_BENCH_SERVICE
#include "service_benchmark.hpp"
#endif

namespace {

void printSummary(const nlohmann::json& report, const std::string& prefix = {}) {
  for (const auto& [key, value] : report.items()) {
    if (!value.is_object()) {
      std::cout << prefix << key << ": " << value.dump() << '\n';
    } else if (!prefix.empty() || key == "in_process" || key == "grpc" || key == "latency" || key == "summary") {
      printSummary(value, prefix + key + ".");  // the service benchmarks' modes
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"m3plan-bench: benchmarks of the m3plan planning library"};
  app.require_subcommand(1);
  bool json = false;
  app.add_flag("--json", json, "print one JSON object instead of a summary");

  m3plan::bench::IkBenchmarkOptions ik;
  std::string mode = "base_fixed";
  auto* ikCommand = app.add_subcommand("ik", "FK, Jacobian and IK on reachable poses of one robot");
  ikCommand->add_option("--robot", ik.robotPath, "robot description YAML")->required()->check(CLI::ExistingFile);
  ikCommand->add_option("--samples", ik.samples, "number of target poses")->check(CLI::PositiveNumber);
  ikCommand->add_option("--seed", ik.seed, "seed of the target sampler");
  ikCommand->add_option("--mode", mode, "base_fixed (the paper's computeIK) or whole_body")
      ->check(CLI::IsMember({"base_fixed", "whole_body"}));
  ikCommand->add_option("--tolerance", ik.ik.tolerance, "IK tolerance [m, rad]")->check(CLI::PositiveNumber);
  ikCommand->add_flag("--closed-form", ik.closedForm,
                      "base fixed: the closed form where the arm has one (UR type), the iterative solver elsewhere");
  ikCommand->add_flag("--json", json, "print one JSON object instead of a summary");

  m3plan::bench::CollisionBenchmarkOptions collision;
  auto* collisionCommand = app.add_subcommand("collision", "robot, object and clearance queries on a scene");
  collisionCommand->add_option("--scene", collision.scenePath, "problem YAML")->required()->check(CLI::ExistingFile);
  collisionCommand->add_option("--samples", collision.samples, "queries of each kind")->check(CLI::PositiveNumber);
  collisionCommand->add_option("--seed", collision.seed, "seed of the sampler");
  collisionCommand->add_flag("--json", json, "print one JSON object instead of a summary");

  m3plan::bench::PlanBenchmarkOptions plan;
  m3plan::bench::RobotLoadBenchmarkOptions load;
  auto* loadCommand = app.add_subcommand("load-robot", "load a mesh robot: a generated one of --links links, or --robot");
  loadCommand->add_option("--robot", load.robotPath, "robot description YAML (default: generate one)")->check(CLI::ExistingFile);
  loadCommand->add_option("--links", load.links, "generated robot: links with a mesh (at least 11)")->check(CLI::Range(11, 200));
  loadCommand->add_option("--segments", load.segments, "generated robot: segments of its round meshes")->check(CLI::Range(8, 256));
  loadCommand->add_option("--repeats", load.repeats, "loads timed after the first")->check(CLI::PositiveNumber);

  auto* planCommand = app.add_subcommand("plan", "repeated planning runs on a scene");
  planCommand->add_option("--scene", plan.scenePath, "problem YAML")->required()->check(CLI::ExistingFile);
  planCommand->add_option("--framework", plan.framework,
                          "schf, decoupled, centralized, a fully centralized baseline (pj, at, tb) or the virtual-structure baseline (virtual)")
      ->check(CLI::IsMember({"schf", "semi_coupled", "decoupled", "centralized", "pj", "at", "tb", "virtual"}));
  planCommand->add_flag("--paper-mode", plan.paperMode,
                        "SCHF as the paper compared it: iterative IK only, no corridor guide (guide bias 0), Eq. (13) as it stands (no motion penalty, every waypoint)");
  planCommand->add_option("--max-object-paths", plan.maxObjectPaths,
                          "object paths handed to the robots before giving up (0 = until the time limit; 1 = the "
                          "paper's single-attempt decoupled framework)")
      ->check(CLI::NonNegativeNumber);
  planCommand->add_option("--composite-range", plan.composite.range,
                          "pj/at/tb: planner range in the composite space (0 = OMPL's default)")
      ->check(CLI::NonNegativeNumber);
  planCommand->add_option("--composite-delta", plan.composite.delta, "pj/at/tb: manifold step (OMPL's delta)")
      ->check(CLI::PositiveNumber);
  planCommand->add_option("--sampler", plan.sampler, "sampler (fCC) plugin by name (default: the framework's)");
  planCommand->add_option("--sampler-config", plan.samplerConfig, "sampler parameters, YAML/JSON text");
  planCommand->add_option("--metric", plan.metric, "metric (fRC) plugin by name");
  planCommand->add_option("--metric-config", plan.metricConfig, "metric parameters, YAML/JSON text");
  planCommand->add_option("--plugin-path", plan.pluginDirs, "extra plugin directory (repeatable)");
  planCommand->add_option("--planner", plan.planner, "OMPL planner name");
  planCommand->add_option("--runs", plan.runs, "number of runs")->check(CLI::PositiveNumber);
  planCommand->add_option("--time", plan.timeLimit, "time limit per run [s]")->check(CLI::PositiveNumber);
  planCommand->add_option("--seed", plan.seed, "seed of the first run (run k: seed + k)");
  planCommand->add_option("--threads", plan.threads, "racing planner instances (0 = all cores)");
  planCommand->add_option("--range", plan.range, "planner extension range (default: PlanParams')");
  planCommand->add_option("--guide-bias", plan.guideBias, "share of samples near the relaxed guide path, 0 = off");
  planCommand->add_option("--guide-spread", plan.guideSpread, "spread of guide samples' positions (state-space distance)");
  planCommand->add_option("--guide-rotation-spread", plan.guideRotationSpread, "spread of guide samples' angles (state-space distance)");
  planCommand->add_option("--guide-candidates", plan.guideCandidates, "relaxed paths per guide, the shortest kept");
  planCommand->add_option("--guide-smoothing", plan.guideCentringSmoothing, "guide centring moves averaged over ± this many poses");
  planCommand->add_option("--guide-yaw-step", plan.guideCentringYawStep, "guide centring turn step [rad], 0 = 0.05 m at the farthest base");
  planCommand->add_option("--guide-time", plan.guideTime, "time the guide path may take [s]");
  planCommand->add_option("--guide-refresh", plan.guideRefresh, "validity checks before a new guide, 0 = never");
  planCommand->add_option("--thres", plan.threshold, "fRC threshold of the ASR (Eq. 15)");
  planCommand->add_flag("--strict-threshold", plan.strictThreshold, "every waypoint must beat the threshold");
  planCommand->add_option("--optimize-time", plan.optimizeTime, "anytime path improvement [s]: an optimal planner's search, else more shortcuts");
  planCommand->add_option("--control-period", plan.controlPeriod, "resample the trajectory at this period [s]");
  planCommand->add_option("--min-base-clearance", plan.minBaseClearance, "base clearance from obstacles [m]");
  planCommand->add_option("--reposition-reach", plan.repositionReach,
                          "how far a robot below thres at a checked state may reposition there [m], 0 = never");
  planCommand->add_option("--motion-penalty", plan.motionPenalty,
                          "Eq. (13) times exp(-this x the base's squared departure from tracking, in steps); default 0.3, 0 = the paper's")
      ->check(CLI::Range(0.0, 100.0));
  planCommand->add_option("--optimization-stride", plan.optimizationStride,
                          "Nelder-Mead at every n-th waypoint while f_RC is above thres, tracking between; default 2, 1 = the paper's")
      ->check(CLI::Range(1, 100));
  planCommand->add_flag("--json", json, "print one JSON object instead of a summary");

  m3plan::bench::ScalingOptions scaling;
  auto* scalingCommand =
      app.add_subcommand("scaling", "SCHF and PJ against the team size on generated corridor problems (log-log exponents)");
  scalingCommand->add_option("--robots", scaling.robots, "team sizes (repeatable; default 2 3 4 6 8)")->check(CLI::Range(2, 16));
  scalingCommand->add_option("--checks", scaling.checks, "validity checks timed per framework and size")
      ->check(CLI::PositiveNumber);
  scalingCommand->add_option("--plans", scaling.plans, "plans per framework and size (0: checks only)")
      ->check(CLI::NonNegativeNumber);
  scalingCommand->add_option("--time", scaling.planTime, "time limit per plan [s]")->check(CLI::PositiveNumber);
  scalingCommand->add_option("--robots-dir", scaling.robotsDir, "where ur5_omni.yaml and iiwa14_omni.yaml are")
      ->check(CLI::ExistingDirectory);
  scalingCommand->add_option("--out", scaling.outFile, "JSON lines, one per framework and size (for plot_tables.py)");
  scalingCommand->add_option("--seed", scaling.seed, "seed");
  scalingCommand->add_flag("--json", json, "print one JSON object instead of a summary");

  m3plan::bench::TablesOptions tables;
  auto* tablesCommand = app.add_subcommand(
      "tables", "the paper's Tables III-V measured here: results.jsonl (resumable) and tables.md in --out");
  tablesCommand->add_option("--profile", tables.profile, "smoke (one cell, seconds), quick (< 10 min), paper (the full tables)")
      ->check(CLI::IsMember({"smoke", "quick", "paper"}));
  tablesCommand->add_option("--out", tables.outDir, "output directory (an interrupted run resumes from it)");
  tablesCommand->add_option("--scenes-dir", tables.scenesDir, "where a.yaml ... f.yaml are")->check(CLI::ExistingDirectory);
  tablesCommand->add_option("--paper-numbers", tables.paperNumbers, "the paper's tables as JSON");
  tablesCommand->add_option("--table", tables.tables, "only this table: III, IV or V (repeatable)")
      ->check(CLI::IsMember({"III", "IV", "V"}));
  tablesCommand->add_option("--scene", tables.scenes, "only this scene: a ... f (repeatable)")
      ->check(CLI::IsMember({"a", "b", "c", "d", "e", "f"}));
  tablesCommand->add_option("--framework", tables.frameworks, "only this framework (repeatable)")
      ->check(CLI::IsMember({"pj", "at", "tb", "schf_paper", "schf", "decoupled", "decoupled_retrying"}));
  tablesCommand->add_option("--planner", tables.planners, "only this planner (repeatable)")
      ->check(CLI::IsMember({"RRT", "RRTConnect", "BKPIECE1", "EST", "STRIDE", "PRM"}));
  tablesCommand->add_option("--runs", tables.runs, "runs per cell (default: the profile's)")->check(CLI::PositiveNumber);
  tablesCommand->add_option("--threads", tables.threads, "planner threads per run")->check(CLI::Range(1, 64));
  tablesCommand->add_option("--seed", tables.seed, "seed of run 0 (run k: seed + k)");
  tablesCommand->add_option("--progress", tables.progress, "auto (on a terminal), always, never")
      ->check(CLI::IsMember({"auto", "always", "never"}));
  tablesCommand->add_option("--plugin-path", tables.pluginDirs, "extra plugin directory (repeatable)");
  tablesCommand->add_option("--server", tables.server,
                            "send the runs to this planning server (or replicas behind one address) instead of planning here");
  tablesCommand->add_option("--jobs", tables.jobs, "with --server: runs in flight at once")->check(CLI::Range(1, 256));
  tablesCommand->add_flag("--render-only", tables.renderOnly,
                          "write tables.md from the runs already recorded in --out, running nothing (unfinished cells as they stand)");
  tablesCommand->add_flag("--json", json, "print one JSON object instead of a summary");

#ifdef M3PLAN_BENCH_SERVICE
  m3plan::bench::ResolveBenchmarkOptions resolve;
  auto* resolveCommand = app.add_subcommand("resolve", "ResolveRedundancy in process and over gRPC along a plan");
  resolveCommand->add_option("--scene", resolve.scenePath, "problem YAML")->required()->check(CLI::ExistingFile);
  resolveCommand->add_option("--server", resolve.server, "a running m3plan-server (default: one in this process)");
  resolveCommand->add_option("--threads", resolve.threads, "calling threads")->check(CLI::PositiveNumber);
  resolveCommand->add_option("--calls", resolve.calls, "calls per mode")->check(CLI::PositiveNumber);
  resolveCommand->add_option("--seed", resolve.seed, "seed of the plan resolved along");
  resolveCommand->add_flag("--json", json, "print one JSON object instead of a summary");
  m3plan::bench::ServeBenchmarkOptions serve;
  m3plan::bench::SoakBenchmarkOptions soak;
  auto* soakCommand = app.add_subcommand("soak", "clients mixing plans, 1 ms deadlines, cancels and resolves for a while");
  soakCommand->add_option("--scene", soak.scenePaths, "problem YAML planned at random (repeatable)")
      ->required()->check(CLI::ExistingFile);
  soakCommand->add_option("--server", soak.server, "a running m3plan-server (default: one in this process)");
  soakCommand->add_option("--clients", soak.clients, "concurrent clients")->check(CLI::PositiveNumber);
  soakCommand->add_option("--seconds", soak.seconds, "how long [s]")->check(CLI::PositiveNumber);
  soakCommand->add_option("--time", soak.planTimeLimit, "time limit of each plan [s]")->check(CLI::PositiveNumber);
  soakCommand->add_option("--seed", soak.seed, "seed of the clients' draws");
  soakCommand->add_flag("--json", json, "print one JSON object instead of a summary");

  auto* serveCommand = app.add_subcommand("serve", "PlanObjectPath over gRPC under concurrent clients");
  serveCommand->add_option("--scene", serve.scenePath, "problem YAML")->required()->check(CLI::ExistingFile);
  serveCommand->add_option("--server", serve.server, "a running m3plan-server (default: one in this process)");
  serveCommand->add_option("--clients", serve.clients, "concurrent clients")->check(CLI::PositiveNumber);
  serveCommand->add_option("--plans", serve.plans, "plans over all clients")->check(CLI::PositiveNumber);
  serveCommand->add_option("--time", serve.timeLimit, "time limit per plan [s]")->check(CLI::PositiveNumber);
  serveCommand->add_option("--threads", serve.threads, "racing planner threads per plan")->check(CLI::PositiveNumber);
  serveCommand->add_flag("--json", json, "print one JSON object instead of a summary");
#endif

  CLI11_PARSE(app, argc, argv);
  try {
    nlohmann::json report;
    if (*ikCommand) {
      ik.mode = mode == "whole_body" ? m3plan::kinematics::IkMode::WholeBody : m3plan::kinematics::IkMode::BaseFixed;
      if (ik.closedForm && ik.mode != m3plan::kinematics::IkMode::BaseFixed) {
        std::cerr << "m3plan-bench ik: --closed-form solves base-fixed IK only\n";
        return 2;
      }
      report = m3plan::bench::runIkBenchmark(ik);
    } else if (*collisionCommand) {
      report = m3plan::bench::runCollisionBenchmark(collision);
    } else if (*loadCommand) {
      report = m3plan::bench::runRobotLoadBenchmark(load);
    } else if (*planCommand) {
      report = m3plan::bench::runPlanBenchmark(plan);
    } else if (*scalingCommand) {
      report = m3plan::bench::runScalingBenchmark(scaling);
    } else if (*tablesCommand) {
      report = m3plan::bench::runTablesBenchmark(tables);
    }
#ifdef M3PLAN_BENCH_SERVICE
    else if (*resolveCommand) {
      report = m3plan::bench::runResolveBenchmark(resolve);
    } else if (*serveCommand) {
      report = m3plan::bench::runServeBenchmark(serve);
    } else if (*soakCommand) {
      report = m3plan::bench::runSoakBenchmark(soak);
    }
#endif
    if (json) {
      std::cout << report.dump() << std::endl;
    } else {
      printSummary(report);
    }
  } catch (const std::exception& e) {
    std::cerr << "m3plan-bench: " << e.what() << '\n';
    return 2;
  }
  return 0;
}
