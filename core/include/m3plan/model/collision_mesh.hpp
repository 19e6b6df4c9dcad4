#pragma once
/// \file
/// \brief A link's mesh collision geometry, as loaded and prepared once with the robot model.

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace m3plan::model {

/// \brief How a mesh takes part in collision checks (chosen per link in the description).
enum class MeshCollision {
  ConvexHull,    ///< the convex hull of the mesh's vertices (default; what MoveIt and Tesseract do)
  TriangleMesh,  ///< every triangle (a bounding-volume hierarchy): exact for concave parts, slower
};

/// \brief A triangle mesh in its shape frame (URDF `scale` applied). For ConvexHull it holds the
/// hull (triangulated facets), for TriangleMesh the file's triangles.
struct CollisionMesh {
  /// \brief URI as written in the URDF (for messages and reports).
  std::string uri;
  /// \brief Which representation this is.
  MeshCollision collision = MeshCollision::ConvexHull;
  /// \brief Vertices [m] in the shape frame.
  std::vector<Eigen::Vector3d> vertices;
  /// \brief Triangles as vertex indices.
  std::vector<std::array<int, 3>> triangles;
  /// \brief Triangles of the mesh file (before a hull replaced them).
  std::size_t fileTriangles = 0;
};

}  // namespace m3plan::model
