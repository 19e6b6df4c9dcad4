#pragma once
/// \file
/// \brief The default f_RC,i = μ · F · B (paper, Eq. (16); after Zhang et al., 2022).

#include <memory>
#include <vector>

#include "m3plan/collision/scene_collision_checker.hpp"
#include "m3plan/redundancy/nominal_formation.hpp"
#include "m3plan/redundancy/redundancy_metric.hpp"

namespace m3plan::redundancy {

/// \brief Tunables of DexterityFormationObstacleMetric.
struct DexterityFormationObstacleParams {
  /// \brief Position tolerance of the formation factor F [m]: F = exp(−½(‖Δp‖²/σp² + Δψ²/σψ²)).
  /// Default 0.35.
  double formationPositionSigma = 0.35;
  /// \brief Heading tolerance of F [rad]. Default 0.6.
  double formationYawSigma = 0.6;
  /// \brief Base clearance at which B saturates at 1 [m]: B = clamp(clearance / d, 0, 1). Default 0.5.
  double safeClearance = 0.5;
  /// \brief Random in-limit configurations used to estimate each arm's maximum manipulability.
  /// Default 20000.
  int manipulabilitySamples = 20000;
  /// \brief Which factors are used (the others count as 1): lets the plugins offer μ alone, μ·B…
  bool useDexterity = true;
  bool useFormation = true;
  bool useClearance = true;

  /// \brief Empty when valid, else a message naming the bad field.
  std::string validate() const;
};

/// \brief μ · F · B with μ = manipulability / its maximum over the arm's workspace (estimated
/// once per robot model), F the closeness to the nominal formation, B the saturated base
/// clearance from ground obstacles.
class DexterityFormationObstacleMetric final : public RedundancyMetric {
 public:
  DexterityFormationObstacleMetric(std::shared_ptr<const collision::SceneCollisionChecker> checker,
                                   NominalFormation formation, DexterityFormationObstacleParams params = {});
  std::string name() const override;
  MetricValue evaluate(const MetricInput& input) const override;
  /// \brief F · B of the base (μ ≤ 1 whatever the arm does).
  double baseUpperBound(const BaseBoundInput& input) const override;
  /// \brief The maximum manipulability used to normalise μ for robot i.
  double maxManipulability(int robot) const { return maxManipulability_[static_cast<std::size_t>(robot)]; }

 private:
  double formationFactor(int robot, const Eigen::Vector3d& base, const Pose& objectPose) const;
  double clearanceFactor(int robot, const Eigen::Vector3d& base) const;

  std::shared_ptr<const collision::SceneCollisionChecker> checker_;
  NominalFormation formation_;
  DexterityFormationObstacleParams params_;
  std::vector<double> maxManipulability_;
};

/// \brief Estimates max μ of a robot's arm over random in-limit configurations (deterministic).
double estimateMaxManipulability(const model::RobotModel& robot, int samples);

}  // namespace m3plan::redundancy
