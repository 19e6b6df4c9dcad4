#pragma once
/// \file
/// \brief A necessary condition of every plan, decided before planning: each robot's base can
/// drive on the ground, from where it starts, to a place from which its arm could hold the goal
/// grasp. A goal in a closed room, or behind a wall whose gaps no base fits through, fails it in
/// milliseconds instead of searching until the time limit.

#include <string>

#include "m3plan/model/robot_model.hpp"
#include "m3plan/planning/planning_scene.hpp"

namespace m3plan::planning {

/// \brief Upper bound of the horizontal distance from a base's centre (x, y) to its arm's tip,
/// over every configuration: the base offset and every link's length added (joint limits
/// ignored) [m].
double armReachBound(const model::RobotModel& robot);

/// \brief Why some robot's base cannot get from its start, over ground its footprint fits on (the
/// 2-D field of ground obstacles and the workspace edge, 8-connected cells), to a place from
/// which its arm may hold its grasp on the goal object pose (kinematics::armMayReach at any
/// heading, within `closedChainTolerance` [m]); empty when every robot's can, or when the test
/// cannot tell (a start base off that ground, or more than 8 M cells to visit). Sound: a cell
/// counts as ground the footprint fits on wherever a base pose the validation accepts could have
/// its centre in it (its inscribed half width, less the field's interpolation and sampling
/// slack), and as a place to hold the grasp from wherever some base pose centred in it might, so
/// no goal that a plan could reach is refused. A best-first search toward the goal: 0.2–0.5 ms on the shipped scenes; where the goal
/// is cut off the whole component is visited (3 ms for 18 m × 16 m at 5 cm, 0.34 s for 4 M
/// cells). Thread-safe.
std::string groundReachabilityRefusal(const PlanningScene& scene, double closedChainTolerance);

}  // namespace m3plan::planning
