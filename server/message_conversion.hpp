#pragma once
/// \file
/// \brief The one place where m3plan.v1 messages and core types meet. Reading functions check
/// what they read and throw ServiceError(INVALID_ARGUMENT) naming the field path, e.g.
/// `start_configurations[1]: 8 values, robot 'r2' (ur5_omni) has 9 coordinates`.

#include <string>
#include <vector>

#include "m3plan/math/pose.hpp"
#include "m3plan/model/robot_resources.hpp"
#include "m3plan/planning/plan_progress.hpp"
#include "m3plan/planning/plan_result.hpp"
#include "m3plan/world/pose_bounds.hpp"
#include "m3plan/world/problem.hpp"
#include "m3plan/v1/planner.pb.h"
#include "model_store.hpp"

namespace m3plan::server {

/// \brief A pose message: finite, with a unit quaternion (an unset orientation is the identity).
Pose readPose(const v1::Pose& message, const std::string& field);
void writePose(const Pose& pose, v1::Pose* message);

/// \brief Six lower and six upper values, each lower ≤ upper.
world::PoseBounds readBounds(const v1::PoseBounds& message, const std::string& field);
void writeBounds(const world::PoseBounds& bounds, v1::PoseBounds* message);

/// \brief A configuration of `robot` (team member `member`): exactly its coordinate count, finite.
JointVector readConfiguration(const v1::JointPositions& message, const model::RobotModel& robot,
                              const std::string& member, const std::string& field);
void writeConfiguration(const JointVector& q, v1::JointPositions* message);

/// \brief An axis-aligned box, min below max.
Eigen::AlignedBox3d readBox(const v1::Box3& message, const std::string& field);
void writeBox(const Eigen::AlignedBox3d& box, v1::Box3* message);

/// \brief What identifies an environment's content (for its ID) and how to build it.
struct EnvironmentBuild {
  std::string contentKey;
  std::function<std::shared_ptr<const world::Environment>()> build;
};
/// \brief Checks an EnvironmentSource (octree within `maxOctreeBytes` and, by its header,
/// `maxOctreeNodes`; primitives valid).
EnvironmentBuild readEnvironmentSource(const v1::EnvironmentSource& message, const std::string& field,
                                       std::int64_t maxOctreeBytes, std::int64_t maxOctreeNodes);

/// \brief A request's robot model: description, URDF (both required) and files by reference.
model::RobotFiles readRobotSource(const v1::RobotModelSource& message, const std::string& field);
/// \brief The message carrying `files` (what a client uploads for a model it loaded locally).
void writeRobotSource(const model::RobotFiles& files, v1::RobotModelSource* message);

void writeMetric(const redundancy::MetricValue& value, v1::MetricValue* message);
v1::PlanStatus toMessage(planning::PlanStatus status);
v1::PlanPhase toMessage(planning::PlanPhase phase);

/// \brief The plan's path, trajectories (velocities by central differences), metrics with their
/// minimum, 5th percentile and median per robot, validation and timing.
void writePlanResult(const planning::PlanResult& result, v1::PlanObjectPathResponse* response);

void writeRobotInfo(const StoredRobot& robot, v1::RobotInfo* message);
void writeEnvironmentInfo(const StoredEnvironment& environment, v1::EnvironmentInfo* message);
void writeProblemInfo(const StoredProblem& problem, v1::ProblemInfo* message);

/// \brief The q = (x, y, yaw, q_a) paths of a response's trajectories, per waypoint and robot, and
/// the object path: what validateCompositePath reads (checks the shapes against the problem).
struct CompositePath {
  std::vector<Pose> objectPath;
  std::vector<std::vector<JointVector>> configurations;  ///< [waypoint][robot]
};
CompositePath readCompositePath(const v1::PlanObjectPathResponse& response, const world::Problem& problem);

}  // namespace m3plan::server
