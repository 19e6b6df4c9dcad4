#include "m3plan/world/problem.hpp"

#include <map>

#include "../io/text_file.hpp"
#include "../io/yaml_reader.hpp"
#include "m3plan/model/model_error.hpp"
#include "m3plan/world/world_error.hpp"

namespace m3plan::world {
namespace {

using Reader = io::YamlReader<WorldError>;

Pose readPose(const Reader& r, const YAML::Node& parent, const std::string& key, const std::string& where) {
  const YAML::Node node = r.requireMap(parent, key, where);
  const std::string what = where + key;
  r.rejectUnknownKeys(node, "'" + what + "'", {"xyz", "rpy"});
  const auto xyz = r.numbers(r.requireNode(node, "xyz", what + "."), what + ".xyz", 3);
  const auto rpy = node["rpy"] ? r.numbers(node["rpy"], what + ".rpy", 3) : std::vector<double>{0, 0, 0};
  return makePose(xyz[0], xyz[1], xyz[2], rpy[0], rpy[1], rpy[2]);
}

Eigen::AlignedBox3d readWorkspace(const Reader& r, const YAML::Node& env) {
  const YAML::Node ws = r.requireMap(env, "workspace", "environment.");
  r.rejectUnknownKeys(ws, "'environment.workspace'", {"min", "max"});
  const auto lo = r.numbers(r.requireNode(ws, "min", "environment.workspace."), "environment.workspace.min", 3);
  const auto hi = r.numbers(r.requireNode(ws, "max", "environment.workspace."), "environment.workspace.max", 3);
  for (int k = 0; k < 3; ++k) {
    if (!(lo[static_cast<std::size_t>(k)] < hi[static_cast<std::size_t>(k)])) {
      r.fail("'environment.workspace' min must be below max in every coordinate");
    }
  }
  return Eigen::AlignedBox3d(Eigen::Vector3d(lo[0], lo[1], lo[2]), Eigen::Vector3d(hi[0], hi[1], hi[2]));
}

ObstaclePrimitive readObstacle(const Reader& r, const YAML::Node& node, const std::string& what) {
  if (!node.IsMap() || node.size() != 1) r.fail("'" + what + "' must be {box: {...}} or {cylinder: {...}}");
  ObstaclePrimitive o;
  const std::string kind = node.begin()->first.as<std::string>();
  const YAML::Node spec = node.begin()->second;
  const std::string where = what + "." + kind + ".";
  if (!spec.IsMap()) r.fail("'" + what + "." + kind + "' must be a mapping");
  const auto center = r.numbers(r.requireNode(spec, "center", where), where + "center", 2);
  o.center = Eigen::Vector2d(center[0], center[1]);
  o.height = r.positive(spec, "height", where);
  o.zMin = r.number(spec, "z_min", where, 0.0);
  if (kind == "box") {
    r.rejectUnknownKeys(spec, "'" + what + ".box'", {"center", "size", "height", "yaw", "z_min"});
    o.type = ObstaclePrimitive::Type::Box;
    const auto size = r.numbers(r.requireNode(spec, "size", where), where + "size", 2);
    if (!(size[0] > 0 && size[1] > 0)) r.fail("'" + where + "size' must be > 0");
    o.size = Eigen::Vector2d(size[0], size[1]);
    o.yaw = r.number(spec, "yaw", where, 0.0);
  } else if (kind == "cylinder") {
    r.rejectUnknownKeys(spec, "'" + what + ".cylinder'", {"center", "radius", "height", "z_min"});
    o.type = ObstaclePrimitive::Type::Cylinder;
    o.radius = r.positive(spec, "radius", where);
  } else {
    r.fail("'" + what + "' has unknown obstacle type '" + kind + "' (box or cylinder)");
  }
  return o;
}

std::shared_ptr<const Environment> readEnvironment(const Reader& r, const YAML::Node& env,
                                                   const ProblemReferences& references) {
  if (!env.IsMap()) r.fail("'environment' must be a mapping");
  r.rejectUnknownKeys(env, "'environment'", {"file", "resolution", "obstacles", "workspace"});
  const Eigen::AlignedBox3d workspace = readWorkspace(r, env);
  if (env["file"]) {
    if (env["obstacles"] || env["resolution"]) r.fail("'environment' has both 'file' and 'obstacles'/'resolution'");
    const std::string file = r.asString(env["file"], "environment.file");
    std::shared_ptr<const Environment> environment;
    try {
      environment = references.environment(file, workspace);
    } catch (const WorldError& e) {
      r.fail(std::string("environment.file: ") + e.what());
    }
    if (!environment) r.fail("'environment.file': unknown environment '" + file + "'");
    return environment;
  }
  const double resolution = r.positive(env, "resolution", "environment.");
  if (resolution < 0.005 || resolution > 5.0) r.fail("'environment.resolution' must be within [0.005, 5] m");
  std::vector<ObstaclePrimitive> obstacles;
  if (const YAML::Node list = env["obstacles"]) {
    if (!list.IsSequence()) r.fail("'environment.obstacles' must be a list");
    for (std::size_t i = 0; i < list.size(); ++i) {
      obstacles.push_back(readObstacle(r, list[i], "environment.obstacles[" + std::to_string(i) + "]"));
    }
  }
  return buildEnvironment(obstacles, resolution, workspace, "primitives of " + r.source());
}

PoseBounds readBounds(const Reader& r, const YAML::Node& root) {
  const YAML::Node b = r.requireMap(root, "bounds", "");
  static const char* names[6] = {"x", "y", "z", "roll", "pitch", "yaw"};
  r.rejectUnknownKeys(b, "'bounds'", {"x", "y", "z", "roll", "pitch", "yaw"});
  PoseBounds bounds;
  for (int k = 0; k < 6; ++k) {
    const std::string what = std::string("bounds.") + names[k];
    const auto range = r.numbers(r.requireNode(b, names[k], "bounds."), what, 2);
    if (!(range[0] <= range[1])) r.fail("'" + what + "' must be [low, high] with low ≤ high");
    bounds.lower[k] = range[0];
    bounds.upper[k] = range[1];
  }
  return bounds;
}

}  // namespace

ProblemReferences fileReferences(const std::filesystem::path& baseDirectory) {
  ProblemReferences references;
  // One model per file, shared by the team members that name it.
  auto models = std::make_shared<std::map<std::filesystem::path, std::shared_ptr<const model::RobotModel>>>();
  references.robot = [baseDirectory, models](const std::string& reference) {
    std::filesystem::path file = reference;
    if (file.is_relative()) file = baseDirectory / file;
    auto& cached = (*models)[file.lexically_normal()];
    if (!cached) cached = model::loadRobotModel(file.lexically_normal());
    return cached;
  };
  references.environment = [baseDirectory](const std::string& reference, const Eigen::AlignedBox3d& workspace) {
    std::filesystem::path file = reference;
    if (file.is_relative()) file = baseDirectory / file;
    return loadEnvironmentFile(file, workspace);
  };
  return references;
}

Problem loadProblem(const std::filesystem::path& path, const ProblemParseOptions& options) {
  const auto text = io::readTextFile(path);
  if (!text) throw WorldError(path.string() + ": cannot open problem file");
  Problem p = parseProblem(*text, path.string(), fileReferences(path.parent_path()), options);
  p.sourcePath = path;
  return p;
}

Problem parseProblem(const std::string& yamlText, const std::string& sourceName, const ProblemReferences& references,
                     const ProblemParseOptions& options) {
  const std::string& source = sourceName;
  const Reader r(source);
  const YAML::Node root = r.parse(yamlText);
  if (!root.IsMap()) r.fail("a problem file must be a YAML mapping");

  Problem p;
  try {
    r.rejectUnknownKeys(root, "the problem",
                        {"name", "description", "environment", "object", "team", "start", "goal", "bounds"});
    p.name = r.requireString(root, "name", "");
    if (root["description"]) p.description = r.asString(root["description"], "description");
    p.environment = readEnvironment(r, r.requireNode(root, "environment", ""), references);

    const YAML::Node object = r.requireMap(root, "object", "");
    r.rejectUnknownKeys(object, "'object'", {"name", "size"});
    auto obj = std::make_shared<model::ObjectModel>();
    if (object["name"]) obj->name = r.asString(object["name"], "object.name");
    const auto size = r.numbers(r.requireNode(object, "size", "object."), "object.size", 3);
    for (double s : size) {
      if (!(s > 0 && s <= model::ObjectModel::kMaxExtent)) {
        r.fail("'object.size' must be within (0, " + std::to_string(static_cast<int>(model::ObjectModel::kMaxExtent)) +
               "] m in every dimension");
      }
    }
    obj->size = Eigen::Vector3d(size[0], size[1], size[2]);
    p.object = obj;

    const YAML::Node team = r.requireNode(root, "team", "");
    if (!team.IsSequence() || team.size() == 0) r.fail("'team' must be a non-empty list of robots");
    auto t = std::make_shared<model::Team>();
    for (std::size_t i = 0; i < team.size(); ++i) {
      const std::string where = "team[" + std::to_string(i) + "]";
      const YAML::Node member = team[i];
      if (!member.IsMap()) r.fail("'" + where + "' must be a mapping");
      r.rejectUnknownKeys(member, "'" + where + "'", {"name", "robot", "grasp", "start"});
      model::TeamMember m;
      m.name = r.requireString(member, "name", where + ".");
      for (const auto& other : t->members) {
        if (other.name == m.name) r.fail("'" + where + ".name' repeats the robot name '" + m.name + "'");
      }
      const std::string robot = r.requireString(member, "robot", where + ".");
      try {
        m.robot = references.robot(robot);
      } catch (const model::ModelError& e) {
        r.fail("'" + where + ".robot': " + e.what());
      } catch (const WorldError& e) {
        r.fail("'" + where + ".robot': " + e.what());
      }
      if (!m.robot) r.fail("'" + where + ".robot': unknown robot '" + robot + "'");
      m.grasp = readPose(r, member, "grasp", where + ".");
      const auto dof = static_cast<std::size_t>(m.robot->dof());
      const YAML::Node start = member["start"];
      if (options.startsOptional && (!start || !start.IsSequence() || start.size() != dof)) {
        p.unsetStarts.push_back(static_cast<int>(i));
        p.startConfigurations.push_back(m.robot->neutralConfiguration());
        if (start && start.IsSequence() && start.size() == 3) {
          const auto base = r.numbers(start, where + ".start", 3);
          p.startConfigurations.back().head<3>() = Eigen::Vector3d(base[0], base[1], base[2]);
          p.givenBases.push_back(static_cast<int>(i));
        }
      } else {
        if (!start) r.fail("missing required key '" + where + ".start' (`m3plan solve-start` proposes start configurations)");
        if (start.IsSequence() && start.size() != dof) {
          r.fail("'" + where + ".start' must have " + std::to_string(dof) + " values for " + m.robot->name() + " (got " +
                 std::to_string(start.size()) + "; `m3plan solve-start` proposes start configurations)");
        }
        const auto q = r.numbers(start, where + ".start", dof);
        p.startConfigurations.push_back(Eigen::Map<const Eigen::VectorXd>(q.data(), static_cast<Eigen::Index>(q.size())));
      }
      t->members.push_back(std::move(m));
    }
    p.team = t;
    p.startObjectPose = readPose(r, root, "start", "");
    p.goalObjectPose = readPose(r, root, "goal", "");
    p.objectBounds = readBounds(r, root);
  } catch (const YAML::Exception& e) {
    r.fail("malformed value at line " + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }

  if (auto out = p.objectBounds.outside(toMinimalPose(p.startObjectPose)); !out.empty()) {
    r.fail("the start object pose is outside 'bounds' (" + out + ")");
  }
  if (auto out = p.objectBounds.outside(toMinimalPose(p.goalObjectPose)); !out.empty()) {
    r.fail("the goal object pose is outside 'bounds' (" + out + ")");
  }
  return p;
}

std::shared_ptr<const Environment> loadEnvironmentSpec(const std::filesystem::path& path) {
  const std::string source = path.string();
  const auto text = io::readTextFile(path);
  if (!text) throw WorldError(source + ": cannot open environment file");
  const Reader r(source);
  const YAML::Node root = r.parse(*text);
  if (!root.IsMap()) r.fail("an environment file must be a YAML mapping");
  try {
    return readEnvironment(r, root["environment"] ? root["environment"] : root, fileReferences(path.parent_path()));
  } catch (const YAML::Exception& e) {
    r.fail("malformed value at line " + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
}

}  // namespace m3plan::world
