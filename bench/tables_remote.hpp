#pragma once
/// \file
/// \brief The tables harness's runs on a planning server (`m3plan-bench tables --server`): one
/// PlanObjectPath per run, the scene self-contained in the request so that any replica serves it,
/// the record in the same fields as an in-process run plus the host that planned.

#include <cstdint>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "planner_client.hpp"
#include "tables_benchmark.hpp"

namespace m3plan::bench {

/// \brief The problem file `scene` with every model it names carried in the message.
v1::InlineProblem remoteScene(const std::filesystem::path& scene);

/// \brief Plans run `seed` of `cell` on `client`. A planner failure the server reports as an
/// error (INVALID_ARGUMENT, INTERNAL) is a failed run in the record; a transport failure
/// (unavailable, deadline) throws cli::CallError: the run is not recorded, a later call redoes it.
nlohmann::json planRemotely(cli::PlannerClient& client, const v1::InlineProblem& problem, const TableCell& cell,
                            std::uint64_t seed, int threads);

}  // namespace m3plan::bench
