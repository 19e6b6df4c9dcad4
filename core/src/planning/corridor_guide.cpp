#include "corridor_guide.hpp"
#include "partial_shortcuts.hpp"

#include <ompl/base/MotionValidator.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>

#include "edge_steps.hpp"
#include "m3plan/collision/collision_world.hpp"
#include "m3plan/redundancy/nominal_formation.hpp"
#include "ompl_object_space.hpp"
#include "seeded_ompl.hpp"

namespace m3plan::planning::detail {
namespace {

namespace og = ompl::geometric;

double wrapAngle(double a) { return std::remainder(a, 2.0 * 3.141592653589793); }

/// The rotation between two minimal poses as the space's distance counts it: tilt plus yaw [rad].
double rotationBetween(const MinimalPose& a, const MinimalPose& b) {
  return std::hypot(b[3] - a[3], b[4] - a[4]) + std::abs(wrapAngle(b[5] - a[5]));
}

/// The space's distance between two minimal poses (compound: translation + weighted rotations).
double distance(const MinimalPose& a, const MinimalPose& b, double rotationWeight) {
  return (b.head<3>() - a.head<3>()).norm() + rotationWeight * rotationBetween(a, b);
}

class RelaxedValidity : public ob::StateValidityChecker {
 public:
  RelaxedValidity(const ob::SpaceInformationPtr& si, const RelaxedTeamCheck& check)
      : ob::StateValidityChecker(si), check_(check) {}
  bool isValid(const ob::State* s) const override { return si_->satisfiesBounds(s) && check_.valid(stateToPose(s)); }

 private:
  const RelaxedTeamCheck& check_;
};

/// Relaxed edges: every pose at `resolution` (no robot follows anything).
class RelaxedMotion : public ob::MotionValidator {
 public:
  RelaxedMotion(const ob::SpaceInformationPtr& si, const RelaxedTeamCheck& check, double radius, double resolution)
      : ob::MotionValidator(si), check_(check), radius_(radius), resolution_(resolution) {}
  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    std::pair<ob::State*, double> unused{nullptr, 0.0};
    return checkMotion(s1, s2, unused);
  }
  bool checkMotion(const ob::State* s1, const ob::State* s2, std::pair<ob::State*, double>& lastValid) const override {
    const auto& space = *si_->getStateSpace();
    const int steps = edgeSteps(stateToPose(s1), stateToPose(s2), radius_, resolution_);
    ob::State* tmp = space.allocState();
    bool ok = si_->satisfiesBounds(s2);
    int k = 1;
    Pose poses[2];  // the current step's and the one the field last proved free, alternating
    const Pose* provenFree = nullptr;
    double margin = 0.0;
    for (; ok && k <= steps; ++k) {
      space.interpolate(s1, s2, static_cast<double>(k) / steps, tmp);
      Pose& pose = poses[provenFree == &poses[0] ? 1 : 0];
      pose = stateToPose(tmp);
      ok = check_.valid(pose, provenFree, margin);
    }
    space.freeState(tmp);
    ok ? ++valid_ : ++invalid_;
    if (!ok) {
      lastValid.second = static_cast<double>(std::max(0, k - 2)) / steps;
      if (lastValid.first) space.interpolate(s1, s2, lastValid.second, lastValid.first);
    }
    return ok;
  }

 private:
  const RelaxedTeamCheck& check_;
  double radius_, resolution_;
};

}  // namespace

GuidePath::GuidePath(std::vector<MinimalPose> poses, double rotationWeight, std::vector<double> density)
    : poses_(std::move(poses)), rotationWeight_(rotationWeight) {
  if (poses_.empty()) throw std::invalid_argument("a guide path needs at least one pose");
  if (!density.empty() && density.size() != poses_.size()) {
    throw std::invalid_argument("a guide path needs one density per pose");
  }
  for (const double d : density) {
    if (!(d > 0.0) || !std::isfinite(d)) throw std::invalid_argument("a guide path's densities must be finite and > 0");
  }
  cumulative_.reserve(poses_.size());
  arc_.reserve(poses_.size());
  double length = 0.0, arc = 0.0;
  for (std::size_t k = 0; k < poses_.size(); ++k) {
    if (k > 0) {
      const double step = distance(poses_[k - 1], poses_[k], rotationWeight);
      length += (density.empty() ? 1.0 : 0.5 * (density[k - 1] + density[k])) * step;
      arc += step;
    }
    cumulative_.push_back(length);
    arc_.push_back(arc);
  }
}

namespace {

/// The pose a fraction t of the way from a to b, the yaw the short way round.
MinimalPose between(const MinimalPose& a, const MinimalPose& b, double t) {
  MinimalPose m = a + t * (b - a);
  m[5] = wrapAngle(a[5] + t * wrapAngle(b[5] - a[5]));
  return m;
}

/// The point at `at` along `cumulative` (one nondecreasing value per pose, the first 0).
MinimalPose interpolateAlong(const std::vector<MinimalPose>& poses, const std::vector<double>& cumulative, double at) {
  if (poses.size() < 2 || !(cumulative.back() > 0.0)) return poses.front();
  at = std::clamp(at, 0.0, cumulative.back());
  const auto upper = std::upper_bound(cumulative.begin(), cumulative.end(), at);
  if (upper == cumulative.end()) return poses.back();
  const auto k = static_cast<std::size_t>(upper - cumulative.begin());  // ≥ 1: cumulative[0] = 0 ≤ at
  const double span = cumulative[k] - cumulative[k - 1];
  const double t = span > 0.0 ? (at - cumulative[k - 1]) / span : 0.0;
  return between(poses[k - 1], poses[k], t);
}

}  // namespace

MinimalPose GuidePath::pointAt(double fraction) const {
  return interpolateAlong(poses_, cumulative_, std::clamp(fraction, 0.0, 1.0) * cumulative_.back());
}

MinimalPose GuidePath::pointAtArcLength(double s) const { return interpolateAlong(poses_, arc_, s); }

GuidePath::Nearest GuidePath::nearest(const MinimalPose& m) const {
  // Called for most near samples, so cheap: the nearest pose by the squared difference in
  // coordinates scaled like the distance (angles at rotationWeight_, yaw the short way), then the
  // nearest point of the two segments at that pose. On a dense guide (poses 0.1 m apart) that is
  // the path's nearest point but where the path passes close to itself.
  const auto scaledDelta = [&](const MinimalPose& from, const MinimalPose& to) {
    MinimalPose d = to - from;
    d[5] = wrapAngle(d[5]);  // twice a call, not in the scan: the slow remainder is fine here
    d.tail<3>() *= rotationWeight_;
    return d;
  };
  std::size_t at = 0;
  double nearestSquared = std::numeric_limits<double>::infinity();
  const double w2 = rotationWeight_ * rotationWeight_;
  for (std::size_t k = 0; k < poses_.size(); ++k) {
    const MinimalPose& p = poses_[k];
    double yaw = std::abs(m[5] - p[5]);
    if (yaw > std::numbers::pi) yaw = 2.0 * std::numbers::pi - yaw;  // both within ±π: a ranking, not the distance
    const double d = (m.head<3>() - p.head<3>()).squaredNorm() + w2 * ((m.segment<2>(3) - p.segment<2>(3)).squaredNorm() + yaw * yaw);
    if (d < nearestSquared) {
      nearestSquared = d;
      at = k;
    }
  }
  Nearest best{arc_[at], distance(poses_[at], m, rotationWeight_)};
  for (std::size_t k = std::max<std::size_t>(at, 1); k <= std::min(at + 1, poses_.size() - 1); ++k) {
    const MinimalPose segment = scaledDelta(poses_[k - 1], poses_[k]);
    const double squared = segment.squaredNorm();
    const double t = squared > 0.0 ? std::clamp(segment.dot(scaledDelta(poses_[k - 1], m)) / squared, 0.0, 1.0) : 0.0;
    if (const double d = distance(between(poses_[k - 1], poses_[k], t), m, rotationWeight_); d < best.distance) {
      best = {arc_[k - 1] + t * (arc_[k] - arc_[k - 1]), d};
    }
  }
  return best;
}

void GuideSlot::replace(std::shared_ptr<const GuidePath> next) {
  if (path) {
    earlier.push_back(std::move(path));
    if (earlier.size() > kept) earlier.erase(earlier.begin());
  }
  path = std::move(next);
}

RelaxedTeamCheck::RelaxedTeamCheck(const PlanningScene& scene, std::vector<Eigen::Vector3d> nominalOffsets, double baseRadius)
    : scene_(scene), nominal_(std::move(nominalOffsets)), baseRadius_(baseRadius) {}

bool RelaxedTeamCheck::valid(const Pose& objectPose) const {
  const Pose* none = nullptr;
  double margin = 0.0;
  return valid(objectPose, none, margin);
}

bool RelaxedTeamCheck::valid(const Pose& objectPose, const Pose*& provenFree, double& margin) const {
  ++checks_;
  // As PlannerInstance::objectFreeUntil: a pose the field proves free with margin m vouches for
  // the object at poses whose points all moved less than m from it.
  if (!provenFree || !scene_.checker->freeByMargin(*provenFree, margin, objectPose)) {
    provenFree = nullptr;
    if (scene_.checker->objectCollides(objectPose, margin)) return false;
    if (margin > 0.0) provenFree = &objectPose;
  }
  return room(objectPose) > baseRadius_;
}

double RelaxedTeamCheck::room(const Pose& objectPose) const {
  const auto& team = *scene_.problem->team;
  const auto& ground = scene_.checker->world().groundField();
  double r = std::numeric_limits<double>::infinity();
  for (int i = 0; i < team.size(); ++i) {
    const Eigen::Vector3d base =
        redundancy::NominalFormation::absoluteBase(team.graspInWorld(i, objectPose), nominal_[static_cast<std::size_t>(i)]);
    r = std::min(r, ground.bilinear2d(base.x(), base.y()));
  }
  return r;
}

void centreGuidePoses(std::vector<MinimalPose>& poses, const RelaxedTeamCheck& check, const world::PoseBounds& bounds,
                      const GuideParams& params, double teamRadius) {
  if (!(params.centringRoom > 0.0)) return;
  // Steepest ascent of the tightest base's room over single steps in x, y and yaw: those move the
  // bases sideways and turn the team in a gap; z, roll and pitch barely change where bases stand.
  constexpr int kAxes[] = {0, 1, 5};
  const double yawStep = params.centringYawStep > 0.0 ? params.centringYawStep : params.centringStep / std::max(teamRadius, 1.0);
  std::vector<MinimalPose> centred = poses;
  for (std::size_t k = 1; k + 1 < poses.size(); ++k) {  // start and goal stay
    MinimalPose m = poses[k];
    double room = check.room(fromMinimalPose(m));
    bool moved = false;
    for (int move = 0; move < params.centringMoves && room < params.centringRoom; ++move) {
      MinimalPose best = m;
      double bestRoom = room;
      for (const int axis : kAxes) {
        for (const double sign : {-1.0, 1.0}) {
          MinimalPose c = m;
          c[axis] += sign * (axis == 5 ? yawStep : params.centringStep);
          if (axis == 5) {
            c[5] = wrapAngle(c[5]);
          } else if (c[axis] < bounds.lower[axis] || c[axis] > bounds.upper[axis]) {
            continue;
          }
          if (const double r = check.room(fromMinimalPose(c)); r > bestRoom) {
            bestRoom = r;
            best = c;
          }
        }
      }
      if (!(bestRoom > room + 1e-3)) break;  // a local maximum (or a plateau)
      m = best;
      room = bestRoom;
      moved = true;
    }
    if (moved && check.valid(fromMinimalPose(m))) centred[k] = m;
  }
  // Each pose climbs on its own, so neighbours end up turned differently: the guide — and the
  // samples drawn along it — would wobble in yaw (scene (a): 0.8 rad of rotation became 4.3).
  // The moves are averaged over a window along the path; a pose whose averaged move fails the
  // relaxation keeps its own.
  const int window = std::max(0, params.centringSmoothing);
  const auto n = static_cast<int>(poses.size());
  std::vector<MinimalPose> out = centred;
  for (int k = 1; k + 1 < n; ++k) {
    MinimalPose mean = MinimalPose::Zero();
    int count = 0;
    for (int j = std::max(0, k - window); j <= std::min(n - 1, k + window); ++j, ++count) {
      MinimalPose d = centred[static_cast<std::size_t>(j)] - poses[static_cast<std::size_t>(j)];
      d[5] = wrapAngle(d[5]);
      mean += d;
    }
    MinimalPose m = poses[static_cast<std::size_t>(k)] + mean / count;
    m[5] = wrapAngle(m[5]);
    if (check.valid(fromMinimalPose(m))) out[static_cast<std::size_t>(k)] = m;
  }
  poses = std::move(out);
}

std::vector<double> guideDensity(const std::vector<MinimalPose>& poses, const RelaxedTeamCheck& check,
                                 const GuideParams& params) {
  if (!(params.densityOffset > 0.0)) return {};
  std::vector<double> density;
  density.reserve(poses.size());
  for (const auto& m : poses) density.push_back(1.0 / (params.densityOffset + std::max(0.0, check.room(fromMinimalPose(m)))));
  return density;
}

std::vector<std::vector<MinimalPose>> planGuideRoutes(const PlanningScene& scene, const std::vector<Eigen::Vector3d>& nominalOffsets,
                                                      double teamRadius, const GuideParams& params, std::uint32_t seed,
                                                      const ob::PlannerTerminationCondition& ptc) {
  const auto& problem = *scene.problem;
  const RelaxedTeamCheck check(scene, nominalOffsets, params.baseRadius);
  if (!check.valid(problem.startObjectPose) || !check.valid(problem.goalObjectPose)) return {};
  const double rotationWeight = objectRotationWeight(problem);
  auto space = makeObjectStateSpace(problem.objectBounds, rotationWeight);
  std::uint32_t samplers = 0;
  const MinimalPose startMinimal = toMinimalPose(problem.startObjectPose), goalMinimal = toMinimalPose(problem.goalObjectPose);
  double band = -1.0;  // the heading band's half width while the band candidate is searched
  space->setStateSamplerAllocator([&, seed](const ob::StateSpace* s) {
    auto sampler = std::make_shared<ObjectStateSampler>(s, seed * 2654435761U + ++samplers);
    if (band >= 0.0) sampler->setHeadingBand(startMinimal, goalMinimal, band);
    return sampler;
  });
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(std::make_shared<RelaxedValidity>(si, check));
  si->setMotionValidator(std::make_shared<RelaxedMotion>(si, check, teamRadius, params.edgeResolution));
  si->setup();
  ob::ScopedState<> start(space), goal(space);
  poseToState(problem.startObjectPose, start.get());
  poseToState(problem.goalObjectPose, goal.get());
  const StretchCheck edgewise = [&si](const std::vector<const ob::State*>& stretch) {
    for (std::size_t m = 0; m + 1 < stretch.size(); ++m) {
      if (!si->checkMotion(stretch[m], stretch[m + 1])) return false;
    }
    return true;
  };
  // One relaxed path: RRTConnect, then — since the samples follow the guide, its swings become
  // the plan's, and relaxed checks are cheap — straightened hard: shortcuts, partial shortcuts of
  // its translation, tilt and yaw, then full shortcuts over the whole path.
  const auto relaxedPath = [&](std::uint32_t pathSeed, std::size_t budget) -> std::optional<og::PathGeometric> {
    const std::size_t before = check.checks();
    const ob::PlannerTerminationCondition searchStop([&] { return ptc() || check.checks() - before > budget; });
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    pdef->setStartAndGoalStates(start, goal, 1e-9);
    auto planner = std::make_shared<Seeded<og::RRTConnect>>(si, pathSeed);
    planner->setRange(params.range);
    planner->setProblemDefinition(pdef);
    planner->setup();
    if (planner->solve(searchStop) != ob::PlannerStatus::EXACT_SOLUTION || !pdef->hasExactSolution()) return std::nullopt;
    og::PathGeometric path(*pdef->getSolutionPath()->as<og::PathGeometric>());
    SeededSimplifier simplifier(si, pathSeed);
    simplifier.shortcutPath(path, 0, 0, 0.33, 0.005);
    subdividePath(path, *si, params.straighteningSegment);
    shortcutPartially(path, *si, edgewise, pathSeed, {params.straighteningAttempts, 100});
    simplifier.reduceVertices(path, 0, 0, 1.0);
    simplifier.shortcutPath(path, 0, 0, 1.0, 0.005);
    return path;
  };
  // The first path found sets the route — which side of an obstacle, whether the team turns
  // through a gap or wheels round — and straightening keeps it; the shortest of a few
  // independent ones is far likelier to take the route the optimum takes (scene (a): the team
  // turned by π/2 and back above a pillar where a shallow turn below it suffices). Rotations
  // count at twice the team's radius (candidateRotationCost): by how far they move the bases,
  // and again for the turning the plan inherits.
  const auto cost = [&](const og::PathGeometric& p) {
    double c = 0.0;
    for (std::size_t k = 1; k < p.getStateCount(); ++k) {
      c += distance(stateToMinimal(p.getState(k - 1)), stateToMinimal(p.getState(k)), params.candidateRotationCost * teamRadius);
    }
    return c;
  };
  const auto rotation = [](const og::PathGeometric& p) {
    double r = 0.0;
    for (std::size_t k = 1; k < p.getStateCount(); ++k) {
      r += rotationBetween(stateToMinimal(p.getState(k - 1)), stateToMinimal(p.getState(k)));
    }
    return r;
  };
  std::vector<std::pair<double, og::PathGeometric>> found;
  for (int candidate = 0; candidate < std::max(1, params.candidates) && !ptc(); ++candidate) {
    auto path = relaxedPath(seed + static_cast<std::uint32_t>(candidate) * 7919U, std::numeric_limits<std::size_t>::max());
    if (path) found.emplace_back(cost(*path), std::move(*path));
  }
  // A route that winds (the team turned lengthwise through a gap and back, or the long way round)
  // may have a calm twin the uniform candidates missed: a search whose samples keep the straight
  // start–goal heading ± headingBand finds it or fails within its budget, and joins the pick by
  // cost (scene (e): median rotation 4.47 → 2.14 rad, half the validity checks; docs/benchmarks.md).
  if (params.headingBand > 0.0 && !found.empty() && !ptc()) {
    const auto shortest = std::min_element(found.begin(), found.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
    const double straightTurn = std::abs(wrapAngle(goalMinimal[5] - startMinimal[5]));
    if (rotation(shortest->second) > straightTurn + params.headingBandWinding) {
      band = params.headingBand;
      auto path = relaxedPath(seed + 0x62616e64U, static_cast<std::size_t>(std::max(0L, params.headingBandChecks)));
      band = -1.0;
      if (path) found.emplace_back(cost(*path), std::move(*path));
    }
  }
  std::stable_sort(found.begin(), found.end(), [](const auto& x, const auto& y) { return x.first < y.first; });

  std::vector<std::vector<MinimalPose>> routes;
  ob::State* tmp = space->allocState();
  for (const auto& [routeCost, path] : found) {
    if (routeCost > params.spareRouteCost * found.front().first) break;  // the shortest always passes
    std::vector<MinimalPose>& dense = routes.emplace_back();
    for (std::size_t k = 0; k + 1 < path.getStateCount(); ++k) {
      const int steps = edgeSteps(stateToPose(path.getState(k)), stateToPose(path.getState(k + 1)), teamRadius,
                                  params.edgeResolution);
      for (int s = 0; s < steps; ++s) {
        space->interpolate(path.getState(k), path.getState(k + 1), static_cast<double>(s) / steps, tmp);
        dense.push_back(stateToMinimal(tmp));
      }
    }
    dense.push_back(stateToMinimal(path.getState(path.getStateCount() - 1)));
  }
  space->freeState(tmp);
  return routes;
}

std::shared_ptr<const GuidePath> guideFromRoute(const PlanningScene& scene, const std::vector<Eigen::Vector3d>& nominalOffsets,
                                                double teamRadius, const GuideParams& params, std::vector<MinimalPose> route) {
  if (route.empty()) return nullptr;
  const auto& problem = *scene.problem;
  const RelaxedTeamCheck check(scene, nominalOffsets, params.baseRadius);
  centreGuidePoses(route, check, problem.objectBounds, params, teamRadius);
  auto density = guideDensity(route, check, params);
  return std::make_shared<const GuidePath>(std::move(route), objectRotationWeight(problem), std::move(density));
}

std::shared_ptr<const GuidePath> planGuidePath(const PlanningScene& scene, const std::vector<Eigen::Vector3d>& nominalOffsets,
                                               double teamRadius, const GuideParams& params, std::uint32_t seed,
                                               const ob::PlannerTerminationCondition& ptc) {
  auto routes = planGuideRoutes(scene, nominalOffsets, teamRadius, params, seed, ptc);
  return routes.empty() ? nullptr : guideFromRoute(scene, nominalOffsets, teamRadius, params, std::move(routes.front()));
}

}  // namespace m3plan::planning::detail
