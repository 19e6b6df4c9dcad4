#include "partial_shortcuts.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/util/RandomNumbers.h>

namespace m3plan::planning::detail {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

/// Which subspace of (position, tilt, yaw) a shortcut straightens: the tilt apart from the yaw,
/// since sampled tilts wobble where the yaw must turn (or the other way round).
enum class Part : unsigned { Translation = 0, Tilt = 1, Yaw = 2 };

bool straightened(Part part, unsigned subspace) { return subspace == static_cast<unsigned>(part); }

}  // namespace

void subdividePath(og::PathGeometric& path, const ob::SpaceInformation& si, double maxSegment) {
  auto& states = path.getStates();
  if (states.size() < 2 || !(maxSegment > 0.0)) return;
  std::vector<ob::State*> out;
  out.reserve(states.size());
  for (std::size_t k = 0; k + 1 < states.size(); ++k) {
    out.push_back(states[k]);
    const int pieces = static_cast<int>(std::ceil(si.distance(states[k], states[k + 1]) / maxSegment));
    for (int s = 1; s < pieces; ++s) {
      ob::State* mid = si.allocState();
      si.getStateSpace()->interpolate(states[k], states[k + 1], static_cast<double>(s) / pieces, mid);
      out.push_back(mid);
    }
  }
  out.push_back(states.back());
  states = std::move(out);
}

namespace {

/// Distance between two states in the subspaces a part does not straighten: the progress that
/// schedules the straightened part along the stretch.
double keptDistance(const ob::CompoundStateSpace& space, Part part, const ob::State* a, const ob::State* b) {
  const auto* ca = a->as<ob::CompoundState>();
  const auto* cb = b->as<ob::CompoundState>();
  double d = 0.0;
  for (unsigned s = 0; s < space.getSubspaceCount(); ++s) {
    if (straightened(part, s)) continue;
    d += space.getSubspaceWeight(s) * space.getSubspace(s)->distance(ca->components[s], cb->components[s]);
  }
  return d;
}

}  // namespace

bool shortcutPartially(og::PathGeometric& path, const ob::SpaceInformation& si, const StretchCheck& check, std::uint32_t seed,
                       const PartialShortcutParams& params) {
  if (path.getStateCount() < 3) return false;
  const auto& space = *si.getStateSpace()->as<ob::CompoundStateSpace>();
  auto& states = path.getStates();
  const int n = static_cast<int>(states.size());
  ompl::RNG rng;
  rng.setLocalSeed(seed);
  const int attempts = static_cast<int>(std::ceil(params.attemptsPerVertex * n));
  bool changed = false;
  std::vector<ob::State*> candidate;
  std::vector<const ob::State*> stretch;
  std::vector<double> progress;
  for (int a = 0, futile = 0; a < attempts && futile < params.maxFutileAttempts; ++a) {
    // Stretches of 2 … n−1 edges, log-uniformly: short ones (a local swing) are the likeliest to
    // be followable, long ones gain most when they are.
    const int span = std::clamp(static_cast<int>(std::lround(std::exp(rng.uniformReal(std::log(2.0), std::log(n - 1.0))))), 2, n - 1);
    const int i = rng.uniformInt(0, n - 1 - span);
    const int j = i + span;
    const auto part = static_cast<Part>(rng.uniformInt(0, 2));
    // Each interior vertex keeps its place in the kept part's progress (by vertex count where
    // that part does not move) and gets the straight interpolation of the other part there.
    progress.assign(static_cast<std::size_t>(j - i + 1), 0.0);
    for (int k = i + 1; k <= j; ++k) {
      progress[static_cast<std::size_t>(k - i)] =
          progress[static_cast<std::size_t>(k - i - 1)] + keptDistance(space, part, states[static_cast<std::size_t>(k - 1)],
                                                                       states[static_cast<std::size_t>(k)]);
    }
    const double total = progress.back();
    double before = 0.0, after = 0.0;
    candidate.clear();
    const auto* from = states[static_cast<std::size_t>(i)]->as<ob::CompoundState>();
    const auto* to = states[static_cast<std::size_t>(j)]->as<ob::CompoundState>();
    for (int k = i + 1; k < j; ++k) {
      const double t = total > 1e-9 ? progress[static_cast<std::size_t>(k - i)] / total : static_cast<double>(k - i) / (j - i);
      ob::State* s = si.cloneState(states[static_cast<std::size_t>(k)]);
      auto* c = s->as<ob::CompoundState>();
      for (unsigned sub = 0; sub < space.getSubspaceCount(); ++sub) {
        if (straightened(part, sub)) {
          space.getSubspace(sub)->interpolate(from->components[sub], to->components[sub], t, c->components[sub]);
        }
      }
      candidate.push_back(s);
    }
    const auto at = [&](int k) -> const ob::State* {
      return k == i ? states[static_cast<std::size_t>(i)]
                    : k == j ? states[static_cast<std::size_t>(j)] : candidate[static_cast<std::size_t>(k - i - 1)];
    };
    for (int k = i; k < j; ++k) {
      before += si.distance(states[static_cast<std::size_t>(k)], states[static_cast<std::size_t>(k + 1)]);
      after += si.distance(at(k), at(k + 1));
    }
    const bool shorter = after < before - 1e-6;  // else straight already: nothing to check
    bool accepted = false;
    if (shorter) {
      stretch.clear();
      for (int k = i; k <= j; ++k) stretch.push_back(at(k));
      accepted = check(stretch);
    }
    if (!accepted) {
      for (ob::State* s : candidate) si.freeState(s);
      if (shorter) ++futile;  // a stretch that was straight already cost no check
      continue;
    }
    for (int k = i + 1; k < j; ++k) {
      si.freeState(states[static_cast<std::size_t>(k)]);
      states[static_cast<std::size_t>(k)] = candidate[static_cast<std::size_t>(k - i - 1)];
    }
    changed = true;
    futile = 0;
  }
  return changed;
}

std::size_t removeDetourVertices(og::PathGeometric& path, const ob::SpaceInformation& si, double minGain) {
  auto& states = path.getStates();
  std::size_t removed = 0;
  for (std::size_t i = 1; i + 1 < states.size();) {
    const double direct = si.distance(states[i - 1], states[i + 1]);
    const double via = si.distance(states[i - 1], states[i]) + si.distance(states[i], states[i + 1]);
    if (via - direct > minGain && si.checkMotion(states[i - 1], states[i + 1])) {
      si.freeState(states[i]);
      states.erase(states.begin() + static_cast<std::ptrdiff_t>(i));
      ++removed;
      if (i > 1) --i;  // the previous vertex has a new successor: it may be a detour now
    } else {
      ++i;
    }
  }
  return removed;
}

}  // namespace m3plan::planning::detail
