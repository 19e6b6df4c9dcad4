#pragma once
// A mesh robot made from a primitive one: every collision primitive of a URDF becomes a mesh file
// of a ROS package (formats in turn, so one robot exercises every loader), and the primitive
// robot inflated to contain those meshes. Used by the tests (same robot as primitives and as
// meshes) and to generate the shipped mesh robot (m3plan-make-mesh-robot).

#include <filesystem>
#include <map>
#include <string>

namespace m3plan::test {

/// \brief How the meshes are made.
struct MeshRobotOptions {
  /// \brief ROS package name: the URDF names its meshes `package://<name>/meshes/<file>`.
  std::string packageName;
  /// \brief Segments of a cylinder's or sphere's polygon. Default 32 (0.5 % radius error).
  int segments = 32;
};

/// \brief The files of a mesh robot: path inside the package → content.
using PackageFiles = std::map<std::string, std::string>;

/// \brief From a primitive URDF's text: a package holding `package.xml`, `urdf/<robot>.urdf`
/// (the URDF with every collision primitive replaced by a mesh) and `meshes/<link>_<k>.<ext>`.
/// Throws std::runtime_error for malformed XML.
PackageFiles makeMeshRobot(const std::string& primitiveUrdf, const MeshRobotOptions& options);

/// \brief The primitive URDF with every cylinder's and sphere's radius grown to the bound of its
/// mesh: the robot that contains makeMeshRobot's meshes (boxes are exact).
std::string inflatePrimitives(const std::string& primitiveUrdf, int segments);

/// \brief Writes `files` under `directory` (creating folders).
void writePackage(const PackageFiles& files, const std::filesystem::path& directory);

}  // namespace m3plan::test
