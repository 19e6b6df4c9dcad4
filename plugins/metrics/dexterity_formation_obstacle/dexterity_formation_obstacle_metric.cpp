// Metric plugin "dexterity_formation_obstacle": the paper's f_RC,i = μ · F · B (Eq. (16); after
// Zhang et al., 2022), the default metric of m3plan.

#include "m3plan/plugin/plugin.hpp"

namespace {

using namespace m3plan;

/// Tunables (keys of the plugin's configuration in brackets).
struct DexterityFormationObstacleParams {
  /// Position tolerance of F [m] (formation_position_sigma). Default 0.35.
  double formationPositionSigma = 0.35;
  /// Heading tolerance of F [rad] (formation_yaw_sigma). Default 0.6.
  double formationYawSigma = 0.6;
  /// Base clearance at which B saturates at 1 [m] (safe_clearance). Default 0.5.
  double safeClearance = 0.5;
  /// Random arm configurations estimating each arm's maximum μ (manipulability_samples). Default 20000.
  int manipulabilitySamples = redundancy::DexterityScale::kDefaultSamples;
};

class DexterityFormationObstacleMetric final : public redundancy::RedundancyMetric {
 public:
  DexterityFormationObstacleMetric(const redundancy::MetricContext& context, DexterityFormationObstacleParams params)
      : context_(context), params_(params), scale_(context.checker->team(), params.manipulabilitySamples) {}

  std::string name() const override { return "dexterity_formation_obstacle"; }

  redundancy::MetricValue evaluate(const redundancy::MetricInput& in) const override {
    redundancy::MetricValue v;
    const Eigen::Vector3d base = in.q.head<3>();
    v.dexterity = scale_.dexterity(in.robot, in.frames);
    v.formation = formation(in.robot, base, in.objectPose);
    v.clearance = redundancy::clearanceFactor(context_, in.robot, base, params_.safeClearance);
    v.value = v.dexterity * v.formation * v.clearance;
    return v;
  }

  /// F · B: μ ≤ 1 whatever the arm does. F alone when it cannot beat the bar (B ≤ 1): the
  /// clearance is the expensive factor, and most sampled bases are too far from their formation
  /// place for it to matter.
  double baseUpperBound(const redundancy::BaseBoundInput& in) const override {
    const double f = formation(in.robot, in.base, in.objectPose);
    if (!(f > in.bar)) return f;
    return f * redundancy::clearanceFactor(context_, in.robot, in.base, params_.safeClearance);
  }

 private:
  double formation(int robot, const Eigen::Vector3d& base, const Pose& objectPose) const {
    return redundancy::formationFactor(context_, robot, base, objectPose, params_.formationPositionSigma,
                                       params_.formationYawSigma);
  }

  redundancy::MetricContext context_;
  DexterityFormationObstacleParams params_;
  redundancy::DexterityScale scale_;
};

std::unique_ptr<redundancy::RedundancyMetric> makeMetric(const redundancy::MetricContext& context,
                                                         config::ParameterMap& config) {
  DexterityFormationObstacleParams p;
  p.formationPositionSigma = config.number("formation_position_sigma", p.formationPositionSigma);
  p.formationYawSigma = config.number("formation_yaw_sigma", p.formationYawSigma);
  p.safeClearance = config.number("safe_clearance", p.safeClearance);
  p.manipulabilitySamples = redundancy::DexterityScale::readSamples(config);
  if (!(p.formationPositionSigma > 0.0)) config.fail("formation_position_sigma", "must be > 0");
  if (!(p.formationYawSigma > 0.0)) config.fail("formation_yaw_sigma", "must be > 0");
  if (!(p.safeClearance > 0.0)) config.fail("safe_clearance", "must be > 0");
  if (context.formation.offsets.size() != context.checker->team().members.size()) {
    throw std::invalid_argument("the formation has " + std::to_string(context.formation.offsets.size()) +
                                " robots, the team " + std::to_string(context.checker->team().members.size()));
  }
  return std::make_unique<DexterityFormationObstacleMetric>(context, p);
}

}  // namespace

M3PLAN_METRIC_PLUGIN("dexterity_formation_obstacle", "1.0.0", makeMetric)
