#include "tables_benchmark.hpp"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <atomic>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "m3plan/planning/deferred_release.hpp"
#include "m3plan/plugin_host/planning_setup.hpp"
#include "m3plan/version.hpp"
#include "m3plan_build_commit.hpp"
#ifdef M3PLAN_BENCH_SERVICE
#include "tables_remote.hpp"
#endif
#include "plan_benchmark.hpp"

namespace m3plan::bench {
namespace {

using Clock = std::chrono::steady_clock;

const std::vector<std::string> kPlanners = {"RRT", "RRTConnect", "BKPIECE1", "EST", "STRIDE", "PRM"};
const std::vector<std::string> kScenes = {"a", "b", "c", "d", "e", "f"};
const std::vector<double> kThresholds = {0.0, 0.2, 0.4, 0.6, 0.8, 1.0};
/// The paper's time limit per scene (Section IV-B) [s].
const std::map<std::string, double> kTimeLimits = {{"a", 20}, {"b", 20}, {"c", 30}, {"d", 30}, {"e", 50}, {"f", 50}};

/// Table III's rows, Table IV's and Table V's framework, as the records name them.
const std::vector<std::string> kTable3Frameworks = {"pj", "at", "tb", "schf_paper", "schf"};
const std::vector<std::string> kTable4Frameworks = {"decoupled", "decoupled_retrying"};

std::string label(const std::string& framework) {
  static const std::map<std::string, std::string> labels = {
      {"pj", "PJ"}, {"at", "AT"}, {"tb", "TB"}, {"schf_paper", "SCHF, paper mode"}, {"schf", "SCHF, default"},
      {"decoupled", "decoupled, one attempt (paper)"}, {"decoupled_retrying", "decoupled, retrying (ours)"}};
  const auto it = labels.find(framework);
  return it == labels.end() ? framework : it->second;
}

using Cell = TableCell;

bool wanted(const std::vector<std::string>& only, const std::string& name) {
  return only.empty() || std::find(only.begin(), only.end(), name) != only.end();
}

std::vector<Cell> cellsOf(const TablesOptions& o) {
  std::vector<Cell> cells;
  const auto add = [&](const std::string& table, const std::string& scene, const std::string& framework,
                       const std::string& planner, double threshold, double limit) {
    if (wanted(o.tables, table) && wanted(o.scenes, scene) && wanted(o.frameworks, framework) && wanted(o.planners, planner)) {
      cells.push_back({table, scene, framework, planner, threshold, limit});
    }
  };
  if (o.profile == "smoke") {
    add("III", "a", "schf", "RRTConnect", -1.0, kTimeLimits.at("a"));
  } else if (o.profile == "quick") {
    // A taste of every table: the baselines and both SCHF modes where the paper's baselines
    // succeed, the decoupled framework where it succeeds and where it fails, the thres sweep.
    const double cap = 10.0;
    for (const std::string scene : {"a", "b"}) {
      for (const auto& framework : kTable3Frameworks) {
        for (const std::string planner : {"RRTConnect", "EST"}) add("III", scene, framework, planner, -1.0, cap);
      }
    }
    for (const std::string scene : {"a", "c"}) {
      for (const auto& framework : kTable4Frameworks) add("IV", scene, framework, "RRTConnect", -1.0, cap);
    }
    for (double t : kThresholds) add("V", "b", "schf", "RRTConnect", t, cap);
  } else if (o.profile == "paper") {
    for (const auto& scene : kScenes) {
      const double limit = kTimeLimits.at(scene);
      for (const auto& framework : kTable3Frameworks) {
        for (const auto& planner : kPlanners) add("III", scene, framework, planner, -1.0, limit);
      }
      for (const auto& framework : kTable4Frameworks) {
        for (const auto& planner : kPlanners) add("IV", scene, framework, planner, -1.0, limit);
      }
      for (double t : kThresholds) add("V", scene, "schf", "RRTConnect", t, limit);
    }
  } else {
    throw std::invalid_argument("unknown profile '" + o.profile + "' (smoke, quick, paper)");
  }
  return cells;
}

int runsOf(const TablesOptions& o) {
  if (o.runs > 0) return o.runs;
  return o.profile == "smoke" ? 1 : o.profile == "quick" ? 2 : 10;
}

std::string hostName() {
  char name[256] = {};
  if (gethostname(name, sizeof name - 1) != 0) return "unknown";
  return name;
}

/// The code that plans an in-process run, in the server's build-id format (commit, compiler), so
/// that runs resumed by another build are told apart in tables.md.
std::string localBuild() { return std::string(M3PLAN_GIT_COMMIT) + ", gcc " + __VERSION__; }

std::string duration(double seconds) {
  const long s = std::lround(std::max(seconds, 0.0));
  std::ostringstream out;
  if (s >= 3600) out << s / 3600 << "h";
  if (s >= 60) out << (s / 60) % 60 << "m";
  out << s % 60 << "s";
  return out.str();
}

/// What identifies a run in its record.
nlohmann::json cellRecord(const Cell& cell, int run, std::uint64_t seed, int threads) {
  return {{"table", cell.table},       {"scene", cell.scene}, {"framework", cell.framework},
          {"planner", cell.planner},   {"threshold", cell.threshold}, {"time_limit_s", cell.timeLimit},
          {"run", run},                {"seed", seed},        {"threads", threads},
          {"key", cell.key(run)}};
}

/// Which version of a scene file a run was planned on: 64-bit FNV-1a of its bytes, in hex; empty
/// when the file cannot be read (render-only from a record whose scenes are elsewhere).
std::string sceneFingerprint(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return {};
  std::uint64_t hash = 14695981039346656037ULL;
  for (char c; in.get(c);) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 1099511628211ULL;
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(hash));
  return hex;
}

/// Loads scenes and builds planners once per (scene, framework, thres).
class CellRunner {
 public:
  explicit CellRunner(const TablesOptions& o)
      : options_(o), registry_(plugin_host::loadPlugins({o.pluginDirs.begin(), o.pluginDirs.end()}, std::cerr)) {}

  nlohmann::json run(const Cell& cell, int run) {
    const planning::TransportPlanner& planner = plannerFor(cell);
    planning::PlanParams params;
    params.planner = cell.planner;
    params.timeLimit = cell.timeLimit;
    params.seed = options_.seed + static_cast<std::uint64_t>(run);
    params.threads = options_.threads;
    if (cell.framework == "schf_paper") {
      params.guideBias = 0.0;                 // the paper's SCHF had no corridor guide
      params.resolver.motionPenalty = 0.0;    // and Eq. (13) as it stands,
      params.resolver.optimizationStride = 1;  // at every waypoint
    }
    if (cell.framework == "decoupled") params.maxObjectPaths = 1;  // Table IV: one object path, followed or not
    const auto result = planner.plan(params);
    planning::waitForReleases();  // the last run's cleanup off the machine before the next
    nlohmann::json record = cellRecord(cell, run, params.seed, options_.threads);
    record["host"] = hostName();
    record["build"] = localBuild();
    record.update(runRecord(result));
    return record;
  }

 private:
  const planning::TransportPlanner& plannerFor(const Cell& cell) {
    std::ostringstream key;
    key << cell.scene << '|' << cell.framework << '|' << cell.threshold;
    auto& slot = planners_[key.str()];
    if (slot) return *slot;
    auto& scene = scenes_[cell.scene];
    if (!scene) {
      const auto path = std::filesystem::path(options_.scenesDir) / (cell.scene + ".yaml");
      auto problem = std::make_shared<const world::Problem>(world::loadProblem(path));
      scene = std::make_unique<planning::PlanningScene>(plugin_host::createPlanningScene(registry_, problem));
    }
    const bool decoupled = cell.framework.rfind("decoupled", 0) == 0;
    std::string config;
    if (cell.threshold >= 0.0) config += "threshold: " + std::to_string(cell.threshold) + "\n";
    // The paper's SCHF used an iterative IK "for the fairness of the comparison".
    if (cell.framework == "schf_paper") config += "ik_closed_form: false\n";
    const auto sampler = registry_.createSampler(decoupled ? "decoupled" : plugin_host::kDefaultSampler, config);
    const bool composite = cell.framework == "pj" || cell.framework == "at" || cell.framework == "tb";
    slot = plugin_host::createTransportPlanner(*scene, composite ? cell.framework : "schf", sampler);
    return *slot;
  }

  const TablesOptions& options_;
  plugin_host::PluginRegistry registry_;
  std::map<std::string, std::unique_ptr<planning::PlanningScene>> scenes_;
  std::map<std::string, std::unique_ptr<planning::TransportPlanner>> planners_;
};

/// "s/t · mean ± sd" of the successful runs' times, "s/t · —" when none succeeded.
struct CellStats {
  int success = 0, total = 0;
  double mean = 0.0, sd = 0.0;
};

CellStats statsOf(const std::vector<const nlohmann::json*>& runs) {
  CellStats s;
  std::vector<double> times;
  for (const auto* r : runs) {
    ++s.total;
    if ((*r)["success"].get<bool>()) times.push_back((*r)["time_s"].get<double>());
  }
  s.success = static_cast<int>(times.size());
  if (times.empty()) return s;
  for (double t : times) s.mean += t / static_cast<double>(times.size());
  for (double t : times) s.sd += (t - s.mean) * (t - s.mean);
  s.sd = times.size() > 1 ? std::sqrt(s.sd / static_cast<double>(times.size() - 1)) : 0.0;
  return s;
}

std::string formatStats(int success, int total, std::optional<double> mean, std::optional<double> sd) {
  std::ostringstream out;
  out << success << "/" << total;
  if (success > 0 && mean) {
    out.precision(2);
    out << std::fixed << " · " << *mean << " ± " << sd.value_or(0.0);
  } else {
    out << " · —";
  }
  return out.str();
}

std::string formatPaper(const nlohmann::json& p) {
  if (p.is_null()) return "";
  std::optional<double> mean, sd;
  if (!p["mean_s"].is_null()) mean = p["mean_s"].get<double>();
  if (!p["sd_s"].is_null()) sd = p["sd_s"].get<double>();
  return formatStats(p["success"].get<int>(), p["total"].get<int>(), mean, sd);
}

const nlohmann::json& at(const nlohmann::json& j, std::initializer_list<std::string> path) {
  static const nlohmann::json null;
  const nlohmann::json* node = &j;
  for (const auto& k : path) {
    if (!node->is_object() || !node->contains(k)) return null;
    node = &(*node)[k];
  }
  return *node;
}

std::string thresholdName(double t) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%.1f", t);
  return buf;
}

/// The Markdown tables of every cell with records, ours and the paper's.
std::string renderTables(const std::vector<Cell>& cells, const std::map<std::string, nlohmann::json>& records, int runs,
                         const nlohmann::json& paper, const TablesOptions& o) {
  const auto runsOfCell = [&](const Cell& c) {
    std::vector<const nlohmann::json*> out;
    for (int k = 0; k < runs; ++k) {
      if (auto it = records.find(c.key(k)); it != records.end()) out.push_back(&it->second);
    }
    return out;
  };
  // A cell resumed from fewer runs than the profile's (a render-only look at a profile under way)
  // says so.
  const auto cellText = [&](const CellStats& stats) {
    if (stats.total == 0) return std::string("…");
    std::string text = formatStats(stats.success, stats.total, stats.mean, stats.sd);
    if (stats.total < runs) text += " (" + std::to_string(stats.total) + " of " + std::to_string(runs) + " runs)";
    return text;
  };
  // table → scene → row → column → cell
  std::map<std::string, std::map<std::string, std::map<std::string, std::map<std::string, const Cell*>>>> layout;
  std::set<std::string> columnsSeen;
  for (const auto& c : cells) {
    const std::string column = c.table == "V" ? thresholdName(c.threshold) : c.planner;
    layout[c.table][c.scene][c.framework][column] = &c;
  }
  // Which machines and builds planned the runs shown: a resumed profile may mix them.
  std::map<std::string, int> hosts, builds;
  for (const auto& c : cells) {
    for (const auto* r : runsOfCell(c)) {
      ++hosts[r->value("host", std::string())];
      ++builds[r->value("build", std::string())];
    }
  }
  const auto list = [](const std::map<std::string, int>& counts) {
    std::string text;
    for (const auto& [name, n] : counts) {
      text += (text.empty() ? "" : "; ") + (name.empty() ? std::string("not recorded") : "`" + name + "`") + " (" +
              std::to_string(n) + ")";
    }
    return text.empty() ? std::string("none yet") : text;
  };
  std::ostringstream md;
  md << "# The paper's Tables III–V, measured here\n\n"
     << "Profile `" << o.profile << "`, " << runs << " run(s) per cell, " << o.threads
     << " planner thread(s) per run. Each cell: successes/runs · mean ± sd of the "
     << "successful runs' planning time [s] (validated composite paths only). *paper*: the paper's number "
     << "(Intel i7-8700; its scenes, which ours rebuild from its text).\n\n"
     << "Hosts (runs): " << list(hosts) << ".\nBuilds (runs): " << list(builds) << ".\n";
  const auto columnsOf = [&](const std::string& table) {
    if (table == "V") {
      std::vector<std::string> v;
      for (double t : kThresholds) v.push_back(thresholdName(t));
      return v;
    }
    return kPlanners;
  };
  for (const auto& [table, scenes] : layout) {
    const auto columns = columnsOf(table);
    md << "\n## Table " << table << " — "
       << (table == "III" ? "SCHF vs the fully centralized frameworks"
           : table == "IV" ? "the fully decoupled framework"
                           : "SCHF with different thres (RRTConnect)")
       << "\n\n| scene | framework |";
    for (const auto& c : columns) md << ' ' << (table == "V" ? "thres " + c : c) << " |";
    md << "\n|---|---|";
    for (std::size_t k = 0; k < columns.size(); ++k) md << "---|";
    md << '\n';
    for (const auto& scene : kScenes) {
      const auto sceneIt = scenes.find(scene);
      if (sceneIt == scenes.end()) continue;
      const auto& frameworks = table == "III" ? kTable3Frameworks
                               : table == "IV" ? kTable4Frameworks
                                               : std::vector<std::string>{"schf"};
      for (const auto& framework : frameworks) {
        const auto rowIt = sceneIt->second.find(framework);
        if (rowIt == sceneIt->second.end()) continue;
        md << "| (" << scene << ") | " << label(framework) << " |";
        for (const auto& column : columns) {
          const auto cellIt = rowIt->second.find(column);
          if (cellIt == rowIt->second.end()) {
            md << "  |";
            continue;
          }
          md << ' ' << cellText(statsOf(runsOfCell(*cellIt->second))) << " |";
        }
        md << '\n';
        // The paper's row beside ours: its SCHF is our paper mode; its Table V is its SCHF.
        nlohmann::json paperRow;
        if (table == "III") {
          const std::string key = framework == "schf_paper" ? "schf" : framework;
          if (framework != "schf") paperRow = at(paper, {"table3", scene, key});
        } else if (table == "IV" && framework == "decoupled") {
          paperRow = at(paper, {"table4", scene});
        } else if (table == "V") {
          paperRow = at(paper, {"table5", scene});
        }
        if (!paperRow.is_null()) {
          md << "| | *paper* |";
          for (const auto& column : columns) md << ' ' << formatPaper(at(paperRow, {column})) << " |";
          md << '\n';
        }
      }
    }
  }
  // The goal, cell by cell: SCHF (default) ≥ 10× faster than the best baseline where both
  // succeed, and 10/10 where every baseline fails.
  if (const auto it = layout.find("III"); it != layout.end()) {
    md << "\n## SCHF (default) against the best centralized baseline, same runs\n\n"
       << "| scene | planner | SCHF default | best of PJ/AT/TB | speed-up |\n|---|---|---|---|---|\n";
    for (const auto& [scene, rows] : it->second) {
      for (const auto& planner : kPlanners) {
        const auto schfRow = rows.find("schf");
        if (schfRow == rows.end() || !schfRow->second.count(planner)) continue;
        const auto schf = statsOf(runsOfCell(*schfRow->second.at(planner)));
        std::optional<CellStats> best;
        std::string bestName;
        bool baselineRan = false;
        for (const std::string baseline : {"pj", "at", "tb"}) {
          const auto row = rows.find(baseline);
          if (row == rows.end() || !row->second.count(planner)) continue;
          const auto s = statsOf(runsOfCell(*row->second.at(planner)));
          baselineRan = baselineRan || s.total > 0;
          if (s.success > 0 && (!best || s.mean < best->mean)) {
            best = s;
            bestName = label(baseline);
          }
        }
        md << "| (" << scene << ") | " << planner << " | " << cellText(schf) << " | ";
        if (!best) {
          md << (baselineRan ? "all fail" : "not run") << " | — |\n";
        } else {
          md << bestName << ' ' << cellText(*best) << " | ";
          if (schf.success > 0 && schf.mean > 0.0) {
            char buf[32];
            std::snprintf(buf, sizeof buf, "%.1f×", best->mean / schf.mean);
            md << buf << " |\n";
          } else {
            md << "— |\n";
          }
        }
      }
    }
  }
  return md.str();
}

/// One OMPL benchmark log per table and scene (ompl::tools::Benchmark's format, which
/// ompl_benchmark_statistics.py turns into a Planner Arena database): each framework–planner
/// pair (Table V: each thres) is a "planner". Returns the files written.
std::vector<std::string> writeOmplLogs(const std::vector<Cell>& cells, const std::map<std::string, nlohmann::json>& records,
                                       int runs, const std::filesystem::path& dir) {
  std::map<std::pair<std::string, std::string>, std::vector<const Cell*>> experiments;
  for (const auto& c : cells) experiments[{c.table, c.scene}].push_back(&c);
  std::vector<std::string> written;
  std::filesystem::create_directories(dir);
  // Per-run properties: name, type, record field.
  const std::vector<std::tuple<std::string, std::string, std::string>> properties = {
      {"time", "REAL", "time_s"},
      {"solved", "BOOLEAN", "success"},
      {"path length", "REAL", "path_length"},
      {"rotation", "REAL", "rotation"},
      {"validity checks", "INTEGER", "validity_checks"},
      {"waypoints", "INTEGER", "waypoints"},
      {"execution time", "REAL", "execution_time_s"}};
  for (const auto& [experiment, members] : experiments) {
    const auto& [table, scene] = experiment;
    std::vector<std::pair<std::string, std::vector<const nlohmann::json*>>> planners;
    double total = 0.0;
    for (const auto* c : members) {
      std::vector<const nlohmann::json*> done;
      for (int k = 0; k < runs; ++k) {
        if (auto it = records.find(c->key(k)); it != records.end()) {
          done.push_back(&it->second);
          total += it->second["time_s"].get<double>();
        }
      }
      if (done.empty()) continue;
      const std::string name = table == "V" ? "schf_thres_" + thresholdName(c->threshold) : c->framework + "_" + c->planner;
      planners.emplace_back(name, std::move(done));
    }
    if (planners.empty()) continue;
    const auto path = dir / ("table" + table + "-" + scene + ".log");
    std::ofstream log(path);
    log << "m3plan version " << M3PLAN_VERSION_STRING << "\n"
        << "Experiment table" << table << "_scene_" << scene << "\n"
        << "Running on " << hostName() << "\n"
        << "Starting at unknown\n"
        << "<<<|\nm3plan-bench tables: Table " << table << ", scene (" << scene << ")\n|>>>\n"
        << "<<<|\n|>>>\n"
        << 0 << " is the random seed\n"
        << members.front()->timeLimit << " seconds per run\n"
        << 0 << " MB per run\n"
        << runs << " runs per planner\n"
        << total << " seconds spent to collect the data\n"
        << planners.size() << " planners\n";
    for (const auto& [name, done] : planners) {
      log << name << "\n0 common properties\n" << properties.size() << " properties for each run\n";
      for (const auto& [property, type, field] : properties) log << property << ' ' << type << "\n";
      log << done.size() << " runs\n";
      for (const auto* r : done) {
        for (const auto& [property, type, field] : properties) {
          const auto& v = (*r)[field];
          if (v.is_boolean()) {
            log << (v.get<bool>() ? 1 : 0);
          } else if (v.is_number()) {
            log << v.dump();
          }
          log << "; ";
        }
        log << "\n";
      }
      log << ".\n";
    }
    written.push_back(path.string());
  }
  return written;
}

}  // namespace

std::string TableCell::key(int run) const {
  std::ostringstream k;
  k << table << '|' << scene << '|' << framework << '|' << planner << '|' << threshold << '|' << timeLimit << '|' << run;
  return k.str();
}

nlohmann::json runTablesBenchmark(const TablesOptions& options) {
  const auto cells = cellsOf(options);
  const int runs = runsOf(options);
  std::filesystem::create_directories(options.outDir);
  const auto resultsPath = std::filesystem::path(options.outDir) / "results.jsonl";
  std::map<std::string, std::string> sceneFiles;  // scene → its file's fingerprint
  for (const auto& c : cells) {
    if (!sceneFiles.count(c.scene)) sceneFiles[c.scene] = sceneFingerprint(std::filesystem::path(options.scenesDir) / (c.scene + ".yaml"));
  }
  std::map<std::string, nlohmann::json> records;
  if (std::ifstream in(resultsPath); in) {
    std::string line;
    while (std::getline(in, line)) {
      if (line.empty()) continue;
      try {
        auto record = nlohmann::json::parse(line);
        if (!record.contains("key")) continue;
        // A run made with another --seed or --threads is not this one (it stays in the file).
        if (record.value("seed", std::uint64_t{0}) != options.seed + record.value("run", std::uint64_t{0}) ||
            record.value("threads", 0) != options.threads) {
          continue;
        }
        // Nor is one planned on another version of its scene file (runs recorded before
        // fingerprints were count as made on the file as it is).
        if (const auto scene = sceneFiles.find(record.value("scene", std::string{})); scene != sceneFiles.end() &&
            !scene->second.empty() && record.contains("scene_file") && record["scene_file"] != scene->second) {
          continue;
        }
        const std::string key = record["key"].get<std::string>();
        records[key] = std::move(record);
      } catch (const nlohmann::json::exception&) {
        // A line cut short by an interruption: that run is run again.
      }
    }
  }
  std::vector<std::pair<const Cell*, int>> todo;
  int before = 0;
  for (const auto& c : cells) {
    for (int k = 0; k < runs; ++k) {
      if (records.count(c.key(k))) {
        ++before;
      } else if (!options.renderOnly) {
        todo.emplace_back(&c, k);
      }
    }
  }
  const bool showProgress =
      options.progress == "always" || (options.progress == "auto" && isatty(STDERR_FILENO) != 0);
  std::ofstream out(resultsPath, std::ios::app);
  if (!out) throw std::runtime_error("cannot append to " + resultsPath.string());
  const auto start = Clock::now();
  std::mutex mutex;  // the output, the records and the progress line
  std::size_t done = 0;
  const auto announce = [&](const Cell& cell, int run) {
    if (!showProgress) return;
    const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
    const double eta = done == 0 ? 0.0 : elapsed / static_cast<double>(done) * static_cast<double>(todo.size() - done);
    std::cerr << "\r\033[K[tables] run " << before + static_cast<int>(done) + 1 << "/"
              << cells.size() * static_cast<std::size_t>(runs) << " · Table " << cell.table << " (" << cell.scene << ") "
              << label(cell.framework) << ' ' << cell.planner
              << (cell.threshold >= 0.0 ? " thres " + thresholdName(cell.threshold) : "") << " run " << run + 1 << " · "
              << duration(elapsed) << " elapsed" << (done > 0 ? ", ETA " + duration(eta) : "") << std::flush;
  };
  const auto keep = [&](nlohmann::json record) {
    record["profile"] = options.profile;
    record["scene_file"] = sceneFiles.at(record["scene"].get<std::string>());
    out << record.dump() << '\n' << std::flush;  // one line per run: an interruption loses at most the ones in flight
    const std::string key = record["key"].get<std::string>();
    records[key] = std::move(record);
    ++done;
  };
  if (options.server.empty()) {
    CellRunner runner(options);
    for (const auto& [cell, run] : todo) {
      announce(*cell, run);
      keep(runner.run(*cell, run));
    }
  } else {
#ifdef M3PLAN_BENCH_SERVICE
    // `jobs` runs in flight, each its own connection; every scene self-contained in its requests.
    std::map<std::string, v1::InlineProblem> problems;
    for (const auto& c : cells) {
      if (!problems.count(c.scene)) problems[c.scene] = remoteScene(std::filesystem::path(options.scenesDir) / (c.scene + ".yaml"));
    }
    std::atomic<std::size_t> next{0};
    std::exception_ptr failure;
    const auto worker = [&] {
      try {
        const auto client = cli::connectRemote(options.server, 0.0);
        // Replicas behind one address are one image: the build asked once stands for all.
        const std::string build = client->serverInfo().server().build_id();
        for (std::size_t n = next++; n < todo.size(); n = next++) {
          const auto& [cell, run] = todo[n];
          {
            std::lock_guard lock(mutex);
            if (failure) return;
            announce(*cell, run);
          }
          const std::uint64_t seed = options.seed + static_cast<std::uint64_t>(run);
          nlohmann::json record = cellRecord(*cell, run, seed, options.threads);
          record.update(planRemotely(*client, problems.at(cell->scene), *cell, seed, options.threads));
          record["build"] = build;
          std::lock_guard lock(mutex);
          keep(std::move(record));
        }
      } catch (...) {
        std::lock_guard lock(mutex);
        if (!failure) failure = std::current_exception();
      }
    };
    std::vector<std::thread> workers;
    for (int k = 0; k < std::max(1, options.jobs); ++k) workers.emplace_back(worker);
    for (auto& w : workers) w.join();
    if (failure) {
      if (showProgress) std::cerr << "\r\033[K";
      std::rethrow_exception(failure);  // the finished runs are kept: the next call resumes
    }
#else
    throw std::invalid_argument("tables --server: this m3plan-bench was built without the server (M3PLAN_BUILD_SERVER=OFF)");
#endif
  }
  if (showProgress) std::cerr << "\r\033[K";
  nlohmann::json paper;
  if (std::ifstream in(options.paperNumbers); in) {
    try {
      paper = nlohmann::json::parse(in);
    } catch (const nlohmann::json::exception& e) {
      std::cerr << "tables: " << options.paperNumbers << " is not JSON (" << e.what() << "): the paper's numbers are left out\n";
    }
  } else {
    std::cerr << "tables: no " << options.paperNumbers << ": the paper's numbers are left out\n";
  }
  const auto markdownPath = std::filesystem::path(options.outDir) / "tables.md";
  std::ofstream(markdownPath) << renderTables(cells, records, runs, paper, options);
  const auto logs = writeOmplLogs(cells, records, runs, std::filesystem::path(options.outDir) / "ompl");
  return {{"benchmark", "tables"},
          {"summary",
           {{"profile", options.profile},
            {"cells", cells.size()},
            {"runs_per_cell", runs},
            {"runs_now", todo.size()},
            {"runs_before", before},
            {"server", options.server},
            {"seconds", std::chrono::duration<double>(Clock::now() - start).count()},
            {"results", resultsPath.string()},
            {"tables", markdownPath.string()},
            {"ompl_logs", logs}}}};
}

}  // namespace m3plan::bench
