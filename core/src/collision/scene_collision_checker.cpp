#include "m3plan/collision/scene_collision_checker.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "box_in_grid.hpp"
#include "fcl_geometry.hpp"

namespace m3plan::collision {

struct SceneCollisionChecker::ObjectGeometry {
  std::shared_ptr<fcl::CollisionGeometry<double>> box;
  double radius = 0.0;
  /// Spheres whose union covers the box (centres in the object frame, one radius): a long flat
  /// object's one bounding sphere reaches far beyond it, these do not, so the distance field
  /// proves the object free much closer to obstacles.
  std::vector<Eigen::Vector3d> coverCentres;
  double coverRadius = 0.0;
  /// A finer cover, tried where the first does not prove the object free: near a wall or through
  /// an opening, where FCL's box-in-octree test took ~9 µs a call. Its centres lie inside the box.
  std::vector<Eigen::Vector3d> fineCentres;
  double fineRadius = 0.0;
};

namespace {

/// Worst-case error of the 3-D field: both the query point and the obstacle are known only to
/// the cell they fall in (half a cell diagonal each).
double fieldMargin(const DistanceGrid& field) { return std::sqrt(3.0) * field.cellSize(); }

/// How far the field proves a sphere of `radius` at `centre` clear of obstacles [m]: the field's
/// distance less its error bounds the true distance from below, so a sphere with slack s > 0 is
/// free and stays free while its centre moves less than s. ≤ 0: not proven (or prefilter off).
double freeSlack(const CollisionWorld& world, const Eigen::Vector3d& centre, double radius) {
  if (!world.params().distanceFieldPrefilter) return 0.0;
  const auto& field = world.obstacleField();
  return field.nearest(centre) - fieldMargin(field) - radius;
}

/// True when the field proves a sphere of `radius` at `centre` free of obstacles.
bool provenFree(const CollisionWorld& world, const Eigen::Vector3d& centre, double radius) {
  return freeSlack(world, centre, radius) > 0.0;
}

/// Largest cell of a sphere cover [m]: a link's, the object's.
constexpr double kLinkCoverCell = 0.2;
constexpr double kObjectCoverCell = 0.3;
constexpr double kObjectFineCoverCell = 0.15;

/// Base-frame shapes may overhang the footprint by this much and still count as under it; the
/// rectangle tested is larger by kFootprintTestMargin, so that an obstacle merely touching such
/// a shape overlaps the tested rectangle with positive area.
constexpr double kFootprintShapeMargin = 0.005;
constexpr double kFootprintTestMargin = 0.02;
/// Halvings of the footprint before groundRectangleProvenFree gives up (64 pieces at most).
constexpr int kFootprintDepth = 6;

/// True when the 2-D ground field proves that no ground-obstacle cell meets the rectangle of
/// half extents (a, b) along (u, u⟂) around `centre`. A cell meeting a piece of half-diagonal δ
/// has its centre within δ + √2·h of the centre cell of the piece, so a nearest-obstacle
/// distance beyond that clears the piece; otherwise the piece is halved along its long side.
bool groundRectangleProvenFree(const DistanceGrid& field, const Eigen::Vector2d& centre, const Eigen::Vector2d& u,
                               double a, double b, int depth) {
  const double d = field.nearest(Eigen::Vector3d(centre.x(), centre.y(), 0.0));
  if (d - std::sqrt(2.0) * field.cellSize() - 1e-6 > std::hypot(a, b)) return true;
  if (depth == 0 || !(d > 0.0)) return false;  // out of budget, or the centre cell is occupied
  if (a >= b) {
    const Eigen::Vector2d step = 0.5 * a * u;
    return groundRectangleProvenFree(field, centre - step, u, 0.5 * a, b, depth - 1) &&
           groundRectangleProvenFree(field, centre + step, u, 0.5 * a, b, depth - 1);
  }
  const Eigen::Vector2d step = 0.5 * b * Eigen::Vector2d(-u.y(), u.x());
  return groundRectangleProvenFree(field, centre - step, u, a, 0.5 * b, depth - 1) &&
         groundRectangleProvenFree(field, centre + step, u, a, 0.5 * b, depth - 1);
}

/// The smallest freeSlack of a cover's spheres (centres in `frame`), stopping at the first one
/// not proven; 0 for an empty cover.
double coverFreeSlack(const CollisionWorld& world, const std::vector<Eigen::Vector3d>& centres, double radius,
                      const Pose& frame) {
  if (centres.empty()) return 0.0;
  double slack = std::numeric_limits<double>::infinity();
  for (const auto& c : centres) {
    slack = std::min(slack, freeSlack(world, frame * c, radius));
    if (!(slack > 0.0)) break;
  }
  return slack;
}

/// True when the field proves every sphere of a cover (centres in `frame`) free; false for an
/// empty cover.
bool coverProvenFree(const CollisionWorld& world, const std::vector<Eigen::Vector3d>& centres, double radius,
                     const Pose& frame) {
  return coverFreeSlack(world, centres, radius, frame) > 0.0;
}

/// Sphere covers of long shapes (centres in the link frame): cells filling the shape's own
/// bounding box (a cylinder's: 2r x 2r x length). A mesh keeps only the cells that meet it (FCL
/// decides; every point of the mesh lies in a kept cell), so a bent or hollow part is not
/// covered where it has no material.
void coverShape(const model::CollisionShape& shape, const fcl::CollisionGeometry<double>& geometry, ShapeGeometry& s) {
  const Eigen::AlignedBox3d bounds = shapeBounds(shape, Pose::Identity());
  if (bounds.sizes().maxCoeff() <= kLinkCoverCell) return;
  const Eigen::Vector3d cell = coverBox(bounds.sizes(), kLinkCoverCell, s.coverCentres, s.coverRadius).array() + 1e-6;
  for (auto& c : s.coverCentres) c += bounds.center();
  if (shape.type == model::CollisionShape::Type::Mesh) {
    const fcl::Box<double> box(cell.x(), cell.y(), cell.z());
    std::erase_if(s.coverCentres, [&](const Eigen::Vector3d& c) {
      Pose at = Pose::Identity();
      at.translation() = c;
      return !fclIntersect(box, at, geometry, Pose::Identity());
    });
  }
  for (auto& c : s.coverCentres) c = shape.origin * c;
}

std::unique_ptr<RobotCollisionGeometry> buildRobotGeometry(const model::RobotModel& robot, double groundHeight) {
  auto g = std::make_unique<RobotCollisionGeometry>();
  const auto& links = robot.links();
  for (std::size_t l = 0; l < links.size(); ++l) {
    for (const auto& shape : links[l].shapes) {
      ShapeGeometry s;
      s.link = static_cast<int>(l);
      FclShape made = makeFclShape(shape);
      s.geometry = std::move(made.geometry);
      s.radius = made.radius;
      s.origin = shape.origin;
      s.center = shape.origin * made.center;
      coverShape(shape, *s.geometry, s);
      boundingCapsule(shape, s.center, s.radius, s);
      // Shapes the ground field can vouch for: fixed to the base frame (the footprint is centred
      // on the base's (x, y) only when the base offset has no planar part), within the footprint
      // and entirely below the ground-obstacle height, so that any obstacle they could touch is
      // a ground obstacle inside the footprint.
      const Eigen::Vector2d footprintHalf(0.5 * robot.footprintLength(), 0.5 * robot.footprintWidth());
      if (links[l].frame == 0 && robot.baseOffset().translation().head<2>().isZero(0.0) &&
          footprintHalf.minCoeff() > 0.0) {
        const Eigen::AlignedBox3d box = shapeBounds(shape, links[l].offset * shape.origin);
        const Eigen::Array2d limit = footprintHalf.array() + kFootprintShapeMargin;
        s.underFootprint = (box.min().head<2>().array() >= -limit).all() && (box.max().head<2>().array() <= limit).all() &&
                           robot.baseOffset().translation().z() + box.max().z() < groundHeight;
        if (s.underFootprint && g->footprintLink < 0) {
          g->footprintLink = static_cast<int>(l);
          g->footprintLinkToBase = links[l].offset.inverse();
          g->footprintHalfExtents = footprintHalf.array() + kFootprintTestMargin;
        }
      }
      g->shapes.push_back(std::move(s));
    }
  }
  // Self pairs: links on moving frames more than one joint apart (links on one frame never move
  // relative to each other; links on neighbouring frames meet at their joint), minus the
  // description's allowed pairs.
  std::set<std::pair<int, int>> allowed(robot.allowedCollisions().begin(), robot.allowedCollisions().end());
  for (std::size_t a = 0; a < g->shapes.size(); ++a) {
    for (std::size_t b = a + 1; b < g->shapes.size(); ++b) {
      const int la = g->shapes[a].link, lb = g->shapes[b].link;
      if (la == lb) continue;
      const int fa = links[static_cast<std::size_t>(la)].frame, fb = links[static_cast<std::size_t>(lb)].frame;
      if (std::abs(fa - fb) <= 1) continue;
      if (allowed.count({std::min(la, lb), std::max(la, lb)})) continue;
      g->selfPairs.emplace_back(static_cast<int>(a), static_cast<int>(b));
    }
  }
  const auto& grasp = robot.graspLinks();
  for (std::size_t s = 0; s < g->shapes.size(); ++s) {
    if (std::find(grasp.begin(), grasp.end(), g->shapes[s].link) == grasp.end()) g->objectShapes.push_back(static_cast<int>(s));
  }
  // Footprint samples for the clearance query: the outline every ≤ 10 cm, and the medial axis
  // (the stadium of radius W/2 around it lies inside the rectangle, so an obstacle closer than
  // W/2 to the axis is under the base).
  const double length = robot.footprintLength(), width = robot.footprintWidth();
  constexpr double kSpacing = 0.1;
  const Eigen::Vector2d corners[4] = {{0.5 * length, 0.5 * width}, {-0.5 * length, 0.5 * width},
                                      {-0.5 * length, -0.5 * width}, {0.5 * length, -0.5 * width}};
  for (int c = 0; c < 4; ++c) {
    const Eigen::Vector2d& a = corners[c];
    const Eigen::Vector2d& b = corners[(c + 1) % 4];
    const int steps = std::max(1, static_cast<int>(std::ceil((b - a).norm() / kSpacing)));
    for (int k = 0; k < steps; ++k) g->footprintBoundary.push_back(a + (b - a) * (static_cast<double>(k) / steps));
  }
  const bool alongX = length >= width;
  const double halfAxis = 0.5 * std::abs(length - width);
  g->footprintHalfWidth = 0.5 * std::min(length, width);
  g->clearanceReach = std::max(std::sqrt(2.0) * 0.5 * std::hypot(length, width), std::sqrt(2.0) * halfAxis + g->footprintHalfWidth);
  const int axisSteps = std::max(1, static_cast<int>(std::ceil(2.0 * halfAxis / kSpacing)));
  for (int k = 0; k <= axisSteps; ++k) {
    const double t = -halfAxis + 2.0 * halfAxis * k / axisSteps;
    g->footprintAxis.emplace_back(alongX ? Eigen::Vector2d(t, 0) : Eigen::Vector2d(0, t));
  }
  return g;
}

Pose shapePose(const ShapeGeometry& s, const std::vector<Pose>& linkPoses) {
  return linkPoses[static_cast<std::size_t>(s.link)] * s.origin;
}

Eigen::Vector3d sphereCentre(const ShapeGeometry& s, const std::vector<Pose>& linkPoses) {
  return linkPoses[static_cast<std::size_t>(s.link)] * s.center;
}

/// Whether two shapes meet: their bounding spheres (centres given, see sphereCentres), then their
/// capsules, then FCL.
bool shapesIntersect(const ShapeGeometry& a, const Eigen::Vector3d& centreA, const std::vector<Pose>& posesA,
                     const ShapeGeometry& b, const Eigen::Vector3d& centreB, const std::vector<Pose>& posesB) {
  const double reach = a.radius + b.radius;
  if ((centreA - centreB).squaredNorm() > reach * reach) return false;
  const Pose& linkA = posesA[static_cast<std::size_t>(a.link)];
  const Pose& linkB = posesB[static_cast<std::size_t>(b.link)];
  const double apart = a.capsuleRadius + b.capsuleRadius + 1e-9;
  if (segmentDistanceSquared(linkA * a.capsuleFrom, linkA * a.capsuleTo, linkB * b.capsuleFrom, linkB * b.capsuleTo) >
      apart * apart) {
    return false;
  }
  return fclIntersect(*a.geometry, shapePose(a, posesA), *b.geometry, shapePose(b, posesB));
}

/// The world centres of a robot's bounding spheres, one transform per shape rather than two per
/// pair tested: a robot–robot check tests ~130 pairs, almost all of them far apart.
void sphereCentres(const RobotCollisionGeometry& g, const std::vector<Pose>& linkPoses, std::vector<Eigen::Vector3d>& out) {
  out.resize(g.shapes.size());
  for (std::size_t s = 0; s < g.shapes.size(); ++s) out[s] = sphereCentre(g.shapes[s], linkPoses);
}

}  // namespace

SceneCollisionChecker::SceneCollisionChecker(std::shared_ptr<const CollisionWorld> world,
                                             std::shared_ptr<const model::Team> team,
                                             std::shared_ptr<const model::ObjectModel> object)
    : world_(std::move(world)), team_(std::move(team)), object_(std::move(object)),
      objectGeometry_(std::make_unique<ObjectGeometry>()) {
  for (const auto& member : team_->members) {
    robots_.push_back(buildRobotGeometry(*member.robot, world_->params().groundObstacleHeight));
  }
  objectGeometry_->box = std::make_shared<fcl::Box<double>>(object_->size.x(), object_->size.y(), object_->size.z());
  objectGeometry_->radius = 0.5 * object_->size.norm();
  coverBox(object_->size, kObjectCoverCell, objectGeometry_->coverCentres, objectGeometry_->coverRadius);
  coverBox(object_->size, kObjectFineCoverCell, objectGeometry_->fineCentres, objectGeometry_->fineRadius);
}

SceneCollisionChecker::~SceneCollisionChecker() = default;

bool SceneCollisionChecker::objectCollides(const Pose& objectPose) const {
  double freeMargin = 0.0;
  return objectCollides(objectPose, freeMargin);
}

bool SceneCollisionChecker::objectCollides(const Pose& objectPose, double& freeMargin) const {
  freeMargin = 0.0;
  const double whole = freeSlack(*world_, objectPose.translation(), objectGeometry_->radius);
  if (whole > 0.0) {
    freeMargin = whole;
    return false;
  }
  const double cover = coverFreeSlack(*world_, objectGeometry_->coverCentres, objectGeometry_->coverRadius, objectPose);
  if (cover > 0.0) {
    freeMargin = cover;
    return false;
  }
  if (world_->params().distanceFieldPrefilter) {
    // The finer cover's centres, inside the box: one inside an occupied voxel is a collision (FCL
    // says so too, ~45 % of its calls on scene (c)); every sphere proven free, no collision.
    const auto& field = world_->obstacleField();
    const bool voxels = world_->obstacleCellsAreVoxels();
    double slack = std::numeric_limits<double>::infinity();
    bool inside = false;
    for (const auto& c : objectGeometry_->fineCentres) {
      slack = std::min(slack, field.nearest(objectPose * c, inside) - fieldMargin(field) - objectGeometry_->fineRadius);
      if (inside && voxels) return true;
      if (!voxels && !(slack > 0.0)) break;  // a coarser field proves no collision: nothing left to learn
    }
    if (slack > 0.0) {
      freeMargin = slack;
      return false;
    }
    // The box against the field's occupied cells, which are the octree's voxels: FCL's answer,
    // from blocks around the box instead of the octree's root.
    if (voxels) {
      if (const auto meets = boxMeetsOccupiedCells(field, objectPose, 0.5 * object_->size)) return *meets;
    }
  }
  return fclIntersect(*objectGeometry_->box, objectPose, *world_->fclOctree().tree, Pose::Identity());
}

double SceneCollisionChecker::objectRadius() const { return objectGeometry_->radius; }

bool SceneCollisionChecker::freeByMargin(const Pose& provenFree, double freeMargin, const Pose& objectPose) const {
  return (objectPose.translation() - provenFree.translation()).norm() +
             objectGeometry_->radius * (objectPose.linear() - provenFree.linear()).norm() <
         freeMargin;
}

std::optional<Contact> SceneCollisionChecker::robotEnvironmentContact(int robot, const std::vector<Pose>& linkPoses) const {
  const auto& g = *robots_[static_cast<std::size_t>(robot)];
  // The base box and wheels sit low, close to ground obstacles, where neither their bounding
  // spheres nor their covers clear them; the 2-D ground field clears the whole footprint at once.
  int footprint = -1;  // unknown, then 0 (not proven) or 1 (free)
  for (const auto& s : g.shapes) {
    if (s.underFootprint && world_->params().distanceFieldPrefilter) {
      if (footprint < 0) {
        const Pose base = linkPoses[static_cast<std::size_t>(g.footprintLink)] * g.footprintLinkToBase;
        const Eigen::Vector2d u = base.linear().col(0).head<2>().normalized();
        footprint = groundRectangleProvenFree(world_->groundField(), base.translation().head<2>(), u,
                                              g.footprintHalfExtents.x(), g.footprintHalfExtents.y(), kFootprintDepth);
      }
      if (footprint == 1) continue;
    }
    if (provenFree(*world_, sphereCentre(s, linkPoses), s.radius)) continue;
    if (coverProvenFree(*world_, s.coverCentres, s.coverRadius, linkPoses[static_cast<std::size_t>(s.link)])) continue;
    if (fclIntersect(*s.geometry, shapePose(s, linkPoses), *world_->fclOctree().tree, Pose::Identity())) {
      return Contact{s.link, -1};
    }
  }
  return std::nullopt;
}

std::optional<Contact> SceneCollisionChecker::selfContact(int robot, const std::vector<Pose>& linkPoses) const {
  const auto& g = *robots_[static_cast<std::size_t>(robot)];
  thread_local std::vector<Eigen::Vector3d> centres;
  sphereCentres(g, linkPoses, centres);
  for (const auto& [a, b] : g.selfPairs) {
    const auto ia = static_cast<std::size_t>(a), ib = static_cast<std::size_t>(b);
    const auto& sa = g.shapes[ia];
    const auto& sb = g.shapes[ib];
    if (shapesIntersect(sa, centres[ia], linkPoses, sb, centres[ib], linkPoses)) return Contact{sa.link, sb.link};
  }
  return std::nullopt;
}

std::vector<std::pair<int, int>> SceneCollisionChecker::intersectingLinkPairs(int robot,
                                                                              const std::vector<Pose>& linkPoses) const {
  const auto& g = *robots_[static_cast<std::size_t>(robot)];
  const auto& shapes = g.shapes;
  std::vector<Eigen::Vector3d> centres;
  sphereCentres(g, linkPoses, centres);
  std::set<std::pair<int, int>> pairs;
  for (std::size_t a = 0; a < shapes.size(); ++a) {
    for (std::size_t b = a + 1; b < shapes.size(); ++b) {
      const int la = shapes[a].link, lb = shapes[b].link;
      if (la == lb || pairs.count({std::min(la, lb), std::max(la, lb)})) continue;
      if (shapesIntersect(shapes[a], centres[a], linkPoses, shapes[b], centres[b], linkPoses)) {
        pairs.emplace(std::min(la, lb), std::max(la, lb));
      }
    }
  }
  return {pairs.begin(), pairs.end()};
}

std::optional<Contact> SceneCollisionChecker::robotRobotContact(int robotI, const std::vector<Pose>& posesI, int robotJ,
                                                                const std::vector<Pose>& posesJ) const {
  const auto& gi = *robots_[static_cast<std::size_t>(robotI)];
  const auto& gj = *robots_[static_cast<std::size_t>(robotJ)];
  thread_local std::vector<Eigen::Vector3d> centresI, centresJ;
  sphereCentres(gi, posesI, centresI);
  sphereCentres(gj, posesJ, centresJ);
  // The box around robot j's spheres: a sphere of robot i that misses it meets none of them, so
  // its pairs are skipped unseen (only pairs the sphere test would skip; the rest in order).
  Eigen::AlignedBox3d boxJ;
  for (std::size_t b = 0; b < gj.shapes.size(); ++b) {
    const Eigen::Vector3d r = Eigen::Vector3d::Constant(gj.shapes[b].radius);
    boxJ.extend(centresJ[b] - r);
    boxJ.extend(centresJ[b] + r);
  }
  for (std::size_t a = 0; a < gi.shapes.size(); ++a) {
    const auto& sa = gi.shapes[a];
    if (boxJ.isEmpty() || boxJ.squaredExteriorDistance(centresI[a]) > sa.radius * sa.radius) continue;
    for (std::size_t b = 0; b < gj.shapes.size(); ++b) {
      if (shapesIntersect(sa, centresI[a], posesI, gj.shapes[b], centresJ[b], posesJ)) return Contact{sa.link, gj.shapes[b].link};
    }
  }
  return std::nullopt;
}

std::optional<Contact> SceneCollisionChecker::robotObjectContact(int robot, const std::vector<Pose>& linkPoses,
                                                                 const Pose& objectPose) const {
  const auto& g = *robots_[static_cast<std::size_t>(robot)];
  // A sphere that misses the box exactly (its centre farther from the box than its radius) rules
  // a shape out; the object's own bounding sphere (1.3 m for a 2.4 m panel) let nearly every
  // link near it through to FCL.
  const Pose toObject = objectPose.inverse();
  const Eigen::Array3d half = 0.5 * object_->size.array();
  const auto missesBox = [&](const Eigen::Vector3d& centre, double radius) {
    const Eigen::Array3d outside = ((toObject * centre).array().abs() - half).max(0.0);
    return outside.matrix().squaredNorm() > radius * radius;
  };
  for (const int index : g.objectShapes) {
    const auto& s = g.shapes[static_cast<std::size_t>(index)];
    if (missesBox(sphereCentre(s, linkPoses), s.radius)) continue;
    const Pose& link = linkPoses[static_cast<std::size_t>(s.link)];
    if (!s.coverCentres.empty() &&
        std::all_of(s.coverCentres.begin(), s.coverCentres.end(), [&](const Eigen::Vector3d& c) { return missesBox(link * c, s.coverRadius); })) {
      continue;
    }
    if (fclIntersect(*s.geometry, shapePose(s, linkPoses), *objectGeometry_->box, objectPose)) return Contact{s.link, -1};
  }
  return std::nullopt;
}

std::optional<Contact> SceneCollisionChecker::robotSphereContact(int robot, const std::vector<Pose>& linkPoses,
                                                                 const Eigen::Vector3d& centre, double radius) const {
  // FCL wants a positive radius: a point is a sphere far below any shape's tolerance.
  const fcl::Sphere<double> sphere(std::max(radius, 1e-6));
  Pose at = Pose::Identity();
  at.translation() = centre;
  for (const auto& s : robots_[static_cast<std::size_t>(robot)]->shapes) {
    const double reach = s.radius + radius;
    if ((sphereCentre(s, linkPoses) - centre).squaredNorm() > reach * reach) continue;
    if (fclIntersect(*s.geometry, shapePose(s, linkPoses), sphere, at)) return Contact{s.link, -1};
  }
  return std::nullopt;
}

double SceneCollisionChecker::baseClearance(int robot, double x, double y, double yaw) const {
  const auto& g = *robots_[static_cast<std::size_t>(robot)];
  const auto& field = world_->groundField();
  const double c = std::cos(yaw), s = std::sin(yaw);
  const auto at = [&](const Eigen::Vector2d& o) { return field.bilinear2d(x + c * o.x() - s * o.y(), y + s * o.x() + c * o.y()); };
  // Distance from the rectangle to the obstacles is the smallest distance on its outline, unless
  // an obstacle is inside it; the field measures to obstacle cell centres, half a cell too far.
  double outline = std::numeric_limits<double>::infinity();
  for (const auto& o : g.footprintBoundary) outline = std::min(outline, at(o));
  double axis = std::numeric_limits<double>::infinity();
  for (const auto& o : g.footprintAxis) axis = std::min(axis, at(o));
  const double halfCell = 0.5 * field.cellSize();
  if (axis - halfCell < g.footprintHalfWidth) return std::min(outline, axis - g.footprintHalfWidth) - halfCell;
  return outline - halfCell;
}

double SceneCollisionChecker::baseClearance(int robot, double x, double y, double yaw, double atLeast) const {
  // The field's bilinear interpolant changes by at most √2 per metre (neighbouring cells' distances
  // differ by at most a cell), and every sample of the footprint lies within clearanceReach / √2
  // (the axis: less the half width) of the centre; 1 µm covers the field's float rounding.
  const auto& g = *robots_[static_cast<std::size_t>(robot)];
  const auto& field = world_->groundField();
  const double bound = field.bilinear2d(x, y) - g.clearanceReach - 0.5 * field.cellSize() - 1e-6;
  if (bound >= atLeast) return bound;
  return baseClearance(robot, x, y, yaw);
}

std::size_t SceneCollisionChecker::selfPairCount(int robot) const {
  return robots_[static_cast<std::size_t>(robot)]->selfPairs.size();
}

}  // namespace m3plan::collision
