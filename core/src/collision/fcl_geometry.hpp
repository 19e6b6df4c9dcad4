#pragma once
// FCL types behind the collision layer's opaque holders. Only collision/ sources include this:
// FCL's headers are heavy and nothing outside this module needs them.

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/octree/octree.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/convex.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>

#include <Eigen/Geometry>

#include <memory>
#include <vector>

#include "m3plan/collision/collision_world.hpp"
#include "m3plan/math/pose.hpp"
#include "m3plan/model/collision_shape.hpp"

namespace m3plan::collision {

struct FclOctree {
  std::shared_ptr<fcl::OcTree<double>> tree;
};

/// One collision primitive of a link, with its bounding sphere in the link frame.
struct ShapeGeometry {
  int link = -1;
  std::shared_ptr<fcl::CollisionGeometry<double>> geometry;
  Pose origin = Pose::Identity();          // shape in link frame
  Eigen::Vector3d center = Eigen::Vector3d::Zero();  // bounding-sphere centre in link frame
  double radius = 0.0;                     // bounding-sphere radius [m]
  // Smaller spheres whose union covers the shape (centres in link frame; empty when the shape is
  // small enough for its bounding sphere): they let the distance field prove a long link free
  // close to an obstacle, where its one bounding sphere cannot.
  std::vector<Eigen::Vector3d> coverCentres;
  double coverRadius = 0.0;
  // On the base frame, inside the footprint and below the ground-obstacle height: free whenever
  // the ground field proves the footprint free (see groundRectangleProvenFree).
  bool underFootprint = false;
  // A capsule containing the shape (segment ends in link frame, radius): a cylinder's own axis, a
  // box's longest axis, a point for a sphere or mesh (its bounding sphere). Two links whose
  // spheres overlap — neighbours on one arm, arms over one object — are mostly apart by more
  // than their capsules' radii, which is cheaper to tell than FCL's GJK.
  Eigen::Vector3d capsuleFrom = Eigen::Vector3d::Zero(), capsuleTo = Eigen::Vector3d::Zero();
  double capsuleRadius = 0.0;
};

/// A capsule containing a shape, in its link's frame (see ShapeGeometry).
void boundingCapsule(const model::CollisionShape& shape, const Eigen::Vector3d& sphereCentre, double sphereRadius,
                     ShapeGeometry& s);

/// Squared distance between the segments [p0, p1] and [q0, q1].
double segmentDistanceSquared(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Eigen::Vector3d& q0,
                              const Eigen::Vector3d& q1);

/// Most spheres of one cover (coverBox makes its cells coarser past it).
constexpr std::size_t kMaxCoverSpheres = 4096;

/// Centres (in the box frame, the box centred at the origin) and the common radius of spheres
/// covering a box of finite `extents`, cut into cells of at most `cell` per side (coarser when
/// that needs more than kMaxCoverSpheres). Returns the size of a cell.
Eigen::Vector3d coverBox(const Eigen::Vector3d& extents, double cell, std::vector<Eigen::Vector3d>& centres, double& radius);

/// FCL geometry of one robot and the pair lists derived from its model.
struct RobotCollisionGeometry {
  std::vector<ShapeGeometry> shapes;
  std::vector<std::pair<int, int>> selfPairs;  // shape indices, links neither adjacent nor allowed
  std::vector<int> objectShapes;               // shapes that must not touch the object
  std::vector<Eigen::Vector2d> footprintBoundary;  // base-frame samples of the footprint's outline
  std::vector<Eigen::Vector2d> footprintAxis;      // samples of its medial axis (long centre line)
  double footprintHalfWidth = 0.0;
  // How far below the 2-D field's value at the base centre baseClearance can be at most (its
  // samples lie within this much, less the field's √2 slope, of the centre; see baseClearance).
  double clearanceReach = 0.0;
  // A link on the base frame and the inverse of its offset: recovers the base pose (x, y, yaw)
  // from link poses; −1 when no shape is underFootprint.
  int footprintLink = -1;
  Pose footprintLinkToBase = Pose::Identity();
  Eigen::Vector2d footprintHalfExtents = Eigen::Vector2d::Zero();  // of the rectangle tested
};

/// The FCL geometry of a model shape (a primitive, a mesh's convex hull or its triangles' BVH)
/// and a sphere containing it (centre in the shape frame).
struct FclShape {
  std::shared_ptr<fcl::CollisionGeometry<double>> geometry;
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  double radius = 0.0;
};
FclShape makeFclShape(const model::CollisionShape& shape);

/// An axis-aligned box containing the shape when the shape frame sits at `pose`.
Eigen::AlignedBox3d shapeBounds(const model::CollisionShape& shape, const Pose& pose);

/// Exact FCL test of one geometry at `pose` against another at `otherPose`.
bool fclIntersect(const fcl::CollisionGeometry<double>& a, const Pose& pose, const fcl::CollisionGeometry<double>& b,
                  const Pose& otherPose);

}  // namespace m3plan::collision
