#pragma once
// Mesh files for tests and shipped data: primitives tessellated so that the mesh contains the
// primitive (cylinders and spheres circumscribed), written as binary or ASCII STL, OBJ or COLLADA.
// What a real robot's meshes look like to the loader, made from shapes whose exact collision
// answers are known.

#include <string>

#include "m3plan/model/collision_mesh.hpp"

namespace m3plan::test {

/// \brief The file formats the mesh loader must read.
enum class MeshFormat { BinaryStl, AsciiStl, Obj, Collada };

/// \brief File extension of a format ("stl", "obj", "dae").
const char* extensionOf(MeshFormat format);

/// \brief A box of full extents `size` centred at the origin (8 vertices, 12 triangles).
model::CollisionMesh boxMesh(const Eigen::Vector3d& size);
/// \brief A cylinder along z centred at the origin: a prism on the `segments`-gon circumscribing
/// the circle of `radius`, so the mesh contains the cylinder and lies within circumscribedRadius.
model::CollisionMesh cylinderMesh(double radius, double length, int segments);
/// \brief A sphere: a latitude–longitude polyhedron (`segments` meridians, segments / 2 bands)
/// with its vertices at sphereMeshBound(radius, segments), so that it holds the sphere of `radius`
/// (up to the bend of its split quads, well under a millimetre at 32 segments).
model::CollisionMesh sphereMesh(double radius, int segments);

/// \brief Radius of the `segments`-gon circumscribing a circle of `radius`.
double circumscribedRadius(double radius, int segments);
/// \brief Radius of a sphere containing sphereMesh(radius, segments).
double sphereMeshBound(double radius, int segments);

/// \brief The content of a mesh file holding `mesh`. COLLADA: Z-up, metres, the geometry under a
/// node translated by `nodeOffset` (its vertices written minus that offset, so the file means the
/// same mesh only when node transforms are applied).
std::string meshFileContent(const model::CollisionMesh& mesh, MeshFormat format, const std::string& name,
                            const Eigen::Vector3d& nodeOffset = Eigen::Vector3d::Zero());

}  // namespace m3plan::test
