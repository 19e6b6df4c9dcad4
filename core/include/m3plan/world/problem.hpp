#pragma once
/// \file
/// \brief A cooperative-transportation problem (paper, Eq. (8)): world, team, object, start and
/// goal, and the object's pose bounds; loaded from a problem file (docs/problem-files.md).

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "m3plan/model/object_model.hpp"
#include "m3plan/model/team.hpp"
#include "m3plan/world/environment.hpp"
#include "m3plan/world/pose_bounds.hpp"

namespace m3plan::world {

/// \brief Everything a planning request needs, immutable once loaded.
struct Problem {
  /// \brief Problem name (the file's `name`).
  std::string name;
  /// \brief Free-text description.
  std::string description;
  /// \brief The static world.
  std::shared_ptr<const Environment> environment;
  /// \brief Robots and grasps.
  std::shared_ptr<const model::Team> team;
  /// \brief The carried object.
  std::shared_ptr<const model::ObjectModel> object;
  /// \brief Start pose of the object t_start.
  Pose startObjectPose = Pose::Identity();
  /// \brief Start configuration q_i of every robot (closed chain holds with startObjectPose).
  std::vector<JointVector> startConfigurations;
  /// \brief Goal pose of the object t_goal.
  Pose goalObjectPose = Pose::Identity();
  /// \brief Ranges of the object's pose.
  PoseBounds objectBounds;
  /// \brief The problem file.
  std::filesystem::path sourcePath;
};

/// \brief Reads a problem file: loads its environment (a `.bt`/`.ot` file or inline primitives)
/// and its robots, and checks its structure (sizes, ranges, start and goal within bounds).
/// Collision and closed-chain checks of the start need the collision layer:
/// collision::validateProblem. Throws WorldError (or model::ModelError for a bad robot).
Problem loadProblem(const std::filesystem::path& path);

/// \brief Reads an environment spec file (the `environment:` section of a problem file on its
/// own) or a problem file, and returns its environment.
std::shared_ptr<const Environment> loadEnvironmentSpec(const std::filesystem::path& path);

}  // namespace m3plan::world
