/// \file
/// \brief Fuzzes problem files (YAML: team, grasps, object, start, goal, bounds, inline
/// obstacles) as LoadProblem and `m3plan check` parse them. Robot references resolve to the
/// shipped models by file name and an octree reference to a small shipped-like world, so each
/// run parses instead of reading files. Only world::WorldError and model::ModelError may come out.

#include <map>
#include <memory>

#include "fuzz_input.hpp"
#include "fuzz_worlds.hpp"
#include "m3plan/model/model_error.hpp"
#include "m3plan/model/robot_model.hpp"
#include "m3plan/world/environment.hpp"
#include "m3plan/world/problem.hpp"
#include "m3plan/world/world_error.hpp"

namespace {

using namespace m3plan;

const world::ProblemReferences& references() {
  static const auto robots = [] {
    std::map<std::string, std::shared_ptr<const model::RobotModel>> byFile;
    for (const char* name : {"ur5_omni.yaml", "iiwa14_omni.yaml"}) {
      byFile[name] = model::loadRobotModel(fuzz::sourceDirectory() / "configs/robots" / name);
    }
    return byFile;
  }();
  static const world::ProblemReferences refs{
      [](const std::string& reference) -> std::shared_ptr<const model::RobotModel> {
        const auto it = robots.find(std::filesystem::path(reference).filename().string());
        return it == robots.end() ? nullptr : it->second;
      },
      [](const std::string& reference, const Eigen::AlignedBox3d& workspace) -> std::shared_ptr<const world::Environment> {
        if (std::filesystem::path(reference).extension() != ".bt") return nullptr;
        // A pillar: what the reference loads does not matter to the parser, its workspace does.
        return world::buildEnvironment({fuzz::cylinder(1.0, 1.0, 0.2, 2.0)}, 0.1, workspace, reference);
      }};
  return refs;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, std::size_t size) {
  const auto& refs = references();
  try {
    const auto problem = world::parseProblem(std::string(reinterpret_cast<const char*>(data), size), "fuzz.yaml", refs);
    if (!problem.team || !problem.object || !problem.environment ||
        problem.startConfigurations.size() != static_cast<std::size_t>(problem.team->size())) {
      fuzz::contractBroken("a parsed problem lacks its team, object, environment or start configurations");
    }
    fuzz::outcome("parsed, " + std::to_string(problem.team->size()) + " robots");
  } catch (const world::WorldError& e) {
    fuzz::outcome(std::string("refused: ") + e.what());
  } catch (const model::ModelError& e) {
    fuzz::outcome(std::string("refused: ") + e.what());
  } catch (const std::exception& e) {
    fuzz::contractBroken(std::string("problem parsing threw an undocumented exception: ") + e.what());
  }
  return 0;
}
