#include "team_following.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <numbers>

#include "m3plan/redundancy/grasp_tracking.hpp"
#include "m3plan/redundancy/nominal_formation.hpp"
#include "helper_crew.hpp"

namespace m3plan::planning::detail {
namespace {

/// Below this many poses the robots are followed on the caller's thread alone: waking the crew
/// would cost about what splitting saves.
constexpr std::size_t kMinPosesToSplit = 5;

}  // namespace

std::size_t followObject(const PlanningScene& scene, const std::vector<Pose>& poses, std::vector<JointVector>& q,
                         const std::vector<Eigen::Vector3d>& target, const FollowSettings& settings,
                         collision::TeamWorkspace& ws, FollowWorkspace& buffers, FollowCounts& counts,
                         const std::vector<std::size_t>* keep, std::vector<std::vector<JointVector>>* kept, HelperCrew* crew) {
  const auto& team = *scene.problem->team;
  const int n = team.size();
  const std::size_t last = poses.size() - 1;
  const auto robot = [](int i) { return static_cast<std::size_t>(i); };
  // Scheduled: each base moved evenly along the motion from where it is relative to its grasp
  // to its place in `target`, reaching it at the last pose (tracking recentred fully each step).
  redundancy::TrackingParams tracking = settings.tracking;
  std::vector<Eigen::Vector3d> from;
  if (settings.scheduled) {
    tracking.recentering = 1.0;
    for (int i = 0; i < n; ++i) {
      const JointVector& qi = q[robot(i)];
      from.push_back(redundancy::NominalFormation::relativeBase(team.graspInWorld(i, poses.front()), qi[0], qi[1], qi[2]));
    }
  }
  const auto formationAt = [&](int i, std::size_t k) -> Eigen::Vector3d {
    const Eigen::Vector3d& b = target[robot(i)];
    if (!settings.scheduled) return b;
    const double t = static_cast<double>(k) / static_cast<double>(last);
    const Eigen::Vector3d& a = from[robot(i)];
    Eigen::Vector3d f = a + t * (b - a);
    f.z() = a.z() + t * std::remainder(b.z() - a.z(), 2.0 * std::numbers::pi);
    return f;
  };
  // Robot i from poses[k − 1] (qi) to poses[k]; qi is replaced when it succeeds.
  const auto step = [&](int i, std::size_t k, JointVector& qi, int& evaluations) {
    const Pose& prevPose = poses[k - 1];
    const Pose& pose = poses[k];
    const Eigen::Vector3d formation = formationAt(i, k);
    if (settings.strict) {
      const auto r = redundancy::resolveRedundancy(scene, i, qi, prevPose, pose, *settings.strict, ws, {}, &formation);
      evaluations = r.evaluations;
      if (!r.ok || !(r.metric.value > settings.threshold)) return false;
      qi = r.q;
      return true;
    }
    evaluations = 0;
    const auto r = redundancy::trackGrasp(scene, i, qi, team.graspInWorld(i, prevPose), team.graspInWorld(i, pose), pose,
                                          formation, tracking, ws);
    if (!r.ok) return false;
    qi = r.q;
    return true;
  };
  std::size_t nextKept = 0;
  const auto record = [&](std::size_t k, const std::vector<JointVector>& configurations) {
    if (keep && nextKept < keep->size() && (*keep)[nextKept] == k) {
      kept->push_back(configurations);
      ++nextKept;
    }
  };

  const int workers = crew && last >= kMinPosesToSplit ? std::min(crew->workers(), n) : 1;
  if (workers == 1) {
    record(0, q);
    for (std::size_t k = 1; k <= last; ++k) {
      for (int i = 0; i < n; ++i) {
        int evaluations = 0;
        const bool ok = step(i, k, q[robot(i)], evaluations);
        ++counts.ikCalls;
        counts.resolverEvaluations += evaluations;
        if (!ok) return k - 1;
      }
      if (collision::firstRobotPairContact(*scene.checker, q, ws)) return k - 1;
      record(k, q);
    }
    return last;
  }

  // Split: worker w follows robots w, w + workers, … through the poses; worker 0 (the caller)
  // also checks the robot pairs at every pose all workers have passed. A failure at pose f (a
  // robot's, or a pair's) stops every robot after f; the answer is then assembled as if the
  // robots had been tried one after another at each pose.
  buffers.along.resize(robot(n));
  buffers.evaluations.resize(robot(n));
  buffers.failedAt.assign(robot(n), last + 1);
  buffers.atPose.resize(robot(n));
  for (int i = 0; i < n; ++i) {
    buffers.along[robot(i)].resize(last + 1);
    buffers.along[robot(i)][0] = q[robot(i)];
    buffers.evaluations[robot(i)].assign(last + 1, 0);
  }
  std::atomic<std::size_t> stopAt{last + 1};  // the first pose known to fail
  const auto failAt = [&stopAt](std::size_t k) {
    std::size_t seen = stopAt.load(std::memory_order_relaxed);
    while (k < seen && !stopAt.compare_exchange_weak(seen, k, std::memory_order_relaxed)) {
    }
  };
  std::vector<std::atomic<std::size_t>> passed(static_cast<std::size_t>(workers));  // poses each worker finished
  std::size_t pairsApartUntil = 0;  // every pose up to this one has its robots apart
  std::size_t pairFailure = last + 1;
  const auto checkPairs = [&](std::size_t upTo) {
    while (pairsApartUntil < upTo && pairFailure > last) {
      const std::size_t k = pairsApartUntil + 1;
      for (int i = 0; i < n; ++i) buffers.atPose[robot(i)] = buffers.along[robot(i)][k];
      if (collision::firstRobotPairContact(*scene.checker, buffers.atPose, buffers.pairs)) {
        pairFailure = k;
        failAt(k);
        return;
      }
      pairsApartUntil = k;
    }
  };
  const auto everyonePassed = [&] {
    std::size_t p = last;
    for (const auto& w : passed) p = std::min(p, w.load(std::memory_order_acquire));
    return p;
  };
  crew->run([&](int w) {
    if (w >= workers) return;
    for (std::size_t k = 1; k <= last && k <= stopAt.load(std::memory_order_relaxed); ++k) {
      for (int i = w; i < n; i += workers) {
        JointVector qi = buffers.along[robot(i)][k - 1];
        if (!step(i, k, qi, buffers.evaluations[robot(i)][k])) {
          buffers.failedAt[robot(i)] = k;
          failAt(k);
          return;
        }
        buffers.along[robot(i)][k] = qi;
      }
      passed[static_cast<std::size_t>(w)].store(k, std::memory_order_release);
      if (w == 0) checkPairs(everyonePassed());
    }
  });
  const std::size_t trackFailure = *std::min_element(buffers.failedAt.begin(), buffers.failedAt.end());
  checkPairs(std::min(trackFailure - 1, last));
  const std::size_t failure = std::min(trackFailure, pairFailure);
  const std::size_t reached = failure <= last ? failure - 1 : last;

  // Counted as one thread would have: every robot at every pose reached, then at the failing
  // pose the robots up to the first that failed there (all of them where a pair touched).
  int triedAtFailure = 0;
  if (failure <= last) {
    triedAtFailure = n;
    if (failure != pairFailure) {
      for (int i = 0; i < n; ++i) {
        if (buffers.failedAt[robot(i)] == failure) {
          triedAtFailure = i + 1;
          break;
        }
      }
    }
  }
  counts.ikCalls += static_cast<long>(n) * static_cast<long>(reached) + triedAtFailure;
  for (int i = 0; i < n; ++i) {
    const auto& e = buffers.evaluations[robot(i)];
    for (std::size_t k = 1; k <= reached; ++k) counts.resolverEvaluations += e[k];
    if (i < triedAtFailure) counts.resolverEvaluations += e[failure];
  }
  for (std::size_t k = 0; keep && nextKept < keep->size() && k <= reached; ++k) {
    if ((*keep)[nextKept] != k) continue;
    for (int i = 0; i < n; ++i) buffers.atPose[robot(i)] = buffers.along[robot(i)][k];
    record(k, buffers.atPose);
  }
  for (int i = 0; i < n; ++i) q[robot(i)] = buffers.along[robot(i)][reached];
  return reached;
}

}  // namespace m3plan::planning::detail
