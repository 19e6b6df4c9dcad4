#pragma once
/// \file
/// \brief Full check of a composite configuration c = (q_1 … q_n, t_obj) (paper, Table II): the
/// closed chain (Eq. (5)), joint limits, workspace, and every collision pair.

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "m3plan/collision/scene_collision_checker.hpp"
#include "m3plan/kinematics/kinematics_workspace.hpp"
#include "m3plan/world/pose_bounds.hpp"
#include "m3plan/world/problem.hpp"

namespace m3plan::collision {

/// \brief What can be wrong with a composite configuration.
enum class StateFault {
  BadConfiguration,      ///< wrong size or non-finite values
  JointLimits,           ///< an arm joint outside its limits
  ClosedChain,           ///< FK(q_i) differs from the grasp pose by more than the tolerance
  ObjectOutOfBounds,     ///< t_obj outside the problem's pose bounds
  BaseOutOfWorkspace,    ///< a base outside the environment's workspace
  ObjectCollision,       ///< object vs environment
  EnvironmentCollision,  ///< robot link vs environment
  SelfCollision,         ///< two links of one robot
  RobotRobotCollision,   ///< links of two robots
  RobotObjectCollision,  ///< a robot link other than a grasp link vs the object
};

/// \brief Name of a StateFault (snake_case, stable: used in reports and on the wire).
const char* toString(StateFault fault);

/// \brief One problem found, with the robot(s) involved and a sentence saying what.
struct StateIssue {
  StateFault fault;
  int robot = -1;       ///< −1 when the object alone is at fault
  int otherRobot = -1;  ///< for RobotRobotCollision
  std::string message;  ///< e.g. "robot 'r1' (ur5_omni): link 'forearm_link' collides with the environment"
};

/// \brief The result of checkCompositeState.
struct StateReport {
  std::vector<StateIssue> issues;
  /// \brief Largest ‖p_e,i − p_g,i‖ over robots [m].
  double maxPositionResidual = 0.0;
  /// \brief Largest rotation angle between tip and grasp over robots [rad].
  double maxOrientationResidual = 0.0;
  /// \brief True when no issue was found.
  bool valid() const { return issues.empty(); }
  /// \brief All messages joined by "; ".
  std::string summary() const;
};

/// \brief Per-thread scratch for state checks: one kinematics workspace per robot.
struct TeamWorkspace {
  explicit TeamWorkspace(const model::Team& team);
  std::vector<kinematics::KinematicsWorkspace> robots;
};

/// \brief The first pair (i, j), i < j, of robots in contact when every robot i stands at
/// configurations[i] (link poses are left in ws); nothing when no two robots touch.
std::optional<std::pair<int, int>> firstRobotPairContact(const SceneCollisionChecker& checker,
                                                         const std::vector<JointVector>& configurations,
                                                         TeamWorkspace& ws);

/// \brief Checks c = (configurations, objectPose) completely and reports every issue found
/// (not just the first). `closedChainTolerance` applies to position [m] and orientation [rad];
/// `bounds` may be null to skip the object-bounds check.
StateReport checkCompositeState(const SceneCollisionChecker& checker, const Pose& objectPose,
                                const std::vector<JointVector>& configurations, double closedChainTolerance,
                                const world::PoseBounds* bounds, TeamWorkspace& ws);

/// \brief Validates a loaded problem: the start must pass checkCompositeState, the goal object
/// pose must be in bounds and collision-free. Throws world::WorldError naming the problem file,
/// the robot and the reason.
void validateProblem(const world::Problem& problem, const SceneCollisionChecker& checker,
                     double closedChainTolerance = 0.005);

}  // namespace m3plan::collision
