#pragma once
/// \file
/// \brief A cooperative-transportation problem (paper, Eq. (8)): world, team, object, start and
/// goal, and the object's pose bounds; loaded from a problem file (docs/problem-files.md).

#include <filesystem>
#include <functional>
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
  /// \brief Robots (team indices) whose start the file does not give, or gives with another
  /// number of values than the robot has coordinates: only when parsed with
  /// ProblemParseOptions::startsOptional (their startConfigurations are the robot's neutral
  /// configuration at the origin); empty otherwise.
  std::vector<int> unsetStarts;
  /// \brief Those of unsetStarts whose `start` gives only the base, [x, y, yaw] (where a robot
  /// is parked): their startConfigurations have it, the arm neutral.
  std::vector<int> givenBases;
};

/// \brief How strictly a problem is read.
struct ProblemParseOptions {
  /// \brief A team member's `start` may be missing or of another size (a draft for
  /// `m3plan solve-start`, which proposes the starts). Default false: required.
  bool startsOptional = false;
};

/// \brief How a problem's references are resolved: a team member's `robot:` value and an
/// `environment.file:` value. A function returns null for an unknown reference, or throws
/// WorldError / model::ModelError with the reason it cannot load.
struct ProblemReferences {
  /// \brief The robot model a `robot:` value names.
  std::function<std::shared_ptr<const model::RobotModel>(const std::string& reference)> robot;
  /// \brief The environment an `environment.file:` value names, with the problem's workspace.
  std::function<std::shared_ptr<const Environment>(const std::string& reference, const Eigen::AlignedBox3d& workspace)>
      environment;
};

/// \brief References as files relative to `baseDirectory` (a problem file's folder): robot
/// descriptions and octree files, each robot file loaded once per resolver.
ProblemReferences fileReferences(const std::filesystem::path& baseDirectory);

/// \brief Parses problem YAML text (the format of a problem file) with `references` resolving
/// its robots and environment file; `sourceName` prefixes every message. Checks as loadProblem.
Problem parseProblem(const std::string& yamlText, const std::string& sourceName, const ProblemReferences& references,
                     const ProblemParseOptions& options = {});

/// \brief Reads a problem file: loads its environment (a `.bt`/`.ot` file or inline primitives)
/// and its robots, and checks its structure (sizes, ranges, start and goal within bounds).
/// Collision and closed-chain checks of the start need the collision layer:
/// collision::validateProblem. Throws WorldError (or model::ModelError for a bad robot).
Problem loadProblem(const std::filesystem::path& path, const ProblemParseOptions& options = {});

/// \brief Reads an environment spec file (the `environment:` section of a problem file on its
/// own) or a problem file, and returns its environment.
std::shared_ptr<const Environment> loadEnvironmentSpec(const std::filesystem::path& path);

}  // namespace m3plan::world
