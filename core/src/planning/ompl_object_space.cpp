#include "ompl_object_space.hpp"

#include "corridor_guide.hpp"
#include "m3plan/world/problem.hpp"

#include <cmath>
#include <numbers>

namespace m3plan::planning::detail {
namespace {

const ob::CompoundState* compound(const ob::State* s) { return s->as<ob::CompoundState>(); }
ob::CompoundState* compound(ob::State* s) { return s->as<ob::CompoundState>(); }

bool yawIsSO2(const ob::State* s) { return dynamic_cast<const ob::SO2StateSpace::StateType*>(compound(s)->components[2]) != nullptr; }

/// Writes the six coordinates into a state (yaw into whichever subspace holds it).
void writeMinimal(ob::State* state, const MinimalPose& m) {
  auto* c = compound(state);
  auto* p = c->components[0]->as<ob::RealVectorStateSpace::StateType>();
  auto* t = c->components[1]->as<ob::RealVectorStateSpace::StateType>();
  for (int k = 0; k < 3; ++k) p->values[k] = m[k];
  t->values[0] = m[3];
  t->values[1] = m[4];
  if (yawIsSO2(state)) {
    c->components[2]->as<ob::SO2StateSpace::StateType>()->value = m[5];
  } else {
    c->components[2]->as<ob::RealVectorStateSpace::StateType>()->values[0] = m[5];
  }
}

}  // namespace

double objectRotationWeight(const world::Problem& problem) { return 0.5 * problem.object->size.maxCoeff(); }

std::shared_ptr<ob::CompoundStateSpace> makeObjectStateSpace(const world::PoseBounds& b, double rotationWeight) {
  auto position = std::make_shared<ob::RealVectorStateSpace>(3);
  auto tilt = std::make_shared<ob::RealVectorStateSpace>(2);
  ob::RealVectorBounds pb(3), tb(2);
  // OMPL needs low < high: a fixed coordinate gets a hair of width.
  auto widen = [](double lo, double hi) { return hi > lo ? std::pair{lo, hi} : std::pair{lo - 1e-9, hi + 1e-9}; };
  for (int k = 0; k < 3; ++k) {
    const auto [lo, hi] = widen(b.lower[k], b.upper[k]);
    pb.setLow(static_cast<unsigned>(k), lo);
    pb.setHigh(static_cast<unsigned>(k), hi);
  }
  for (int k = 0; k < 2; ++k) {
    const auto [lo, hi] = widen(b.lower[3 + k], b.upper[3 + k]);
    tb.setLow(static_cast<unsigned>(k), lo);
    tb.setHigh(static_cast<unsigned>(k), hi);
  }
  position->setBounds(pb);
  tilt->setBounds(tb);
  auto space = std::make_shared<ob::CompoundStateSpace>();
  space->addSubspace(position, 1.0);
  space->addSubspace(tilt, rotationWeight);
  if (b.upper[5] - b.lower[5] >= 2.0 * std::numbers::pi - 1e-6) {
    space->addSubspace(std::make_shared<ob::SO2StateSpace>(), rotationWeight);
  } else {
    auto yaw = std::make_shared<ob::RealVectorStateSpace>(1);
    const auto [lo, hi] = widen(b.lower[5], b.upper[5]);
    yaw->setBounds(lo, hi);
    space->addSubspace(yaw, rotationWeight);
  }
  space->lock();
  return space;
}

MinimalPose stateToMinimal(const ob::State* state) {
  const auto* c = compound(state);
  const auto* p = c->components[0]->as<ob::RealVectorStateSpace::StateType>();
  const auto* t = c->components[1]->as<ob::RealVectorStateSpace::StateType>();
  MinimalPose m;
  m << p->values[0], p->values[1], p->values[2], t->values[0], t->values[1], 0.0;
  m[5] = yawIsSO2(state) ? c->components[2]->as<ob::SO2StateSpace::StateType>()->value
                         : c->components[2]->as<ob::RealVectorStateSpace::StateType>()->values[0];
  return m;
}

Pose stateToPose(const ob::State* state) { return fromMinimalPose(stateToMinimal(state)); }

void poseToState(const Pose& pose, ob::State* state) { writeMinimal(state, toMinimalPose(pose)); }

ObjectStateSampler::ObjectStateSampler(const ob::StateSpace* space, std::uint32_t seed) : ob::StateSampler(space) {
  random_.setLocalSeed(seed);
  const auto* compoundSpace = space->as<ob::CompoundStateSpace>();
  const auto& pb = compoundSpace->getSubspace(0)->as<ob::RealVectorStateSpace>()->getBounds();
  const auto& tb = compoundSpace->getSubspace(1)->as<ob::RealVectorStateSpace>()->getBounds();
  for (int k = 0; k < 3; ++k) {
    lower_[k] = pb.low[static_cast<std::size_t>(k)];
    upper_[k] = pb.high[static_cast<std::size_t>(k)];
  }
  for (int k = 0; k < 2; ++k) {
    lower_[3 + k] = tb.low[static_cast<std::size_t>(k)];
    upper_[3 + k] = tb.high[static_cast<std::size_t>(k)];
  }
  yawWraps_ = dynamic_cast<const ob::SO2StateSpace*>(compoundSpace->getSubspace(2).get()) != nullptr;
  // A distance d moves a coordinate by at most d / (its subspace's weight): angles count at the
  // object's half length (makeObjectStateSpace).
  for (int k = 0; k < 6; ++k) {
    const double weight = compoundSpace->getSubspaceWeight(k < 3 ? 0 : k < 5 ? 1 : 2);
    perUnitDistance_[k] = weight > 0.0 ? 1.0 / weight : 1.0;
  }
  if (yawWraps_) {
    lower_[5] = -std::numbers::pi;
    upper_[5] = std::numbers::pi;
  } else {
    const auto& yb = compoundSpace->getSubspace(2)->as<ob::RealVectorStateSpace>()->getBounds();
    lower_[5] = yb.low[0];
    upper_[5] = yb.high[0];
  }
}

void ObjectStateSampler::clampAndWrap(ob::State* state) const {
  MinimalPose m = stateToMinimal(state);
  for (int k = 0; k < 6; ++k) {
    m[k] = (k == 5 && yawWraps_) ? std::remainder(m[5], 2.0 * std::numbers::pi) : std::clamp(m[k], lower_[k], upper_[k]);
  }
  writeMinimal(state, m);
}

void ObjectStateSampler::setGuide(std::shared_ptr<const GuideSlot> guide, double bias, double spread, double rotationSpread) {
  guide_ = std::move(guide);
  guideBias_ = bias;
  guideSpread_ = spread;
  guideRotationSpread_ = rotationSpread;
}

void ObjectStateSampler::spreadLikeGuideSample(MinimalPose& m) {
  for (int k = 0; k < 6; ++k) {
    const double h = (k < 3 ? guideSpread_ : guideRotationSpread_) * perUnitDistance_[k];
    m[k] += random_.uniformReal(-h, h);
  }
}

void ObjectStateSampler::sampleUniform(ob::State* state) {
  MinimalPose m;
  if (guide_ && guide_->path && random_.uniform01() < guideBias_) {
    m = guide_->path->randomPoint(random_);
    spreadLikeGuideSample(m);
    writeMinimal(state, m);
    clampAndWrap(state);
    return;
  }
  for (int k = 0; k < 6; ++k) m[k] = random_.uniformReal(lower_[k], upper_[k]);
  if (bandHalfWidth_ >= 0.0) {
    const Eigen::Vector2d a = bandStart_.head<2>(), ab = bandGoal_.head<2>() - a;
    const double t = ab.squaredNorm() > 1e-12 ? std::clamp((m.head<2>() - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
    m[5] = bandStart_[5] + t * std::remainder(bandGoal_[5] - bandStart_[5], 2.0 * std::numbers::pi) +
           random_.uniformReal(-bandHalfWidth_, bandHalfWidth_);
    writeMinimal(state, m);
    clampAndWrap(state);
    return;
  }
  writeMinimal(state, m);
}

void ObjectStateSampler::setHeadingBand(const MinimalPose& start, const MinimalPose& goal, double halfWidth) {
  bandStart_ = start;
  bandGoal_ = goal;
  bandHalfWidth_ = halfWidth;
}

void ObjectStateSampler::sampleUniformNear(ob::State* state, const ob::State* near, double distance) {
  if (guide_ && guide_->path && random_.uniform01() < guideBias_) {
    sampleAlongGuide(state, near, distance);
    return;
  }
  // Uniform in the box of half-width distance / weight around `near`, cut by the bounds (not
  // clamped to them: clamping would pile samples up on the bounds, e.g. at the largest tilt).
  MinimalPose m = stateToMinimal(near);
  for (int k = 0; k < 6; ++k) {
    const double h = distance * perUnitDistance_[k];
    if (k == 5 && yawWraps_) {
      m[5] = std::remainder(m[5] + random_.uniformReal(-h, h), 2.0 * std::numbers::pi);
    } else {
      const double lo = std::clamp(m[k] - h, lower_[k], upper_[k]), hi = std::clamp(m[k] + h, lower_[k], upper_[k]);
      m[k] = lo < hi ? random_.uniformReal(lo, hi) : lo;
    }
  }
  space_->copyState(state, near);
  writeMinimal(state, m);
}

void ObjectStateSampler::sampleAlongGuide(ob::State* state, const ob::State* near, double distance) {
  // Planners that grow a tree by samples near its states (EST, KPIECE, STRIDE, PRM's expansion)
  // never draw a uniform sample, so the guide steers them here: a point of the guide up to
  // `distance` ahead of or behind the guide's point nearest `near` (a tree may grow either way),
  // moved like a guide sample, then pulled to within `distance` of `near`. A state off the guide
  // is thus drawn back towards it, one on it moves along the corridor instead of in all six
  // directions.
  // Of the current and the earlier guides, the one nearest `near`: the guide is replaced when the
  // search is stuck, and a tree grown along the old one would otherwise be pulled off its route.
  const MinimalPose from = stateToMinimal(near);
  const GuidePath* path = guide_->path.get();
  GuidePath::Nearest best = path->nearest(from);
  for (const auto& earlier : guide_->earlier) {
    if (const auto n = earlier->nearest(from); n.distance < best.distance) {
      best = n;
      path = earlier.get();
    }
  }
  MinimalPose m = path->pointAtArcLength(best.arcLength + random_.uniformReal(-distance, distance));
  spreadLikeGuideSample(m);
  space_->copyState(state, near);
  writeMinimal(state, m);
  clampAndWrap(state);
  if (const double d = space_->distance(near, state); d > distance) space_->interpolate(near, state, distance / d, state);
}

void ObjectStateSampler::sampleGaussian(ob::State* state, const ob::State* mean, double stdDev) {
  MinimalPose m = stateToMinimal(mean);
  for (int k = 0; k < 6; ++k) m[k] += random_.gaussian(0.0, stdDev * perUnitDistance_[k]);
  space_->copyState(state, mean);
  writeMinimal(state, m);
  clampAndWrap(state);
}

void GroundProjection::project(const ob::State* state, Eigen::Ref<Eigen::VectorXd> projection) const {
  const auto* p = state->as<ob::CompoundState>()->components[0]->as<ob::RealVectorStateSpace::StateType>();
  projection[0] = p->values[0];
  projection[1] = p->values[1];
}

}  // namespace m3plan::planning::detail
