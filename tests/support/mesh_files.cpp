#include "mesh_files.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <numbers>
#include <sstream>

namespace m3plan::test {
namespace {

int addVertex(model::CollisionMesh& mesh, const Eigen::Vector3d& v) {
  mesh.vertices.push_back(v);
  return static_cast<int>(mesh.vertices.size()) - 1;
}

Eigen::Vector3d normalOf(const model::CollisionMesh& mesh, const std::array<int, 3>& t) {
  const auto& a = mesh.vertices[static_cast<std::size_t>(t[0])];
  const Eigen::Vector3d n = (mesh.vertices[static_cast<std::size_t>(t[1])] - a).cross(mesh.vertices[static_cast<std::size_t>(t[2])] - a);
  return n.norm() > 0.0 ? n.normalized() : Eigen::Vector3d::UnitZ();
}

void appendFloat(std::string& out, double value) {
  const float f = static_cast<float>(value);
  char bytes[4];
  std::memcpy(bytes, &f, 4);
  out.append(bytes, 4);
}

std::string binaryStl(const model::CollisionMesh& mesh, const std::string& name) {
  std::string out(80, ' ');
  out.replace(0, std::min<std::size_t>(name.size(), 80), name.substr(0, 80));
  const auto count = static_cast<std::uint32_t>(mesh.triangles.size());
  char bytes[4];
  std::memcpy(bytes, &count, 4);
  out.append(bytes, 4);
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d n = normalOf(mesh, t);
    for (int k = 0; k < 3; ++k) appendFloat(out, n[k]);
    for (const int v : t) {
      for (int k = 0; k < 3; ++k) appendFloat(out, mesh.vertices[static_cast<std::size_t>(v)][k]);
    }
    out.append(2, '\0');
  }
  return out;
}

std::string asciiStl(const model::CollisionMesh& mesh, const std::string& name) {
  std::ostringstream out;
  out.precision(9);
  out << "solid " << name << '\n';
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d n = normalOf(mesh, t);
    out << "  facet normal " << n.x() << ' ' << n.y() << ' ' << n.z() << "\n    outer loop\n";
    for (const int v : t) {
      const auto& p = mesh.vertices[static_cast<std::size_t>(v)];
      out << "      vertex " << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
    }
    out << "    endloop\n  endfacet\n";
  }
  out << "endsolid " << name << '\n';
  return out.str();
}

std::string obj(const model::CollisionMesh& mesh, const std::string& name) {
  std::ostringstream out;
  out.precision(9);
  out << "# " << name << "\no " << name << '\n';
  for (const auto& p : mesh.vertices) out << "v " << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
  for (const auto& t : mesh.triangles) out << "f " << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << '\n';
  return out.str();
}

std::string collada(const model::CollisionMesh& mesh, const std::string& name, const Eigen::Vector3d& offset) {
  std::ostringstream out;
  out.precision(9);
  out << R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="meter" meter="1"/><up_axis>Z_UP</up_axis></asset>
  <library_geometries>
    <geometry id="shape" name=")" << name << R"(">
      <mesh>
        <source id="shape-positions">
          <float_array id="shape-positions-array" count=")" << 3 * mesh.vertices.size() << "\">";
  for (const auto& p : mesh.vertices) {
    const Eigen::Vector3d local = p - offset;
    out << local.x() << ' ' << local.y() << ' ' << local.z() << ' ';
  }
  out << R"(</float_array>
          <technique_common>
            <accessor source="#shape-positions-array" count=")" << mesh.vertices.size() << R"(" stride="3">
              <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
            </accessor>
          </technique_common>
        </source>
        <vertices id="shape-vertices"><input semantic="POSITION" source="#shape-positions"/></vertices>
        <triangles count=")" << mesh.triangles.size() << R"(">
          <input semantic="VERTEX" source="#shape-vertices" offset="0"/>
          <p>)";
  for (const auto& t : mesh.triangles) out << t[0] << ' ' << t[1] << ' ' << t[2] << ' ';
  out << R"(</p>
        </triangles>
      </mesh>
    </geometry>
  </library_geometries>
  <library_visual_scenes>
    <visual_scene id="scene">
      <node id="part" name="part">
        <translate>)" << offset.x() << ' ' << offset.y() << ' ' << offset.z() << R"(</translate>
        <instance_geometry url="#shape"/>
      </node>
    </visual_scene>
  </library_visual_scenes>
  <scene><instance_visual_scene url="#scene"/></scene>
</COLLADA>
)";
  return out.str();
}

}  // namespace

const char* extensionOf(MeshFormat format) {
  switch (format) {
    case MeshFormat::BinaryStl:
    case MeshFormat::AsciiStl: return "stl";
    case MeshFormat::Obj: return "obj";
    case MeshFormat::Collada: return "dae";
  }
  return "";
}

double circumscribedRadius(double radius, int segments) { return radius / std::cos(std::numbers::pi / segments); }

double sphereMeshBound(double radius, int segments) {
  // Every vertex of sphereMesh lies at the doubly circumscribed radius.
  const double c = std::cos(std::numbers::pi / segments);
  return radius / (c * c);
}

model::CollisionMesh boxMesh(const Eigen::Vector3d& size) {
  model::CollisionMesh mesh;
  const Eigen::Vector3d h = 0.5 * size;
  for (int i = 0; i < 8; ++i) addVertex(mesh, Eigen::Vector3d(i & 1 ? h.x() : -h.x(), i & 2 ? h.y() : -h.y(), i & 4 ? h.z() : -h.z()));
  // Two triangles per face, outward normals.
  mesh.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                    {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  mesh.fileTriangles = mesh.triangles.size();
  return mesh;
}

model::CollisionMesh cylinderMesh(double radius, double length, int segments) {
  model::CollisionMesh mesh;
  const double r = circumscribedRadius(radius, segments), h = 0.5 * length;
  const int bottomCentre = addVertex(mesh, Eigen::Vector3d(0, 0, -h));
  const int topCentre = addVertex(mesh, Eigen::Vector3d(0, 0, h));
  for (int k = 0; k < segments; ++k) {
    const double a = 2.0 * std::numbers::pi * k / segments;
    addVertex(mesh, Eigen::Vector3d(r * std::cos(a), r * std::sin(a), -h));
    addVertex(mesh, Eigen::Vector3d(r * std::cos(a), r * std::sin(a), h));
  }
  for (int k = 0; k < segments; ++k) {
    const int b0 = 2 + 2 * k, t0 = b0 + 1, b1 = 2 + 2 * ((k + 1) % segments), t1 = b1 + 1;
    mesh.triangles.push_back({b0, b1, t1});
    mesh.triangles.push_back({b0, t1, t0});
    mesh.triangles.push_back({bottomCentre, b1, b0});
    mesh.triangles.push_back({topCentre, t0, t1});
  }
  mesh.fileTriangles = mesh.triangles.size();
  return mesh;
}

model::CollisionMesh sphereMesh(double radius, int segments) {
  model::CollisionMesh mesh;
  const double r = sphereMeshBound(radius, segments);
  const int bands = std::max(2, segments / 2);
  const int south = addVertex(mesh, Eigen::Vector3d(0, 0, -r));
  const int north = addVertex(mesh, Eigen::Vector3d(0, 0, r));
  for (int b = 1; b < bands; ++b) {
    const double polar = std::numbers::pi * b / bands;
    for (int k = 0; k < segments; ++k) {
      const double a = 2.0 * std::numbers::pi * k / segments;
      addVertex(mesh, r * Eigen::Vector3d(std::sin(polar) * std::cos(a), std::sin(polar) * std::sin(a), -std::cos(polar)));
    }
  }
  const auto at = [&](int band, int k) { return 2 + (band - 1) * segments + (k % segments); };
  for (int k = 0; k < segments; ++k) {
    mesh.triangles.push_back({south, at(1, k + 1), at(1, k)});
    mesh.triangles.push_back({north, at(bands - 1, k), at(bands - 1, k + 1)});
    for (int b = 1; b + 1 < bands; ++b) {
      mesh.triangles.push_back({at(b, k), at(b, k + 1), at(b + 1, k + 1)});
      mesh.triangles.push_back({at(b, k), at(b + 1, k + 1), at(b + 1, k)});
    }
  }
  mesh.fileTriangles = mesh.triangles.size();
  return mesh;
}

std::string meshFileContent(const model::CollisionMesh& mesh, MeshFormat format, const std::string& name,
                            const Eigen::Vector3d& nodeOffset) {
  switch (format) {
    case MeshFormat::BinaryStl: return binaryStl(mesh, name);
    case MeshFormat::AsciiStl: return asciiStl(mesh, name);
    case MeshFormat::Obj: return obj(mesh, name);
    case MeshFormat::Collada: return collada(mesh, name, nodeOffset);
  }
  return {};
}

}  // namespace m3plan::test
