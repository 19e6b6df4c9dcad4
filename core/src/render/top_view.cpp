#include "m3plan/render/top_view.hpp"

#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "m3plan/kinematics/forward_kinematics.hpp"

namespace m3plan::render {
namespace {

constexpr Color kTall{60, 60, 70};
constexpr Color kLow{235, 235, 235};
constexpr Color kCrossable{245, 170, 80};
constexpr Color kOverhead{170, 120, 200};
constexpr Color kStart{40, 90, 220};
constexpr Color kGoal{30, 160, 60};
constexpr Color kPath{220, 40, 40};

Color mix(Color a, Color b, double t) {
  const auto m = [t](std::uint8_t x, std::uint8_t y) { return static_cast<std::uint8_t>(std::lround(x + (y - x) * t)); };
  return {m(a.r, b.r), m(a.g, b.g), m(a.b, b.b)};
}

class Projection {
 public:
  Projection(const Eigen::AlignedBox3d& ws, double scale) : ws_(ws), s_(scale) {}
  std::array<double, 2> operator()(double x, double y) const { return {(x - ws_.min().x()) * s_, (ws_.max().y() - y) * s_}; }
  double scale() const { return s_; }

 private:
  Eigen::AlignedBox3d ws_;
  double s_;
};

std::vector<std::array<double, 2>> rectangle(const Projection& p, const Pose& pose, double length, double width) {
  std::vector<std::array<double, 2>> out;
  for (const auto& [u, v] : {std::pair{0.5, 0.5}, {-0.5, 0.5}, {-0.5, -0.5}, {0.5, -0.5}}) {
    const Eigen::Vector3d w = pose * Eigen::Vector3d(u * length, v * width, 0.0);
    out.push_back(p(w.x(), w.y()));
  }
  return out;
}

void drawOutline(Image& img, const std::vector<std::array<double, 2>>& poly, Color c, double width) {
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const auto& a = poly[i];
    const auto& b = poly[(i + 1) % poly.size()];
    img.line(a[0], a[1], b[0], b[1], c, width);
  }
}

void drawTeam(Image& img, const Projection& p, const world::Problem& problem, const TeamSnapshot& snap, Color c,
              double alpha) {
  const auto& team = *problem.team;
  for (int i = 0; i < team.size() && i < static_cast<int>(snap.configurations.size()); ++i) {
    const auto& robot = *team.members[static_cast<std::size_t>(i)].robot;
    const JointVector& q = snap.configurations[static_cast<std::size_t>(i)];
    if (q.size() != robot.dof()) continue;
    const Pose base = makePose(q[0], q[1], 0, 0, 0, q[2]);
    img.fillPolygon(rectangle(p, base, robot.footprintLength(), robot.footprintWidth()), c, 0.35 * alpha);
    drawOutline(img, rectangle(p, base, robot.footprintLength(), robot.footprintWidth()), c, 1.5);
    kinematics::KinematicsWorkspace ws(robot);
    kinematics::computeFrames(robot, q, ws);
    for (int k = 0; k < robot.armDof(); ++k) {
      const auto& a = ws.framePosition[static_cast<std::size_t>(k + 1)];
      const auto& b = k + 1 < robot.armDof() ? ws.framePosition[static_cast<std::size_t>(k + 2)] : ws.tip.translation();
      const auto pa = p(a.x(), a.y()), pb = p(b.x(), b.y());
      img.line(pa[0], pa[1], pb[0], pb[1], c, 2.0, alpha);
    }
  }
  const auto& size = problem.object->size;
  const auto object = rectangle(p, snap.object, size.x(), size.y());
  img.fillPolygon(object, c, 0.5 * alpha);
  drawOutline(img, object, c, 2.0);
}

}  // namespace

Image renderTopView(const world::Problem& problem, const std::vector<TeamSnapshot>& path, const TopViewOptions& options) {
  const auto& env = *problem.environment;
  const auto& ws = env.workspace();
  const Projection p(ws, options.pixelsPerMetre);
  const int width = static_cast<int>(std::ceil(ws.sizes().x() * p.scale()));
  const int height = static_cast<int>(std::ceil(ws.sizes().y() * p.scale()));
  Image img(width, height);
  const double crossable = options.crossableBelow >= 0
                               ? options.crossableBelow
                               : problem.objectBounds.upper[2] - 0.5 * problem.object->size.z();

  // Height map: highest top and lowest bottom of occupied voxels in every pixel column.
  std::vector<double> top(static_cast<std::size_t>(width) * height, -std::numeric_limits<double>::infinity());
  std::vector<double> bottom(top.size(), std::numeric_limits<double>::infinity());
  const auto& tree = *env.octree();
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    if (!tree.isNodeOccupied(*it)) continue;
    const double half = 0.5 * it.getSize();
    const auto a = p(it.getX() - half, it.getY() + half), b = p(it.getX() + half, it.getY() - half);
    for (int y = std::max(0, static_cast<int>(std::floor(a[1]))); y < std::min(height, static_cast<int>(std::ceil(b[1]))); ++y) {
      for (int x = std::max(0, static_cast<int>(std::floor(a[0]))); x < std::min(width, static_cast<int>(std::ceil(b[0]))); ++x) {
        const auto i = static_cast<std::size_t>(y) * width + x;
        top[i] = std::max(top[i], it.getZ() + half);
        bottom[i] = std::min(bottom[i], it.getZ() - half);
      }
    }
  }
  const double tallest = std::max(1e-3, ws.max().z());
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const auto i = static_cast<std::size_t>(y) * width + x;
      if (!std::isfinite(top[i])) continue;
      Color c;
      if (bottom[i] > 0.3) {
        c = kOverhead;  // floating: a beam or an overhang the bases can pass under
      } else if (top[i] < crossable) {
        c = kCrossable;  // low enough for the object to pass over
      } else {
        c = mix(kLow, kTall, std::clamp(top[i] / tallest, 0.25, 1.0));
      }
      img.blend(x, y, c);
    }
  }

  for (std::size_t k = 0; k < path.size(); ++k) {
    if (k % std::max<std::size_t>(1, path.size() / 12) == 0) drawTeam(img, p, problem, path[k], kPath, 0.25);
  }
  for (std::size_t k = 1; k < path.size(); ++k) {
    const auto a = p(path[k - 1].object.translation().x(), path[k - 1].object.translation().y());
    const auto b = p(path[k].object.translation().x(), path[k].object.translation().y());
    img.line(a[0], a[1], b[0], b[1], kPath, 2.5);
  }
  drawTeam(img, p, problem, TeamSnapshot{problem.startObjectPose, problem.startConfigurations}, kStart, 1.0);
  const auto goal = rectangle(p, problem.goalObjectPose, problem.object->size.x(), problem.object->size.y());
  img.fillPolygon(goal, kGoal, 0.5);
  drawOutline(img, goal, kGoal, 2.0);
  // Frame.
  drawOutline(img, {{0, 0}, {width - 1.0, 0}, {width - 1.0, height - 1.0}, {0, height - 1.0}}, {0, 0, 0}, 1.0);
  return img;
}

}  // namespace m3plan::render
