// sim::EpipoleFilter (epipoles.filter_tau_s): a first-order low-pass of the epipoles' bearings.
// What a first-order filter x_f += g (x - x_f), g = 1 - exp(-dt / tau), must do: pass the first
// measurement through, approach a step as exp(-t / tau), divide white noise's variance by (2 - g) / g,
// forget across a long gap, and, on bearings, cross the epipole's point at infinity by the short way.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "episervo/sim/epipole_filter.h"

namespace {

using episervo::geometry::Epipoles;
using episervo::sim::EpipoleFilter;

constexpr double kAlpha = 600.0;  // focal length [px] of the 6 mm / 10 um camera
constexpr double kTau = 0.3;      // [s]
constexpr double kDt = 1.0 / 30.0;

double bearing(double e) { return std::atan(e / kAlpha); }

TEST(EpipoleFilter, OffLeavesTheMeasurementAsItIs) {
  EpipoleFilter f(0.0, kAlpha);
  EXPECT_FALSE(f.enabled());
  Epipoles e{123.4, -56.7};
  f.update(0.0, e);
  f.update(1.0, e = Epipoles{-3.0, 4.0});
  EXPECT_EQ(e.ecx, -3.0);
  EXPECT_EQ(e.etx, 4.0);
}

TEST(EpipoleFilter, FirstMeasurementPassesThroughThenAStepDecaysAsExpMinusTOverTau) {
  EpipoleFilter f(kTau, kAlpha);
  Epipoles e{-150.0, 80.0};
  f.update(0.0, e);
  EXPECT_NEAR(e.ecx, -150.0, 1e-9);
  EXPECT_NEAR(e.etx, 80.0, 1e-9);
  for (int n = 1; n <= 30; ++n) {
    Epipoles m{50.0, -20.0};
    f.update(n * kDt, m);
    const double decay = std::exp(-n * kDt / kTau);
    EXPECT_NEAR(bearing(m.ecx), bearing(50.0) + (bearing(-150.0) - bearing(50.0)) * decay, 1e-12) << n;
    EXPECT_NEAR(bearing(m.etx), bearing(-20.0) + (bearing(80.0) - bearing(-20.0)) * decay, 1e-12) << n;
  }
}

TEST(EpipoleFilter, DividesTheVarianceOfWhiteNoiseByTwoMinusGOverG) {
  EpipoleFilter f(kTau, kAlpha);
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.0, 1.0);  // [px], small against alpha: bearings ~ e / alpha
  const double e0 = 100.0;
  double sum = 0.0, sum2 = 0.0;
  const int warmup = 300, n = 200000;
  for (int k = 0; k < warmup + n; ++k) {
    Epipoles m{e0 + noise(rng), e0};
    f.update(k * kDt, m);
    if (k < warmup) continue;
    sum += m.ecx - e0;
    sum2 += (m.ecx - e0) * (m.ecx - e0);
  }
  const double mean = sum / n;
  const double sd = std::sqrt(sum2 / n - mean * mean);
  const double g = 1.0 - std::exp(-kDt / kTau);
  // 0.236 px for 1 px at tau = 0.3 s, 30 Hz. The series is AR(1) with rho = 1 - g: about n g / 2
  // independent samples, so the standard deviation is known to ~0.7 %; 3 % is four of those.
  EXPECT_NEAR(sd, std::sqrt(g / (2.0 - g)), 0.03 * std::sqrt(g / (2.0 - g)));
  EXPECT_NEAR(mean, 0.0, 0.01);
}

TEST(EpipoleFilter, ALongGapForgetsTheOldValue) {
  EpipoleFilter f(kTau, kAlpha);
  Epipoles e{-300.0, 300.0};
  f.update(0.0, e);
  Epipoles m{200.0, -100.0};
  f.update(10.0 * kTau, m);  // held or refused frames for 10 tau: exp(-10) of the old value is left
  EXPECT_NEAR(bearing(m.ecx), bearing(200.0), 1e-4 * std::fabs(bearing(200.0) - bearing(-300.0)) + 1e-12);
  EXPECT_NEAR(bearing(m.etx), bearing(-100.0), 1e-4 * std::fabs(bearing(-100.0) - bearing(300.0)) + 1e-12);
}

TEST(EpipoleFilter, ASecondMeasurementAtTheSameTimeDoesNotMoveIt) {
  EpipoleFilter f(kTau, kAlpha);
  Epipoles e{10.0, 20.0};
  f.update(1.0, e);
  Epipoles m{500.0, -500.0};
  f.update(1.0, m);
  EXPECT_NEAR(m.ecx, 10.0, 1e-9);
  EXPECT_NEAR(m.etx, 20.0, 1e-9);
}

// An epipole passing through infinity (the baseline parallel to the image plane) jumps from large
// positive to large negative pixels while its bearing crosses 90 deg: the filter follows the bearing the
// short way (through infinity), where averaging pixels would put it near the image centre.
TEST(EpipoleFilter, CrossesThePointAtInfinityTheShortWay) {
  EpipoleFilter f(kTau, kAlpha);
  Epipoles e{6000.0, 0.0};  // bearing +84.3 deg
  f.update(0.0, e);
  Epipoles m{-6000.0, 0.0};  // bearing -84.3 deg, 11.4 deg away through 90 deg
  f.update(kTau * std::log(2.0), m);  // g = 1/2: the bearing half way, at +-90 deg
  EXPECT_GT(std::fabs(m.ecx), 1e5) << m.ecx;
  for (int n = 1; n <= 60; ++n) {
    m = Epipoles{-6000.0, 0.0};
    f.update(kTau * std::log(2.0) + n * kDt, m);
    EXPECT_TRUE(m.ecx < -6000.0 || m.ecx > 1e5) << "the filtered epipole came back through the image: " << m.ecx;
  }
  EXPECT_NEAR(m.ecx, -6000.0, 0.01 * 6000.0);
}

}  // namespace
