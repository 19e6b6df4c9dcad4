#pragma once
/// \file
/// \brief ModelStore: the robots, environments and problems a server has loaded, each under its
/// content ID, shared read-only by every request. Bounded: past `maxEntries` the least recently
/// used entry that was not preloaded is dropped (requests that hold it keep it alive).

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "m3plan/model/robot_model.hpp"
#include "m3plan/model/robot_resources.hpp"
#include "m3plan/world/environment.hpp"
#include "m3plan/world/problem.hpp"

namespace m3plan::collision {
class CollisionWorld;
}

namespace m3plan::server {

/// \brief A loaded robot model.
struct StoredRobot {
  std::string id;
  std::shared_ptr<const model::RobotModel> model;
  std::string source;  ///< where it came from: a file, or "request"
};

/// \brief A loaded environment.
struct StoredEnvironment {
  std::string id;
  std::string name;
  std::shared_ptr<const world::Environment> environment;
  std::string source;
  /// \brief Its FCL world and prefilters, built on first use (standalone-robot resolves).
  std::shared_ptr<const collision::CollisionWorld> collisionWorld() const;

 private:
  mutable std::once_flag worldOnce_;
  mutable std::shared_ptr<const collision::CollisionWorld> world_;
};

/// \brief A loaded problem, with the IDs of what it refers to and its collision world (built on
/// first use: the distance fields take a while and only planning needs them).
class StoredProblem {
 public:
  StoredProblem(std::string id, std::shared_ptr<const world::Problem> problem, std::vector<std::string> robotIds,
                std::string environmentId, std::string source);
  const std::string& id() const { return id_; }
  const std::shared_ptr<const world::Problem>& problem() const { return problem_; }
  /// \brief The loaded robot model of each team member, in team order.
  const std::vector<std::string>& robotIds() const { return robotIds_; }
  /// \brief The loaded environment it names, or empty when its obstacles are inline.
  const std::string& environmentId() const { return environmentId_; }
  const std::string& source() const { return source_; }
  /// \brief The FCL world and prefilters of the problem's environment (thread-safe, built once).
  std::shared_ptr<const collision::CollisionWorld> collisionWorld() const;

 private:
  std::string id_;
  std::shared_ptr<const world::Problem> problem_;
  std::vector<std::string> robotIds_;
  std::string environmentId_;
  std::string source_;
  mutable std::once_flag worldOnce_;
  mutable std::shared_ptr<const collision::CollisionWorld> world_;
};

/// \brief What a load returned: the entry, and whether the same content was there already.
template <typename T>
struct Loaded {
  std::shared_ptr<const T> entry;
  bool alreadyLoaded = false;
};

/// \brief A problem as text: the YAML and how its references resolve (see InlineProblem in
/// proto/m3plan/v1/planner.proto). Inline models are loaded into the store first.
struct ProblemSource {
  std::string yaml;
  std::string sourceName;  ///< labels messages (a file path, or "request")
  /// \brief Reference as written → loaded ID (after the inline models have been loaded).
  std::map<std::string, std::string> references;
};

/// \brief Limits of the store.
struct StoreLimits {
  int maxEntries = 512;  ///< robots + environments + problems
  int maxRobots = 8;     ///< team size of a problem
};

/// \brief Thread-safe store of loaded models. Loading errors throw ServiceError (INVALID_ARGUMENT
/// with the parser's message, NOT_FOUND for an unknown reference, RESOURCE_EXHAUSTED for a team
/// over the limit).
class ModelStore {
 public:
  explicit ModelStore(StoreLimits limits);

  /// \brief A robot from its description YAML, URDF text and the files they name (the
  /// description's `urdf:` key is not read: the URDF is given; nothing is read from disk).
  /// Messages name the texts `<source>.description_yaml` and `<source>.urdf_xml` (a request's
  /// field paths).
  Loaded<StoredRobot> loadRobot(const model::RobotFiles& files, const std::string& source, bool preloaded = false);
  /// \brief A robot from its description file (and the URDF, meshes and SRDF it names), at
  /// start-up. Gets the ID the same model uploaded by a client gets.
  Loaded<StoredRobot> loadRobotFile(const std::filesystem::path& description, bool preloaded);
  /// \brief An environment: `contentKey` identifies the content completely (bytes and workspace);
  /// `build` is called only when it is new.
  Loaded<StoredEnvironment> loadEnvironment(const std::string& contentKey, const std::string& name,
                                            const std::function<std::shared_ptr<const world::Environment>()>& build,
                                            const std::string& source, bool preloaded = false);
  /// \brief A problem; its robot and environment-file references resolve through
  /// `source.references`, then as a loaded ID, then as a loaded robot's unique name.
  Loaded<StoredProblem> loadProblem(const ProblemSource& source, bool preloaded = false);
  /// \brief A problem file at start-up: its robot files and octree file are loaded as models.
  Loaded<StoredProblem> loadProblemFile(const std::filesystem::path& path, bool preloaded);

  /// \brief By ID, else by unique name; null when unknown. A name several entries share throws
  /// ServiceError(INVALID_ARGUMENT) listing their IDs.
  std::shared_ptr<const StoredRobot> findRobot(const std::string& idOrName) const;
  std::shared_ptr<const StoredEnvironment> findEnvironment(const std::string& idOrName) const;
  std::shared_ptr<const StoredProblem> findProblem(const std::string& idOrName) const;

  std::vector<std::shared_ptr<const StoredRobot>> robots() const;
  std::vector<std::shared_ptr<const StoredEnvironment>> environments() const;
  std::vector<std::shared_ptr<const StoredProblem>> problems() const;

  /// \brief "known: a, b, c" for a NOT_FOUND message (names and IDs).
  std::string knownRobots() const;
  std::string knownEnvironments() const;
  std::string knownProblems() const;

  /// \brief Entries held now (all kinds).
  int size() const;

 private:
  template <typename T>
  struct Slot {
    std::shared_ptr<const T> entry;
    bool preloaded = false;
    std::uint64_t lastUse = 0;
  };
  void makeRoom();  // with the lock held
  std::string resolveReference(const ProblemSource& source, const std::string& reference, bool robot) const;
  template <typename T>
  std::shared_ptr<const T> find(std::map<std::string, Slot<T>>& slots, const std::string& idOrName) const;
  /// The entry under `id` (marked used, and preloaded if asked), or an empty Loaded.
  template <typename T>
  Loaded<T> existing(std::map<std::string, Slot<T>>& slots, const std::string& id, bool preloaded);
  /// Adds `entry` under `id` unless a racing load did first; makes room for it.
  template <typename T>
  Loaded<T> insert(std::map<std::string, Slot<T>>& slots, const std::string& id, std::shared_ptr<const T> entry,
                   bool preloaded);

  StoreLimits limits_;
  mutable std::mutex mutex_;
  mutable std::uint64_t clock_ = 0;  // use counter, under mutex_
  mutable std::map<std::string, Slot<StoredRobot>> robots_;
  mutable std::map<std::string, Slot<StoredEnvironment>> environments_;
  mutable std::map<std::string, Slot<StoredProblem>> problems_;
};

}  // namespace m3plan::server
