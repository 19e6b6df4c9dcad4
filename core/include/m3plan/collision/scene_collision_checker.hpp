#pragma once
/// \file
/// \brief SceneCollisionChecker: every collision query the planner makes, for one team and
/// object in one CollisionWorld.
///
/// Exact answers come from FCL (shape vs octree, shape vs shape). A query first consults the
/// precomputed 3-D distance field: a shape whose bounding sphere is farther from every occupied
/// voxel than the field's worst-case error is free without calling FCL. Robot–robot, self and
/// robot–object pairs are pre-filtered with bounding spheres the same way.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "m3plan/collision/collision_world.hpp"
#include "m3plan/model/object_model.hpp"
#include "m3plan/model/team.hpp"

namespace m3plan::collision {

/// \brief Opaque per-robot FCL geometry (keeps FCL out of this header).
struct RobotCollisionGeometry;

/// \brief Which links touched: link indices of RobotModel::links(), −1 for "not a robot link"
/// (the environment or the object).
struct Contact {
  int linkA = -1;
  int linkB = -1;
};

/// \brief Immutable, shared by every thread; queries take link poses the caller computed
/// (kinematics::computeLinkPoses), so no per-call state lives here.
class SceneCollisionChecker {
 public:
  SceneCollisionChecker(std::shared_ptr<const CollisionWorld> world, std::shared_ptr<const model::Team> team,
                        std::shared_ptr<const model::ObjectModel> object);
  ~SceneCollisionChecker();
  SceneCollisionChecker(const SceneCollisionChecker&) = delete;
  SceneCollisionChecker& operator=(const SceneCollisionChecker&) = delete;

  /// \brief The object at `objectPose` intersects an obstacle.
  bool objectCollides(const Pose& objectPose) const;
  /// \brief objectCollides, and when the distance field alone proves the object free, how far
  /// [m] every point of the object may move from this pose and stay free (`freeMargin` > 0;
  /// 0 when FCL decided). A caller stepping along a path may skip the poses within that margin.
  bool objectCollides(const Pose& objectPose, double& freeMargin) const;
  /// \brief Whether that margin alone makes the object free at `objectPose`, given free with
  /// `freeMargin` at `provenFree`: every point of it moved less than the margin
  /// (|Δt| + objectRadius()·‖ΔR‖_F bounds the motion).
  bool freeByMargin(const Pose& provenFree, double freeMargin, const Pose& objectPose) const;
  /// \brief Radius of the sphere about the object's origin that contains the object [m].
  double objectRadius() const;
  /// \brief First link of robot i (links at `linkPoses`) that intersects an obstacle.
  std::optional<Contact> robotEnvironmentContact(int robot, const std::vector<Pose>& linkPoses) const;
  /// \brief First pair of non-adjacent, not-allowed links of robot i that intersect.
  std::optional<Contact> selfContact(int robot, const std::vector<Pose>& linkPoses) const;
  /// \brief Every pair of distinct links (i < j) of robot i whose geometry intersects, adjacent
  /// and allowed pairs included: what a model check counts to suggest which pairs to exclude.
  std::vector<std::pair<int, int>> intersectingLinkPairs(int robot, const std::vector<Pose>& linkPoses) const;
  /// \brief First pair (link of i, link of j) that intersects.
  std::optional<Contact> robotRobotContact(int robotI, const std::vector<Pose>& posesI, int robotJ,
                                           const std::vector<Pose>& posesJ) const;
  /// \brief First link of robot i (links at `linkPoses`) that intersects the sphere (a point
  /// when `radius` is 0): a dynamic obstacle.
  std::optional<Contact> robotSphereContact(int robot, const std::vector<Pose>& linkPoses, const Eigen::Vector3d& centre,
                                            double radius) const;
  /// \brief First link of robot i, other than its grasp links, that intersects the object.
  std::optional<Contact> robotObjectContact(int robot, const std::vector<Pose>& linkPoses,
                                            const Pose& objectPose) const;
  /// \brief Clearance [m] between robot i's base footprint at (x, y, yaw) and the nearest ground
  /// obstacle or workspace edge; ≤ 0 when the footprint overlaps one. Evaluated on the 2-D
  /// field along the footprint's outline (every 10 cm) and medial axis: accurate to about a cell.
  double baseClearance(int robot, double x, double y, double yaw) const;
  /// \brief The same where it is below `atLeast`; where it is at least `atLeast`, possibly a
  /// smaller value that still is (a bound from the field at the base centre alone, most bases
  /// far from obstacles): for tests against a clearance and for factors that saturate there.
  double baseClearance(int robot, double x, double y, double yaw, double atLeast) const;

  /// \brief Number of self-collision pairs checked for robot i (after exclusions).
  std::size_t selfPairCount(int robot) const;
  /// \brief The world.
  const CollisionWorld& world() const { return *world_; }
  /// \brief The team.
  const model::Team& team() const { return *team_; }
  /// \brief The object.
  const model::ObjectModel& object() const { return *object_; }

 private:
  std::shared_ptr<const CollisionWorld> world_;
  std::shared_ptr<const model::Team> team_;
  std::shared_ptr<const model::ObjectModel> object_;
  std::vector<std::unique_ptr<RobotCollisionGeometry>> robots_;
  struct ObjectGeometry;
  std::unique_ptr<ObjectGeometry> objectGeometry_;
};

}  // namespace m3plan::collision
