#pragma once
/// \file
/// \brief The CLI's offline subcommands: they read problem files and run core in this process.

#include <string>
#include <vector>

namespace m3plan::cli {

/// \brief Loads and validates a problem; reports whether every robot's ASR at the goal is
/// non-empty at the threshold and each robot's best f_RC at start and goal. 0 when plannable.
int checkScene(const std::string& scene, const std::vector<std::string>& pluginDirectories);
/// \brief Top view of a problem as a PNG.
int renderScene(const std::string& scene, const std::string& png);
/// \brief Prints start configurations that close the chain (YAML lines to paste); with
/// `keepBases` only the arms, each base where the problem's start puts it.
int solveStart(const std::string& scene, bool keepBases);
/// \brief The plugins that load from the built-in directory and `pluginDirectories`.
int listPlugins(const std::vector<std::string>& pluginDirectories);
/// \brief The OMPL planners.
int listPlanners();
/// \brief Checks a plan written with `plan --out` against its problem file (end-to-end
/// validation again). 0 when it passes.
int validatePlan(const std::string& planJson, const std::string& scene);

}  // namespace m3plan::cli
