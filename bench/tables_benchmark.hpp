#pragma once
/// \file
/// \brief `m3plan-bench tables`: the paper's Tables III–V measured here — every framework with
/// every planner of Table III on the six scenes, the decoupled framework (Table IV), SCHF's thres
/// sweep (Table V) — run by run into a JSON-lines file that an interrupted run resumes from, then
/// Markdown tables laid out like the paper's with its numbers beside ours.

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace m3plan::bench {

/// \brief One cell of a table: what each of its runs plans. `framework`: pj, at, tb, schf_paper,
/// schf, decoupled (one attempt), decoupled_retrying.
struct TableCell {
  std::string table, scene, framework, planner;
  double threshold = -1.0;  ///< Table V's thres; < 0: the sampler's default (0.4)
  double timeLimit = 0.0;   ///< [s]
  /// \brief The key of run `run` in results.jsonl.
  std::string key(int run) const;
};

/// \brief What `tables` runs and where it writes.
struct TablesOptions {
  /// \brief "smoke" (one cell, seconds: CI), "quick" (a few cells, under ten minutes), "paper"
  /// (the full tables, 10 runs per cell with the paper's time limits).
  std::string profile = "quick";
  /// \brief results.jsonl (one line per run, appended) and tables.md go here.
  std::string outDir = "tables";
  /// \brief Where the scenes a.yaml … f.yaml are.
  std::string scenesDir = "configs/scenes";
  /// \brief The paper's numbers (scripts/extract_paper_tables.py); missing = ours alone.
  std::string paperNumbers = "docs/reference/paper-tables.json";
  /// \brief Only these tables ("III", "IV", "V") and scenes ("a" … "f"); empty = the profile's.
  std::vector<std::string> tables, scenes;
  /// \brief Only these frameworks (the records' names: pj, at, tb, schf_paper, schf, decoupled,
  /// decoupled_retrying) and planners (RRT … PRM); empty = the profile's.
  std::vector<std::string> frameworks, planners;
  /// \brief Runs per cell; 0 = the profile's (smoke 1, quick 2, paper 10).
  int runs = 0;
  /// \brief Planner threads per run (the paper's planners ran on one). Default 1.
  int threads = 1;
  /// \brief Run k of a cell uses seed + k.
  std::uint64_t seed = 1;
  /// \brief Progress on standard error: "auto" (when it is a terminal), "always", "never".
  std::string progress = "auto";
  /// \brief Extra plugin directories.
  std::vector<std::string> pluginDirs;
  /// \brief Send the runs to this planning server (one, or replicas behind one address) instead
  /// of planning in this process; each scene goes self-contained in its request. Empty = here.
  std::string server;
  /// \brief Runs in flight at once with `server` (each with `threads` planner threads there).
  int jobs = 1;
  /// \brief Write tables.md and the OMPL logs from the runs already in results.jsonl and run
  /// nothing: a selection with unfinished cells shows them as they stand ("…" for none yet, k/n
  /// with fewer than the profile's runs).
  bool renderOnly = false;
};

/// \brief Runs the cells not yet in outDir/results.jsonl (runs recorded with another seed or
/// thread count do not count), then writes outDir/tables.md. Returns
/// a summary: cells, runs run now and before, the Markdown file's path.
nlohmann::json runTablesBenchmark(const TablesOptions& options);

}  // namespace m3plan::bench
