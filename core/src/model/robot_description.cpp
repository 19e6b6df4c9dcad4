#include "m3plan/model/robot_description.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "m3plan/model/model_error.hpp"

namespace m3plan::model {
namespace {

/// Reads one description file; every message starts with "<file>: " and names the key.
class DescriptionReader {
 public:
  explicit DescriptionReader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const std::string& what) const { throw ModelError(source_ + ": " + what); }

  void rejectUnknownKeys(const YAML::Node& map, const std::string& where,
                         const std::set<std::string>& known) const {
    for (const auto& entry : map) {
      const auto key = entry.first.as<std::string>();
      if (!known.count(key)) {
        std::string list;
        for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
        fail("unknown key '" + key + "' in " + where + " (expected one of: " + list + ")");
      }
    }
  }

  YAML::Node requireMap(const YAML::Node& parent, const std::string& key, const std::string& where) const {
    const YAML::Node node = parent[key];
    if (!node) fail("missing required key '" + where + key + "'");
    if (!node.IsMap()) fail("'" + where + key + "' must be a mapping");
    return node;
  }

  std::string requireString(const YAML::Node& parent, const std::string& key, const std::string& where) const {
    const YAML::Node node = parent[key];
    if (!node) fail("missing required key '" + where + key + "'");
    return asString(node, where + key);
  }

  std::string asString(const YAML::Node& node, const std::string& what) const {
    if (!node.IsScalar()) fail("'" + what + "' must be a string");
    auto value = node.as<std::string>();
    if (value.empty()) fail("'" + what + "' must not be empty");
    return value;
  }

  double asNumber(const YAML::Node& node, const std::string& what) const {
    double value = 0.0;
    if (!node.IsScalar() || !YAML::convert<double>::decode(node, value)) {
      fail("'" + what + "' must be a number");
    }
    if (!std::isfinite(value)) fail("'" + what + "' must be finite");
    return value;
  }

  double positive(const YAML::Node& parent, const std::string& key, const std::string& where,
                  std::optional<double> fallback) const {
    const YAML::Node node = parent[key];
    if (!node) {
      if (!fallback) fail("missing required key '" + where + key + "'");
      return *fallback;
    }
    const double value = asNumber(node, where + key);
    if (value <= 0.0) fail("'" + where + key + "' must be > 0 (got " + node.as<std::string>() + ")");
    return value;
  }

  std::vector<std::string> stringList(const YAML::Node& node, const std::string& what) const {
    if (!node.IsSequence()) fail("'" + what + "' must be a list of names");
    std::vector<std::string> out;
    for (std::size_t i = 0; i < node.size(); ++i) {
      out.push_back(asString(node[i], what + "[" + std::to_string(i) + "]"));
    }
    return out;
  }

 private:
  std::string source_;
};

}  // namespace

RobotDescription parseRobotDescription(const std::string& yamlText, const std::filesystem::path& baseDirectory,
                                       const std::string& sourceName) {
  DescriptionReader reader(sourceName);
  YAML::Node root;
  try {
    root = YAML::Load(yamlText);
  } catch (const YAML::Exception& e) {
    reader.fail("invalid YAML at line " + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  if (!root.IsMap()) reader.fail("a robot description must be a YAML mapping");

  RobotDescription d;
  d.sourcePath = sourceName;
  try {
    reader.rejectUnknownKeys(root, "the description",
                             {"name", "urdf", "base", "arm", "grasp_links", "allowed_collisions"});
    d.name = reader.requireString(root, "name", "");
    const std::filesystem::path urdf = reader.requireString(root, "urdf", "");
    d.urdfPath = urdf.is_absolute() ? urdf : baseDirectory / urdf;

    const YAML::Node base = reader.requireMap(root, "base", "");
    reader.rejectUnknownKeys(base, "'base'",
                             {"planar_joint", "joints", "footprint", "max_linear_velocity", "max_angular_velocity"});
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
    d.footprintLength = reader.positive(footprint, "length", "base.footprint.", std::nullopt);
    d.footprintWidth = reader.positive(footprint, "width", "base.footprint.", std::nullopt);
    d.maxLinearVelocity = reader.positive(base, "max_linear_velocity", "base.", 1.0);
    d.maxAngularVelocity = reader.positive(base, "max_angular_velocity", "base.", 1.0);

    const YAML::Node arm = reader.requireMap(root, "arm", "");
    reader.rejectUnknownKeys(arm, "'arm'", {"root_link", "tip_link", "nominal_reach", "neutral"});
    d.armRootLink = reader.requireString(arm, "root_link", "arm.");
    d.tipLink = reader.requireString(arm, "tip_link", "arm.");
    if (arm["nominal_reach"]) d.nominalReach = reader.positive(arm, "nominal_reach", "arm.", std::nullopt);
    if (const YAML::Node neutral = arm["neutral"]) {
      if (!neutral.IsSequence()) reader.fail("'arm.neutral' must be a list of joint positions [rad]");
      std::vector<double> values;
      for (std::size_t i = 0; i < neutral.size(); ++i) {
        values.push_back(reader.asNumber(neutral[i], "arm.neutral[" + std::to_string(i) + "]"));
      }
      d.neutral = std::move(values);
    }

    if (const YAML::Node grasp = root["grasp_links"]) d.graspLinks = reader.stringList(grasp, "grasp_links");
    if (const YAML::Node allowed = root["allowed_collisions"]) {
      if (!allowed.IsSequence()) reader.fail("'allowed_collisions' must be a list of [link, link] pairs");
      for (std::size_t i = 0; i < allowed.size(); ++i) {
        const std::string what = "allowed_collisions[" + std::to_string(i) + "]";
        const auto pair = reader.stringList(allowed[i], what);
        if (pair.size() != 2) reader.fail("'" + what + "' must name exactly two links");
        d.allowedCollisions.emplace_back(pair[0], pair[1]);
      }
    }
  } catch (const YAML::Exception& e) {
    reader.fail("malformed value at line " + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  return d;
}

RobotDescription loadRobotDescription(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw ModelError(path.string() + ": cannot open robot description");
  std::stringstream text;
  text << in.rdbuf();
  return parseRobotDescription(text.str(), path.parent_path(), path.string());
}

}  // namespace m3plan::model
