// m3plan: the command line of the m3plan planning service.
//   offline:  check, render, solve-start, plugins, planners, validate      (problem files, in process)
//   server:   plan, resolve, robots, envs, problems, load-robot, load-env, load-problem, info, health
// The server is --server ADDR, else $M3PLAN_SERVER, else 127.0.0.1:50051; `plan --local` runs the
// same service in this process. Exit codes: 0 solved / ok, 3 ran but not solved, 1 error, 2 usage.

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <sstream>

#include "m3plan/world/problem.hpp"
#include "offline_commands.hpp"
#include "plan_report.hpp"
#include "robot_check.hpp"
#include "planner_client.hpp"
#include "scene_upload.hpp"

namespace {

using namespace m3plan;
using namespace m3plan::cli;

struct PlanOptions {
  std::string scene, problem, planner, framework, sampler, samplerConfig, metric, metricConfig, requestId;
  std::string out, png, plot;
  std::vector<std::string> pluginDirs;
  std::optional<double> threshold, minBaseClearance, motionPenalty;
  std::optional<int> optimizationStride;
  bool strictThreshold = false;
  double controlPeriod = 0.0, optimizeTime = 0.0;
  double time = 30.0;
  std::uint64_t seed = 1;
  int threads = 0;
  bool local = false;
  bool progressLines = false;
};

std::vector<double> numbers(const std::string& text, std::size_t count, const std::string& what) {
  std::istringstream in(text);
  std::vector<double> values;
  for (double v; in >> v;) values.push_back(v);
  if (!in.eof() || (count > 0 && values.size() != count)) {
    throw CLI::ValidationError(what, "needs " + std::to_string(count) + " numbers separated by spaces");
  }
  return values;
}

/// The server names an uploaded scene by its request field ("inline_problem: …"); the user knows
/// it by its file.
CallError namingTheFile(const CallError& e, const std::string& file) {
  std::string message = std::string(e.what()).substr(e.code().size() + 2);
  const std::string field = "inline_problem: ";
  if (message.rfind(field, 0) == 0) message = file + ": " + message.substr(field.size());
  return CallError(e.code(), message);
}

int plan(PlannerClient& client, const PlanOptions& o) {
  v1::PlanObjectPathRequest request;
  if (!o.scene.empty()) {
    *request.mutable_inline_problem() = uploadScene(client, o.scene);
  } else {
    request.set_problem_id(o.problem);
  }
  request.set_planner(o.planner);
  request.set_framework(o.framework);
  request.mutable_sampler()->set_name(o.sampler);
  request.mutable_sampler()->set_config(o.samplerConfig);
  request.mutable_metric()->set_name(o.metric);
  request.mutable_metric()->set_config(o.metricConfig);
  if (o.threshold) request.set_threshold(*o.threshold);
  if (o.minBaseClearance) request.mutable_tuning()->set_min_base_clearance_m(*o.minBaseClearance);
  if (o.strictThreshold) request.mutable_tuning()->set_strict_threshold(true);
  if (o.motionPenalty) request.mutable_tuning()->set_resolver_motion_penalty(*o.motionPenalty);
  if (o.optimizationStride) request.mutable_tuning()->set_resolver_optimization_stride(*o.optimizationStride);
  request.mutable_tuning()->set_control_period_s(o.controlPeriod);
  request.mutable_tuning()->set_optimize_time_s(o.optimizeTime);
  request.set_time_limit_s(o.time);
  request.set_seed(o.seed);
  request.set_threads(o.threads);
  request.set_request_id(o.requestId);
  const bool terminal = isatty(STDERR_FILENO) != 0;
  int lastSecond = -1;
  v1::PlanPhase lastPhase = v1::PLAN_PHASE_UNSPECIFIED;
  const auto showProgress = [&](const v1::PlanProgress& p) {
    if (terminal && !o.progressLines) {
      std::fprintf(stderr, "\r%s\033[K", progressLine(p).c_str());
    } else if (o.progressLines && (static_cast<int>(p.elapsed_s()) != lastSecond || p.phase() != lastPhase)) {
      // A line each second, and at each new phase.
      lastSecond = static_cast<int>(p.elapsed_s());
      lastPhase = p.phase();
      std::fprintf(stderr, "%s\n", progressLine(p).c_str());
    }
  };
  v1::PlanObjectPathResponse response;
  try {
    try {
      response = client.plan(request, showProgress);
    } catch (const CallError& e) {
      // Behind a load balancer the uploads may have gone to another replica: send the models with
      // the plan itself, once.
      if (o.scene.empty() || !lacksUploadedModel(e, request.inline_problem())) throw;
      std::cerr << "m3plan: " << e.what() << "\nm3plan: sending the scene's models with the plan\n";
      *request.mutable_inline_problem() = selfContainedScene(o.scene);
      response = client.plan(request, showProgress);
    }
  } catch (const CallError& e) {
    if (o.scene.empty()) throw;
    throw namingTheFile(e, o.scene);
  }
  if (terminal && !o.progressLines) std::fprintf(stderr, "\r\033[K");
  std::cout << (o.scene.empty() ? "problem " + o.problem : "scene " + o.scene) << " (" << response.problem_id() << ")\n";
  printPlanSummary(response, std::cout);
  if (!o.out.empty()) {
    writeJson(response, o.out);
    std::cout << "response: " << o.out << '\n';
  }
  if (!o.png.empty()) {
    renderPlan(world::loadProblem(o.scene), response, o.png);
    std::cout << "picture: " << o.png << '\n';
  }
  if (!o.plot.empty() && response.status() == v1::PLAN_STATUS_SOLVED) {
    plotPlanMetrics(response, o.plot);
    std::cout << "metrics: " << o.plot << '\n';
  }
  return response.status() == v1::PLAN_STATUS_SOLVED ? 0 : 3;
}

void printJson(const google::protobuf::Message& message) {
  const std::string tmp = "/dev/stdout";
  writeJson(message, tmp);
  std::cout << '\n';
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"m3plan: plan cooperative transportation with the m3plan service"};
  app.require_subcommand(1);
  const char* env = std::getenv("M3PLAN_SERVER");
  std::string server = env && *env ? env : "127.0.0.1:50051";
  double deadline = 0.0;
  app.add_option("--server", server, "planning server address (default $M3PLAN_SERVER or 127.0.0.1:50051)");
  app.add_option("--deadline", deadline, "deadline of each call to the server [s]; 0 = none");
  Connection connection;
  std::string tokenFile;
  app.add_option("--tls-ca", connection.tlsCa, "use TLS, trusting this CA (PEM) for the server's certificate");
  app.add_option("--tls-cert", connection.tlsCertificate, "client certificate (PEM) for mutual TLS")->needs("--tls-ca");
  app.add_option("--tls-key", connection.tlsKey, "client private key (PEM) for mutual TLS")->needs("--tls-cert");
  app.add_option("--token-file", tokenFile, "bearer token for the server, from this file (default $M3PLAN_TOKEN)");
  std::string scene, out, planFile;
  std::vector<std::string> pluginDirs;

  auto* check = app.add_subcommand("check", "load and validate a problem file; is the goal plannable?");
  check->add_option("scene", scene, "problem YAML")->required();
  check->add_option("--plugin-path", pluginDirs, "extra plugin directory (repeatable)");
  RobotCheckOptions robotCheck;
  auto* checkRobotCmd = app.add_subcommand("check-robot", "check a robot description: joints, reach, self-collision pairs, IK, timing");
  checkRobotCmd->add_option("description", robotCheck.description, "robot description YAML")->required();
  checkRobotCmd->add_option("--samples", robotCheck.samples, "random configurations (default 1000)")->check(CLI::PositiveNumber);
  checkRobotCmd->add_option("--seed", robotCheck.seed, "seed of the random configurations");
  checkRobotCmd->add_option("--srdf-out", robotCheck.srdfOut, "write the pairs never to check as an SRDF");
  auto* render = app.add_subcommand("render", "write a problem's top view (PNG, or SVG for .svg)");
  render->add_option("scene", scene, "problem YAML")->required();
  render->add_option("out", out, "PNG file")->required();
  auto* solve = app.add_subcommand("solve-start", "print start configurations that close the chain");
  solve->add_option("scene", scene, "problem YAML")->required();
  bool keepBases = false;
  solve->add_flag("--keep-bases", keepBases, "keep each base where the problem's start puts it; solve only the arms");
  auto* plugins = app.add_subcommand("plugins", "list the plugins that load here (and those refused)");
  plugins->add_option("--plugin-path", pluginDirs, "extra plugin directory (repeatable)");
  auto* planners = app.add_subcommand("planners", "list the OMPL planners");
  auto* validate = app.add_subcommand(
      "validate", "validate a plan written by `plan --out` against its problem file (its checks, and its start and goal)");
  validate->add_option("plan", planFile, "plan JSON")->required();
  validate->add_option("--scene", scene, "the problem file it was planned on")->required();

  PlanOptions o;
  auto* planCmd = app.add_subcommand("plan", "plan a problem (uploading a scene file's models) and report");
  auto* what = planCmd->add_option_group("problem");
  what->add_option("--scene", o.scene, "problem file: its robots and octree are uploaded as needed");
  what->add_option("--problem", o.problem, "a problem the server has loaded (ID or name)");
  what->require_option(1);
  planCmd->add_flag("--local", o.local, "run the service in this process instead of on a server");
  planCmd->add_option("--planner", o.planner, "OMPL planner (default RRTConnect)");
  planCmd->add_option("--framework", o.framework, "schf (default), decoupled, centralized, virtual (the virtual-structure baseline), or a centralized baseline: pj, at, tb");
  planCmd->add_option("--sampler", o.sampler, "sampler (fCC) plugin, overrides --framework");
  planCmd->add_option("--sampler-config", o.samplerConfig, "sampler parameters, YAML/JSON text");
  planCmd->add_option("--metric", o.metric, "metric (fRC) plugin");
  planCmd->add_option("--metric-config", o.metricConfig, "metric parameters, YAML/JSON text");
  planCmd->add_option("--threshold", o.threshold, "thres of Eq. (15), in [0, 1]");
  planCmd->add_flag("--strict-threshold", o.strictThreshold, "every waypoint beats the threshold, not only the checked states");
  planCmd->add_option("--min-base-clearance", o.minBaseClearance, "clearance of every base from obstacles [m] (default 0.05)");
  planCmd->add_option("--control-period", o.controlPeriod, "also sample the trajectory every this many seconds (0.01 = 100 Hz)");
  planCmd->add_option("--motion-penalty", o.motionPenalty,
                      "Eq. (13) times exp(-this x each base's squared departure from tracking): faster execution; default 0.3, 0 = the paper's");
  planCmd->add_option("--optimization-stride", o.optimizationStride,
                      "Nelder-Mead at every n-th waypoint while f_RC is above thres, tracking between; default 2, 1 = the paper's")
      ->check(CLI::Range(1, 100));
  planCmd->add_option("--optimize-time", o.optimizeTime, "anytime path improvement [s]: an optimal planner's search (RRTstar, BITstar, …), else more shortcuts");
  planCmd->add_option("--time", o.time, "time limit [s]");
  planCmd->add_option("--seed", o.seed, "seed");
  planCmd->add_option("--threads", o.threads, "racing planner instances (0 = the server's default)");
  planCmd->add_option("--request-id", o.requestId, "request ID for the server's log");
  planCmd->add_option("--out", o.out, "write the response as canonical JSON");
  planCmd->add_option("--png", o.png, "write the top view with the plan, PNG or .svg (needs --scene)");
  planCmd->add_option("--plot", o.plot, "plot mu, F, B and f_RC per robot against time, PNG or .svg");
  planCmd->add_option("--plugin-path", o.pluginDirs, "with --local: extra plugin directory (repeatable)");
  planCmd->add_flag("--progress", o.progressLines, "print a progress line each second and phase (also off a terminal)");

  std::string problem, robot, objectPose, current, metric;
  auto* resolve = app.add_subcommand("resolve", "resolve one robot's redundancy (Eq. (13)) on the server");
  resolve->add_option("--problem", problem, "loaded problem (ID or name)")->required();
  resolve->add_option("--robot", robot, "team member (e.g. r1)")->required();
  resolve->add_option("--object-pose", objectPose, "\"x y z roll pitch yaw\" [m, rad]")->required();
  resolve->add_option("--current", current, "current configuration, space separated")->required();
  resolve->add_option("--metric", metric, "metric plugin");

  auto* robots = app.add_subcommand("robots", "list the server's robot models");
  auto* envs = app.add_subcommand("envs", "list the server's environments");
  auto* problems = app.add_subcommand("problems", "list the server's problems");
  auto* info = app.add_subcommand("info", "the server's version, limits and load");
  auto* health = app.add_subcommand("health", "grpc.health.v1 check: exit 0 when serving");
  std::string file, name;
  auto* loadRobot = app.add_subcommand("load-robot", "upload a robot description, its URDF and its meshes and SRDF");
  loadRobot->add_option("description", file, "robot description YAML")->required();
  auto* loadEnv = app.add_subcommand("load-env", "upload an OctoMap .bt/.ot file");
  loadEnv->add_option("octree", file, "octree file")->required();
  loadEnv->add_option("--name", name, "a name for it");
  auto* loadProblem = app.add_subcommand("load-problem", "upload a problem file with its robots and octree");
  loadProblem->add_option("scene", file, "problem YAML")->required();

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  }
  if (*planCmd && !o.png.empty() && o.scene.empty()) {
    std::cerr << "m3plan plan: --png needs --scene (the picture draws the problem file's world)\n";
    return 2;
  }
  try {
    if (*check) return checkScene(scene, pluginDirs);
    if (*checkRobotCmd) return checkRobot(robotCheck);
    if (*render) return renderScene(scene, out);
    if (*solve) return solveStart(scene, keepBases);
    if (*plugins) return listPlugins(pluginDirs);
    if (*planners) return listPlanners();
    if (*validate) return validatePlan(planFile, scene);
    connection.address = server;
    connection.deadlineSeconds = deadline;
    if (!tokenFile.empty()) {
      std::istringstream in(readFile(tokenFile));
      in >> connection.token;
    } else if (const char* token = std::getenv("M3PLAN_TOKEN")) {
      connection.token = token;
    }
    if (*health) {
      std::string state;
      const bool serving = checkHealth(connection, state);
      std::cout << server << ": " << state << '\n';
      return serving ? 0 : 1;
    }
    auto client = *planCmd && o.local ? makeLocal(o.pluginDirs) : connectRemote(connection);
    if (*planCmd) return plan(*client, o);
    if (*resolve) {
      v1::ResolveRedundancyRequest request;
      request.set_problem_id(problem);
      request.mutable_metric()->set_name(metric);
      auto* q = request.add_queries();
      q->set_robot(robot);
      const auto t = numbers(objectPose, 6, "--object-pose");
      const Pose pose = makePose(t[0], t[1], t[2], t[3], t[4], t[5]);
      auto* p = q->mutable_object_pose();
      p->mutable_position()->set_x(pose.translation().x());
      p->mutable_position()->set_y(pose.translation().y());
      p->mutable_position()->set_z(pose.translation().z());
      const Eigen::Quaterniond rotation(pose.linear());
      p->mutable_orientation()->set_x(rotation.x());
      p->mutable_orientation()->set_y(rotation.y());
      p->mutable_orientation()->set_z(rotation.z());
      p->mutable_orientation()->set_w(rotation.w());
      for (double v : numbers(current, 0, "--current")) q->mutable_current()->add_values(v);
      const auto response = client->resolve(request);
      printJson(response);
      return response.results(0).status() == v1::RESOLVE_STATUS_OK ? 0 : 3;
    }
    if (*robots) {
      const auto list = client->listRobots();
      for (const auto& r : list.robots()) {
        std::printf("%-24s %-16s %2d dof  %s\n", r.id().c_str(), r.name().c_str(), r.dof(), r.source().c_str());
      }
      return 0;
    }
    if (*envs) {
      const auto list = client->listEnvironments();
      for (const auto& e : list.environments()) {
        std::printf("%-22s %-16s %.3f m  %8lld voxels  %s\n", e.id().c_str(), e.name().c_str(), e.resolution_m(),
                    static_cast<long long>(e.occupied_voxels()), e.source().c_str());
      }
      return 0;
    }
    if (*problems) {
      const auto list = client->listProblems();
      for (const auto& p : list.problems()) {
        std::printf("%-26s %-8s %d robots  %s\n", p.id().c_str(), p.name().c_str(), p.team_size(), p.description().c_str());
      }
      return 0;
    }
    if (*info) {
      printJson(client->serverInfo());
      return 0;
    }
    if (*loadRobot) {
      const auto r = client->loadRobot(robotUpload(file));
      std::cout << r.robot_id() << (r.already_loaded() ? " (already loaded)" : " (loaded)") << '\n';
      return 0;
    }
    if (*loadEnv) {
      v1::LoadEnvironmentRequest request;
      request.mutable_source()->set_octree(readFile(file));
      request.mutable_source()->set_name(name.empty() ? std::filesystem::path(file).stem().string() : name);
      const auto r = client->loadEnvironment(request);
      std::cout << r.environment_id() << (r.already_loaded() ? " (already loaded)" : " (loaded)") << '\n';
      return 0;
    }
    if (*loadProblem) {
      v1::LoadProblemRequest request;
      *request.mutable_problem() = uploadScene(*client, file);
      const auto r = client->loadProblem(request);
      std::cout << r.problem_id() << (r.already_loaded() ? " (already loaded)" : " (loaded)") << '\n';
      return 0;
    }
  } catch (const CallError& e) {
    std::cerr << "m3plan: " << e.what() << '\n';
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "m3plan: " << e.what() << '\n';
    return 1;
  }
  return 2;
}
