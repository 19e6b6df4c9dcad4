#pragma once
/// \file
/// \brief The fully centralized baselines of the paper's Simulation 1 (Table III): one OMPL
/// planner over the whole composite configuration c = (q_1 … q_n, t_obj) on the closed-chain
/// manifold f_C³(c) = 0, with OMPL's constrained state spaces — PJ (ProjectedStateSpace: Newton
/// projection of every sample, Appendix A), AT (AtlasStateSpace) and TB (TangentBundleStateSpace).
/// Same collision checking, validation and timing as SCHF; no redundancy metric in the search.

#include <memory>
#include <optional>
#include <string>

#include "m3plan/planning/asr_sampler.hpp"
#include "m3plan/planning/transport_planner.hpp"

namespace m3plan::baselines {

/// \brief How the planner stays on the manifold.
enum class ConstrainedMethod {
  Projection,     ///< "pj": ProjectedStateSpace
  Atlas,          ///< "at": AtlasStateSpace
  TangentBundle,  ///< "tb": TangentBundleStateSpace
};

/// \brief "pj", "at", "tb" (the framework names the bench and the server accept).
const char* frameworkName(ConstrainedMethod method);
/// \brief The method of a framework name; nothing for any other name.
std::optional<ConstrainedMethod> constrainedMethodOf(const std::string& framework);

/// \brief Tunables of the constrained spaces. Zero means OMPL's own default where noted.
struct ConstrainedParams {
  ConstrainedMethod method = ConstrainedMethod::Projection;
  /// \brief ‖f_C³(c)‖ a state may keep (position [m] and rotation [rad] rows together). Default
  /// 1e-3: well inside the validation's closed-chain tolerance (PlanParams, 5e-3).
  double tolerance = 1e-3;
  /// \brief Newton iterations of one projection. Default 50 (OMPL's).
  int projectionIterations = 50;
  /// \brief Step along the manifold when checking and interpolating motions, in c's Euclidean
  /// distance (metres and radians mixed). Default 0.05 (OMPL's).
  double delta = 0.05;
  /// \brief Largest manifold distance a step may travel per ambient step (OMPL's λ). Default 2.
  double lambda = 2.0;
  /// \brief AT/TB: how far a chart's points may leave the manifold (OMPL's ε); 0 = OMPL's 0.05.
  double atlasEpsilon = 0.0;
  /// \brief AT/TB: radius of a chart's validity region (OMPL's ρ); 0 = OMPL's 5 δ.
  double atlasRho = 0.0;
  /// \brief AT/TB: share of samples that explore beyond the charts (OMPL's exploration); 0 =
  /// OMPL's 0.75.
  double atlasExploration = 0.0;
  /// \brief The planner's extension range in c's distance (its "range" parameter, where it has
  /// one); 0 = OMPL's default, a fifth of the space's extent (tens of units here: every base's
  /// workspace and every joint's range add to it).
  double range = 0.0;
  /// \brief Composite start-goal pairs sampled before the goal counts as unreachable: each robot's
  /// goal configuration is an ASR witness at t_goal (the paper samples c_goal with π(c_goal) =
  /// t_goal); the team's must also be free of robot–robot contact. Default 20.
  int goalSearches = 20;
  /// \brief Empty when valid, else a message naming the bad field.
  std::string validate() const;
};

/// \brief PJ / AT / TB on one scene. The goal sampler (SCHF's fCC, e.g. semi_coupled) gives the
/// goal configuration; it plays no part in the search.
class ConstrainedCompositePlanner : public planning::TransportPlanner {
 public:
  ConstrainedCompositePlanner(planning::PlanningScene scene, std::shared_ptr<const planning::AsrSampler> goalSampler,
                              ConstrainedParams params = {});
  /// \brief The composite path: the OMPL planner `params.planner` on the manifold until an exact
  /// solution whose interpolated path passes the end-to-end validation (a path that fails it is
  /// dropped and the search goes on), simplified when `params.simplify`, timed like SCHF's.
  /// Reads planner, timeLimit, seed, threads (racing instances as SCHF), simplify,
  /// controlPeriod, closedChainTolerance, resolver (step limits, base clearance, timing scales).
  /// AT and TB sample through OMPL's atlas sampler, seeded process-wide: their runs are not
  /// reproducible by `seed` alone (PJ's are, with one thread).
  planning::PlanResult plan(const planning::PlanParams& params, const std::atomic<bool>* cancel = nullptr,
                            planning::PlanProgress* progress = nullptr) const override;
  const planning::PlanningScene& scene() const override { return scene_; }
  const ConstrainedParams& params() const { return params_; }

 private:
  planning::PlanningScene scene_;
  std::shared_ptr<const planning::AsrSampler> goalSampler_;
  ConstrainedParams params_;
};

}  // namespace m3plan::baselines
