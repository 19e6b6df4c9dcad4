#include "fcl_geometry.hpp"

#include <cmath>

namespace m3plan::collision {

std::shared_ptr<fcl::CollisionGeometry<double>> makeFclShape(const model::CollisionShape& shape, double& radius) {
  switch (shape.type) {
    case model::CollisionShape::Type::Box:
      radius = 0.5 * shape.size.norm();
      return std::make_shared<fcl::Box<double>>(shape.size.x(), shape.size.y(), shape.size.z());
    case model::CollisionShape::Type::Cylinder:
      radius = std::hypot(shape.size.x(), 0.5 * shape.size.y());
      return std::make_shared<fcl::Cylinder<double>>(shape.size.x(), shape.size.y());
    case model::CollisionShape::Type::Sphere:
      radius = shape.size.x();
      return std::make_shared<fcl::Sphere<double>>(shape.size.x());
  }
  radius = 0.0;
  return nullptr;
}

void coverBox(const Eigen::Vector3d& extents, double cell, std::vector<Eigen::Vector3d>& centres, double& radius) {
  const Eigen::Vector3i cells = (extents / cell).array().ceil().max(1.0).cast<int>();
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
