#include "mesh_import.hpp"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <tiny_obj_loader.h>
#include <tinyxml2.h>

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <string_view>

#include "m3plan/model/model_error.hpp"

namespace m3plan::model {
namespace {

std::string extensionOf(const std::string& reference) {
  const auto dot = reference.find_last_of('.');
  if (dot == std::string::npos || reference.find('/', dot) != std::string::npos) return {};
  std::string ext = reference.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

void collect(const aiScene& scene, const aiNode& node, const aiMatrix4x4& transform, const Eigen::Vector3d& scale,
             CollisionMesh& out) {
  for (unsigned m = 0; m < node.mNumMeshes; ++m) {
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[m]];
    if (!(mesh.mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) continue;  // points and lines have no volume
    const int first = static_cast<int>(out.vertices.size());
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D p = transform * mesh.mVertices[v];
      out.vertices.emplace_back(scale.x() * static_cast<double>(p.x), scale.y() * static_cast<double>(p.y),
                                scale.z() * static_cast<double>(p.z));
    }
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) continue;
      out.triangles.push_back({first + static_cast<int>(face.mIndices[0]), first + static_cast<int>(face.mIndices[1]),
                               first + static_cast<int>(face.mIndices[2])});
    }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c) {
    const aiNode& child = *node.mChildren[c];
    collect(scene, child, transform * child.mTransformation, scale, out);
  }
}

/// The mesh, once it is known to have triangles and finite vertices.
CollisionMesh checked(CollisionMesh mesh) {
  if (mesh.triangles.empty()) throw ModelError("the mesh has no triangles");
  for (const auto& v : mesh.vertices) {
    if (!v.allFinite()) throw ModelError("the mesh has a vertex that is not finite");
  }
  mesh.fileTriangles = mesh.triangles.size();
  return mesh;
}

/// COLLADA's numbers, checked before assimp reads them, which trusts them (found by
/// tests/fuzz/robot_description_fuzzer): assimp 5.2 does not advance past a character it does not
/// expect in an index list (<p>) and grows its arrays until memory runs out (a 4 kB file with one
/// '/' took 12.6 GB and 115 s), and dereferences null when an array holds fewer values than its
/// `count`, has none, or an accessor reads past its array. So: number lists hold numbers only,
/// every count, stride, offset and set is a decimal integer, arrays and accessors have a count, an
/// array holds exactly `count` values, and an accessor's count × stride + offset fits in the array
/// it names.
void checkColladaStructure(const std::string& content) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(content.data(), content.size()) != tinyxml2::XML_SUCCESS) {
    throw ModelError(std::string("cannot read the mesh as dae: not valid XML: ") + doc.ErrorStr());
  }
  const auto fail = [](const std::string& what) { throw ModelError("cannot read the mesh as dae: " + what); };
  const auto isIndexList = [](std::string_view name) { return name == "p" || name == "vcount" || name == "v" || name == "int_array"; };
  const auto integer = [&](const tinyxml2::XMLElement& e, const char* attribute) -> std::optional<unsigned long> {
    const char* text = e.Attribute(attribute);
    if (!text) return std::nullopt;
    const std::string_view v(text);
    if (v.empty() || v.size() > 9 || !std::all_of(v.begin(), v.end(), [](char c) { return c >= '0' && c <= '9'; })) {
      std::string what = "<";
      what.append(e.Name()).append("> ").append(attribute).append("=\"").append(v).append("\" is not a count");
      fail(what);
    }
    return std::stoul(std::string(v));
  };
  std::map<std::string, unsigned long> arraySizes;  // id → values
  std::vector<const tinyxml2::XMLElement*> accessors;
  std::vector<const tinyxml2::XMLElement*> pending{doc.RootElement()};
  while (!pending.empty()) {
    const auto* e = pending.back();
    pending.pop_back();
    if (!e) continue;
    const std::string_view name = e->Name();
    for (const char* attribute : {"count", "stride", "offset", "set"}) integer(*e, attribute);
    const bool index = isIndexList(name);
    if (index || name == "float_array") {
      unsigned long values = 0;
      bool inValue = false;
      for (const char c : std::string_view(e->GetText() ? e->GetText() : "")) {
        const bool space = std::isspace(static_cast<unsigned char>(c));
        const bool ok = space || std::isdigit(static_cast<unsigned char>(c)) || c == '-' ||
                        (!index && (c == '.' || c == '+' || c == 'e' || c == 'E'));
        if (!ok) {
          std::string what = "<";
          what.append(name).append("> holds '").push_back(c);
          what.append("', not a ").append(index ? "list of indices" : "list of numbers");
          fail(what);
        }
        if (!space && !inValue) ++values;
        inValue = !space;
      }
      if (name == "float_array" || name == "int_array") {
        const auto count = integer(*e, "count");
        if (!count) fail("<" + std::string(name) + "> has no count");
        if (*count != values) {
          fail("<" + std::string(name) + "> declares " + std::to_string(*count) + " values and holds " + std::to_string(values));
        }
        if (const char* id = e->Attribute("id")) arraySizes[id] = values;
      }
    }
    if (name == "accessor") accessors.push_back(e);
    for (const auto* child = e->FirstChildElement(); child; child = child->NextSiblingElement()) pending.push_back(child);
  }
  for (const auto* a : accessors) {
    if (!a->Attribute("count")) fail("an <accessor> has no count");
    const char* source = a->Attribute("source");
    if (!source || source[0] != '#') continue;
    const auto array = arraySizes.find(source + 1);
    if (array == arraySizes.end()) fail(std::string("an accessor reads '") + source + "', which is not an array of the file");
    const unsigned long count = integer(*a, "count").value_or(0), stride = integer(*a, "stride").value_or(1),
                        offset = integer(*a, "offset").value_or(0);
    if (count * std::max(stride, 1ul) + offset > array->second) {
      fail(std::string("an accessor reads ") + std::to_string(count) + " x " + std::to_string(stride) + " values from '" +
           source + "', which holds " + std::to_string(array->second));
    }
  }
}

/// OBJ through tinyobjloader: assimp's OBJ importer allocates and clears a 16 MiB stream buffer
/// per file (about 45 ms each, whatever the file's size).
CollisionMesh importObj(const std::string& content, const std::string& reference, const Eigen::Vector3d& scale) {
  tinyobj::ObjReader reader;
  tinyobj::ObjReaderConfig config;
  config.triangulate = true;
  if (!reader.ParseFromString(content, "", config)) throw ModelError("cannot read the mesh as obj: " + reader.Error());
  CollisionMesh mesh;
  mesh.uri = reference;
  mesh.collision = MeshCollision::TriangleMesh;
  const auto& v = reader.GetAttrib().vertices;
  for (std::size_t i = 0; i + 2 < v.size(); i += 3) mesh.vertices.emplace_back(scale.cwiseProduct(Eigen::Vector3d(v[i], v[i + 1], v[i + 2])));
  const int count = static_cast<int>(mesh.vertices.size());
  for (const auto& shape : reader.GetShapes()) {
    std::size_t offset = 0;
    for (const auto corners : shape.mesh.num_face_vertices) {
      if (corners == 3) {
        std::array<int, 3> t{};
        for (std::size_t k = 0; k < 3; ++k) t[k] = shape.mesh.indices[offset + k].vertex_index;
        if (std::any_of(t.begin(), t.end(), [&](int i) { return i < 0 || i >= count; })) {
          throw ModelError("the mesh has a face with a vertex index out of range");
        }
        mesh.triangles.push_back(t);
      }
      offset += corners;
    }
  }
  return mesh;
}

}  // namespace

CollisionMesh importMesh(const std::string& content, const std::string& reference, const Eigen::Vector3d& scale) {
  const std::string ext = extensionOf(reference);
  if (ext.empty()) throw ModelError("the mesh reference has no file extension to tell its format (.stl, .dae, .obj)");
  if (ext == "obj") return checked(importObj(content, reference, scale));
  if (ext == "dae") checkColladaStructure(content);
  Assimp::Importer importer;
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const aiScene* scene = importer.ReadFileFromMemory(
      content.data(), content.size(),
      aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_SortByPType, ext.c_str());
  if (!scene || !scene->mRootNode) {
    throw ModelError(std::string("cannot read the mesh as ") + ext + ": " + importer.GetErrorString());
  }
  CollisionMesh mesh;
  mesh.uri = reference;
  mesh.collision = MeshCollision::TriangleMesh;
  collect(*scene, *scene->mRootNode, aiMatrix4x4(), scale, mesh);
  return checked(std::move(mesh));
}

CollisionMesh convexHullOf(const CollisionMesh& mesh) {
  std::vector<coordT> points;
  points.reserve(3 * mesh.vertices.size());
  for (const auto& v : mesh.vertices) points.insert(points.end(), {v.x(), v.y(), v.z()});
  const int count = static_cast<int>(mesh.vertices.size());

  CollisionMesh hull;
  hull.uri = mesh.uri;
  hull.collision = MeshCollision::ConvexHull;
  hull.fileTriangles = mesh.fileTriangles;
  std::string lastError;
  // Qt: triangulated facets. QJ (second try): joggle the input so a flat mesh gets a thin hull.
  for (const char* options : {"qhull Qt", "qhull QJ"}) {
    char* errorText = nullptr;
    std::size_t errorSize = 0;
    FILE* errors = open_memstream(&errorText, &errorSize);
    qhT context;
    qhT* qh = &context;
    qh_zero(qh, errors);
    const int exitCode = qh_new_qhull(qh, 3, count, points.data(), False, const_cast<char*>(options), nullptr, errors);
    if (exitCode == 0) {
      std::map<int, int> index;  // input point → hull vertex
      facetT* facet;
      FORALLfacets {
        std::array<int, 3> triangle{};
        int k = 0;
        vertexT *vertex, **vertexp;
        FOREACHvertex_(facet->vertices) {
          if (k == 3) break;
          const int id = qh_pointid(qh, vertex->point);
          const auto [it, inserted] = index.emplace(id, static_cast<int>(hull.vertices.size()));
          if (inserted) hull.vertices.push_back(mesh.vertices[static_cast<std::size_t>(id)]);
          triangle[static_cast<std::size_t>(k++)] = it->second;
        }
        if (k != 3) continue;
        if (!facet->toporient) std::swap(triangle[1], triangle[2]);
        hull.triangles.push_back(triangle);
      }
    }
    qh_freeqhull(qh, !qh_ALL);
    int longMemory = 0, totalMemory = 0;
    qh_memfreeshort(qh, &longMemory, &totalMemory);
    std::fclose(errors);
    lastError.assign(errorText ? errorText : "", errorSize);
    std::free(errorText);
    if (exitCode == 0 && !hull.triangles.empty()) return hull;
    hull.vertices.clear();
    hull.triangles.clear();
  }
  const auto newline = lastError.find('\n');
  throw ModelError("no convex hull of its " + std::to_string(count) + " vertices (qhull: " +
                   lastError.substr(0, newline) + "); use the triangle mesh for this link (triangle_mesh_links)");
}

}  // namespace m3plan::model
