// Sampler plugin "virtual_structure": the virtual-structure baseline of the paper's Simulation 3
// (Tang 2018, Alonso-Mora 2017, Jiao 2015). The team moves as one rigid body in the formation it
// started in, and its ground footprint — the convex hull of every base footprint and the object's
// projection — must not meet any ground obstacle, whatever its height: the team bypasses a low
// bench that SCHF carries the object over. A robot's region is non-empty when the hull is free
// and the robot holds its grasp from its place in the formation (IK, collision-free, f_RC,i above
// `threshold`, by default 0: the approach has no redundancy criterion).

#include <algorithm>
#include <array>
#include <cmath>

#include "m3plan/collision/collision_world.hpp"
#include "m3plan/planning/base_candidate.hpp"
#include "m3plan/plugin/plugin.hpp"
#include "m3plan/redundancy/nominal_formation.hpp"

namespace {

using namespace m3plan;
using Point = Eigen::Vector2d;

double cross(const Point& o, const Point& a, const Point& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

/// Counter-clockwise convex hull (Andrew's monotone chain).
std::vector<Point> convexHull(std::vector<Point> points) {
  std::sort(points.begin(), points.end(), [](const Point& a, const Point& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  if (points.size() < 3) return points;
  std::vector<Point> hull(2 * points.size());
  std::size_t k = 0;
  for (const auto& p : points) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], p) <= 0) --k;
    hull[k++] = p;
  }
  for (std::size_t i = points.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && cross(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
    hull[k++] = points[i];
  }
  hull.resize(k - 1);
  return hull;
}

bool insideConvex(const std::vector<Point>& hull, const Point& p) {
  for (std::size_t i = 0; i < hull.size(); ++i) {
    if (cross(hull[i], hull[(i + 1) % hull.size()], p) < 0) return false;
  }
  return true;
}

class VirtualStructureSampler final : public planning::RobotCheckingSampler {
 public:
  using RobotCheckingSampler::RobotCheckingSampler;
  std::string name() const override { return "virtual_structure"; }

  /// Every base (x, y, yaw) in the rigid formation, where it stood relative to its grasp at the
  /// start, with the object at `objectPose`.
  static std::vector<Eigen::Vector3d> formationBases(const planning::PlanningScene& scene, const Pose& objectPose) {
    const auto& problem = *scene.problem;
    const auto& team = *problem.team;
    const auto formation =
        redundancy::NominalFormation::fromConfiguration(team, problem.startObjectPose, problem.startConfigurations);
    std::vector<Eigen::Vector3d> bases;
    for (int i = 0; i < team.size(); ++i) {
      bases.push_back(redundancy::NominalFormation::absoluteBase(team.graspInWorld(i, objectPose),
                                                                 formation.offsets[static_cast<std::size_t>(i)]));
    }
    return bases;
  }

  /// The team's ground footprint at `objectPose` meets an obstacle (every cell of the hull of the
  /// bases in the rigid formation and the object's projection is checked in the ground field:
  /// obstacles standing on the ground, any height, and the workspace's edge).
  std::string objectPoseRefusal(const planning::PlanningScene& scene, const Pose& objectPose) const override {
    const auto& problem = *scene.problem;
    std::vector<Point> corners;
    const auto bases = formationBases(scene, objectPose);
    for (std::size_t i = 0; i < bases.size(); ++i) {
      const Eigen::Vector3d& base = bases[i];
      const auto& model = *problem.team->members[i].robot;
      const double c = std::cos(base.z()), s = std::sin(base.z());
      for (const double u : {-0.5, 0.5}) {
        for (const double v : {-0.5, 0.5}) {
          const double dx = u * model.footprintLength(), dy = v * model.footprintWidth();
          corners.emplace_back(base.x() + c * dx - s * dy, base.y() + s * dx + c * dy);
        }
      }
    }
    const Eigen::Vector3d half = 0.5 * problem.object->size;
    for (const double x : {-1.0, 1.0}) {
      for (const double y : {-1.0, 1.0}) {
        for (const double z : {-1.0, 1.0}) {
          const Eigen::Vector3d p = objectPose * Eigen::Vector3d(x * half.x(), y * half.y(), z * half.z());
          corners.emplace_back(p.x(), p.y());
        }
      }
    }
    const auto hull = convexHull(corners);
    const auto& field = scene.checker->world().groundField();
    const double step = field.cellSize();
    Point low = hull.front(), high = hull.front();
    for (const auto& p : hull) {
      low = low.cwiseMin(p);
      high = high.cwiseMax(p);
    }
    for (double x = low.x(); x <= high.x() + 1e-9; x += step) {
      for (double y = low.y(); y <= high.y() + 1e-9; y += step) {
        // The field measures to obstacle cells' centres: half a cell too far.
        if (insideConvex(hull, {x, y}) && field.bilinear2d(x, y) - 0.5 * step <= 0.0) {
          return "the team's footprint meets an obstacle";
        }
      }
    }
    return {};
  }

  planning::AsrResult sample(const planning::PlanningScene& scene, const planning::AsrQuery& query,
                             collision::TeamWorkspace& ws) const override {
    planning::AsrResult result;
    const auto& problem = *scene.problem;
    const auto& team = *problem.team;
    if (auto refusal = objectPoseRefusal(scene, query.objectPose); !refusal.empty()) {
      result.reason = std::move(refusal);
      return result;
    }
    const auto bases = formationBases(scene, query.objectPose);
    // The robot's place in the formation: IK there, from its start arm.
    const int i = query.robot;
    const auto& model = *team.members[static_cast<std::size_t>(i)].robot;
    const JointVector arm = problem.startConfigurations[static_cast<std::size_t>(i)].tail(model.armDof());
    const auto candidate = planning::evaluateBaseCandidate(scene, i, bases[static_cast<std::size_t>(i)], query.grasp,
                                                           query.objectPose, arm, params().ikFor(model.armDof()),
                                                           params().threshold, query.minBaseClearance, ws);
    result.samples = 1;
    result.ikCalls = 1;
    switch (candidate.outcome) {
      case planning::CandidateOutcome::Accepted:
        result.nonEmpty = true;
        result.witness = candidate.q;
        result.metric = candidate.metric;
        break;
      case planning::CandidateOutcome::NoIk: result.reason = "no IK solution at the robot's place in the formation"; break;
      case planning::CandidateOutcome::BelowBar: result.reason = "metric below threshold"; break;
      case planning::CandidateOutcome::Collision: result.reason = "collision"; break;
      case planning::CandidateOutcome::BaseTooClose: result.reason = "base too close to an obstacle"; break;
      case planning::CandidateOutcome::MetricFailure:
        result.reason = "metric failed";
        result.metricFailures = 1;
        break;
    }
    return result;
  }
};

std::unique_ptr<planning::AsrSampler> makeSampler(config::ParameterMap& config) {
  planning::AsrParams params;
  // No redundancy criterion by default: any configuration that holds the grasp.
  params.threshold = config.number("threshold", 0.0);
  if (const auto error = params.validate(); !error.empty()) config.fail(error);
  return std::make_unique<VirtualStructureSampler>(params);
}

}  // namespace

M3PLAN_SAMPLER_PLUGIN("virtual_structure", "1.0.0", makeSampler)
