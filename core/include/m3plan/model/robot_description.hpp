#pragma once
/// \file
/// \brief The robot description file: what a URDF does not say but the planner needs.
///
/// Format (YAML, documented in docs/robot-description.md):
/// \code
/// name: ur5_omni
/// urdf: ur5_omni.urdf            # relative to this file
/// base:
///   planar_joint: base_planar    # a URDF planar joint with axis z, or
///   # joints: {x: base_x, y: base_y, yaw: base_yaw}
///   footprint: {length: 0.8, width: 0.6}   # [m], rectangle centred at the base origin
///   max_linear_velocity: 1.0     # [m/s]
///   max_angular_velocity: 1.0    # [rad/s]
/// arm:
///   root_link: ur5_base_link
///   tip_link: tool0
///   nominal_reach: 0.85          # [m], optional
///   neutral: [0, -1.57, 1.57, -1.57, -1.57, 0]   # [rad], optional IK seed
/// grasp_links: [tool0, wrist_3_link]
/// allowed_collisions: [[base_link, ur5_base_link]]
/// srdf: ur5_omni.srdf            # optional: MoveIt's disabled collision pairs
/// packages: {ur_description: ../ur_description}   # optional: package:// roots
/// triangle_mesh_links: [gripper] # optional: meshes checked triangle by triangle, not as hulls
/// \endcode

#include <array>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace m3plan::model {

/// \brief Names of the three URDF joints driving a holonomic base (prismatic x, prismatic y,
/// revolute yaw), as an alternative to one planar joint.
struct BaseJointNames {
  std::string x;
  std::string y;
  std::string yaw;
};

/// \brief The parsed description file, before it is checked against its URDF.
struct RobotDescription {
  /// \brief Robot name, unique within a team.
  std::string name;
  /// \brief Absolute path of the URDF (resolved relative to the description file).
  std::filesystem::path urdfPath;
  /// \brief The description file itself (for messages).
  std::filesystem::path sourcePath;
  /// \brief Directory relative references (meshes, the SRDF, packages) are resolved against.
  std::filesystem::path baseDirectory;
  /// \brief A URDF `planar` joint driving the base (exclusive with baseJoints).
  std::optional<std::string> planarJoint;
  /// \brief Three URDF joints driving the base (exclusive with planarJoint).
  std::optional<BaseJointNames> baseJoints;
  /// \brief Base footprint length along base x [m] (> 0).
  double footprintLength = 0.0;
  /// \brief Base footprint width along base y [m] (> 0).
  double footprintWidth = 0.0;
  /// \brief Base speed limit [m/s]. Default 1.0.
  double maxLinearVelocity = 1.0;
  /// \brief Base yaw-rate limit [rad/s]. Default 1.0.
  double maxAngularVelocity = 1.0;
  /// \brief Base acceleration limit [m/s²] (norm of the planar acceleration). Default 0.5.
  double maxLinearAcceleration = 0.5;
  /// \brief Base yaw acceleration limit [rad/s²]. Default 1.0.
  double maxAngularAcceleration = 1.0;
  /// \brief Arm joint acceleration limits [rad/s²] (URDF has none): one value for every joint or
  /// one per joint; empty = 2.0 for every joint.
  std::vector<double> armAccelerations;
  /// \brief First link of the arm chain (the arm's mounting link).
  std::string armRootLink;
  /// \brief Last link of the arm chain (the end effector / grasp frame).
  std::string tipLink;
  /// \brief Nominal reach of the arm [m]; computed from the chain when absent.
  std::optional<double> nominalReach;
  /// \brief Neutral arm configuration [rad] used as IK seed; mid-range when absent.
  std::optional<std::vector<double>> neutral;
  /// \brief Links allowed to touch the carried object.
  std::vector<std::string> graspLinks;
  /// \brief Link pairs of this robot excluded from self-collision checks (adjacent links are
  /// always excluded).
  std::vector<std::pair<std::string, std::string>> allowedCollisions;
  /// \brief SRDF whose disabled collision pairs add to allowedCollisions (reference as written,
  /// resolved like a mesh URI).
  std::optional<std::string> srdf;
  /// \brief `package://NAME/…` roots: NAME → directory (resolved against baseDirectory).
  std::map<std::string, std::filesystem::path> packages;
  /// \brief Links whose meshes are checked as triangle meshes instead of convex hulls.
  std::vector<std::string> triangleMeshLinks;
};

/// \brief Reads and checks a description file (syntax, required keys, types, ranges, unknown
/// keys). Throws ModelError naming the file and the key at fault.
RobotDescription loadRobotDescription(const std::filesystem::path& path);

/// \brief Parses description YAML text; relative paths are resolved against `baseDirectory`.
RobotDescription parseRobotDescription(const std::string& yamlText,
                                       const std::filesystem::path& baseDirectory,
                                       const std::string& sourceName);

}  // namespace m3plan::model
