// Real robot descriptions: mesh collision geometry in every format the loader reads, package://
// and file:// references, SRDF collision rules, uploaded files, and the shipped mesh robot.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cstdlib>
#include <fstream>

#include "common/temp_dir.hpp"
#include "common/test_robots.hpp"
#include "m3plan/model/model_error.hpp"
#include "m3plan/model/robot_model.hpp"
#include "m3plan/model/robot_resources.hpp"
#include "m3plan/model/srdf.hpp"
#include "mesh_files.hpp"
#include "mesh_robot.hpp"

namespace m3plan::model {
namespace {

using ::testing::HasSubstr;
using test::TempDir;

/// A two-joint robot whose base link's collision is `baseGeometry` (a <mesh …/> element).
std::string meshUrdf(const std::string& baseGeometry, const std::string& armGeometry = R"(<box size="0.1 0.1 0.2"/>)") {
  return R"(<?xml version="1.0"?>
<robot name="meshy">
  <link name="odom"/>
  <joint name="base_planar" type="planar"><parent link="odom"/><child link="base_link"/><axis xyz="0 0 1"/></joint>
  <link name="base_link"><collision><geometry>)" + baseGeometry + R"(</geometry></collision></link>
  <joint name="mount" type="fixed"><parent link="base_link"/><child link="arm_root"/><origin xyz="0 0 0.3"/></joint>
  <link name="arm_root"/>
  <joint name="j1" type="revolute"><parent link="arm_root"/><child link="link1"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
  <link name="link1"><collision><origin xyz="0 0 0.1"/><geometry>)" + armGeometry + R"(</geometry></collision></link>
  <joint name="j2" type="revolute"><parent link="link1"/><child link="link2"/><origin xyz="0 0 0.2"/><axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="1" velocity="1"/></joint>
  <link name="link2"><collision><geometry><sphere radius="0.05"/></geometry></collision></link>
  <joint name="tip_joint" type="fixed"><parent link="link2"/><child link="tip"/><origin xyz="0 0 0.3"/></joint>
  <link name="tip"/>
</robot>)";
}

/// Writes meshy.urdf and meshy.yaml (with `extraYaml`) into `dir`; loads the description.
std::shared_ptr<const RobotModel> loadMeshy(const TempDir& dir, const std::string& urdf, const std::string& extraYaml = "",
                                            RobotFiles* files = nullptr) {
  dir.write("meshy.urdf", urdf);
  dir.write("meshy.yaml", "name: meshy\nurdf: meshy.urdf\nbase:\n  planar_joint: base_planar\n"
                          "  footprint: {length: 0.5, width: 0.4}\narm:\n  root_link: arm_root\n  tip_link: tip\n" +
                              extraYaml);
  return loadRobotModel(dir.path() / "meshy.yaml", files);
}

std::string loadError(const TempDir& dir, const std::string& urdf, const std::string& extraYaml = "") {
  try {
    loadMeshy(dir, urdf, extraYaml);
  } catch (const ModelError& e) {
    return e.what();
  }
  return "<loaded without error>";
}

const CollisionShape& baseShape(const RobotModel& m) {
  return m.links()[static_cast<std::size_t>(m.linkIndex("base_link"))].shapes.at(0);
}

Eigen::AlignedBox3d boundsOf(const CollisionMesh& mesh) {
  Eigen::AlignedBox3d box;
  for (const auto& v : mesh.vertices) box.extend(v);
  return box;
}

class EveryFormat : public ::testing::TestWithParam<test::MeshFormat> {};

TEST_P(EveryFormat, ABoxMeshLoadsAsItsHullWithTheUrdfScale) {
  const TempDir dir("format");
  const auto format = GetParam();
  const std::string file = std::string("meshes/base.") + test::extensionOf(format);
  // COLLADA: the geometry sits under a translated node; only applying it recentres the box.
  dir.write(file, test::meshFileContent(test::boxMesh({0.5, 0.4, 0.3}), format, "base", {0.1, 0.2, -0.05}));
  const auto m = loadMeshy(dir, meshUrdf(R"(<mesh filename=")" + file + R"(" scale="2 1 0.5"/>)"));
  const auto& shape = baseShape(*m);
  ASSERT_EQ(shape.type, CollisionShape::Type::Mesh);
  EXPECT_EQ(shape.mesh->collision, MeshCollision::ConvexHull);
  EXPECT_EQ(shape.mesh->vertices.size(), 8u);
  EXPECT_EQ(shape.mesh->fileTriangles, 12u);
  const auto box = boundsOf(*shape.mesh);
  EXPECT_TRUE(box.min().isApprox(Eigen::Vector3d(-0.5, -0.2, -0.075), 1e-6)) << box.min().transpose();
  EXPECT_TRUE(box.max().isApprox(Eigen::Vector3d(0.5, 0.2, 0.075), 1e-6)) << box.max().transpose();
}

INSTANTIATE_TEST_SUITE_P(Mesh, EveryFormat,
                         ::testing::Values(test::MeshFormat::BinaryStl, test::MeshFormat::AsciiStl, test::MeshFormat::Obj,
                                           test::MeshFormat::Collada));

TEST(MeshGeometry, TriangleMeshLinksKeepEveryTriangle) {
  const TempDir dir("triangles");
  dir.write("base.stl", test::meshFileContent(test::cylinderMesh(0.2, 0.3, 24), test::MeshFormat::BinaryStl, "base"));
  const auto m = loadMeshy(dir, meshUrdf(R"(<mesh filename="base.stl"/>)"), "triangle_mesh_links: [base_link]\n");
  const auto& mesh = *baseShape(*m).mesh;
  EXPECT_EQ(mesh.collision, MeshCollision::TriangleMesh);
  EXPECT_EQ(mesh.triangles.size(), 4u * 24u);
  EXPECT_THAT(loadError(dir, meshUrdf(R"(<mesh filename="base.stl"/>)"), "triangle_mesh_links: [nope]\n"),
              HasSubstr("triangle_mesh_links names link 'nope'"));
}

TEST(MeshGeometry, AFlatMeshStillGetsAHull) {
  const TempDir dir("flat");
  dir.write("plate.obj", test::meshFileContent(test::boxMesh({0.4, 0.3, 0.0}), test::MeshFormat::Obj, "plate"));
  const auto m = loadMeshy(dir, meshUrdf(R"(<mesh filename="plate.obj"/>)"));
  EXPECT_GE(baseShape(*m).mesh->vertices.size(), 4u);
  EXPECT_NEAR(boundsOf(*baseShape(*m).mesh).sizes().x(), 0.4, 1e-6);
}

TEST(MeshGeometry, BadMeshesNameTheLinkAndTheFile) {
  const TempDir dir("bad");
  dir.write("garbage.stl", "this is not an STL file at all");
  dir.write("noext", test::meshFileContent(test::boxMesh({1, 1, 1}), test::MeshFormat::Obj, "x"));
  EXPECT_THAT(loadError(dir, meshUrdf(R"(<mesh filename="garbage.stl"/>)")),
              HasSubstr("link 'base_link' mesh 'garbage.stl': cannot read the mesh as stl"));
  EXPECT_THAT(loadError(dir, meshUrdf(R"(<mesh filename="noext"/>)")), HasSubstr("no file extension"));
  EXPECT_THAT(loadError(dir, meshUrdf(R"(<mesh filename="missing.stl"/>)")),
              HasSubstr("link 'base_link' mesh 'missing.stl': cannot resolve 'missing.stl': no file"));
  dir.write("ok.obj", test::meshFileContent(test::boxMesh({1, 1, 1}), test::MeshFormat::Obj, "x"));
  EXPECT_THAT(loadError(dir, meshUrdf(R"(<mesh filename="ok.obj" scale="1 0 1"/>)")), HasSubstr("scale must be finite and non-zero"));
}

// Found by tests/fuzz/robot_description_fuzzer: one '/' in a COLLADA index list made assimp 5.2
// grow its arrays until memory ran out (12.6 GB, 115 s for a 4 kB file). Refused before assimp.
TEST(MeshGeometry, ACorruptColladaFileIsRefusedBeforeAssimpReadsIt) {
  const TempDir dir("bad-dae");
  std::string dae = test::meshFileContent(test::boxMesh({1, 1, 1}), test::MeshFormat::Collada, "x");
  const auto p = dae.find("<p>");
  ASSERT_NE(p, std::string::npos);
  dae.insert(p + 5, " / ");
  dir.write("corrupt.dae", dae);
  EXPECT_THAT(loadError(dir, meshUrdf(R"(<mesh filename="corrupt.dae"/>)")),
              HasSubstr("mesh 'corrupt.dae': cannot read the mesh as dae: <p> holds '/', not a list of indices"));
  // A count that is not a number, an array holding fewer values than it declares, an accessor
  // reading past its array: assimp dereferenced null on the first (found by the same fuzzer).
  const std::string good = test::meshFileContent(test::boxMesh({1, 1, 1}), test::MeshFormat::Collada, "x");
  const auto count = good.find("count=\"", good.find("<float_array"));
  ASSERT_NE(count, std::string::npos);
  std::string badCount = good;
  badCount.insert(count + 7, "/");
  dir.write("bad-count.dae", badCount);
  EXPECT_THAT(loadError(dir, meshUrdf(R"(<mesh filename="bad-count.dae"/>)")), HasSubstr("count=\"/"));
  std::string shortArray = good;
  const auto close = shortArray.find("</float_array>");
  const auto lastValue = shortArray.rfind(' ', close - 2);
  shortArray.erase(lastValue, close - lastValue);
  dir.write("short.dae", shortArray);
  EXPECT_THAT(loadError(dir, meshUrdf(R"(<mesh filename="short.dae"/>)")), HasSubstr("values and holds"));
  dir.write("truncated.dae", dae.substr(0, dae.size() / 2));
  EXPECT_THAT(loadError(dir, meshUrdf(R"(<mesh filename="truncated.dae"/>)")), HasSubstr("cannot read the mesh as dae: not valid XML"));
}

TEST(MeshReferences, PackageUrisResolveThroughTheDescriptionThenTheSearchPaths) {
  const TempDir dir("packages");
  const auto box = test::meshFileContent(test::boxMesh({0.5, 0.4, 0.3}), test::MeshFormat::BinaryStl, "b");
  dir.write("pkgs/mybot/package.xml", "<package/>");
  dir.write("pkgs/mybot/meshes/base.stl", box);
  dir.write("elsewhere/meshes/base.stl", box);
  const std::string urdf = meshUrdf(R"(<mesh filename="package://mybot/meshes/base.stl"/>)");
  // The description's packages map (relative to the description).
  EXPECT_NO_THROW(loadMeshy(dir, urdf, "packages: {mybot: elsewhere}\n"));
  // M3PLAN_PACKAGE_PATH: a directory holding mybot/package.xml.
  ::setenv("M3PLAN_PACKAGE_PATH", ("/nonexistent:" + (dir.path() / "pkgs").string()).c_str(), 1);
  EXPECT_NO_THROW(loadMeshy(dir, urdf));
  ::unsetenv("M3PLAN_PACKAGE_PATH");
  // ROS_PACKAGE_PATH naming the package directory itself.
  ::setenv("ROS_PACKAGE_PATH", (dir.path() / "pkgs" / "mybot").string().c_str(), 1);
  EXPECT_NO_THROW(loadMeshy(dir, urdf));
  ::unsetenv("ROS_PACKAGE_PATH");
  // Unresolved: the link, the URI and every place searched.
  ::setenv("M3PLAN_PACKAGE_PATH", "/opt/a:/opt/b", 1);
  const std::string error = loadError(dir, urdf, "packages: {other: elsewhere}\n");
  ::unsetenv("M3PLAN_PACKAGE_PATH");
  EXPECT_THAT(error, HasSubstr("link 'base_link' mesh 'package://mybot/meshes/base.stl'"));
  EXPECT_THAT(error, HasSubstr("no package 'mybot'"));
  EXPECT_THAT(error, HasSubstr("other → "));
  EXPECT_THAT(error, HasSubstr("M3PLAN_PACKAGE_PATH (/opt/a:/opt/b)"));
  EXPECT_THAT(error, HasSubstr("ROS_PACKAGE_PATH (unset)"));
  EXPECT_THAT(loadError(dir, meshUrdf(R"(<mesh filename="package://mybot/meshes/none.stl"/>)"), "packages: {mybot: elsewhere}\n"),
              HasSubstr("package 'mybot' is at"));
}

TEST(MeshReferences, FileUrisAreAbsoluteOrRelativeToTheDescription) {
  const TempDir dir("fileuri");
  dir.write("m/base.obj", test::meshFileContent(test::boxMesh({0.5, 0.4, 0.3}), test::MeshFormat::Obj, "b"));
  EXPECT_NO_THROW(loadMeshy(dir, meshUrdf(R"(<mesh filename="file://m/base.obj"/>)")));
  EXPECT_NO_THROW(loadMeshy(dir, meshUrdf(R"(<mesh filename="file://)" + (dir.path() / "m/base.obj").string() + R"("/>)")));
}

TEST(MeshReferences, AModelBuildsFromItsRecordedFilesAloneAsTheServerBuildsIt) {
  const TempDir dir("upload");
  dir.write("pkg/meshes/base.dae", test::meshFileContent(test::boxMesh({0.5, 0.4, 0.3}), test::MeshFormat::Collada, "b"));
  dir.write("pkg/meshy.srdf", R"(<robot name="meshy"><disable_collisions link1="base_link" link2="link2" reason="Never"/></robot>)");
  RobotFiles files;
  const auto local = loadMeshy(dir, meshUrdf(R"(<mesh filename="package://pkg/meshes/base.dae"/>)"),
                               "packages: {pkg: pkg}\nsrdf: package://pkg/meshy.srdf\n", &files);
  ASSERT_EQ(files.files.size(), 2u);
  EXPECT_TRUE(files.files.count("package://pkg/meshes/base.dae"));
  EXPECT_TRUE(files.files.count("package://pkg/meshy.srdf"));
  const auto description = parseRobotDescription(files.descriptionYaml, {}, "upload");
  const auto uploaded = buildRobotModel(description, files.urdfXml, "upload.urdf", UploadedRobotResources(files.files));
  EXPECT_EQ(boundsOf(*baseShape(*uploaded).mesh).sizes(), boundsOf(*baseShape(*local).mesh).sizes());
  EXPECT_EQ(uploaded->allowedCollisions(), local->allowedCollisions());
  files.files.erase("package://pkg/meshes/base.dae");
  try {
    buildRobotModel(description, files.urdfXml, "upload.urdf", UploadedRobotResources(files.files));
    ADD_FAILURE() << "built without its mesh";
  } catch (const ModelError& e) {
    EXPECT_THAT(e.what(), HasSubstr("'package://pkg/meshes/base.dae' is not among the files uploaded with the model"));
  }
}

TEST(Srdf, DisabledPairsAreAllowedAndEnabledPairsTakeThemBack) {
  const TempDir dir("srdf");
  const std::string urdf = meshUrdf(R"(<box size="0.5 0.4 0.3"/>)");
  dir.write("r.srdf", R"(<?xml version="1.0"?>
<robot name="meshy">
  <group name="arm"><chain base_link="arm_root" tip_link="tip"/></group>
  <disable_collisions link1="base_link" link2="link2" reason="Never"/>
  <disable_default_collisions link="link1"/>
  <enable_collisions link1="link1" link2="link2"/>
  <disable_collisions link1="odom" link2="base_link" reason="Adjacent"/>
</robot>)");
  const auto m = loadMeshy(dir, urdf, "srdf: r.srdf\n");
  const auto index = [&](const char* name) { return m->linkIndex(name); };
  const auto allowed = [&](const char* a, const char* b) {
    const std::pair<int, int> p(std::min(index(a), index(b)), std::max(index(a), index(b)));
    return std::find(m->allowedCollisions().begin(), m->allowedCollisions().end(), p) != m->allowedCollisions().end();
  };
  EXPECT_TRUE(allowed("base_link", "link2"));
  EXPECT_TRUE(allowed("link1", "base_link"));
  EXPECT_FALSE(allowed("link1", "link2"));  // enable_collisions wins

  dir.write("bad.srdf", R"(<robot name="meshy"><disable_collisions link1="base_link" link2="nope"/></robot>)");
  EXPECT_THAT(loadError(dir, urdf, "srdf: bad.srdf\n"), HasSubstr("bad.srdf: link 'nope' is not a link of the URDF"));
  dir.write("broken.srdf", "<robot><disable_collisions link1=");
  EXPECT_THAT(loadError(dir, urdf, "srdf: broken.srdf\n"), HasSubstr("broken.srdf: malformed SRDF"));
  dir.write("noattr.srdf", "<robot>\n<disable_collisions link1=\"base_link\"/></robot>");
  EXPECT_THAT(loadError(dir, urdf, "srdf: noattr.srdf\n"), HasSubstr("line 2: <disable_collisions> needs a 'link2'"));
  EXPECT_THAT(loadError(dir, urdf, "srdf: none.srdf\n"), HasSubstr("meshy.yaml: srdf: cannot resolve 'none.srdf'"));
}

TEST(Srdf, WhatCheckRobotWritesReadsBack) {
  SrdfCollisionRules rules;
  rules.robotName = "meshy";
  rules.disabled = {{"base_link", "link1", "Adjacent"}, {"base_link", "link2", "Never"}};
  const auto read = parseSrdf(writeSrdf(rules), "written.srdf");
  EXPECT_EQ(read.robotName, "meshy");
  ASSERT_EQ(read.disabled.size(), 2u);
  EXPECT_EQ(read.disabled[1].link2, "link2");
  EXPECT_EQ(read.disabled[1].reason, "Never");
}

TEST(ShippedMeshRobot, IsWhatTheGeneratorWritesAndMatchesThePrimitiveRobot) {
  const auto primitiveUrdf = test::sourceDir() / "configs/robots/ur5_omni.urdf";
  std::ifstream in(primitiveUrdf);
  std::stringstream text;
  text << in.rdbuf();
  const auto generated = test::makeMeshRobot(text.str(), {"ur5_omni_mesh"});
  const auto shipped = test::sourceDir() / "configs/robots/ur5_omni_mesh";
  for (const auto& [path, content] : generated) {
    std::ifstream file(shipped / path, std::ios::binary);
    std::stringstream bytes;
    bytes << file.rdbuf();
    EXPECT_EQ(bytes.str(), content) << path << " differs from m3plan-make-mesh-robot's output: regenerate it";
  }
  const auto mesh = test::loadShippedRobot("ur5_omni_mesh");
  const auto primitive = test::loadShippedRobot("ur5_omni");
  ASSERT_EQ(mesh->links().size(), primitive->links().size());
  for (std::size_t l = 0; l < mesh->links().size(); ++l) {
    ASSERT_EQ(mesh->links()[l].shapes.size(), primitive->links()[l].shapes.size()) << mesh->links()[l].name;
    for (const auto& s : mesh->links()[l].shapes) EXPECT_EQ(s.type, CollisionShape::Type::Mesh);
  }
  // The SRDF (written by check-robot) adds its never-colliding pairs to the description's three.
  EXPECT_GT(mesh->allowedCollisions().size(), primitive->allowedCollisions().size());
}

}  // namespace
}  // namespace m3plan::model
