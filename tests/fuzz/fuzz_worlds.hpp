#pragma once
/// \file
/// \brief Small worlds the fuzz targets and the seed generator build: obstacle primitives by their
/// footprint and an environment's bytes as an OctoMap file.

#include <octomap/OcTree.h>

#include <sstream>
#include <string>

#include "m3plan/world/environment.hpp"
#include "m3plan/world/obstacle_primitive.hpp"

namespace m3plan::fuzz {

inline world::ObstaclePrimitive box(double x, double y, double sx, double sy, double height, double zMin = 0.0) {
  world::ObstaclePrimitive b;
  b.center = {x, y};
  b.size = {sx, sy};
  b.height = height;
  b.zMin = zMin;
  return b;
}

inline world::ObstaclePrimitive cylinder(double x, double y, double radius, double height) {
  world::ObstaclePrimitive c;
  c.type = world::ObstaclePrimitive::Type::Cylinder;
  c.center = {x, y};
  c.radius = radius;
  c.height = height;
  return c;
}

/// \brief The `.bt` file of an environment.
inline std::string binaryOctree(const world::Environment& environment) {
  std::ostringstream out;
  environment.octree()->writeBinaryConst(out);
  return out.str();
}

/// \brief The `.ot` file of an environment.
inline std::string fullOctree(const world::Environment& environment) {
  std::ostringstream out;
  environment.octree()->write(out);
  return out.str();
}

}  // namespace m3plan::fuzz
