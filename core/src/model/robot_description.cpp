#include "m3plan/model/robot_description.hpp"

#include "../io/text_file.hpp"
#include "../io/yaml_reader.hpp"
#include "m3plan/model/model_error.hpp"

namespace m3plan::model {
using Reader = io::YamlReader<ModelError>;

RobotDescription parseRobotDescription(const std::string& yamlText, const std::filesystem::path& baseDirectory,
                                       const std::string& sourceName) {
  Reader reader(sourceName);
  const YAML::Node root = reader.parse(yamlText);
  if (!root.IsMap()) reader.fail("a robot description must be a YAML mapping");

  RobotDescription d;
  d.sourcePath = sourceName;
  d.baseDirectory = baseDirectory;
  try {
    reader.rejectUnknownKeys(root, "the description",
                             {"name", "urdf", "base", "arm", "grasp_links", "allowed_collisions", "srdf", "packages",
                              "triangle_mesh_links"});
    d.name = reader.requireString(root, "name", "");
    const std::filesystem::path urdf = reader.requireString(root, "urdf", "");
    d.urdfPath = urdf.is_absolute() ? urdf : baseDirectory / urdf;

    const YAML::Node base = reader.requireMap(root, "base", "");
    reader.rejectUnknownKeys(base, "'base'",
                             {"planar_joint", "joints", "footprint", "max_linear_velocity", "max_angular_velocity",
                              "max_linear_acceleration", "max_angular_acceleration"});
    if (base["planar_joint"] && base["joints"]) {
      reader.fail("'base' has both 'planar_joint' and 'joints': give exactly one");
    }
    if (base["planar_joint"]) {
      d.planarJoint = reader.asString(base["planar_joint"], "base.planar_joint");
    } else if (base["joints"]) {
      const YAML::Node joints = base["joints"];
      if (!joints.IsMap()) reader.fail("'base.joints' must be a mapping {x: ..., y: ..., yaw: ...}");
      reader.rejectUnknownKeys(joints, "'base.joints'", {"x", "y", "yaw"});
      d.baseJoints = BaseJointNames{reader.requireString(joints, "x", "base.joints."),
                                    reader.requireString(joints, "y", "base.joints."),
                                    reader.requireString(joints, "yaw", "base.joints.")};
    } else {
      reader.fail("'base' needs 'planar_joint' (one URDF planar joint) or 'joints' {x, y, yaw}");
    }
    const YAML::Node footprint = reader.requireMap(base, "footprint", "base.");
    reader.rejectUnknownKeys(footprint, "'base.footprint'", {"length", "width"});
    d.footprintLength = reader.positive(footprint, "length", "base.footprint.");
    d.footprintWidth = reader.positive(footprint, "width", "base.footprint.");
    d.maxLinearVelocity = reader.positive(base, "max_linear_velocity", "base.", 1.0);
    d.maxAngularVelocity = reader.positive(base, "max_angular_velocity", "base.", 1.0);
    d.maxLinearAcceleration = reader.positive(base, "max_linear_acceleration", "base.", 0.5);
    d.maxAngularAcceleration = reader.positive(base, "max_angular_acceleration", "base.", 1.0);

    const YAML::Node arm = reader.requireMap(root, "arm", "");
    reader.rejectUnknownKeys(arm, "'arm'", {"root_link", "tip_link", "nominal_reach", "neutral", "max_joint_acceleration"});
    d.armRootLink = reader.requireString(arm, "root_link", "arm.");
    d.tipLink = reader.requireString(arm, "tip_link", "arm.");
    if (arm["nominal_reach"]) d.nominalReach = reader.positive(arm, "nominal_reach", "arm.");
    if (const YAML::Node neutral = arm["neutral"]) {
      d.neutral = reader.numbers(neutral, "arm.neutral");
    }
    if (const YAML::Node acceleration = arm["max_joint_acceleration"]) {
      d.armAccelerations = acceleration.IsSequence() ? reader.numbers(acceleration, "arm.max_joint_acceleration")
                                                     : std::vector<double>{reader.positive(arm, "max_joint_acceleration", "arm.")};
      for (const double a : d.armAccelerations) {
        if (!(a > 0.0) || !std::isfinite(a)) reader.fail("'arm.max_joint_acceleration' values must be finite and > 0");
      }
    }

    if (const YAML::Node grasp = root["grasp_links"]) d.graspLinks = reader.strings(grasp, "grasp_links");
    if (const YAML::Node allowed = root["allowed_collisions"]) {
      if (!allowed.IsSequence()) reader.fail("'allowed_collisions' must be a list of [link, link] pairs");
      for (std::size_t i = 0; i < allowed.size(); ++i) {
        const std::string what = "allowed_collisions[" + std::to_string(i) + "]";
        const auto pair = reader.strings(allowed[i], what);
        if (pair.size() != 2) reader.fail("'" + what + "' must name exactly two links");
        d.allowedCollisions.emplace_back(pair[0], pair[1]);
      }
    }
    if (root["srdf"]) d.srdf = reader.requireString(root, "srdf", "");
    if (const YAML::Node packages = root["packages"]) {
      if (!packages.IsMap()) reader.fail("'packages' must be a mapping {NAME: directory}");
      for (const auto& entry : packages) {
        const std::string name = reader.asString(entry.first, "a key of 'packages'");
        const std::filesystem::path dir = reader.asString(entry.second, "packages." + name);
        if (name.empty() || dir.empty()) reader.fail("'packages' needs non-empty names and directories");
        d.packages[name] = dir.is_absolute() ? dir : baseDirectory / dir;
      }
    }
    if (const YAML::Node links = root["triangle_mesh_links"]) {
      d.triangleMeshLinks = reader.strings(links, "triangle_mesh_links");
    }
  } catch (const YAML::Exception& e) {
    reader.fail("malformed value at line " + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  return d;
}

RobotDescription loadRobotDescription(const std::filesystem::path& path) {
  const auto text = io::readTextFile(path);
  if (!text) throw ModelError(path.string() + ": cannot open robot description");
  return parseRobotDescription(*text, path.parent_path(), path.string());
}

}  // namespace m3plan::model
