#pragma once
/// \file
/// \brief Sending a problem file to a planner: its robot descriptions (with their URDFs) and its
/// octree file are loaded by content (a no-op when the planner has them), and the problem's YAML
/// goes with references to their IDs.

#include <filesystem>

#include "planner_client.hpp"

namespace m3plan::cli {

/// \brief Loads what `scene` refers to into `client` and returns the problem to send.
v1::InlineProblem uploadScene(PlannerClient& client, const std::filesystem::path& scene);

/// \brief The request loading a robot description file: the description, its URDF and every
/// mesh and SRDF they name (read as loading the model here reads them, which also checks it).
/// Throws model::ModelError when the model does not load.
v1::LoadRobotModelRequest robotUpload(const std::filesystem::path& description);

/// \brief The problem with every model it names carried in the message (robots with their files,
/// the octree's bytes): a request any replica can serve without uploads.
v1::InlineProblem selfContainedScene(const std::filesystem::path& scene);

/// \brief True when `error` is the NOT_FOUND of a server that lacks one of the models
/// `problem`'s references name (a replica other than the one the upload went to).
bool lacksUploadedModel(const CallError& error, const v1::InlineProblem& problem);

/// \brief A file's content; throws std::runtime_error naming it when it cannot be read.
std::string readFile(const std::filesystem::path& path);

}  // namespace m3plan::cli
