#pragma once
// Mesh files (STL, DAE and whatever else assimp reads; OBJ through tinyobjloader) to triangles, and triangles to the
// convex hull the collision checker uses. Internal to core: the model builder calls these once per
// distinct mesh, so no planning query ever touches assimp or qhull.

#include <string>

#include "m3plan/model/collision_mesh.hpp"

namespace m3plan::model {

/// \brief The triangles of a mesh file's content, every node's transform applied except the
/// root's (as MoveIt's geometric_shapes reads meshes: a COLLADA file's up axis and unit, which
/// assimp puts into the root node, are ignored), then scaled per axis. The format is taken from
/// the reference's extension. Throws ModelError (without the reference: the caller adds it).
CollisionMesh importMesh(const std::string& content, const std::string& reference, const Eigen::Vector3d& scale);

/// \brief The convex hull of `mesh`'s vertices as triangulated facets (qhull). Nearly flat meshes
/// are joggled (qhull's QJ) so that they still get a hull. Throws ModelError when the vertices
/// span no volume and no plane (fewer than 4 distinct points).
CollisionMesh convexHullOf(const CollisionMesh& mesh);

}  // namespace m3plan::model
