// Builds a RobotModel from a URDF (urdfdom) and its robot description.
//
// Frames: frame 0 is the base link, moved by q_b = (x, y, yaw) through a URDF planar joint or a
// prismatic-x / prismatic-y / revolute-yaw triple. Frame k ≥ 1 is the child of arm joint k. Every
// fixed joint is folded into the next arm joint's origin or into a link offset, so kinematics
// walks only the movable joints.

#include <console_bridge/console.h>
#include <tinyxml2.h>
#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <map>
#include <mutex>
#include <numbers>
#include <set>
#include <sstream>

#include "../io/text_file.hpp"
#include "m3plan/model/model_error.hpp"
#include "m3plan/model/robot_model.hpp"
#include "m3plan/model/robot_resources.hpp"
#include "m3plan/model/srdf.hpp"
#include "mesh_import.hpp"

namespace m3plan::model {
namespace {

/// Collects urdfdom's console_bridge messages so parse failures can be reported precisely.
class CapturingOutputHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) {
      if (!messages.empty()) messages += "; ";
      messages += text;
    }
  }
  std::string messages;
};

/// Checks a URDF before urdfdom reads it. (1) It must be well-formed XML, read by tinyxml2:
/// urdfdom's TinyXML 2.6 reads past its buffer on some malformed files (heap-buffer-overflow in
/// TiXmlBase::ReadName, found by tests/fuzz/robot_description_fuzzer) and accepts garbage a
/// well-formed reading would refuse. (2) Its joints must form a tree: urdfdom accepts a joint
/// whose parent is its child, and a cycle of joints then leaks its model (even when urdfdom
/// refuses the file for another reason afterwards) and makes every walk of the tree endless.
void checkUrdfStructure(const std::string& text, const std::string& source) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(text.c_str(), text.size()) != tinyxml2::XML_SUCCESS) {
    throw ModelError(source + ": invalid URDF: not well-formed XML: " + (doc.ErrorStr() ? doc.ErrorStr() : "XML error"));
  }
  const auto* robot = doc.RootElement();
  if (!robot) return;  // urdfdom names what is missing
  std::map<std::string, std::pair<std::string, std::string>> parentOf;  // child link → (joint, parent link)
  for (const auto* joint = robot->FirstChildElement("joint"); joint; joint = joint->NextSiblingElement("joint")) {
    const auto* parent = joint->FirstChildElement("parent");
    const auto* child = joint->FirstChildElement("child");
    const char* name = joint->Attribute("name");
    const char* parentLink = parent ? parent->Attribute("link") : nullptr;
    const char* childLink = child ? child->Attribute("link") : nullptr;
    if (!name || !parentLink || !childLink) continue;
    if (std::string(parentLink) == childLink) {
      throw ModelError(source + ": joint '" + name + "' has link '" + childLink + "' as both its parent and its child");
    }
    const auto [it, added] = parentOf.try_emplace(childLink, name, parentLink);
    if (!added) {
      throw ModelError(source + ": link '" + childLink + "' is the child of two joints, '" + it->second.first + "' and '" +
                       name + "'; a URDF must be a tree");
    }
  }
  for (const auto& [link, up] : parentOf) {
    std::size_t steps = 0;
    for (auto at = parentOf.find(up.second); at != parentOf.end(); at = parentOf.find(at->second.second)) {
      if (++steps > parentOf.size()) throw ModelError(source + ": link '" + link + "' is on a cycle of joints; a URDF must be a tree");
    }
  }
}

urdf::ModelInterfaceSharedPtr parseUrdf(const std::string& text, const std::string& source) {
  checkUrdfStructure(text, source);
  // console_bridge's handler is process-global: serialise parses that swap it.
  static std::mutex parseMutex;
  std::lock_guard lock(parseMutex);
  CapturingOutputHandler handler;
  console_bridge::useOutputHandler(&handler);
  urdf::ModelInterfaceSharedPtr model;
  try {
    model = urdf::parseURDF(text);
  } catch (const std::exception& e) {
    handler.messages += (handler.messages.empty() ? "" : "; ") + std::string(e.what());
  }
  console_bridge::restorePreviousOutputHandler();
  if (!model) {
    throw ModelError(source + ": invalid URDF" + (handler.messages.empty() ? "" : ": " + handler.messages));
  }
  return model;
}

class Builder {
 public:
  Builder(const RobotDescription& d, const urdf::ModelInterface& urdf, std::string source,
          const RobotResources& resources)
      : d_(d), urdf_(urdf), source_(std::move(source)), resources_(resources) {}

  RobotModel::Parts build() {
    parts_.name = d_.name;
    parts_.descriptionPath = d_.sourcePath;
    parts_.footprintLength = d_.footprintLength;
    parts_.footprintWidth = d_.footprintWidth;
    parts_.maxLinearVelocity = d_.maxLinearVelocity;
    parts_.maxAngularVelocity = d_.maxAngularVelocity;
    parts_.maxLinearAcceleration = d_.maxLinearAcceleration;
    parts_.maxAngularAcceleration = d_.maxAngularAcceleration;
    checkAllOrigins();
    resolveBase();
    resolveArmChain();
    walkLinks(parts_.baseLinkName, 0, Pose::Identity());
    checkNothingOutsideRobot();
    finishArm();
    resolveLinkLists();
    applySrdf();
    return std::move(parts_);
  }

 private:
  [[noreturn]] void fail(const std::string& what) const { throw ModelError(source_ + ": " + what); }

  static Pose toPose(const urdf::Pose& p) {
    Pose pose = Pose::Identity();
    pose.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
    const Eigen::Quaterniond q(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z);
    pose.linear() = q.normalized().toRotationMatrix();
    return pose;
  }

  static bool finite(const urdf::Pose& p) {
    return std::isfinite(p.position.x) && std::isfinite(p.position.y) && std::isfinite(p.position.z) &&
           std::isfinite(p.rotation.x) && std::isfinite(p.rotation.y) && std::isfinite(p.rotation.z) &&
           std::isfinite(p.rotation.w);
  }

  std::string jointList() const {
    std::string list;
    for (const auto& [name, joint] : urdf_.joints_) list += (list.empty() ? "" : ", ") + name;
    return list;
  }

  std::string linkList() const {
    std::string list;
    for (const auto& [name, link] : urdf_.links_) list += (list.empty() ? "" : ", ") + name;
    return list;
  }

  urdf::JointConstSharedPtr joint(const std::string& name, const std::string& role) const {
    auto j = urdf_.getJoint(name);
    if (!j) fail("unknown " + role + " '" + name + "': the URDF has no such joint (joints: " + jointList() + ")");
    return j;
  }

  urdf::LinkConstSharedPtr link(const std::string& name, const std::string& role) const {
    auto l = urdf_.getLink(name);
    if (!l) fail(role + " '" + name + "' is not a link of the URDF (links: " + linkList() + ")");
    return l;
  }

  void checkAllOrigins() const {
    for (const auto& [name, j] : urdf_.joints_) {
      if (!finite(j->parent_to_joint_origin_transform)) fail("joint '" + name + "' has a non-finite origin");
      if (!std::isfinite(j->axis.x) || !std::isfinite(j->axis.y) || !std::isfinite(j->axis.z)) {
        fail("joint '" + name + "' has a non-finite axis");
      }
    }
    for (const auto& [name, l] : urdf_.links_) {
      for (const auto& c : l->collision_array) {
        if (c && !finite(c->origin)) fail("link '" + name + "' has a collision origin that is not finite");
      }
    }
  }

  static bool hasRotation(const urdf::Pose& p) {
    const auto& r = p.rotation;
    return std::abs(std::abs(r.w) - 1.0) > 1e-9 || std::abs(r.x) > 1e-9 || std::abs(r.y) > 1e-9 ||
           std::abs(r.z) > 1e-9;
  }

  static bool axisIs(const urdf::Vector3& a, double x, double y, double z) {
    return std::abs(a.x - x) < 1e-9 && std::abs(a.y - y) < 1e-9 && std::abs(a.z - z) < 1e-9;
  }

  void resolveBase() {
    Eigen::Vector3d offset = Eigen::Vector3d::Zero();
    auto addOrigin = [&](const urdf::JointConstSharedPtr& j, const std::string& role) {
      if (hasRotation(j->parent_to_joint_origin_transform)) {
        fail("base " + role + " '" + j->name + "' has a rotated origin; the base motion must be in the ground plane");
      }
      const auto& p = j->parent_to_joint_origin_transform.position;
      offset += Eigen::Vector3d(p.x, p.y, p.z);
    };
    if (d_.planarJoint) {
      const auto j = joint(*d_.planarJoint, "base joint");
      if (j->type != urdf::Joint::PLANAR) fail("base joint '" + j->name + "' is not a planar joint");
      if (!axisIs(j->axis, 0, 0, 1)) fail("base joint '" + j->name + "' must have axis (0 0 1): it moves in the ground plane");
      addOrigin(j, "joint");
      parts_.baseJointNames = {j->name};
      parts_.baseLinkName = j->child_link_name;
      baseJoints_.insert(j->name);
    } else {
      const auto& names = *d_.baseJoints;
      const auto jx = joint(names.x, "base x joint");
      const auto jy = joint(names.y, "base y joint");
      const auto jyaw = joint(names.yaw, "base yaw joint");
      if (jx->type != urdf::Joint::PRISMATIC || !axisIs(jx->axis, 1, 0, 0)) {
        fail("base x joint '" + jx->name + "' must be prismatic with axis (1 0 0)");
      }
      if (jy->type != urdf::Joint::PRISMATIC || !axisIs(jy->axis, 0, 1, 0)) {
        fail("base y joint '" + jy->name + "' must be prismatic with axis (0 1 0)");
      }
      if ((jyaw->type != urdf::Joint::REVOLUTE && jyaw->type != urdf::Joint::CONTINUOUS) ||
          !axisIs(jyaw->axis, 0, 0, 1)) {
        fail("base yaw joint '" + jyaw->name + "' must be revolute or continuous with axis (0 0 1)");
      }
      if (jx->child_link_name != jy->parent_link_name || jy->child_link_name != jyaw->parent_link_name) {
        fail("base joints must form a chain x → y → yaw ('" + jx->name + "' → '" + jy->name + "' → '" +
             jyaw->name + "')");
      }
      addOrigin(jx, "x joint");
      addOrigin(jy, "y joint");
      addOrigin(jyaw, "yaw joint");
      parts_.baseJointNames = {jx->name, jy->name, jyaw->name};
      parts_.baseLinkName = jyaw->child_link_name;
      baseJoints_ = {jx->name, jy->name, jyaw->name};
    }
    parts_.baseOffset = Pose::Identity();
    parts_.baseOffset.translation() = offset;
  }

  void resolveArmChain() {
    const auto root = link(d_.armRootLink, "arm.root_link");
    const auto tip = link(d_.tipLink, "arm.tip_link");
    // Walk tip → root; every joint on the way is part of the arm chain.
    std::vector<urdf::JointConstSharedPtr> chain;
    for (auto l = tip; l->name != root->name;) {
      const auto j = l->parent_joint;
      if (!j) {
        fail("no kinematic chain from arm root '" + root->name + "' to tip '" + tip->name + "': '" + tip->name +
             "' is not below '" + root->name + "'");
      }
      chain.push_back(j);
      l = urdf_.getLink(j->parent_link_name);
    }
    std::reverse(chain.begin(), chain.end());
    for (const auto& j : chain) {
      if (j->mimic) fail("arm joint '" + j->name + "' is a mimic joint; mimic joints are not supported");
      switch (j->type) {
        case urdf::Joint::REVOLUTE:
        case urdf::Joint::CONTINUOUS:
        {
          const int index = static_cast<int>(chainIndex_.size()) + 1;
          chainIndex_.emplace(j->name, index);
          break;
        }
        case urdf::Joint::FIXED:
          break;
        default:
          fail("arm joint '" + j->name + "' is " + jointTypeName(j->type) +
               "; only revolute, continuous and fixed joints may form the arm");
      }
    }
    if (chainIndex_.empty()) fail("the arm chain from '" + root->name + "' to '" + tip->name + "' has no movable joint");
    if (static_cast<int>(chainIndex_.size()) > kMaxArmJoints) {
      fail("the arm chain has " + std::to_string(chainIndex_.size()) + " movable joints; at most " +
           std::to_string(kMaxArmJoints) + " are supported");
    }
    // The arm must be mounted rigidly on the base link.
    for (auto l = root; l->name != parts_.baseLinkName;) {
      const auto j = l->parent_joint;
      if (!j) fail("arm root '" + root->name + "' is not attached to the base link '" + parts_.baseLinkName + "'");
      if (j->type != urdf::Joint::FIXED) {
        fail("joint '" + j->name + "' between the base link and the arm root is movable; the arm must be mounted rigidly");
      }
      l = urdf_.getLink(j->parent_link_name);
    }
    parts_.armJoints.resize(chainIndex_.size());
    parts_.armRootLinkName = root->name;
    parts_.tipLinkName = tip->name;
  }

  static std::string jointTypeName(int type) {
    switch (type) {
      case urdf::Joint::PRISMATIC: return "prismatic";
      case urdf::Joint::PLANAR: return "planar";
      case urdf::Joint::FLOATING: return "floating";
      default: return "of unknown type";
    }
  }

  void walkLinks(const std::string& linkName, int frame, const Pose& offset) {
    const auto l = urdf_.getLink(linkName);
    RobotLink robotLink;
    robotLink.name = linkName;
    robotLink.frame = frame;
    robotLink.offset = offset;
    robotLink.shapes = shapesOf(*l);
    parts_.links.push_back(std::move(robotLink));
    visited_.insert(linkName);
    if (linkName == d_.tipLink) parts_.tipOffset = offset;

    for (const auto& j : l->child_joints) {
      const Pose origin = toPose(j->parent_to_joint_origin_transform);
      const auto chain = chainIndex_.find(j->name);
      if (chain != chainIndex_.end()) {
        if (chain->second != frame + 1) fail("arm joint '" + j->name + "' is out of order in the chain");
        parts_.armJoints[static_cast<std::size_t>(chain->second - 1)] = armJointOf(*j, offset * origin);
        walkLinks(j->child_link_name, chain->second, Pose::Identity());
      } else {
        if (j->type != urdf::Joint::FIXED) parts_.passiveJoints.push_back(j->name);
        walkLinks(j->child_link_name, frame, offset * origin);
      }
    }
  }

  ArmJoint armJointOf(const urdf::Joint& j, const Pose& origin) const {
    ArmJoint a;
    a.name = j.name;
    a.origin = origin;
    Eigen::Vector3d axis(j.axis.x, j.axis.y, j.axis.z);
    if (axis.norm() < 1e-9) fail("arm joint '" + j.name + "' has a zero axis");
    a.axis = axis.normalized();
    a.axisKind = JointAxis::General;
    for (int k = 0; k < 3; ++k) {
      if (std::abs(std::abs(a.axis[k]) - 1.0) < 1e-12) {
        a.axisKind = static_cast<JointAxis>(k);
        a.axisSign = a.axis[k] > 0 ? 1.0 : -1.0;
        a.axis = Eigen::Vector3d::Unit(k) * a.axisSign;
      }
    }
    a.continuous = j.type == urdf::Joint::CONTINUOUS;
    if (!j.limits) fail("arm joint '" + j.name + "' has no <limit>: its velocity limit is needed");
    if (a.continuous) {
      a.lower = -std::numbers::pi;
      a.upper = std::numbers::pi;
    } else {
      a.lower = j.limits->lower;
      a.upper = j.limits->upper;
      if (!std::isfinite(a.lower) || !std::isfinite(a.upper)) fail("arm joint '" + j.name + "' has non-finite limits");
      if (a.lower >= a.upper) {
        fail("arm joint '" + j.name + "' has lower limit " + std::to_string(a.lower) + " ≥ upper limit " +
             std::to_string(a.upper));
      }
    }
    a.maxVelocity = j.limits->velocity;
    if (!(a.maxVelocity > 0.0) || !std::isfinite(a.maxVelocity)) {
      fail("arm joint '" + j.name + "' has velocity limit " + std::to_string(a.maxVelocity) + "; it must be > 0");
    }
    return a;
  }

  std::vector<CollisionShape> shapesOf(const urdf::Link& l) {
    std::vector<CollisionShape> shapes;
    for (const auto& c : l.collision_array) {
      if (!c || !c->geometry) continue;
      CollisionShape s;
      s.origin = toPose(c->origin);
      const auto& g = *c->geometry;
      auto positive = [&](double v, const char* what) {
        if (!(v > 0.0) || !std::isfinite(v)) {
          fail("link '" + l.name + "' has a collision " + what + " of " + std::to_string(v) + "; it must be > 0");
        }
      };
      switch (g.type) {
        case urdf::Geometry::BOX: {
          const auto& box = static_cast<const urdf::Box&>(g);
          positive(box.dim.x, "box size x");
          positive(box.dim.y, "box size y");
          positive(box.dim.z, "box size z");
          s.type = CollisionShape::Type::Box;
          s.size = Eigen::Vector3d(box.dim.x, box.dim.y, box.dim.z);
          break;
        }
        case urdf::Geometry::CYLINDER: {
          const auto& cyl = static_cast<const urdf::Cylinder&>(g);
          positive(cyl.radius, "cylinder radius");
          positive(cyl.length, "cylinder length");
          s.type = CollisionShape::Type::Cylinder;
          s.size = Eigen::Vector3d(cyl.radius, cyl.length, 0.0);
          break;
        }
        case urdf::Geometry::SPHERE: {
          const auto& sph = static_cast<const urdf::Sphere&>(g);
          positive(sph.radius, "sphere radius");
          s.type = CollisionShape::Type::Sphere;
          s.size = Eigen::Vector3d(sph.radius, 0.0, 0.0);
          break;
        }
        case urdf::Geometry::MESH: {
          const auto& mesh = static_cast<const urdf::Mesh&>(g);
          s.type = CollisionShape::Type::Mesh;
          s.mesh = meshOf(l.name, mesh);
          break;
        }
      }
      shapes.push_back(s);
    }
    return shapes;
  }

  /// Meshes are loaded (and their hulls built) once per file, scale and representation.
  std::shared_ptr<const CollisionMesh> meshOf(const std::string& linkName, const urdf::Mesh& m) {
    const std::string uri = m.filename;
    const std::string where = "link '" + linkName + "' mesh '" + uri + "': ";
    if (uri.empty()) fail("link '" + linkName + "' has a mesh without a filename");
    const Eigen::Vector3d scale(m.scale.x, m.scale.y, m.scale.z);
    if (!scale.allFinite() || (scale.array() == 0.0).any()) {
      fail(where + "scale must be finite and non-zero in every axis");
    }
    const bool triangles = std::find(d_.triangleMeshLinks.begin(), d_.triangleMeshLinks.end(), linkName) !=
                           d_.triangleMeshLinks.end();
    std::ostringstream key;
    key.precision(17);
    key << uri << '|' << scale.x() << ',' << scale.y() << ',' << scale.z() << '|' << triangles;
    if (const auto it = meshes_.find(key.str()); it != meshes_.end()) return it->second;
    try {
      CollisionMesh mesh = importMesh(resources_.read(uri), uri, scale);
      auto shared = std::make_shared<const CollisionMesh>(triangles ? std::move(mesh) : convexHullOf(mesh));
      meshes_.emplace(key.str(), shared);
      return shared;
    } catch (const ModelError& e) {
      fail(where + e.what());
    }
  }

  /// Pairs the SRDF disables (MoveIt's semantics: disable_collisions and
  /// disable_default_collisions, then enable_collisions takes pairs back). Links of the URDF
  /// outside the robot's body carry no geometry and are skipped; unknown links are errors.
  void applySrdf() {
    if (!d_.srdf) return;
    std::string text;
    try {
      text = resources_.read(*d_.srdf);
    } catch (const ModelError& e) {
      throw ModelError(d_.sourcePath.string() + ": srdf: " + e.what());
    }
    const SrdfCollisionRules rules = parseSrdf(text, *d_.srdf);
    const auto index = [&](const std::string& name) {
      const int i = indexOfLink(name);
      if (i < 0 && !urdf_.getLink(name)) {
        throw ModelError(*d_.srdf + ": link '" + name + "' is not a link of the URDF " + source_);
      }
      return i;
    };
    std::set<std::pair<int, int>> allowed(parts_.allowedCollisions.begin(), parts_.allowedCollisions.end());
    std::set<std::pair<int, int>> enabled;
    for (const auto& [a, b] : rules.enabled) {
      const int i = index(a), j = index(b);
      if (i >= 0 && j >= 0) enabled.emplace(std::min(i, j), std::max(i, j));
    }
    const auto allow = [&](int i, int j) {
      if (i < 0 || j < 0 || i == j) return;
      const std::pair<int, int> pair(std::min(i, j), std::max(i, j));
      if (!enabled.count(pair)) allowed.insert(pair);
    };
    for (const auto& pair : rules.disabled) allow(index(pair.link1), index(pair.link2));
    for (const auto& name : rules.disabledDefaultLinks) {
      const int i = index(name);
      for (int j = 0; j < static_cast<int>(parts_.links.size()); ++j) allow(i, j);
    }
    parts_.allowedCollisions.assign(allowed.begin(), allowed.end());
  }

  int indexOfLink(const std::string& name) const {
    for (std::size_t i = 0; i < parts_.links.size(); ++i) {
      if (parts_.links[i].name == name) return static_cast<int>(i);
    }
    return -1;
  }

  void checkNothingOutsideRobot() const {
    for (const auto& [name, l] : urdf_.links_) {
      if (!visited_.count(name) && !l->collision_array.empty()) {
        fail("link '" + name + "' has collision geometry but is not carried by the base link '" +
             parts_.baseLinkName + "'");
      }
    }
  }

  void finishArm() {
    const int n = static_cast<int>(parts_.armJoints.size());
    const auto& accelerations = d_.armAccelerations;
    if (accelerations.size() > 1 && static_cast<int>(accelerations.size()) != n) {
      fail("arm.max_joint_acceleration has " + std::to_string(accelerations.size()) + " values but the arm has " +
           std::to_string(n) + " joints (give one value or one per joint)");
    }
    for (int k = 0; k < n && !accelerations.empty(); ++k) {
      parts_.armJoints[static_cast<std::size_t>(k)].maxAcceleration = accelerations[accelerations.size() == 1 ? 0 : static_cast<std::size_t>(k)];
    }
    parts_.neutral.resize(n);
    if (d_.neutral) {
      if (static_cast<int>(d_.neutral->size()) != n) {
        fail("arm.neutral has " + std::to_string(d_.neutral->size()) + " values but the arm has " + std::to_string(n) +
             " joints");
      }
      for (int k = 0; k < n; ++k) {
        const auto& a = parts_.armJoints[static_cast<std::size_t>(k)];
        const double v = (*d_.neutral)[static_cast<std::size_t>(k)];
        if (!a.continuous && (v < a.lower || v > a.upper)) {
          fail("arm.neutral[" + std::to_string(k) + "] = " + std::to_string(v) + " is outside the limits of joint '" +
               a.name + "'");
        }
        parts_.neutral[k] = v;
      }
    } else {
      for (int k = 0; k < n; ++k) {
        const auto& a = parts_.armJoints[static_cast<std::size_t>(k)];
        parts_.neutral[k] = (a.lower <= 0.0 && a.upper >= 0.0) ? 0.0 : 0.5 * (a.lower + a.upper);
      }
    }
    if (d_.nominalReach) {
      parts_.nominalReach = *d_.nominalReach;
    } else {
      // Upper bound on the distance from the first joint to the tip: the summed link offsets.
      double reach = parts_.tipOffset.translation().norm();
      for (int k = 1; k < n; ++k) reach += parts_.armJoints[static_cast<std::size_t>(k)].origin.translation().norm();
      parts_.nominalReach = reach;
    }
  }

  int linkIndexOrFail(const std::string& name, const std::string& what) const {
    const int i = indexOfLink(name);
    if (i < 0) fail(what + " names link '" + name + "', which is not part of the robot (links: " + linkList() + ")");
    return i;
  }

  void resolveLinkLists() {
    for (const auto& g : d_.graspLinks) parts_.graspLinks.push_back(linkIndexOrFail(g, "grasp_links"));
    for (const auto& name : d_.triangleMeshLinks) linkIndexOrFail(name, "triangle_mesh_links");
    for (const auto& [a, b] : d_.allowedCollisions) {
      const int i = linkIndexOrFail(a, "allowed_collisions");
      const int j = linkIndexOrFail(b, "allowed_collisions");
      parts_.allowedCollisions.emplace_back(std::min(i, j), std::max(i, j));
    }
  }

  const RobotDescription& d_;
  const urdf::ModelInterface& urdf_;
  std::string source_;
  const RobotResources& resources_;
  std::map<std::string, std::shared_ptr<const CollisionMesh>> meshes_;
  RobotModel::Parts parts_;
  std::set<std::string> baseJoints_;
  std::map<std::string, int> chainIndex_;
  std::set<std::string> visited_;
};

}  // namespace

std::shared_ptr<const RobotModel> buildRobotModel(const RobotDescription& description, const std::string& urdfText,
                                                  const std::string& urdfSourceName, const RobotResources& resources) {
  const auto urdf = parseUrdf(urdfText, urdfSourceName);
  Builder builder(description, *urdf, urdfSourceName, resources);
  return std::make_shared<const RobotModel>(builder.build());
}

std::shared_ptr<const RobotModel> loadRobotModel(const std::filesystem::path& descriptionPath, RobotFiles* files) {
  const auto yaml = io::readTextFile(descriptionPath);
  if (!yaml) throw ModelError(descriptionPath.string() + ": cannot open robot description");
  const RobotDescription description = parseRobotDescription(*yaml, descriptionPath.parent_path(), descriptionPath.string());
  const auto text = io::readTextFile(description.urdfPath);
  if (!text) {
    throw ModelError(descriptionPath.string() + ": cannot open URDF '" + description.urdfPath.string() + "'");
  }
  const FileRobotResources onDisk(description.baseDirectory, description.packages);
  const RecordingRobotResources recording(onDisk);
  auto model = buildRobotModel(description, *text, description.urdfPath.string(), recording);
  if (files) *files = RobotFiles{*yaml, *text, recording.files()};
  return model;
}

}  // namespace m3plan::model
