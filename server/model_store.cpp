#include "model_store.hpp"

#include <yaml-cpp/yaml.h>

#include <fstream>
#include <sstream>

#include "content_id.hpp"
#include "m3plan/collision/collision_world.hpp"
#include "m3plan/model/model_error.hpp"
#include "m3plan/world/world_error.hpp"
#include "service_error.hpp"

namespace m3plan::server {
namespace {

std::string readFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ServiceError(ErrorCode::NotFound, path.string() + ": cannot open");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

const std::string& nameOf(const StoredRobot& r) { return r.model->name(); }
const std::string& nameOf(const StoredEnvironment& e) { return e.name; }
const std::string& nameOf(const StoredProblem& p) { return p.problem()->name; }

/// The references a problem's YAML makes: each team member's `robot:` and `environment.file:`.
struct References {
  std::vector<std::string> robots;
  std::string environmentFile;
};

References referencesOf(const std::string& yaml, const std::string& source) {
  References refs;
  YAML::Node root;
  try {
    root = YAML::Load(yaml);
  } catch (const YAML::Exception& e) {
    throw ServiceError(ErrorCode::InvalidArgument,
                       source + ": malformed YAML at line " + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  if (!root.IsMap()) throw ServiceError(ErrorCode::InvalidArgument, source + ": a problem must be a YAML mapping");
  try {
    if (const auto team = root["team"]; team && team.IsSequence()) {
      for (const auto& member : team) {
        if (member.IsMap() && member["robot"] && member["robot"].IsScalar()) refs.robots.push_back(member["robot"].as<std::string>());
      }
    }
    if (const auto env = root["environment"]; env && env.IsMap() && env["file"] && env["file"].IsScalar()) {
      refs.environmentFile = env["file"].as<std::string>();
    }
  } catch (const YAML::Exception&) {
    // The strict parser reports the structure's faults with their keys.
  }
  return refs;
}

}  // namespace

StoredProblem::StoredProblem(std::string id, std::shared_ptr<const world::Problem> problem,
                             std::vector<std::string> robotIds, std::string environmentId, std::string source)
    : id_(std::move(id)), problem_(std::move(problem)), robotIds_(std::move(robotIds)),
      environmentId_(std::move(environmentId)), source_(std::move(source)) {}

std::shared_ptr<const collision::CollisionWorld> StoredProblem::collisionWorld() const {
  std::call_once(worldOnce_, [this] { world_ = std::make_shared<const collision::CollisionWorld>(problem_->environment); });
  return world_;
}

std::shared_ptr<const collision::CollisionWorld> StoredEnvironment::collisionWorld() const {
  std::call_once(worldOnce_, [this] { world_ = std::make_shared<const collision::CollisionWorld>(environment); });
  return world_;
}

ModelStore::ModelStore(StoreLimits limits) : limits_(limits) {}

int ModelStore::size() const {
  std::lock_guard lock(mutex_);
  return static_cast<int>(robots_.size() + environments_.size() + problems_.size());
}

void ModelStore::makeRoom() {
  while (static_cast<int>(robots_.size() + environments_.size() + problems_.size()) >= limits_.maxEntries) {
    // The least recently used entry that was not preloaded, of any kind.
    std::uint64_t oldest = UINT64_MAX;
    std::function<void()> evict;
    const auto consider = [&](auto& slots) {
      for (auto it = slots.begin(); it != slots.end(); ++it) {
        if (!it->second.preloaded && it->second.lastUse < oldest) {
          oldest = it->second.lastUse;
          evict = [&slots, it] { slots.erase(it); };
        }
      }
    };
    consider(robots_);
    consider(environments_);
    consider(problems_);
    if (!evict) {
      throw ServiceError(ErrorCode::ResourceExhausted, "the server holds " + std::to_string(limits_.maxEntries) +
                                                           " preloaded models (limits.max_loaded_models)");
    }
    evict();
  }
}

template <typename T>
std::shared_ptr<const T> ModelStore::find(std::map<std::string, Slot<T>>& slots, const std::string& idOrName) const {
  if (auto it = slots.find(idOrName); it != slots.end()) {
    it->second.lastUse = ++clock_;
    return it->second.entry;
  }
  Slot<T>* match = nullptr;
  std::string ids;
  int matches = 0;
  for (auto& [id, slot] : slots) {
    if (nameOf(*slot.entry) == idOrName) {
      match = &slot;
      ids += (matches++ ? ", " : "") + id;
    }
  }
  if (matches > 1) {
    throw ServiceError(ErrorCode::InvalidArgument, "'" + idOrName + "' names " + std::to_string(matches) +
                                                       " loaded entries (" + ids + "): use an ID");
  }
  if (!match) return nullptr;
  match->lastUse = ++clock_;
  return match->entry;
}

template <typename T>
Loaded<T> ModelStore::existing(std::map<std::string, Slot<T>>& slots, const std::string& id, bool preloaded) {
  std::lock_guard lock(mutex_);
  auto it = slots.find(id);
  if (it == slots.end()) return {};
  it->second.lastUse = ++clock_;
  it->second.preloaded = it->second.preloaded || preloaded;
  return {it->second.entry, true};
}

template <typename T>
Loaded<T> ModelStore::insert(std::map<std::string, Slot<T>>& slots, const std::string& id, std::shared_ptr<const T> entry,
                             bool preloaded) {
  std::lock_guard lock(mutex_);
  if (auto it = slots.find(id); it != slots.end()) return {it->second.entry, true};  // a racing load won
  makeRoom();
  slots[id] = {entry, preloaded, ++clock_};
  return {entry, false};
}

std::shared_ptr<const StoredRobot> ModelStore::findRobot(const std::string& idOrName) const {
  std::lock_guard lock(mutex_);
  return find(robots_, idOrName);
}
std::shared_ptr<const StoredEnvironment> ModelStore::findEnvironment(const std::string& idOrName) const {
  std::lock_guard lock(mutex_);
  return find(environments_, idOrName);
}
std::shared_ptr<const StoredProblem> ModelStore::findProblem(const std::string& idOrName) const {
  std::lock_guard lock(mutex_);
  return find(problems_, idOrName);
}

namespace {
template <typename T, typename Slots>
std::vector<std::shared_ptr<const T>> entriesOf(const Slots& slots) {
  std::vector<std::shared_ptr<const T>> out;
  for (const auto& [id, slot] : slots) out.push_back(slot.entry);
  return out;
}
template <typename Slots>
std::string known(const Slots& slots) {
  if (slots.empty()) return "none loaded";
  std::string out = "known: ";
  bool first = true;
  for (const auto& [id, slot] : slots) {
    out += (first ? "" : ", ") + nameOf(*slot.entry) + " (" + id + ")";
    first = false;
  }
  return out;
}
}  // namespace

std::vector<std::shared_ptr<const StoredRobot>> ModelStore::robots() const {
  std::lock_guard lock(mutex_);
  return entriesOf<StoredRobot>(robots_);
}
std::vector<std::shared_ptr<const StoredEnvironment>> ModelStore::environments() const {
  std::lock_guard lock(mutex_);
  return entriesOf<StoredEnvironment>(environments_);
}
std::vector<std::shared_ptr<const StoredProblem>> ModelStore::problems() const {
  std::lock_guard lock(mutex_);
  return entriesOf<StoredProblem>(problems_);
}
std::string ModelStore::knownRobots() const {
  std::lock_guard lock(mutex_);
  return known(robots_);
}
std::string ModelStore::knownEnvironments() const {
  std::lock_guard lock(mutex_);
  return known(environments_);
}
std::string ModelStore::knownProblems() const {
  std::lock_guard lock(mutex_);
  return known(problems_);
}

namespace {

std::string robotId(const model::RobotFiles& files) {
  std::vector<std::string_view> parts{files.descriptionYaml, files.urdfXml};
  for (const auto& [reference, content] : files.files) parts.insert(parts.end(), {reference, content});
  return contentId("robot", parts);
}

}  // namespace

Loaded<StoredRobot> ModelStore::loadRobot(const model::RobotFiles& files, const std::string& source, bool preloaded) {
  const std::string id = robotId(files);
  if (auto loaded = existing(robots_, id, preloaded); loaded.entry) return loaded;
  auto stored = std::make_shared<StoredRobot>();
  stored->id = id;
  stored->source = source;
  try {
    const auto description = model::parseRobotDescription(files.descriptionYaml, {}, source + ".description_yaml");
    const model::UploadedRobotResources uploaded(files.files);
    stored->model = model::buildRobotModel(description, files.urdfXml, source + ".urdf_xml", uploaded);
  } catch (const model::ModelError& e) {
    throw ServiceError(ErrorCode::InvalidArgument, e.what());
  }
  return insert(robots_, id, std::shared_ptr<const StoredRobot>(std::move(stored)), preloaded);
}

Loaded<StoredRobot> ModelStore::loadRobotFile(const std::filesystem::path& description, bool preloaded) {
  auto stored = std::make_shared<StoredRobot>();
  model::RobotFiles files;
  try {
    stored->model = model::loadRobotModel(description, &files);
  } catch (const model::ModelError& e) {
    throw ServiceError(ErrorCode::InvalidArgument, e.what());
  }
  const std::string id = robotId(files);
  stored->id = id;
  stored->source = description.string();
  if (auto loaded = existing(robots_, id, preloaded); loaded.entry) return loaded;
  return insert(robots_, id, std::shared_ptr<const StoredRobot>(std::move(stored)), preloaded);
}

Loaded<StoredEnvironment> ModelStore::loadEnvironment(const std::string& contentKey, const std::string& name,
                                                      const std::function<std::shared_ptr<const world::Environment>()>& build,
                                                      const std::string& source, bool preloaded) {
  const std::string id = contentId("env", {contentKey});
  if (auto loaded = existing(environments_, id, preloaded); loaded.entry) return loaded;
  auto stored = std::make_shared<StoredEnvironment>();
  stored->id = id;
  stored->name = name.empty() ? id : name;
  stored->source = source;
  try {
    stored->environment = build();
  } catch (const world::WorldError& e) {
    throw ServiceError(ErrorCode::InvalidArgument, e.what());
  }
  return insert(environments_, id, std::shared_ptr<const StoredEnvironment>(std::move(stored)), preloaded);
}

std::string ModelStore::resolveReference(const ProblemSource& source, const std::string& reference, bool robot) const {
  if (auto it = source.references.find(reference); it != source.references.end()) return it->second;
  if (robot) {
    if (auto r = findRobot(reference)) return r->id;
    throw ServiceError(ErrorCode::NotFound, source.sourceName + ": unknown robot '" + reference + "' (" + knownRobots() + ")");
  }
  if (auto e = findEnvironment(reference)) return e->id;
  throw ServiceError(ErrorCode::NotFound,
                     source.sourceName + ": unknown environment '" + reference + "' (" + knownEnvironments() + ")");
}

Loaded<StoredProblem> ModelStore::loadProblem(const ProblemSource& source, bool preloaded) {
  const References refs = referencesOf(source.yaml, source.sourceName);
  if (static_cast<int>(refs.robots.size()) > limits_.maxRobots) {
    throw ServiceError(ErrorCode::ResourceExhausted, source.sourceName + ": team: " + std::to_string(refs.robots.size()) +
                                                         " robots, the server allows " + std::to_string(limits_.maxRobots) +
                                                         " (limits.max_robots)");
  }
  // The ID covers the text and what every reference resolves to now.
  std::map<std::string, std::shared_ptr<const StoredRobot>> robots;
  std::vector<std::string> parts{source.yaml};
  for (const auto& ref : refs.robots) {
    if (robots.count(ref)) continue;
    const std::string id = resolveReference(source, ref, true);
    auto robot = findRobot(id);
    if (!robot) throw ServiceError(ErrorCode::NotFound, source.sourceName + ": unknown robot '" + id + "' (" + knownRobots() + ")");
    robots[ref] = robot;
  }
  std::shared_ptr<const StoredEnvironment> environment;
  if (!refs.environmentFile.empty()) {
    environment = findEnvironment(resolveReference(source, refs.environmentFile, false));
    if (!environment) {
      throw ServiceError(ErrorCode::NotFound, source.sourceName + ": unknown environment '" + refs.environmentFile + "' (" +
                                                  knownEnvironments() + ")");
    }
  }
  std::vector<std::string> resolvedIds;
  for (const auto& [ref, robot] : robots) {
    parts.push_back(ref);
    parts.push_back(robot->id);
  }
  if (environment) parts.push_back(environment->id);
  std::vector<std::string_view> views(parts.begin(), parts.end());
  const std::string id = contentId("problem", views);
  if (auto loaded = existing(problems_, id, preloaded); loaded.entry) return loaded;
  world::ProblemReferences resolver;
  resolver.robot = [&robots](const std::string& ref) -> std::shared_ptr<const model::RobotModel> {
    auto it = robots.find(ref);
    return it == robots.end() ? nullptr : it->second->model;
  };
  resolver.environment = [&environment](const std::string&, const Eigen::AlignedBox3d& workspace)
      -> std::shared_ptr<const world::Environment> {
    if (!environment) return nullptr;
    // The problem's workspace over the loaded octree (shared, not copied).
    const auto& e = *environment->environment;
    return std::make_shared<const world::Environment>(e.octree(), workspace, e.source());
  };
  std::shared_ptr<const world::Problem> problem;
  try {
    problem = std::make_shared<const world::Problem>(world::parseProblem(source.yaml, source.sourceName, resolver));
  } catch (const world::WorldError& e) {
    throw ServiceError(ErrorCode::InvalidArgument, e.what());
  } catch (const model::ModelError& e) {
    throw ServiceError(ErrorCode::InvalidArgument, e.what());
  }
  std::vector<std::string> memberRobots;
  for (std::size_t i = 0; i < refs.robots.size(); ++i) memberRobots.push_back(robots.at(refs.robots[i])->id);
  auto stored = std::make_shared<const StoredProblem>(id, problem, std::move(memberRobots),
                                                      environment ? environment->id : std::string{}, source.sourceName);
  return insert(problems_, id, std::move(stored), preloaded);
}

Loaded<StoredProblem> ModelStore::loadProblemFile(const std::filesystem::path& path, bool preloaded) {
  ProblemSource source;
  source.yaml = readFile(path);
  source.sourceName = path.string();
  const References refs = referencesOf(source.yaml, source.sourceName);
  const auto base = path.parent_path();
  for (const auto& ref : refs.robots) {
    std::filesystem::path file = ref;
    if (file.is_relative()) file = base / file;
    source.references[ref] = loadRobotFile(file.lexically_normal(), preloaded).entry->id;
  }
  if (!refs.environmentFile.empty()) {
    std::filesystem::path file = refs.environmentFile;
    if (file.is_relative()) file = base / file;
    const std::string bytes = readFile(file);
    source.references[refs.environmentFile] =
        loadEnvironment("octree\n" + bytes, file.stem().string(),
                        [&] { return world::loadEnvironmentBytes(bytes, file.string()); }, file.string(), preloaded)
            .entry->id;
  }
  return loadProblem(source, preloaded);
}

}  // namespace m3plan::server
