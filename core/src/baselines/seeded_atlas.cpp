#include "seeded_atlas.hpp"

#include <ompl/base/spaces/constraint/AtlasChart.h>

#include <cmath>

namespace m3plan::baselines::detail {
namespace {

namespace ob = ompl::base;

/// Draws per sample before giving up, OMPL's (ATLAS_STATE_SPACE_SAMPLES).
constexpr unsigned kAttempts = ompl::magic::ATLAS_STATE_SPACE_SAMPLES;

}  // namespace

SeededAtlasSampler::SeededAtlasSampler(const ob::AtlasStateSpace* atlas, std::uint32_t seed)
    : ob::StateSampler(atlas), atlas_(atlas) {
  rng_.setLocalSeed(seed);
}

void SeededAtlasSampler::sampleUniform(ob::State* state) {
  auto& s = *state->as<ob::AtlasStateSpace::StateType>();
  const auto k = atlas_->getManifoldDimension();
  Eigen::VectorXd u(k);
  ob::AtlasChart* chart = nullptr;
  bool found = false;
  for (unsigned attempt = 0; attempt < kAttempts && !found; ++attempt) {
    chart = atlas_->sampleChart();
    // Uniform in the k-ball: a Gaussian direction, a radius distributed as the ball's volume.
    for (unsigned i = 0; i < k; ++i) u[i] = rng_.gaussian01();
    u *= atlas_->getRho_s() * std::pow(rng_.uniform01(), 1.0 / k) / u.norm();
    found = chart->inPolytope(u) && chart->psi(u, s);
  }
  if (!found) atlas_->copyState(&s, chart->getOrigin());  // as OMPL's: the last chart's centre
  space_->enforceBounds(state);
  chart->psiInverse(s, u);
  chart->borderCheck(u);
  s.setChart(atlas_->owningChart(&s));
}

template <typename Draw>
void SeededAtlasSampler::sampleInChartOf(ob::State* state, const ob::State* of, const Draw& draw) {
  auto& s = *state->as<ob::AtlasStateSpace::StateType>();
  const auto* from = of->as<ob::AtlasStateSpace::StateType>();
  ob::AtlasChart* chart = atlas_->getChart(from, true);
  if (chart == nullptr) {  // no chart can be made at `of`
    sampleUniform(state);
    return;
  }
  const auto k = atlas_->getManifoldDimension();
  Eigen::VectorXd at(k), u(k);
  chart->psiInverse(*from, at);
  bool found = false;
  for (unsigned attempt = 1; attempt < kAttempts && !found; ++attempt) {
    draw(at, u);
    found = chart->psi(u, s);
  }
  if (!found) atlas_->copyState(state, of);
  settle(s, chart);
}

void SeededAtlasSampler::sampleUniformNear(ob::State* state, const ob::State* near, double distance) {
  // OMPL 1.5's draw, kept so that AT and TB sample as OMPL's do: a direction biased towards
  // `near`'s chart coordinates, a radius up to `distance` from the chart's centre.
  const double k = atlas_->getManifoldDimension();
  sampleInChartOf(state, near, [&](const Eigen::VectorXd& at, Eigen::VectorXd& u) {
    for (Eigen::Index i = 0; i < u.size(); ++i) u[i] = at[i] + rng_.gaussian01();
    u *= distance * std::pow(rng_.uniform01(), 1.0 / k) / u.norm();
  });
}

void SeededAtlasSampler::sampleGaussian(ob::State* state, const ob::State* mean, double stdDev) {
  sampleInChartOf(state, mean, [&](const Eigen::VectorXd& at, Eigen::VectorXd& u) {
    for (Eigen::Index i = 0; i < u.size(); ++i) u[i] = at[i] + rng_.gaussian(0.0, stdDev);
  });
}

void SeededAtlasSampler::settle(ob::AtlasStateSpace::StateType& state, ob::AtlasChart* chart) const {
  space_->enforceBounds(&state);
  Eigen::VectorXd u(atlas_->getManifoldDimension());
  chart->psiInverse(state, u);
  if (chart->inPolytope(u)) {
    chart->borderCheck(u);
  } else {
    chart = atlas_->getChart(&state, true);
  }
  state.setChart(chart);
}

}  // namespace m3plan::baselines::detail
