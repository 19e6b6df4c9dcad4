#pragma once
/// \file
/// \brief RobotModel: an immutable mobile manipulator (holonomic base + revolute arm).
///
/// Configuration layout (paper, Table II): q = (q_b, q_a) with q_b = (x [m], y [m], yaw [rad]) and
/// q_a the arm joints from root to tip. The model is built once from a URDF and its description
/// and is then shared read-only by every thread (Pinocchio's Model/Data split); per-call scratch
/// lives in kinematics::KinematicsWorkspace.

#include <filesystem>
#include <memory>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "m3plan/math/joint_vector.hpp"
#include "m3plan/math/pose.hpp"
#include "m3plan/model/arm_joint.hpp"
#include "m3plan/model/robot_description.hpp"
#include "m3plan/model/robot_link.hpp"

namespace m3plan::model {

/// \brief An immutable mobile-manipulator model. Create with loadRobotModel().
class RobotModel {
 public:
  /// \brief Everything a model consists of; validated by the RobotModel constructor.
  struct Parts {
    std::string name;
    std::string baseLinkName;
    std::vector<std::string> baseJointNames;  ///< planar: one name; three-joint base: x, y, yaw
    Pose baseOffset = Pose::Identity();       ///< constant transform before the base motion
    std::vector<ArmJoint> armJoints;
    Pose tipOffset = Pose::Identity();  ///< tip link in the frame of the last arm joint
    std::string tipLinkName;
    std::string armRootLinkName;
    std::vector<RobotLink> links;
    std::vector<std::string> passiveJoints;
    double footprintLength = 0.0;
    double footprintWidth = 0.0;
    double maxLinearVelocity = 0.0;
    double maxAngularVelocity = 0.0;
    double maxLinearAcceleration = 0.0;
    double maxAngularAcceleration = 0.0;
    double nominalReach = 0.0;
    JointVector neutral;
    std::vector<int> graspLinks;
    std::vector<std::pair<int, int>> allowedCollisions;
    std::filesystem::path descriptionPath;
  };

  /// \brief Takes validated parts (see loadRobotModel); throws ModelError on inconsistency.
  explicit RobotModel(Parts parts);

  /// \brief Robot name from the description.
  const std::string& name() const { return parts_.name; }
  /// \brief Number of arm joints n_a.
  int armDof() const { return static_cast<int>(parts_.armJoints.size()); }
  /// \brief Whole-robot DOF n_b + n_a = 3 + n_a.
  int dof() const { return kBaseDof + armDof(); }
  /// \brief Arm joints from root to tip.
  const std::vector<ArmJoint>& armJoints() const { return parts_.armJoints; }
  /// \brief Name of configuration coordinate i (base coordinates first, then arm joints).
  const std::string& coordinateName(int i) const { return coordinateNames_[static_cast<std::size_t>(i)]; }
  /// \brief All coordinate names in configuration order.
  const std::vector<std::string>& coordinateNames() const { return coordinateNames_; }
  /// \brief Constant transform from the base motion frame to the base link's frame origin.
  const Pose& baseOffset() const { return parts_.baseOffset; }
  /// \brief Tip (end-effector) link in the frame of the last arm joint.
  const Pose& tipOffset() const { return parts_.tipOffset; }
  /// \brief Links with their frames and collision geometry.
  const std::vector<RobotLink>& links() const { return parts_.links; }
  /// \brief Index of a link by name, or −1.
  int linkIndex(const std::string& linkName) const;
  /// \brief Name of the base link (the child of the base joint).
  const std::string& baseLinkName() const { return parts_.baseLinkName; }
  /// \brief Name of the end-effector link.
  const std::string& tipLinkName() const { return parts_.tipLinkName; }
  /// \brief Name of the arm's root (mounting) link.
  const std::string& armRootLinkName() const { return parts_.armRootLinkName; }
  /// \brief URDF joints driving the base.
  const std::vector<std::string>& baseJointNames() const { return parts_.baseJointNames; }
  /// \brief Movable URDF joints outside the base and arm (wheels, fingers), held at 0.
  const std::vector<std::string>& passiveJoints() const { return parts_.passiveJoints; }
  /// \brief Base footprint length along base x [m].
  double footprintLength() const { return parts_.footprintLength; }
  /// \brief Base footprint width along base y [m].
  double footprintWidth() const { return parts_.footprintWidth; }
  /// \brief Base speed limit [m/s].
  double maxLinearVelocity() const { return parts_.maxLinearVelocity; }
  /// \brief Base yaw-rate limit [rad/s].
  double maxAngularVelocity() const { return parts_.maxAngularVelocity; }
  /// \brief Base acceleration limit [m/s²] (norm of the planar acceleration).
  double maxLinearAcceleration() const { return parts_.maxLinearAcceleration; }
  /// \brief Base yaw acceleration limit [rad/s²].
  double maxAngularAcceleration() const { return parts_.maxAngularAcceleration; }
  /// \brief Arm reach [m] (description value, or the chain's summed link lengths).
  double nominalReach() const { return parts_.nominalReach; }
  /// \brief Neutral arm configuration (size n_a), within limits.
  const JointVector& neutralArmConfiguration() const { return parts_.neutral; }
  /// \brief Link indices allowed to touch the carried object.
  const std::vector<int>& graspLinks() const { return parts_.graspLinks; }
  /// \brief Link index pairs (i < j) excluded from self-collision checks.
  const std::vector<std::pair<int, int>>& allowedCollisions() const { return parts_.allowedCollisions; }
  /// \brief The description file this model was loaded from (may be empty).
  const std::filesystem::path& descriptionPath() const { return parts_.descriptionPath; }

  /// \brief True when every arm joint of q (size dof()) is within its limits (± tolerance).
  bool withinLimits(const JointVector& q, double tolerance = 1e-9) const;
  /// \brief Clamps the arm joints of q into their limits and wraps continuous joints (the base
  /// is left as it is: x, y and yaw are unbounded).
  void enforceLimits(JointVector& q) const;
  /// \brief Sets the arm joints of q (size dof()) to uniformly random in-limit values drawn from
  /// `rng`, joint by joint from the root; the base is left as it is.
  void randomizeArm(JointVector& q, std::mt19937_64& rng) const;
  /// \brief A whole-robot configuration at base pose (x, y, yaw) with the neutral arm.
  JointVector neutralConfiguration(double x = 0.0, double y = 0.0, double yaw = 0.0) const;

 private:
  Parts parts_;
  std::vector<std::string> coordinateNames_;
};

class RobotResources;
struct RobotFiles;

/// \brief Loads a robot from its description YAML, the URDF it names and the files those name
/// (meshes, the SRDF; see FileRobotResources). Throws ModelError with a message naming the file
/// and the link, joint or key at fault. `files`, when given, receives everything read (what a
/// client uploads to the server for this model).
std::shared_ptr<const RobotModel> loadRobotModel(const std::filesystem::path& descriptionPath,
                                                 RobotFiles* files = nullptr);

/// \brief Builds a model from a parsed description and URDF text, reading meshes and the SRDF
/// through `resources` (UploadedRobotResources for a request's files). `urdfSourceName` labels
/// the URDF in messages.
std::shared_ptr<const RobotModel> buildRobotModel(const RobotDescription& description,
                                                  const std::string& urdfText,
                                                  const std::string& urdfSourceName,
                                                  const RobotResources& resources);

}  // namespace m3plan::model
