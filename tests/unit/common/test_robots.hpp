#pragma once
// Paths of the shipped robots and small helpers shared by the unit tests.

#include <filesystem>
#include <random>
#include <string>

#include "m3plan/model/robot_model.hpp"

namespace m3plan::test {

inline std::filesystem::path sourceDir() { return M3PLAN_SOURCE_DIR; }
inline std::filesystem::path robotPath(const std::string& name) {
  return sourceDir() / "configs" / "robots" / (name + ".yaml");
}
inline std::shared_ptr<const model::RobotModel> loadShippedRobot(const std::string& name) {
  return model::loadRobotModel(robotPath(name));
}

/// A uniformly random in-limit configuration with the given base pose.
inline JointVector randomConfiguration(const model::RobotModel& m, std::mt19937_64& rng, double x = 0.0,
                                       double y = 0.0, double yaw = 0.0) {
  JointVector q = m.neutralConfiguration(x, y, yaw);
  m.randomizeArm(q, rng);
  return q;
}

}  // namespace m3plan::test
