#include "m3plan/planning/ground_reachability.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <numbers>
#include <optional>
#include <queue>
#include <sstream>
#include <utility>
#include <vector>

#include "m3plan/collision/collision_world.hpp"
#include "m3plan/collision/scene_collision_checker.hpp"
#include "m3plan/kinematics/arm_reach.hpp"

namespace m3plan::planning {
namespace {

/// Whether the cells of the ground field whose value is at least a bar connect one point to a
/// disc (8-connected: a continuous curve through the plane visits cells sharing an edge or a
/// corner). Best-first toward the disc, so that an open floor is crossed along a strip, not
/// flooded; only where the disc is out of reach is the whole component visited.
class GroundConnection {
 public:
  GroundConnection(const collision::DistanceGrid& field, double bar) : field_(field), bar_(bar) {
    nx_ = field.dims().x();
    ny_ = field.dims().y();
  }

  /// True when a cell within `radius` of `to` that `holds` accepts (given its centre) is reached
  /// from the cell containing `from`; nullopt when that cell is below the bar or outside the
  /// field (the start is off this ground), or when the search visited kMaxVisits cells first (a
  /// huge field: cannot tell within ~1 s).
  std::optional<bool> connects(const Eigen::Vector2d& from, const Eigen::Vector2d& to, double radius,
                               const std::function<bool(const Eigen::Vector2d&)>& holds) const {
    int i = 0, j = 0;
    if (!cellOf(from, i, j) || !passable(i, j)) return std::nullopt;
    enum : std::uint8_t { kUnseen = 0, kSeen = 1 };
    std::vector<std::uint8_t> state(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_), kUnseen);
    using Entry = std::pair<double, int>;  // distance of the cell centre to `to`, cell index
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
    const auto push = [&](int ci, int cj) {
      const int c = index(ci, cj);
      state[static_cast<std::size_t>(c)] = kSeen;
      if (passable(ci, cj)) open.emplace((centre(ci, cj) - to).norm(), c);
    };
    push(i, j);
    for (long visits = 0; !open.empty(); ++visits) {
      if (visits >= kMaxVisits) return std::nullopt;
      const auto [distance, c] = open.top();
      open.pop();
      const int ci = c % nx_, cj = c / nx_;
      if (distance <= radius && holds(centre(ci, cj))) return true;
      for (int dj = -1; dj <= 1; ++dj) {
        for (int di = -1; di <= 1; ++di) {
          const int ni = ci + di, nj = cj + dj;
          if (ni < 0 || nj < 0 || ni >= nx_ || nj >= ny_ || state[static_cast<std::size_t>(index(ni, nj))] != kUnseen) continue;
          push(ni, nj);
        }
      }
    }
    return false;
  }

  /// Whether any cell within `radius` of `to` is accepted by `holds`, and any such cell where a
  /// base fits (passable): what a refusal says.
  std::pair<bool, bool> holdingPlaces(const Eigen::Vector2d& to, double radius,
                                      const std::function<bool(const Eigen::Vector2d&)>& holds) const {
    bool anywhere = false;
    const double cell = field_.cellSize();
    int i0 = 0, j0 = 0, i1 = 0, j1 = 0;
    cellOf(to - Eigen::Vector2d::Constant(radius), i0, j0);
    cellOf(to + Eigen::Vector2d::Constant(radius), i1, j1);
    for (int j = std::max(0, j0); j <= std::min(ny_ - 1, j1); ++j) {
      for (int i = std::max(0, i0); i <= std::min(nx_ - 1, i1); ++i) {
        if ((centre(i, j) - to).norm() > radius + cell || !holds(centre(i, j))) continue;
        anywhere = true;
        if (passable(i, j)) return {true, true};
      }
    }
    return {anywhere, false};
  }

 private:
  static constexpr long kMaxVisits = 8'000'000;  // ~0.7 s; a 4 M-cell component took 0.34 s

  int index(int i, int j) const { return j * nx_ + i; }
  Eigen::Vector2d centre(int i, int j) const {
    return field_.origin().head<2>() + Eigen::Vector2d(i + 0.5, j + 0.5) * field_.cellSize();
  }
  bool cellOf(const Eigen::Vector2d& p, int& i, int& j) const {
    i = static_cast<int>(std::floor((p.x() - field_.origin().x()) / field_.cellSize()));
    j = static_cast<int>(std::floor((p.y() - field_.origin().y()) / field_.cellSize()));
    return i >= 0 && j >= 0 && i < nx_ && j < ny_;
  }
  // The capped interpolant at the cell centre: what the base clearance reads there.
  bool passable(int i, int j) const {
    const Eigen::Vector2d c = centre(i, j);
    return field_.bilinear2d(c.x(), c.y()) >= bar_;
  }

  const collision::DistanceGrid& field_;
  double bar_;
  int nx_ = 0, ny_ = 0;
};

/// The field value below which no accepted base pose has its centre in a cell. The clearance
/// query (SceneCollisionChecker::baseClearance) reads the field on the footprint's medial axis,
/// every ≤ 10 cm, and a pose it accepts has every axis sample at least a half cell beyond the
/// footprint's half width; the axis sample nearest the centre is ≤ 5 cm from it and the
/// interpolant changes by ≤ √2 per metre, so the centre reads ≥ halfWidth + cell/2 − √2 · 0.05,
/// and the centre of its cell (≤ cell/√2 away) ≥ that − cell.
double passableBar(const model::RobotModel& robot, double cell) {
  const double halfWidth = 0.5 * std::min(robot.footprintLength(), robot.footprintWidth());
  return halfWidth + 0.5 * cell - std::sqrt(2.0) * 0.05 - cell;
}

/// Whether a base whose centre lies in the cell centred at `centre` (cell size `cell`), at any
/// heading, may hold `grasp` by the link lengths alone (kinematics::armMayReach at 32 headings).
/// A pose between the samples — its centre up to cell/√2 away, its heading up to half a step —
/// moves the circle armMayReach starts from by at most that distance plus the circle's lever
/// times the half step: added to the tolerance, so no base that may hold the grasp is missed.
bool mayHoldFrom(const model::RobotModel& robot, const Eigen::Vector2d& centre, double cell, const Pose& grasp,
                 double tolerance) {
  constexpr int kHeadings = 32;
  constexpr double kHalfStep = std::numbers::pi / kHeadings;
  const auto& joints = robot.armJoints();
  double lever = robot.baseOffset().translation().head<2>().norm();
  if (!joints.empty()) lever += joints[0].origin.translation().norm();
  if (joints.size() > 1) lever += joints[1].origin.translation().norm();
  const double slack = tolerance + cell / std::sqrt(2.0) + lever * kHalfStep;
  for (int k = 0; k < kHeadings; ++k) {
    if (kinematics::armMayReach(robot, Eigen::Vector3d(centre.x(), centre.y(), 2.0 * kHalfStep * k - std::numbers::pi), grasp, slack)) {
      return true;
    }
  }
  return false;
}

}  // namespace

double armReachBound(const model::RobotModel& robot) {
  double reach = robot.baseOffset().translation().norm() + robot.tipOffset().translation().norm();
  for (const auto& joint : robot.armJoints()) reach += joint.origin.translation().norm();
  return reach;
}

std::string groundReachabilityRefusal(const PlanningScene& scene, double closedChainTolerance) {
  const auto& problem = *scene.problem;
  const auto& field = scene.checker->world().groundField();
  if (field.dims().x() <= 0 || field.dims().y() <= 0) return "";
  for (int i = 0; i < problem.team->size(); ++i) {
    const auto& member = problem.team->members[static_cast<std::size_t>(i)];
    const JointVector& q = problem.startConfigurations[static_cast<std::size_t>(i)];
    const GroundConnection ground(field, passableBar(*member.robot, field.cellSize()));
    const Pose graspPose = problem.team->graspInWorld(i, problem.goalObjectPose);
    const Eigen::Vector3d grasp = graspPose.translation();
    const double reach = armReachBound(*member.robot);
    const auto holds = [&](const Eigen::Vector2d& centre) {
      return mayHoldFrom(*member.robot, centre, field.cellSize(), graspPose, closedChainTolerance);
    };
    // A start cell off that ground, or a search too large (nullopt), cannot tell: never refuse on it.
    if (ground.connects(q.head<2>(), grasp.head<2>(), reach, holds).value_or(true)) continue;
    std::ostringstream why;
    why.precision(2);
    why << std::fixed << "robot '" << member.name << "': ";
    // Say which: the arm reaches the grasp from nowhere, or only from where the base does not fit,
    // or the base cannot drive there.
    const auto [anywhere, fitting] = ground.holdingPlaces(grasp.head<2>(), reach, holds);
    if (!anywhere) {
      why << "its arm cannot hold its goal grasp at (" << grasp.x() << ", " << grasp.y() << ", " << grasp.z()
          << ") from any base place (beyond the reach of its links)";
    } else if (!fitting) {
      why << "its arm could hold its goal grasp at (" << grasp.x() << ", " << grasp.y() << ", " << grasp.z()
          << ") only from places its footprint (" << member.robot->footprintLength() << " m × "
          << member.robot->footprintWidth() << " m) does not fit on";
    } else {
      why << "its base cannot get from its start to any place its arm could hold its goal grasp at (" << grasp.x() << ", "
          << grasp.y() << ") from: no ground its footprint (" << member.robot->footprintLength() << " m × "
          << member.robot->footprintWidth() << " m) fits on connects them — a wall or obstacles close the way";
    }
    return why.str();
  }
  return "";
}

}  // namespace m3plan::planning
