#pragma once
/// \file
/// \brief The compatibility condition fCC: is the allowed sampling region ASR(t_g,i, thres)
/// non-empty (paper, Eq. (15), Alg. 2)? Variants give the paper's frameworks.

#include <cstdint>
#include <optional>
#include <string>

#include "m3plan/collision/state_check.hpp"
#include "m3plan/kinematics/inverse_kinematics.hpp"
#include "m3plan/planning/planning_scene.hpp"
#include "m3plan/redundancy/metric_value.hpp"

namespace m3plan::planning {

/// \brief Tunables of the ASR samplers (one struct for all variants).
struct AsrParams {
  /// \brief thres of Eq. (15): a witness needs f_RC,i > threshold. Default 0.4 (paper, Sec. IV-E).
  double threshold = 0.4;
  /// \brief maxSample of Alg. 2. Default 200.
  int maxSamples = 200;
  /// \brief Base region (getMobileRobotBounds): horizontal distance from the grasp to the base
  /// centre, as [minimum, maximum] [m]; the maximum defaults (≤ 0) to mount offset + 1.15 × reach.
  double minDistance = 0.3;
  /// \brief See minDistance.
  double maxDistance = 0.0;
  /// \brief Bearing of the base around the grasp, ± this angle from straight behind the approach
  /// direction [rad]. Default 1.2.
  double bearingRange = 1.2;
  /// \brief Base heading, ± this angle from facing the grasp [rad]. Default 0.6.
  double headingRange = 0.6;
  /// \brief Try the nominal formation placement before random samples. Default true.
  bool nominalFirst = true;
  /// \brief Halton points instead of pseudo-random ones for the base samples. Default false.
  bool lowDiscrepancy = false;
  /// \brief IK for each base sample (computeIK(t_g, q_b)): few attempts, since a failing base is
  /// cheaper to replace than to insist on (`maxAttempts` applies to arms of 7 or more joints).
  kinematics::IkParams ik = [] {
    kinematics::IkParams p;
    p.maxAttempts = 3;
    p.maxIterations = 60;
    return p;
  }();
  /// \brief IK attempts (`ik.maxAttempts` otherwise) for arms of at most six joints, which have
  /// finitely many solutions per pose: there a failed first attempt almost always means the pose
  /// is out of reach. Scene (f): of 7 902 such poses for the 6-joint arms, 30 attempts of 300
  /// iterations solved 52 (0.7 %); of 939 for the 7-joint arms, 137 (15 %). Default 1.
  int nonRedundantIkAttempts = 1;

  /// \brief `ik` with the attempts for an arm of `armJoints` joints.
  kinematics::IkParams ikFor(int armJoints) const;

  /// \brief Empty when valid, else a message naming the bad field.
  std::string validate() const;
};

/// \brief One query: robot i must hold grasp `grasp` (world) while the object is at `objectPose`.
struct AsrQuery {
  int robot = 0;
  Pose grasp = Pose::Identity();
  Pose objectPose = Pose::Identity();
  /// \brief Seeds this query's samples (derive it from the state so results are reproducible).
  std::uint64_t seed = 0;
  /// \brief A configuration to try before any other (size dof(); empty for none): its base as
  /// the first sample, its arm as that sample's IK seed. The planner passes a neighbouring
  /// state's witness carried to this grasp, so that a tree keeps the placement it has.
  JointVector preferred;
  /// \brief A witness's base footprint must keep this clearance from ground obstacles and the
  /// workspace edge [m] (the plan's min_base_clearance; 0 = touching allowed).
  double minBaseClearance = 0.0;
};

/// \brief Outcome of an ASR check.
struct AsrResult {
  /// \brief ASR non-empty (for samplers that check robots: a witness was found).
  bool nonEmpty = false;
  /// \brief The witness configuration q_i (when checksRobots()).
  JointVector witness;
  /// \brief Its metric.
  redundancy::MetricValue metric;
  /// \brief Base samples tried and IK calls made.
  int samples = 0;
  int ikCalls = 0;
  /// \brief Metric evaluations that failed (NaN, out of range, exception): counted, not fatal.
  int metricFailures = 0;
  /// \brief Why the region is empty: the most frequent rejection ("no IK solution", "collision",
  /// "metric below threshold").
  std::string reason;
};

/// \brief fCC: decides whether a grasp pose is acceptable for robot i. Immutable, thread-safe.
class AsrSampler {
 public:
  virtual ~AsrSampler();
  /// \brief Variant name ("semi_coupled", "decoupled", "centralized").
  virtual std::string name() const = 0;
  /// \brief False for the decoupled framework: no robot is checked, no witness returned.
  virtual bool checksRobots() const = 0;
  /// \brief Threshold the witness must beat (for path following along edges).
  virtual double threshold() const = 0;
  /// \brief Runs the check; `ws` is the caller's.
  virtual AsrResult sample(const PlanningScene& scene, const AsrQuery& query, collision::TeamWorkspace& ws) const = 0;
  /// \brief A condition on the object pose alone, which the object planner checks at every state
  /// and at every step of every edge (after the object's own collision check), where sample()
  /// sees the checked states only: e.g. the virtual-structure baseline's footprint, which must
  /// stay clear along the whole path. Empty = admitted; else why not. Default: every pose.
  virtual std::string objectPoseRefusal(const PlanningScene& scene, const Pose& objectPose) const;
};

}  // namespace m3plan::planning
