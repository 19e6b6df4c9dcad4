#include "scene_upload.hpp"

#include <yaml-cpp/yaml.h>

#include <fstream>
#include <set>
#include <sstream>

#include "m3plan/model/robot_model.hpp"
#include "message_conversion.hpp"

namespace m3plan::cli {
namespace {

/// Calls `robot(reference, file)` for every distinct `team[].robot` of the problem file and
/// `environment(reference, file)` for its `environment.file`, files resolved against the scene's
/// directory. Malformed entries are left for the server to name.
template <typename Robot, typename Environment>
void forEachModel(const YAML::Node& root, const std::filesystem::path& scene, Robot robot, Environment environment) {
  const auto resolve = [&](const std::string& ref) {
    std::filesystem::path file = ref;
    return (file.is_relative() ? scene.parent_path() / file : file).lexically_normal();
  };
  std::set<std::string> robots;
  if (root.IsMap() && root["team"] && root["team"].IsSequence()) {
    for (const auto& member : root["team"]) {
      if (!member.IsMap() || !member["robot"]) continue;
      const auto ref = member["robot"].as<std::string>();
      if (robots.insert(ref).second) robot(ref, resolve(ref));
    }
  }
  if (root.IsMap() && root["environment"] && root["environment"].IsMap() && root["environment"]["file"]) {
    const auto ref = root["environment"]["file"].as<std::string>();
    environment(ref, resolve(ref));
  }
}

v1::EnvironmentSource octreeSource(const std::filesystem::path& file) {
  v1::EnvironmentSource source;
  source.set_octree(readFile(file));
  source.set_name(file.stem().string());
  return source;
}

}  // namespace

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
  forEachModel(
      YAML::Load(problem.problem_yaml()), scene,
      [&](const std::string& ref, const std::filesystem::path& file) {
        (*problem.mutable_references())[ref] = client.loadRobot(robotUpload(file)).robot_id();
      },
      [&](const std::string& ref, const std::filesystem::path& file) {
        v1::LoadEnvironmentRequest request;
        *request.mutable_source() = octreeSource(file);
        (*problem.mutable_references())[ref] = client.loadEnvironment(request).environment_id();
      });
  return problem;
}

v1::InlineProblem selfContainedScene(const std::filesystem::path& scene) {
  v1::InlineProblem problem;
  problem.set_problem_yaml(readFile(scene));
  forEachModel(
      YAML::Load(problem.problem_yaml()), scene,
      [&](const std::string& ref, const std::filesystem::path& file) {
        (*problem.mutable_robots())[ref] = robotUpload(file).source();
      },
      [&](const std::string& ref, const std::filesystem::path& file) {
        (*problem.mutable_environments())[ref] = octreeSource(file);
      });
  return problem;
}

bool lacksUploadedModel(const CallError& error, const v1::InlineProblem& problem) {
  if (error.code() != "NOT_FOUND") return false;
  for (const auto& [ref, id] : problem.references()) {
    if (std::string(error.what()).find("'" + id + "'") != std::string::npos) return true;
  }
  return false;
}

}  // namespace m3plan::cli
