#pragma once
/// \file
/// \brief `m3plan check-robot`: what a user needs to know about a robot description before
/// planning with it (joints, limits, reach, self-collision pairs, IK, query times).

#include <cstdint>
#include <string>

namespace m3plan::cli {

/// \brief What check-robot runs.
struct RobotCheckOptions {
  /// \brief Robot description YAML.
  std::string description;
  /// \brief Random configurations for the self-collision survey and the FK/IK poses. Default 1000.
  int samples = 1000;
  /// \brief Seed of the random configurations.
  std::uint64_t seed = 1;
  /// \brief When set, write an SRDF with the pairs never to check (adjacent, colliding at the
  /// neutral configuration, always or never colliding in the samples), as MoveIt's setup
  /// assistant does.
  std::string srdfOut;
};

/// \brief Prints the report. 0 when the robot can be used; 3 when it loads but cannot be used
/// (self-collision at the neutral configuration, pairs colliding almost always, IK failing on
/// reachable poses); model errors propagate as exceptions.
int checkRobot(const RobotCheckOptions& options);

}  // namespace m3plan::cli
