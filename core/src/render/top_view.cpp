#include "m3plan/render/top_view.hpp"

#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "m3plan/kinematics/forward_kinematics.hpp"
#include "m3plan/render/canvas.hpp"

namespace m3plan::render {
namespace {

constexpr Rgb kTall{0.24, 0.24, 0.28};
constexpr Rgb kLow{0.80, 0.80, 0.82};
constexpr Rgb kCrossable{0.96, 0.67, 0.31};
constexpr Rgb kOverhead{0.67, 0.47, 0.78};
constexpr Rgb kStart{0.16, 0.35, 0.86};
constexpr Rgb kGoal{0.12, 0.63, 0.24};
constexpr Rgb kPath{0.86, 0.16, 0.16};
constexpr Rgb kInk{0.1, 0.1, 0.1};

Rgb mix(const Rgb& a, const Rgb& b, double t) { return {a.r + (b.r - a.r) * t, a.g + (b.g - a.g) * t, a.b + (b.b - a.b) * t}; }

constexpr double kMarginLeft = 20, kMarginTop = 52, kMarginBottom = 64;

/// World (x, y) → picture coordinates, y up in the world and down in the picture.
class Projection {
 public:
  Projection(const Eigen::AlignedBox3d& ws, double scale) : ws_(ws), s_(scale) {}
  std::array<double, 2> operator()(double x, double y) const {
    return {kMarginLeft + (x - ws_.min().x()) * s_, kMarginTop + (ws_.max().y() - y) * s_};
  }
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

void drawTeam(Canvas& canvas, const Projection& p, const world::Problem& problem, const TeamSnapshot& snap, const Rgb& c,
              double alpha, bool labels) {
  const auto& team = *problem.team;
  for (int i = 0; i < team.size() && i < static_cast<int>(snap.configurations.size()); ++i) {
    const auto& member = team.members[static_cast<std::size_t>(i)];
    const auto& robot = *member.robot;
    const JointVector& q = snap.configurations[static_cast<std::size_t>(i)];
    if (q.size() != robot.dof()) continue;
    const Pose base = makePose(q[0], q[1], 0, 0, 0, q[2]);
    canvas.polygon(rectangle(p, base, robot.footprintLength(), robot.footprintWidth()), c, 0.3 * alpha, alpha >= 1 ? 1.5 : 0.8);
    kinematics::KinematicsWorkspace ws(robot);
    kinematics::computeFrames(robot, q, ws);
    for (int k = 0; k < robot.armDof(); ++k) {
      const auto& a = ws.framePosition[static_cast<std::size_t>(k + 1)];
      const auto& b = k + 1 < robot.armDof() ? ws.framePosition[static_cast<std::size_t>(k + 2)] : ws.tip.translation();
      const auto pa = p(a.x(), a.y()), pb = p(b.x(), b.y());
      canvas.line(pa[0], pa[1], pb[0], pb[1], c, 2.0, alpha);
    }
    if (labels) {
      const auto at = p(q[0], q[1]);
      canvas.text(at[0], at[1] + 4, member.name, 11, kInk, 0.5, true);
    }
  }
  const auto& size = problem.object->size;
  canvas.polygon(rectangle(p, snap.object, size.x(), size.y()), c, 0.45 * alpha, alpha >= 1 ? 2.0 : 0.8);
}

/// Obstacle columns on a grid at the octree's resolution (coarser for huge maps): the highest top
/// and the lowest bottom of the occupied voxels over each cell.
struct HeightGrid {
  double cell;
  int nx, ny;
  std::vector<double> top, bottom;
};

HeightGrid heightGrid(const world::Environment& env) {
  const auto& ws = env.workspace();
  HeightGrid g;
  g.cell = std::max(env.resolution(), std::max(ws.sizes().x(), ws.sizes().y()) / 2000.0);
  g.nx = static_cast<int>(std::ceil(ws.sizes().x() / g.cell));
  g.ny = static_cast<int>(std::ceil(ws.sizes().y() / g.cell));
  g.top.assign(static_cast<std::size_t>(g.nx) * g.ny, -std::numeric_limits<double>::infinity());
  g.bottom.assign(g.top.size(), std::numeric_limits<double>::infinity());
  const auto& tree = *env.octree();
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    if (!tree.isNodeOccupied(*it)) continue;
    const double half = 0.5 * it.getSize();
    const int x0 = std::max(0, static_cast<int>(std::floor((it.getX() - half - ws.min().x()) / g.cell + 1e-9)));
    const int x1 = std::min(g.nx, static_cast<int>(std::ceil((it.getX() + half - ws.min().x()) / g.cell - 1e-9)));
    const int y0 = std::max(0, static_cast<int>(std::floor((it.getY() - half - ws.min().y()) / g.cell + 1e-9)));
    const int y1 = std::min(g.ny, static_cast<int>(std::ceil((it.getY() + half - ws.min().y()) / g.cell - 1e-9)));
    for (int y = y0; y < y1; ++y) {
      for (int x = x0; x < x1; ++x) {
        const auto i = static_cast<std::size_t>(y) * g.nx + x;
        g.top[i] = std::max(g.top[i], it.getZ() + half);
        g.bottom[i] = std::min(g.bottom[i], it.getZ() - half);
      }
    }
  }
  return g;
}

void legendEntry(Canvas& canvas, double& x, double y, const Rgb& c, const std::string& label) {
  canvas.fillRect(x, y - 10, 14, 12, c, 0.85);
  canvas.text(x + 19, y, label, 11, kInk);
  x += 30 + 6.5 * static_cast<double>(label.size());
}

}  // namespace

void drawTopView(const world::Problem& problem, const std::vector<TeamSnapshot>& path, const std::filesystem::path& file,
                 const TopViewOptions& options) {
  const auto& env = *problem.environment;
  const auto& ws = env.workspace();
  const Projection p(ws, options.pixelsPerMetre);
  const double mapWidth = ws.sizes().x() * p.scale(), mapHeight = ws.sizes().y() * p.scale();
  // At least as wide as the legend's one line and a plan's subtitle (a narrow scene cut both).
  Canvas canvas(file, std::max(mapWidth + 2 * kMarginLeft, 800.0), mapHeight + kMarginTop + kMarginBottom);
  const double crossable = options.crossableBelow >= 0 ? options.crossableBelow
                                                       : problem.objectBounds.upper[2] - 0.5 * problem.object->size.z();

  // Obstacles: one rectangle per run of equal colour along a row of the grid.
  const HeightGrid g = heightGrid(env);
  const double tallest = std::max(1e-3, ws.max().z());
  const auto colourOf = [&](std::size_t i, Rgb& c) {
    if (!std::isfinite(g.top[i])) return false;
    if (g.bottom[i] > 0.3) {
      c = kOverhead;  // floating: a beam or an overhang the bases can pass under
    } else if (g.top[i] < crossable) {
      c = kCrossable;  // low enough for the object to pass over
    } else {
      c = mix(kLow, kTall, std::clamp(std::round(8 * g.top[i] / tallest) / 8, 0.25, 1.0));
    }
    return true;
  };
  for (int y = 0; y < g.ny; ++y) {
    int x = 0;
    while (x < g.nx) {
      Rgb c;
      if (!colourOf(static_cast<std::size_t>(y) * g.nx + x, c)) {
        ++x;
        continue;
      }
      int end = x + 1;
      Rgb next;
      while (end < g.nx && colourOf(static_cast<std::size_t>(y) * g.nx + end, next) && next.r == c.r && next.g == c.g &&
             next.b == c.b) {
        ++end;
      }
      const auto a = p(ws.min().x() + x * g.cell, ws.min().y() + (y + 1) * g.cell);
      canvas.fillRect(a[0], a[1], (end - x) * g.cell * p.scale() + 0.3, g.cell * p.scale() + 0.3, c);
      x = end;
    }
  }

  for (std::size_t k = 0; k < path.size(); ++k) {
    if (k % std::max<std::size_t>(1, path.size() / 12) == 0) drawTeam(canvas, p, problem, path[k], kPath, 0.3, false);
  }
  for (std::size_t k = 1; k < path.size(); ++k) {
    const auto a = p(path[k - 1].object.translation().x(), path[k - 1].object.translation().y());
    const auto b = p(path[k].object.translation().x(), path[k].object.translation().y());
    canvas.line(a[0], a[1], b[0], b[1], kPath, 2.5);
  }
  drawTeam(canvas, p, problem, TeamSnapshot{problem.startObjectPose, problem.startConfigurations}, kStart, 1.0, true);
  const auto goal = rectangle(p, problem.goalObjectPose, problem.object->size.x(), problem.object->size.y());
  canvas.polygon(goal, kGoal, 0.5, 2.0);
  const auto goalAt = p(problem.goalObjectPose.translation().x(), problem.goalObjectPose.translation().y());
  canvas.text(goalAt[0], goalAt[1] + 4, "goal", 11, kInk, 0.5, true);
  // Frame of the workspace.
  const auto lo = p(ws.min().x(), ws.max().y());
  canvas.polygon({{lo[0], lo[1]}, {lo[0] + mapWidth, lo[1]}, {lo[0] + mapWidth, lo[1] + mapHeight}, {lo[0], lo[1] + mapHeight}},
                 kInk, 0.0, 1.0);

  // Title, legend, scale bar.
  const std::string title = "scene " + problem.name + (problem.description.empty() ? "" : ": " + problem.description);
  const double room = canvas.width() - 2.0 * kMarginLeft;  // long descriptions shrink, then are cut
  canvas.text(kMarginLeft, 20, title, 14, kInk, 0.0, true, room);
  if (!options.subtitle.empty()) canvas.text(kMarginLeft, 40, options.subtitle, 11, kInk, 0.0, false, room);
  double x = kMarginLeft;
  const double y = kMarginTop + mapHeight + 24;
  legendEntry(canvas, x, y, kTall, "tall obstacle");
  legendEntry(canvas, x, y, kCrossable, "crossable (object passes over)");
  legendEntry(canvas, x, y, kOverhead, "overhang");
  legendEntry(canvas, x, y, kStart, "start");
  legendEntry(canvas, x, y, kGoal, "goal");
  if (!path.empty()) legendEntry(canvas, x, y, kPath, "planned path");
  const double metres = ws.sizes().x() > 20 ? 5.0 : 1.0;
  const double barX = kMarginLeft, barY = y + 22;
  canvas.line(barX, barY, barX + metres * p.scale(), barY, kInk, 3.0);
  char label[32];
  std::snprintf(label, sizeof label, "%g m", metres);
  canvas.text(barX + metres * p.scale() + 8, barY + 4, label, 11, kInk);
  canvas.write();
}

}  // namespace m3plan::render
