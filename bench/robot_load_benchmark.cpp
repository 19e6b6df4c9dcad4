#include "robot_load_benchmark.hpp"

#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "m3plan/model/robot_model.hpp"
#include "m3plan/model/robot_resources.hpp"
#include "mesh_robot.hpp"
#include "timing_statistics.hpp"

namespace m3plan::bench {
namespace {

using Clock = std::chrono::steady_clock;

/// A planar base with four wheels, a six-joint arm, and fixed parts (covers, sensors, cables)
/// on the arm links until `links` links carry geometry; every shape round (spheres and
/// cylinders), so the mesh version's size follows the segments.
std::string generatedUrdf(int links) {
  std::ostringstream u;
  u << "<?xml version=\"1.0\"?>\n<robot name=\"generated\">\n  <link name=\"odom\"/>\n"
       "  <joint name=\"base_planar\" type=\"planar\"><parent link=\"odom\"/><child link=\"base_link\"/>"
       "<axis xyz=\"0 0 1\"/></joint>\n"
       "  <link name=\"base_link\"><collision><origin xyz=\"0 0 0.2\"/><geometry><cylinder radius=\"0.35\" length=\"0.3\"/>"
       "</geometry></collision></link>\n";
  int made = 1;
  for (int w = 0; w < 4 && made < links; ++w, ++made) {
    u << "  <joint name=\"wheel_" << w << "_joint\" type=\"continuous\"><parent link=\"base_link\"/><child link=\"wheel_" << w
      << "\"/><origin xyz=\"" << (w < 2 ? 0.25 : -0.25) << ' ' << (w % 2 ? 0.25 : -0.25)
      << " 0.08\" rpy=\"1.5708 0 0\"/><axis xyz=\"0 0 1\"/></joint>\n  <link name=\"wheel_" << w
      << "\"><collision><geometry><cylinder radius=\"0.08\" length=\"0.05\"/></geometry></collision></link>\n";
  }
  std::string parent = "base_link";
  const int armLinks = 6;
  for (int j = 1; j <= armLinks; ++j, ++made) {
    const std::string link = "arm_" + std::to_string(j);
    u << "  <joint name=\"joint_" << j << "\" type=\"revolute\"><parent link=\"" << parent << "\"/><child link=\"" << link
      << "\"/><origin xyz=\"0 0 " << (j == 1 ? 0.4 : 0.25) << "\"/><axis xyz=\"" << (j % 2 ? "0 0 1" : "0 1 0")
      << "\"/><limit lower=\"-3\" upper=\"3\" effort=\"1\" velocity=\"2\"/></joint>\n  <link name=\"" << link
      << "\"><collision><origin xyz=\"0 0 0.12\"/><geometry><cylinder radius=\"0.05\" length=\"0.2\"/></geometry>"
         "</collision></link>\n";
    parent = link;
  }
  u << "  <joint name=\"tip_joint\" type=\"fixed\"><parent link=\"arm_6\"/><child link=\"tip\"/><origin xyz=\"0 0 0.25\"/>"
       "</joint>\n  <link name=\"tip\"/>\n";
  for (int p = 0; made < links; ++p, ++made) {
    const std::string on = "arm_" + std::to_string(1 + p % armLinks);
    u << "  <joint name=\"part_" << p << "_joint\" type=\"fixed\"><parent link=\"" << on << "\"/><child link=\"part_" << p
      << "\"/><origin xyz=\"0.06 0 " << 0.05 + 0.05 * (p / armLinks) << "\"/></joint>\n  <link name=\"part_" << p
      << "\"><collision><geometry><sphere radius=\"0.03\"/></geometry></collision></link>\n";
  }
  u << "</robot>\n";
  return u.str();
}

}  // namespace

nlohmann::json runRobotLoadBenchmark(const RobotLoadBenchmarkOptions& options) {
  std::filesystem::path description = options.robotPath;
  std::filesystem::path generated;
  if (description.empty()) {
    generated = std::filesystem::temp_directory_path() / ("m3plan-load-bench-" + std::to_string(::getpid()));
    std::filesystem::remove_all(generated);
    test::writePackage(test::makeMeshRobot(generatedUrdf(options.links), {"generated_mesh", options.segments}),
                       generated / "generated_mesh");
    std::ofstream(generated / "robot.yaml")
        << "name: generated_mesh\nurdf: generated_mesh/urdf/generated_mesh.urdf\npackages: {generated_mesh: generated_mesh}\n"
           "base: {planar_joint: base_planar, footprint: {length: 0.7, width: 0.7}}\n"
           "arm: {root_link: base_link, tip_link: tip}\n";
    description = generated / "robot.yaml";
  }
  const auto seconds = [](Clock::duration d) { return std::chrono::duration<double>(d).count(); };
  model::RobotFiles files;
  auto t0 = Clock::now();
  const auto first = model::loadRobotModel(description, &files);
  const double firstSeconds = seconds(Clock::now() - t0);
  std::vector<double> times;
  for (int k = 0; k < options.repeats; ++k) {
    t0 = Clock::now();
    (void)model::loadRobotModel(description);
    times.push_back(seconds(Clock::now() - t0));
  }
  std::size_t bytes = 0, meshLinks = 0, fileTriangles = 0, hullVertices = 0;
  for (const auto& [reference, content] : files.files) bytes += content.size();
  for (const auto& link : first->links()) {
    bool hasMesh = false;
    for (const auto& s : link.shapes) {
      if (!s.mesh) continue;
      hasMesh = true;
      fileTriangles += s.mesh->fileTriangles;
      hullVertices += s.mesh->vertices.size();
    }
    meshLinks += hasMesh;
  }
  if (!generated.empty()) std::filesystem::remove_all(generated);
  const auto steady = summarize(times);
  return {{"benchmark", "load-robot"},
          {"robot", first->name()},
          {"links", first->links().size()},
          {"mesh_links", meshLinks},
          {"files", files.files.size()},
          {"mesh_bytes", bytes},
          {"file_triangles", fileTriangles},
          {"hull_vertices", hullVertices},
          {"first_load_s", firstSeconds},
          {"load_median_s", steady.median},
          {"load_p99_s", steady.p99},
          {"repeats", options.repeats}};
}

}  // namespace m3plan::bench
