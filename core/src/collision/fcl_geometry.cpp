#include "fcl_geometry.hpp"

#include <algorithm>
#include <cmath>

namespace m3plan::collision {

namespace {

std::shared_ptr<fcl::CollisionGeometry<double>> meshGeometry(const model::CollisionMesh& mesh) {
  if (mesh.collision == model::MeshCollision::ConvexHull) {
    auto vertices = std::make_shared<std::vector<fcl::Vector3<double>>>(mesh.vertices.begin(), mesh.vertices.end());
    auto faces = std::make_shared<std::vector<int>>();
    faces->reserve(4 * mesh.triangles.size());
    for (const auto& t : mesh.triangles) faces->insert(faces->end(), {3, t[0], t[1], t[2]});
    return std::make_shared<fcl::Convex<double>>(vertices, static_cast<int>(mesh.triangles.size()), faces);
  }
  auto bvh = std::make_shared<fcl::BVHModel<fcl::OBBRSS<double>>>();
  std::vector<fcl::Triangle> triangles;
  triangles.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) {
    triangles.emplace_back(static_cast<std::size_t>(t[0]), static_cast<std::size_t>(t[1]), static_cast<std::size_t>(t[2]));
  }
  const std::vector<fcl::Vector3<double>> vertices(mesh.vertices.begin(), mesh.vertices.end());
  bvh->beginModel(static_cast<int>(triangles.size()), static_cast<int>(vertices.size()));
  bvh->addSubModel(vertices, triangles);
  bvh->endModel();
  return bvh;
}

/// Axis-aligned half extents of a primitive whose orientation in some frame is `rotation`.
Eigen::Vector3d primitiveHalfExtents(const model::CollisionShape& shape, const Eigen::Matrix3d& rotation) {
  using Type = model::CollisionShape::Type;
  if (shape.type == Type::Sphere) return Eigen::Vector3d::Constant(shape.size.x());
  if (shape.type == Type::Box) return rotation.cwiseAbs() * (0.5 * shape.size);
  const Eigen::Vector3d axis = rotation.col(2);  // cylinder: radius, length along its z
  const double r = shape.size.x(), half = 0.5 * shape.size.y();
  return (axis.cwiseAbs() * half).array() + r * (1.0 - axis.array().square()).max(0.0).sqrt();
}

}  // namespace

FclShape makeFclShape(const model::CollisionShape& shape) {
  FclShape out;
  switch (shape.type) {
    case model::CollisionShape::Type::Box:
      out.radius = 0.5 * shape.size.norm();
      out.geometry = std::make_shared<fcl::Box<double>>(shape.size.x(), shape.size.y(), shape.size.z());
      break;
    case model::CollisionShape::Type::Cylinder:
      out.radius = std::hypot(shape.size.x(), 0.5 * shape.size.y());
      out.geometry = std::make_shared<fcl::Cylinder<double>>(shape.size.x(), shape.size.y());
      break;
    case model::CollisionShape::Type::Sphere:
      out.radius = shape.size.x();
      out.geometry = std::make_shared<fcl::Sphere<double>>(shape.size.x());
      break;
    case model::CollisionShape::Type::Mesh: {
      // Centred on the mesh's bounding box: a mesh's frame is often far from its geometry.
      out.center = shapeBounds(shape, Pose::Identity()).center();
      for (const auto& v : shape.mesh->vertices) out.radius = std::max(out.radius, (v - out.center).norm());
      out.geometry = meshGeometry(*shape.mesh);
      break;
    }
  }
  return out;
}

void boundingCapsule(const model::CollisionShape& shape, const Eigen::Vector3d& sphereCentre, double sphereRadius,
                     ShapeGeometry& s) {
  using Type = model::CollisionShape::Type;
  Eigen::Vector3d half = Eigen::Vector3d::Zero();  // half the segment, in the shape frame
  double radius = sphereRadius;
  if (shape.type == Type::Cylinder) {
    half = Eigen::Vector3d(0.0, 0.0, 0.5 * shape.size.y());
    radius = shape.size.x();
  } else if (shape.type == Type::Box) {
    // Along the longest side, the whole length; the radius reaches the cross-section's corners.
    int longest = 0;
    shape.size.maxCoeff(&longest);
    half[longest] = 0.5 * shape.size[longest];
    Eigen::Vector3d across = 0.5 * shape.size;
    across[longest] = 0.0;
    radius = across.norm();
  }
  if (shape.type == Type::Cylinder || shape.type == Type::Box) {
    s.capsuleFrom = shape.origin * (-half);
    s.capsuleTo = shape.origin * half;
  } else {
    s.capsuleFrom = s.capsuleTo = sphereCentre;  // sphere, mesh: the bounding sphere
  }
  s.capsuleRadius = radius;
}

double segmentDistanceSquared(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Eigen::Vector3d& q0,
                              const Eigen::Vector3d& q1) {
  // Closest points p0 + s·u, q0 + t·v: minimise over s for the best t, clamping to [0, 1] and
  // re-solving for the other parameter when a clamp binds.
  constexpr double kDegenerate = 1e-18;
  const Eigen::Vector3d u = p1 - p0, v = q1 - q0, w = p0 - q0;
  const double a = u.squaredNorm(), e = v.squaredNorm(), f = v.dot(w);
  double s = 0.0, t = 0.0;
  if (a <= kDegenerate && e <= kDegenerate) return w.squaredNorm();
  if (a <= kDegenerate) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = u.dot(w);
    if (e <= kDegenerate) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = u.dot(v), denominator = a * e - b * b;
      s = denominator > kDegenerate ? std::clamp((b * f - c * e) / denominator, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0.0) {
        t = 0.0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1.0) {
        t = 1.0;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  return (w + s * u - t * v).squaredNorm();
}

Eigen::AlignedBox3d shapeBounds(const model::CollisionShape& shape, const Pose& pose) {
  if (shape.type == model::CollisionShape::Type::Mesh) {
    Eigen::AlignedBox3d box;
    for (const auto& v : shape.mesh->vertices) box.extend(pose * v);
    return box;
  }
  const Eigen::Vector3d half = primitiveHalfExtents(shape, pose.linear());
  return {pose.translation() - half, pose.translation() + half};
}

Eigen::Vector3d coverBox(const Eigen::Vector3d& extents, double cell, std::vector<Eigen::Vector3d>& centres, double& radius) {
  // Coarser cells for a box too large for the sphere budget (a 100 m object at 0.3 m would need
  // 37 million spheres; a fuzzed 1e19 m one overflowed the cell count).
  const auto cellsAt = [&](double c) { return (extents / c).array().ceil().max(1.0).eval(); };
  while (cellsAt(cell).prod() > static_cast<double>(kMaxCoverSpheres)) cell *= 2.0;
  const Eigen::Vector3i cells = cellsAt(cell).cast<int>();
  const Eigen::Vector3d size = extents.cwiseQuotient(cells.cast<double>());
  radius = 0.5 * size.norm();
  centres.clear();
  for (int i = 0; i < cells.x(); ++i) {
    for (int j = 0; j < cells.y(); ++j) {
      for (int k = 0; k < cells.z(); ++k) {
        centres.push_back(-0.5 * extents + size.cwiseProduct(Eigen::Vector3d(i + 0.5, j + 0.5, k + 0.5)));
      }
    }
  }
  return size;
}

bool fclIntersect(const fcl::CollisionGeometry<double>& a, const Pose& pose, const fcl::CollisionGeometry<double>& b,
                  const Pose& otherPose) {
  const fcl::CollisionRequest<double> request(1, false);
  fcl::CollisionResult<double> result;
  fcl::Transform3<double> ta = fcl::Transform3<double>::Identity(), tb = fcl::Transform3<double>::Identity();
  ta.linear() = pose.linear();
  ta.translation() = pose.translation();
  tb.linear() = otherPose.linear();
  tb.translation() = otherPose.translation();
  return fcl::collide(&a, ta, &b, tb, request, result) > 0;
}

}  // namespace m3plan::collision
