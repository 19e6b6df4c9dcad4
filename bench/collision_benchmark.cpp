#include "collision_benchmark.hpp"

#include <chrono>
#include <random>

#include "m3plan/collision/scene_collision_checker.hpp"
#include "m3plan/kinematics/forward_kinematics.hpp"
#include "m3plan/world/problem.hpp"
#include "timing_statistics.hpp"

namespace m3plan::bench {
namespace {

using Clock = std::chrono::steady_clock;
double microseconds(Clock::duration d) { return std::chrono::duration<double, std::micro>(d).count(); }

struct Samples {
  std::vector<std::pair<int, std::vector<Pose>>> robots;  // robot index, link poses
  std::vector<Pose> objects;
  std::vector<Eigen::Vector3d> bases;  // robot index in z
};

Samples draw(const world::Problem& p, int n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const auto& ws = p.environment->workspace();
  std::uniform_real_distribution<double> x(ws.min().x(), ws.max().x()), y(ws.min().y(), ws.max().y()),
      yaw(-3.14159, 3.14159);
  Samples s;
  const auto& team = *p.team;
  std::vector<kinematics::KinematicsWorkspace> kws;
  for (const auto& m : team.members) kws.emplace_back(*m.robot);
  for (int i = 0; i < n; ++i) {
    const int r = i % team.size();
    const auto& robot = *team.members[static_cast<std::size_t>(r)].robot;
    JointVector q = robot.neutralConfiguration(x(rng), y(rng), yaw(rng));
    robot.randomizeArm(q, rng);
    s.robots.emplace_back(r, kinematics::computeLinkPoses(robot, q, kws[static_cast<std::size_t>(r)]));
    MinimalPose t;
    for (int k = 0; k < 6; ++k) t[k] = std::uniform_real_distribution<double>(p.objectBounds.lower[k], p.objectBounds.upper[k])(rng);
    s.objects.push_back(fromMinimalPose(t));
    s.bases.emplace_back(x(rng), y(rng), yaw(rng));
  }
  return s;
}

nlohmann::json measure(const collision::SceneCollisionChecker& checker, const Samples& s) {
  std::vector<double> robotTimes, objectTimes, clearanceTimes;
  int robotHits = 0, objectHits = 0;
  for (const auto& [r, links] : s.robots) {
    const auto t0 = Clock::now();
    robotHits += checker.robotEnvironmentContact(r, links).has_value();
    robotTimes.push_back(microseconds(Clock::now() - t0));
  }
  for (const auto& o : s.objects) {
    const auto t0 = Clock::now();
    objectHits += checker.objectCollides(o);
    objectTimes.push_back(microseconds(Clock::now() - t0));
  }
  double sink = 0.0;
  constexpr int kBatch = 64;  // clearance takes well under a microsecond: time batches
  for (std::size_t i = 0; i + kBatch <= s.bases.size(); i += kBatch) {
    const auto t0 = Clock::now();
    for (int b = 0; b < kBatch; ++b) {
      const auto& base = s.bases[i + static_cast<std::size_t>(b)];
      sink += checker.baseClearance(static_cast<int>((i + static_cast<std::size_t>(b)) % static_cast<std::size_t>(checker.team().size())),
                                    base.x(), base.y(), base.z());
    }
    clearanceTimes.push_back(microseconds(Clock::now() - t0) / kBatch);
  }
  volatile double observed = sink;
  (void)observed;
  const auto robot = summarize(robotTimes), object = summarize(objectTimes), clearance = summarize(clearanceTimes);
  const double n = static_cast<double>(std::max<std::size_t>(1, s.robots.size()));
  return {{"robot_check_median_us", robot.median}, {"robot_check_p99_us", robot.p99},
          {"robot_check_mean_us", robot.mean},     {"robot_colliding_fraction", robotHits / n},
          {"object_check_median_us", object.median}, {"object_check_p99_us", object.p99},
          {"object_check_mean_us", object.mean},   {"object_colliding_fraction", objectHits / n},
          {"clearance_median_us", clearance.median}, {"clearance_p99_us", clearance.p99}};
}

}  // namespace

nlohmann::json runCollisionBenchmark(const CollisionBenchmarkOptions& options) {
  const auto problem = world::loadProblem(options.scenePath);
  const Samples samples = draw(problem, options.samples, options.seed);

  const auto t0 = Clock::now();
  auto world = std::make_shared<const collision::CollisionWorld>(problem.environment);
  const double buildSeconds = std::chrono::duration<double>(Clock::now() - t0).count();
  const collision::SceneCollisionChecker checker(world, problem.team, problem.object);
  nlohmann::json report = measure(checker, samples);

  collision::CollisionParams exactOnly;
  exactOnly.distanceFieldPrefilter = false;
  auto exactWorld = std::make_shared<const collision::CollisionWorld>(problem.environment, exactOnly);
  const collision::SceneCollisionChecker exactChecker(exactWorld, problem.team, problem.object);
  nlohmann::json exact = measure(exactChecker, samples);
  exact.erase("clearance_median_us");
  exact.erase("clearance_p99_us");

  report["benchmark"] = "collision";
  report["scene"] = problem.name;
  report["samples"] = options.samples;
  report["seed"] = options.seed;
  report["resolution_m"] = problem.environment->resolution();
  report["occupied_voxels"] = problem.environment->occupiedLeafCount();
  report["world_build_s"] = buildSeconds;
  report["distance_field_cell_m"] = world->obstacleField().cellSize();
  report["without_prefilter"] = exact;
  return report;
}

}  // namespace m3plan::bench
