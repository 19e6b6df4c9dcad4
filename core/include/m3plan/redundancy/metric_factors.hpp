#pragma once
/// \file
/// \brief The factors of f_RC,i = μ · F · B (paper, Eq. (16)) as building blocks, so that every
/// metric variant (each its own plugin) computes them the same way.

#include <vector>

#include "m3plan/config/parameter_map.hpp"
#include "m3plan/kinematics/kinematics_workspace.hpp"
#include "m3plan/redundancy/metric_context.hpp"

namespace m3plan::redundancy {

/// \brief μ normalised to [0, 1]: manipulability over its maximum on the arm's workspace, the
/// maximum estimated once per distinct robot model of the team (deterministic).
class DexterityScale {
 public:
  /// \brief Default number of random arm configurations of the estimate.
  static constexpr int kDefaultSamples = 20000;
  /// \brief The sample count from a metric's configuration (key `manipulability_samples`,
  /// default kDefaultSamples, at least 100).
  static int readSamples(config::ParameterMap& config);

  /// \brief Estimates every robot's maximum from `samples` random in-limit arm configurations.
  DexterityScale(const model::Team& team, int samples);
  /// \brief μ_i / max μ_i for the configuration whose frames are in `frames`, clamped to [0, 1].
  double dexterity(int robot, const kinematics::KinematicsWorkspace& frames) const;
  /// \brief The maximum manipulability used for robot i.
  double maxManipulability(int robot) const { return max_[static_cast<std::size_t>(robot)]; }

 private:
  const model::Team* team_;
  std::vector<double> max_;
};

/// \brief F: exp(−½(‖Δp‖²/σp² + Δψ²/σψ²)) with (Δp, Δψ) the base's offset from its place in the
/// nominal formation, in the grasp's ground frame (see docs/planning.md). In (0, 1].
double formationFactor(const MetricContext& context, int robot, const Eigen::Vector3d& base, const Pose& objectPose,
                       double positionSigma, double yawSigma);

/// \brief B: the base footprint's clearance from ground obstacles over `safeClearance`, clamped
/// to [0, 1] (0 when the base stands on an obstacle).
double clearanceFactor(const MetricContext& context, int robot, const Eigen::Vector3d& base, double safeClearance);

/// \brief Estimates max μ of a robot's arm over random in-limit configurations (deterministic).
double estimateMaxManipulability(const model::RobotModel& robot, int samples);

}  // namespace m3plan::redundancy
