#include "scene_upload.hpp"

#include <yaml-cpp/yaml.h>

#include <fstream>
#include <set>
#include <sstream>

#include "m3plan/model/robot_model.hpp"
#include "message_conversion.hpp"

namespace m3plan::cli {

std::string readFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path.string() + ": cannot open");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

v1::LoadRobotModelRequest robotUpload(const std::filesystem::path& description) {
  model::RobotFiles files;
  model::loadRobotModel(description, &files);
  v1::LoadRobotModelRequest request;
  server::writeRobotSource(files, request.mutable_source());
  return request;
}

v1::InlineProblem uploadScene(PlannerClient& client, const std::filesystem::path& scene) {
  v1::InlineProblem problem;
  problem.set_problem_yaml(readFile(scene));
  const YAML::Node root = YAML::Load(problem.problem_yaml());
  const auto base = scene.parent_path();
  const auto resolve = [&](const std::string& ref) {
    std::filesystem::path file = ref;
    return (file.is_relative() ? base / file : file).lexically_normal();
  };
  std::set<std::string> robots;
  if (root.IsMap() && root["team"] && root["team"].IsSequence()) {
    for (const auto& member : root["team"]) {
      if (!member.IsMap() || !member["robot"]) continue;  // the server names the fault
      const auto ref = member["robot"].as<std::string>();
      if (!robots.insert(ref).second) continue;
      (*problem.mutable_references())[ref] = client.loadRobot(robotUpload(resolve(ref))).robot_id();
    }
  }
  if (root.IsMap() && root["environment"] && root["environment"].IsMap() && root["environment"]["file"]) {
    const auto ref = root["environment"]["file"].as<std::string>();
    const auto file = resolve(ref);
    v1::LoadEnvironmentRequest request;
    request.mutable_source()->set_octree(readFile(file));
    request.mutable_source()->set_name(file.stem().string());
    (*problem.mutable_references())[ref] = client.loadEnvironment(request).environment_id();
  }
  return problem;
}

}  // namespace m3plan::cli
