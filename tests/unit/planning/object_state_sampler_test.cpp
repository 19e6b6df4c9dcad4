// The object state sampler's near and Gaussian samples: scaled like the space's distance, inside
// the bounds without piling up on them, yaw wrapping. (EST, KPIECE, STRIDE and SBL grow by near
// samples; RRT-type planners only use uniform ones.)

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "planning/ompl_object_space.hpp"

namespace m3plan::planning::detail {
namespace {

constexpr double kRotationWeight = 1.2;

world::PoseBounds bounds() {
  world::PoseBounds b;
  b.lower << 0.5, 0.5, 0.7, -0.25, -0.25, -std::numbers::pi;
  b.upper << 24.5, 14.5, 1.4, 0.25, 0.25, std::numbers::pi;
  return b;
}

/// The space with a reference state and a sample state it owns.
class ObjectStateSamplerTest : public ::testing::Test {
 protected:
  ~ObjectStateSamplerTest() override {
    space->freeState(near);
    space->freeState(sample);
  }
  std::shared_ptr<ob::CompoundStateSpace> space = makeObjectStateSpace(bounds(), kRotationWeight);
  ob::State* near = space->allocState();
  ob::State* sample = space->allocState();
};

TEST_F(ObjectStateSamplerTest, NearSamplesScaleAnglesByTheRotationWeightAndStayOffTheBounds) {
  ObjectStateSampler sampler(space.get(), 7);
  MinimalPose centre;
  centre << 10.0, 7.0, 1.0, 0.25, 0.0, 0.0;  // at the largest roll
  poseToState(fromMinimalPose(centre), near);
  const double distance = 0.6;
  int onBound = 0, aboveZeroRoll = 0;
  double largestYawStep = 0.0;
  constexpr int kSamples = 4000;
  for (int k = 0; k < kSamples; ++k) {
    sampler.sampleUniformNear(sample, near, distance);
    const MinimalPose m = stateToMinimal(sample);
    ASSERT_TRUE(bounds().contains(m)) << m.transpose();
    for (int d = 0; d < 3; ++d) EXPECT_LE(std::abs(m[d] - centre[d]), distance + 1e-12);
    EXPECT_LE(std::abs(m[4] - centre[4]), distance / kRotationWeight + 1e-12);
    largestYawStep = std::max(largestYawStep, std::abs(m[5] - centre[5]));
    if (m[3] == 0.25 || std::abs(m[4]) == 0.25) ++onBound;
    if (m[3] > 0.0) ++aboveZeroRoll;
  }
  EXPECT_LE(largestYawStep, distance / kRotationWeight + 1e-12);
  EXPECT_GT(largestYawStep, 0.9 * distance / kRotationWeight);  // the whole range is used
  EXPECT_LT(onBound, kSamples / 100) << "samples clamped onto the tilt bounds";
  // Roll lies in [0.25 − 0.5, 0.25]: uniform there, so about half of it above 0.
  EXPECT_NEAR(static_cast<double>(aboveZeroRoll) / kSamples, 0.5, 0.05);
}

TEST_F(ObjectStateSamplerTest, NearSamplesWrapTheYaw) {
  ObjectStateSampler sampler(space.get(), 11);
  MinimalPose centre;
  centre << 10.0, 7.0, 1.0, 0.0, 0.0, std::numbers::pi - 0.05;
  poseToState(fromMinimalPose(centre), near);
  int wrapped = 0;
  for (int k = 0; k < 1000; ++k) {
    sampler.sampleUniformNear(sample, near, 0.6);
    const double yaw = stateToMinimal(sample)[5];
    ASSERT_LE(std::abs(yaw), std::numbers::pi + 1e-12);
    EXPECT_LE(std::abs(std::remainder(yaw - centre[5], 2.0 * std::numbers::pi)), 0.5 + 1e-12);
    if (yaw < 0.0) ++wrapped;
  }
  EXPECT_GT(wrapped, 300);  // 0.45 of the 1.0 rad window lies beyond +π
}

TEST_F(ObjectStateSamplerTest, AHeadingBandKeepsUniformSamplesNearTheStraightHeadingAcrossTheWrap) {
  ObjectStateSampler sampler(space.get(), 17);
  MinimalPose start, goal;
  start << 2.0, 7.0, 1.0, 0.0, 0.0, 3.0;
  goal << 22.0, 7.0, 1.0, 0.0, 0.0, -3.0;  // the short turn: +0.28 rad, across +π
  const double turn = 2.0 * std::numbers::pi - 6.0;
  sampler.setHeadingBand(start, goal, 0.2);
  int wrapped = 0;
  double widest = 0.0;
  for (int k = 0; k < 2000; ++k) {
    sampler.sampleUniform(sample);
    const MinimalPose m = stateToMinimal(sample);
    ASSERT_TRUE(bounds().contains(m)) << m.transpose();
    const double t = std::clamp((m[0] - 2.0) / 20.0, 0.0, 1.0);  // progress along the start–goal line
    const double off = std::abs(std::remainder(m[5] - (3.0 + t * turn), 2.0 * std::numbers::pi));
    EXPECT_LE(off, 0.2 + 1e-9) << m.transpose();
    widest = std::max(widest, off);
    if (m[5] < 0.0) ++wrapped;
  }
  EXPECT_GT(widest, 0.18);  // the whole band is used
  EXPECT_GT(wrapped, 600);  // the heading passes +π half way
}

TEST_F(ObjectStateSamplerTest, GaussianSamplesScaleAnglesByTheRotationWeight) {
  ObjectStateSampler sampler(space.get(), 13);
  ob::State* mean = near;
  MinimalPose centre;
  centre << 10.0, 7.0, 1.0, 0.0, 0.0, 0.0;
  poseToState(fromMinimalPose(centre), mean);
  const double stdDev = 0.12;
  double sumX = 0.0, sumYaw = 0.0;
  constexpr int kSamples = 4000;
  for (int k = 0; k < kSamples; ++k) {
    sampler.sampleGaussian(sample, mean, stdDev);
    const MinimalPose m = stateToMinimal(sample);
    sumX += (m[0] - centre[0]) * (m[0] - centre[0]);
    sumYaw += m[5] * m[5];
  }
  EXPECT_NEAR(std::sqrt(sumX / kSamples), stdDev, 0.01);
  EXPECT_NEAR(std::sqrt(sumYaw / kSamples), stdDev / kRotationWeight, 0.01);
}

}  // namespace
}  // namespace m3plan::planning::detail
