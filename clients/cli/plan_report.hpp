#pragma once
/// \file
/// \brief What the CLI shows of a plan: a short summary, the response as canonical JSON
/// (protobuf's JSON mapping), and the top-view picture.

#include <filesystem>
#include <iosfwd>

#include "m3plan/v1/planner.pb.h"
#include "m3plan/world/problem.hpp"

namespace m3plan::cli {

/// \brief The status, timing, work, path and validation in a few lines.
void printPlanSummary(const v1::PlanObjectPathResponse& response, std::ostream& out);

/// \brief One progress line (for a terminal: overwritten in place).
std::string progressLine(const v1::PlanProgress& progress);

/// \brief Writes / reads a message as protobuf's canonical JSON. Throw std::runtime_error.
void writeJson(const google::protobuf::Message& message, const std::filesystem::path& path);
void readJson(const std::filesystem::path& path, google::protobuf::Message& message);

/// \brief The problem's top view with the planned path and team snapshots (.svg: SVG, else PNG).
void renderPlan(const world::Problem& problem, const v1::PlanObjectPathResponse& response,
                const std::filesystem::path& picture);

/// \brief μ, F, B and f_RC per robot against time, with the threshold (.svg: SVG, else PNG).
void plotPlanMetrics(const v1::PlanObjectPathResponse& response, const std::filesystem::path& picture);

}  // namespace m3plan::cli
