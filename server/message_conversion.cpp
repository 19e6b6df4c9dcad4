#include "message_conversion.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "m3plan/world/obstacle_primitive.hpp"
#include "service_error.hpp"

namespace m3plan::server {
namespace {

[[noreturn]] void invalid(const std::string& field, const std::string& what) {
  throw ServiceError(ErrorCode::InvalidArgument, field + ": " + what);
}

void requireFinite(double v, const std::string& field) {
  if (!std::isfinite(v)) invalid(field, "must be a finite number");
}

std::string number(double v) {
  std::ostringstream out;
  out.precision(17);
  out << v;
  return out.str();
}

}  // namespace

Pose readPose(const v1::Pose& message, const std::string& field) {
  const auto& p = message.position();
  requireFinite(p.x(), field + ".position.x");
  requireFinite(p.y(), field + ".position.y");
  requireFinite(p.z(), field + ".position.z");
  Pose pose = Pose::Identity();
  pose.translation() = Eigen::Vector3d(p.x(), p.y(), p.z());
  if (message.has_orientation()) {
    const auto& o = message.orientation();
    for (double v : {o.x(), o.y(), o.z(), o.w()}) requireFinite(v, field + ".orientation");
    Eigen::Quaterniond q(o.w(), o.x(), o.y(), o.z());
    const double norm = q.norm();
    if (norm == 0.0) invalid(field + ".orientation", "all zero: leave it unset for the identity");
    if (std::abs(norm - 1.0) > 1e-3) {
      invalid(field + ".orientation", "not a unit quaternion (norm " + number(norm) + ")");
    }
    pose.linear() = q.normalized().toRotationMatrix();
  }
  return pose;
}

void writePose(const Pose& pose, v1::Pose* message) {
  auto* p = message->mutable_position();
  p->set_x(pose.translation().x());
  p->set_y(pose.translation().y());
  p->set_z(pose.translation().z());
  const Eigen::Quaterniond q(pose.linear());
  auto* o = message->mutable_orientation();
  o->set_x(q.x());
  o->set_y(q.y());
  o->set_z(q.z());
  o->set_w(q.w());
}

world::PoseBounds readBounds(const v1::PoseBounds& message, const std::string& field) {
  if (message.lower_size() != 6 || message.upper_size() != 6) {
    invalid(field, "needs 6 lower and 6 upper values (x, y, z, roll, pitch, yaw), got " +
                       std::to_string(message.lower_size()) + " and " + std::to_string(message.upper_size()));
  }
  world::PoseBounds bounds;
  static const char* names[6] = {"x", "y", "z", "roll", "pitch", "yaw"};
  for (int k = 0; k < 6; ++k) {
    const double lo = message.lower(k), hi = message.upper(k);
    requireFinite(lo, field + ".lower[" + std::to_string(k) + "]");
    requireFinite(hi, field + ".upper[" + std::to_string(k) + "]");
    if (!(lo <= hi)) invalid(field, std::string(names[k]) + ": lower " + number(lo) + " is above upper " + number(hi));
    bounds.lower[k] = lo;
    bounds.upper[k] = hi;
  }
  return bounds;
}

void writeBounds(const world::PoseBounds& bounds, v1::PoseBounds* message) {
  for (int k = 0; k < 6; ++k) {
    message->add_lower(bounds.lower[k]);
    message->add_upper(bounds.upper[k]);
  }
}

JointVector readConfiguration(const v1::JointPositions& message, const model::RobotModel& robot,
                              const std::string& member, const std::string& field) {
  if (message.values_size() != robot.dof()) {
    invalid(field, std::to_string(message.values_size()) + " values, robot '" + member + "' (" + robot.name() + ") has " +
                       std::to_string(robot.dof()) + " coordinates");
  }
  JointVector q(robot.dof());
  for (int k = 0; k < robot.dof(); ++k) {
    requireFinite(message.values(k), field + ".values[" + std::to_string(k) + "] (" + robot.coordinateName(k) + ")");
    q[k] = message.values(k);
  }
  return q;
}

void writeConfiguration(const JointVector& q, v1::JointPositions* message) {
  for (int k = 0; k < q.size(); ++k) message->add_values(q[k]);
}

Eigen::AlignedBox3d readBox(const v1::Box3& message, const std::string& field) {
  const Eigen::Vector3d lo(message.min().x(), message.min().y(), message.min().z());
  const Eigen::Vector3d hi(message.max().x(), message.max().y(), message.max().z());
  if (!lo.allFinite() || !hi.allFinite()) invalid(field, "must be finite");
  if (!(lo.array() < hi.array()).all()) invalid(field, "min must be below max in every coordinate");
  return Eigen::AlignedBox3d(lo, hi);
}

void writeBox(const Eigen::AlignedBox3d& box, v1::Box3* message) {
  message->mutable_min()->set_x(box.min().x());
  message->mutable_min()->set_y(box.min().y());
  message->mutable_min()->set_z(box.min().z());
  message->mutable_max()->set_x(box.max().x());
  message->mutable_max()->set_y(box.max().y());
  message->mutable_max()->set_z(box.max().z());
}

model::RobotFiles readRobotSource(const v1::RobotModelSource& message, const std::string& field) {
  if (message.description_yaml().empty()) invalid(field + ".description_yaml", "required");
  if (message.urdf_xml().empty()) invalid(field + ".urdf_xml", "required");
  model::RobotFiles files{message.description_yaml(), message.urdf_xml(), {}};
  for (const auto& [reference, content] : message.files()) {
    if (reference.empty()) invalid(field + ".files", "a file needs its reference (as the URDF writes it) as key");
    files.files.emplace(reference, content);
  }
  return files;
}

void writeRobotSource(const model::RobotFiles& files, v1::RobotModelSource* message) {
  message->set_description_yaml(files.descriptionYaml);
  message->set_urdf_xml(files.urdfXml);
  for (const auto& [reference, content] : files.files) (*message->mutable_files())[reference] = content;
}

EnvironmentBuild readEnvironmentSource(const v1::EnvironmentSource& message, const std::string& field,
                                       std::int64_t maxOctreeBytes, std::int64_t maxOctreeNodes) {
  EnvironmentBuild out;
  const std::string label = field + (message.name().empty() ? "" : " ('" + message.name() + "')");
  if (message.has_octree()) {
    auto bytes = std::make_shared<const std::string>(message.octree());
    if (static_cast<std::int64_t>(bytes->size()) > maxOctreeBytes) {
      throw ServiceError(ErrorCode::ResourceExhausted, field + ".octree: " + std::to_string(bytes->size()) +
                                                           " bytes, the server accepts " + std::to_string(maxOctreeBytes) +
                                                           " (limits.max_octree_bytes)");
    }
    Eigen::AlignedBox3d workspace;  // empty: the octree's bounding box
    out.contentKey = "octree\n" + *bytes;
    if (message.has_workspace()) {
      workspace = readBox(message.workspace(), field + ".workspace");
      out.contentKey += "\nworkspace " + message.workspace().SerializeAsString();
    }
    world::EnvironmentLimits limits;
    limits.maxFileBytes = static_cast<std::uintmax_t>(maxOctreeBytes);
    limits.maxNodes = static_cast<std::uint64_t>(maxOctreeNodes);  // limits.max_octree_nodes
    out.build = [bytes, workspace, label, limits] {
      return world::loadEnvironmentBytes(*bytes, label + ".octree", workspace, limits);
    };
    return out;
  }
  if (!message.has_primitives()) invalid(field, "needs octree bytes or primitives");
  if (!message.has_workspace()) invalid(field + ".workspace", "is required with primitives");
  const auto workspace = readBox(message.workspace(), field + ".workspace");
  const auto& list = message.primitives();
  const double resolution = list.resolution_m();
  if (!(resolution >= 0.005 && resolution <= 5.0)) invalid(field + ".primitives.resolution_m", "must be within [0.005, 5] m");
  const double extent = (workspace.max() - workspace.min()).maxCoeff();
  if (extent / resolution > 20000) invalid(field + ".workspace", "is over 20 000 voxels across at this resolution");
  std::vector<world::ObstaclePrimitive> obstacles;
  for (int i = 0; i < list.obstacles_size(); ++i) {
    const auto& o = list.obstacles(i);
    const std::string where = field + ".primitives.obstacles[" + std::to_string(i) + "]";
    world::ObstaclePrimitive p;
    if (!(o.height_m() > 0.0) || !std::isfinite(o.height_m())) invalid(where + ".height_m", "must be > 0");
    requireFinite(o.z_min_m(), where + ".z_min_m");
    p.height = o.height_m();
    p.zMin = o.z_min_m();
    if (o.has_box()) {
      const auto& b = o.box();
      for (double v : {b.center_x_m(), b.center_y_m(), b.yaw_rad()}) requireFinite(v, where + ".box");
      if (!(b.size_x_m() > 0 && b.size_y_m() > 0) || !std::isfinite(b.size_x_m() + b.size_y_m())) {
        invalid(where + ".box", "size_x_m and size_y_m must be > 0");
      }
      p.type = world::ObstaclePrimitive::Type::Box;
      p.center = {b.center_x_m(), b.center_y_m()};
      p.size = {b.size_x_m(), b.size_y_m()};
      p.yaw = b.yaw_rad();
    } else if (o.has_cylinder()) {
      const auto& c = o.cylinder();
      requireFinite(c.center_x_m(), where + ".cylinder.center_x_m");
      requireFinite(c.center_y_m(), where + ".cylinder.center_y_m");
      if (!(c.radius_m() > 0) || !std::isfinite(c.radius_m())) invalid(where + ".cylinder.radius_m", "must be > 0");
      p.type = world::ObstaclePrimitive::Type::Cylinder;
      p.center = {c.center_x_m(), c.center_y_m()};
      p.radius = c.radius_m();
    } else {
      invalid(where, "needs a box or a cylinder");
    }
    obstacles.push_back(p);
  }
  v1::EnvironmentSource keyed = message;
  keyed.clear_name();
  out.contentKey = "primitives\n" + keyed.SerializeAsString();
  out.build = [obstacles, resolution, workspace, label] {
    return world::buildEnvironment(obstacles, resolution, workspace, "primitives of " + label);
  };
  return out;
}

void writeMetric(const redundancy::MetricValue& value, v1::MetricValue* message) {
  message->set_value(value.value);
  message->set_dexterity(value.dexterity);
  message->set_formation(value.formation);
  message->set_clearance(value.clearance);
  message->set_ok(value.ok);
}

v1::PlanStatus toMessage(planning::PlanStatus status) {
  switch (status) {
    case planning::PlanStatus::ExactSolution: return v1::PLAN_STATUS_SOLVED;
    case planning::PlanStatus::Timeout: return v1::PLAN_STATUS_TIMEOUT;
    case planning::PlanStatus::NotFollowable: return v1::PLAN_STATUS_NOT_FOLLOWABLE;
    case planning::PlanStatus::InvalidStart: return v1::PLAN_STATUS_INVALID_START;
    case planning::PlanStatus::InvalidGoal: return v1::PLAN_STATUS_INVALID_GOAL;
    case planning::PlanStatus::Cancelled: return v1::PLAN_STATUS_CANCELLED;
    case planning::PlanStatus::InvalidParameters: break;  // refused before planning (INVALID_ARGUMENT)
    case planning::PlanStatus::PlannerError: break;       // a fault (INTERNAL)
  }
  return v1::PLAN_STATUS_UNSPECIFIED;
}

v1::PlanPhase toMessage(planning::PlanPhase phase) {
  switch (phase) {
    case planning::PlanPhase::Checking: return v1::PLAN_PHASE_CHECKING;
    case planning::PlanPhase::Guide: return v1::PLAN_PHASE_GUIDE;
    case planning::PlanPhase::Centralized: return v1::PLAN_PHASE_CENTRALIZED;
    case planning::PlanPhase::Simplifying: return v1::PLAN_PHASE_SIMPLIFYING;
    case planning::PlanPhase::Decentralized: return v1::PLAN_PHASE_DECENTRALIZED;
    case planning::PlanPhase::Validating: return v1::PLAN_PHASE_VALIDATING;
    case planning::PlanPhase::Done: return v1::PLAN_PHASE_DONE;
  }
  return v1::PLAN_PHASE_UNSPECIFIED;
}

namespace {

void writeTrajectoryPoint(const JointVector& q, const JointVector* velocity, const JointVector* acceleration, double time,
                          v1::JointTrajectoryPoint* point) {
  for (int j = 0; j < q.size(); ++j) point->add_positions(q[j]);
  for (int j = 0; j < q.size(); ++j) point->add_velocities(velocity && velocity->size() == q.size() ? (*velocity)[j] : 0.0);
  for (int j = 0; j < q.size(); ++j) {
    point->add_accelerations(acceleration && acceleration->size() == q.size() ? (*acceleration)[j] : 0.0);
  }
  point->set_time_from_start_s(time);
}

}  // namespace

void writePlanResult(const planning::PlanResult& r, v1::PlanObjectPathResponse* response) {
  response->set_status(toMessage(r.status));
  response->set_message(r.message);
  response->set_planner(r.planner);
  response->set_framework(r.framework);
  response->set_seed(r.seed);
  response->set_threads(r.threads);
  response->set_path_length_m(r.quality.pathLength);
  response->set_path_rotation_rad(r.quality.rotation);
  response->set_min_metric(r.quality.teamMetric.min);
  response->set_team_metric_p5(r.quality.teamMetric.p5);
  response->set_team_metric_median(r.quality.teamMetric.median);
  response->set_max_yaw_excursion_rad(r.quality.maxYawExcursion);
  response->set_execution_time_s(r.quality.executionSeconds);
  for (const std::size_t k : r.checkedWaypoints) response->add_checked_waypoints(static_cast<std::uint32_t>(k));
  response->set_checked_metric_min(r.quality.checkedStateMetric.min);
  response->set_checked_not_above_threshold(r.quality.checkedStatesNotAboveThreshold);
  response->set_repositions(r.repositions);
  const std::size_t n = r.objectPath.size();
  for (std::size_t k = 0; k < n; ++k) {
    auto* w = response->add_object_path();
    writePose(r.objectPath[k], w->mutable_pose());
    w->set_time_from_start_s(k < r.times.size() ? r.times[k] : 0.0);
  }
  for (std::size_t i = 0; i < r.trajectories.size(); ++i) {
    const auto& t = r.trajectories[i];
    auto* out = response->add_trajectories();
    out->set_robot(t.robot);
    for (const auto& name : t.jointNames) out->add_joint_names(name);
    for (std::size_t k = 0; k < t.positions.size(); ++k) {
      writeTrajectoryPoint(t.positions[k], k < t.velocities.size() ? &t.velocities[k] : nullptr,
                           k < t.accelerations.size() ? &t.accelerations[k] : nullptr, k < r.times.size() ? r.times[k] : 0.0,
                           out->add_points());
    }
    auto* m = response->add_metrics();
    m->set_robot(t.robot);
    for (const auto& waypoint : r.metrics) {
      if (i < waypoint.size()) writeMetric(waypoint[i], m->add_waypoints());
    }
    if (i < r.quality.robotMetric.size()) {
      m->set_min(r.quality.robotMetric[i].min);
      m->set_p5(r.quality.robotMetric[i].p5);
      m->set_median(r.quality.robotMetric[i].median);
    }
  }
  response->set_velocity_limited_time_s(r.quality.velocityLimitedSeconds);
  if (r.resampled) {
    const auto& rs = *r.resampled;
    auto* out = response->mutable_resampled();
    out->set_period_s(rs.period);
    out->set_max_closed_chain_residual_m(rs.maxPositionResidual);
    out->set_max_closed_chain_residual_rad(rs.maxOrientationResidual);
    for (std::size_t k = 0; k < rs.times.size(); ++k) {
      auto* w = out->add_object_path();
      writePose(rs.objectPoses[k], w->mutable_pose());
      w->set_time_from_start_s(rs.times[k]);
    }
    for (std::size_t i = 0; i < r.trajectories.size(); ++i) {
      auto* trajectory = out->add_trajectories();
      trajectory->set_robot(r.trajectories[i].robot);
      for (const auto& name : r.trajectories[i].jointNames) trajectory->add_joint_names(name);
      for (std::size_t k = 0; k < rs.times.size(); ++k) {
        writeTrajectoryPoint(rs.positions[k][i], &rs.velocities[k][i], &rs.accelerations[k][i], rs.times[k],
                             trajectory->add_points());
      }
    }
  }
  const auto& v = r.validation;
  auto* report = response->mutable_validation();
  report->set_valid(v.valid);
  for (const auto& c : v.checks) {
    auto* check = report->add_checks();
    check->set_name(c.name);
    check->set_passed(c.passed);
    check->set_worst(c.worst);
    check->set_unit(c.unit);
    check->set_detail(c.detail);
  }
  report->set_waypoints(v.waypoints);
  report->set_max_position_residual_m(v.maxPositionResidual);
  report->set_max_orientation_residual_rad(v.maxOrientationResidual);
  report->set_min_base_clearance_m(v.minBaseClearance);
  report->set_max_joint_step_rad(v.maxJointStep);
  report->set_max_base_step_m(v.maxBaseStep);
  report->set_limit_violations(v.limitViolations);
  report->set_collisions(v.collisions);
  report->set_first_failure(v.firstFailure);
  const auto& t = r.timing;
  auto* timing = response->mutable_timing();
  timing->set_total_s(t.totalSeconds);
  timing->set_guide_s(t.guideSeconds);
  timing->set_centralized_s(t.centralizedSeconds);
  timing->set_simplification_s(t.simplificationSeconds);
  timing->set_decentralized_s(t.decentralizedSeconds);
  timing->set_validation_s(t.validationSeconds);
  timing->set_validity_checks(t.validityChecks);
  timing->set_motion_checks(t.motionChecks);
  timing->set_asr_samples(t.asrSamples);
  timing->set_ik_calls(t.ikCalls);
  timing->set_metric_failures(t.metricFailures);
  timing->set_resolver_evaluations(t.resolverEvaluations);
  timing->set_object_paths_found(t.objectPathsFound);
  timing->set_guide_paths_found(t.guidePathsFound);
}

void writeRobotInfo(const StoredRobot& robot, v1::RobotInfo* message) {
  message->set_id(robot.id);
  message->set_name(robot.model->name());
  message->set_dof(robot.model->dof());
  for (const auto& name : robot.model->coordinateNames()) message->add_coordinate_names(name);
  message->set_source(robot.source);
  message->set_nominal_reach_m(robot.model->nominalReach());
}

void writeEnvironmentInfo(const StoredEnvironment& environment, v1::EnvironmentInfo* message) {
  const auto& e = *environment.environment;
  message->set_id(environment.id);
  message->set_name(environment.name);
  message->set_resolution_m(e.resolution());
  message->set_occupied_voxels(static_cast<std::int64_t>(e.occupiedLeafCount()));
  writeBox(e.workspace(), message->mutable_workspace());
  message->set_source(environment.source);
}

void writeProblemInfo(const StoredProblem& stored, v1::ProblemInfo* message) {
  const auto& p = *stored.problem();
  message->set_id(stored.id());
  message->set_name(p.name);
  message->set_description(p.description);
  message->set_environment_id(stored.environmentId());
  for (int i = 0; i < p.team->size(); ++i) {
    const auto& m = p.team->members[static_cast<std::size_t>(i)];
    auto* member = message->add_team();
    member->set_name(m.name);
    member->set_robot_id(stored.robotIds()[static_cast<std::size_t>(i)]);
    member->set_robot_name(m.robot->name());
    writePose(m.grasp, member->mutable_grasp());
    writeConfiguration(p.startConfigurations[static_cast<std::size_t>(i)], member->mutable_start());
  }
  message->mutable_object_size()->set_x(p.object->size.x());
  message->mutable_object_size()->set_y(p.object->size.y());
  message->mutable_object_size()->set_z(p.object->size.z());
  writePose(p.startObjectPose, message->mutable_start());
  writePose(p.goalObjectPose, message->mutable_goal());
  writeBounds(p.objectBounds, message->mutable_bounds());
}

CompositePath readCompositePath(const v1::PlanObjectPathResponse& response, const world::Problem& problem) {
  CompositePath path;
  const auto& team = *problem.team;
  if (response.trajectories_size() != team.size()) {
    invalid("trajectories", std::to_string(response.trajectories_size()) + " trajectories, the team has " +
                                std::to_string(team.size()) + " robots");
  }
  const int n = response.object_path_size();
  for (int k = 0; k < n; ++k) path.objectPath.push_back(readPose(response.object_path(k).pose(), "object_path[" + std::to_string(k) + "].pose"));
  path.configurations.assign(static_cast<std::size_t>(n), {});
  for (int i = 0; i < team.size(); ++i) {
    const auto& t = response.trajectories(i);
    const auto& member = team.members[static_cast<std::size_t>(i)];
    const std::string field = "trajectories[" + std::to_string(i) + "]";
    if (t.robot() != member.name) invalid(field + ".robot", "'" + t.robot() + "', the team's robot " + std::to_string(i) + " is '" + member.name + "'");
    if (t.points_size() != n) {
      invalid(field + ".points", std::to_string(t.points_size()) + " points, the object path has " + std::to_string(n));
    }
    for (int k = 0; k < n; ++k) {
      v1::JointPositions q;
      *q.mutable_values() = t.points(k).positions();
      path.configurations[static_cast<std::size_t>(k)].push_back(
          readConfiguration(q, *member.robot, member.name, field + ".points[" + std::to_string(k) + "].positions"));
    }
  }
  return path;
}

}  // namespace m3plan::server
