// The drive (robot/actuator.h): velocity saturation -> acceleration limit -> first-order lag, and
// the chattering statistics of run_summary.h (sign reversals with a dead zone, total variation).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "episervo/robot/actuator.h"
#include "episervo/sim/run_summary.h"

namespace rob = episervo::robot;
namespace sim = episervo::sim;

namespace {
rob::ActuatorLimits smallRobot() {
  rob::ActuatorLimits p;
  p.max_v = 0.7;
  p.max_w = 1.5;
  p.max_a = 0.3;
  p.max_alpha = 2.0;
  p.tau = 0.05;
  return p;
}
}  // namespace

// Without acceleration limit and lag the drive is the per-axis saturation, bit for bit
// (the paper's runs are unchanged).
TEST(Actuator, OffIsTheVelocitySaturationExactly) {
  rob::ActuatorLimits p;
  rob::Actuator drive(p, 0.01);
  for (const rob::Twist u : {rob::Twist{0.3, -0.1}, rob::Twist{5.0, -7.0}, rob::Twist{-0.123456789, 1.9999},
                             rob::Twist{std::numeric_limits<double>::quiet_NaN(), 0.2}}) {
    const rob::ActuatorStep s = drive.step(u);
    const rob::Twist clipped = p.apply(u);
    EXPECT_EQ(s.drive.v, clipped.v);
    EXPECT_EQ(s.drive.w, clipped.w);
    EXPECT_EQ(s.applied.v, clipped.v);
    EXPECT_EQ(s.applied.w, clipped.w);
  }
}

// Order: the saturation first (a command of 5 m/s is a ramp to 0.7, not to 5), then the rate
// limit from rest, a_max dt per period.
TEST(Actuator, RateLimitAppliesToTheSaturatedCommandFromRest) {
  rob::ActuatorLimits p = smallRobot();
  p.tau = 0.0;
  const double dt = 0.01;
  rob::Actuator drive(p, dt);
  for (int k = 1; k <= 400; ++k) {
    const rob::ActuatorStep s = drive.step({5.0, -9.0});
    ASSERT_NEAR(s.drive.v, std::min(0.7, 0.3 * dt * k), 1e-12) << k;
    ASSERT_NEAR(s.drive.w, std::max(-1.5, -2.0 * dt * k), 1e-12) << k;
    ASSERT_EQ(s.applied.v, s.drive.v);
  }
  // Reversal: down at the same rate.
  const rob::ActuatorStep s = drive.step({-5.0, 9.0});
  EXPECT_NEAR(s.drive.v, 0.7 - 0.3 * dt, 1e-12);
  EXPECT_NEAR(s.drive.w, -1.5 + 2.0 * dt, 1e-12);
}

// The lag q' = (u - q) / tau, exact over the period for the held input: the state after n periods
// of a step u is u (1 - e^{-n dt / tau}); the period's mean is the integral of that, checked
// against a fine numerical integration.
TEST(Actuator, LagIsTheExactDiscretisationOfTheFirstOrderSystem) {
  rob::ActuatorLimits p;
  p.max_v = 10.0;
  p.max_w = 10.0;
  p.tau = 0.05;
  const double dt = 1.0 / 30.0;
  rob::Actuator drive(p, dt);
  double q_fine = 0.0;
  for (int n = 1; n <= 30; ++n) {
    const rob::ActuatorStep s = drive.step({1.0, -2.0});
    double integral = 0.0;
    const int sub = 20000;
    for (int i = 0; i < sub; ++i) {  // RK-exact per substep: q decays toward 1
      const double h = dt / sub;
      const double q_next = 1.0 + (q_fine - 1.0) * std::exp(-h / p.tau);
      integral += 0.5 * (q_fine + q_next) * h;
      q_fine = q_next;
    }
    EXPECT_NEAR(drive.velocity().v, 1.0 - std::exp(-n * dt / p.tau), 1e-12) << n;
    EXPECT_NEAR(drive.velocity().w, -2.0 * (1.0 - std::exp(-n * dt / p.tau)), 1e-12) << n;
    EXPECT_NEAR(s.applied.v, integral / dt, 1e-9) << n;
  }
}

// With the small robot's limits, the robot's velocity (the lag's state) accelerates by at most
// about a_max: |q_{k+1} - q_k| <= a_max dt (the lag of a rate-limited input is rate-limited by the
// same bound), here driven by a chattering command (+-1 m/s, +-2 rad/s every period) and by steps.
TEST(Actuator, TheRobotNeverAcceleratesFasterThanTheLimit) {
  for (double dt : {0.01, 1.0 / 30.0}) {
    rob::Actuator drive(smallRobot(), dt);
    rob::Twist prev = drive.velocity();
    double prev_applied_v = 0.0;
    for (int k = 0; k < 3000; ++k) {
      const double sgn = (k / (k < 1500 ? 1 : 200)) % 2 ? 1.0 : -1.0;
      const rob::ActuatorStep s = drive.step({sgn * 1.0, -sgn * 2.0});
      const rob::Twist q = drive.velocity();
      ASSERT_LE(std::fabs(q.v - prev.v), 0.3 * dt * (1.0 + 1e-9)) << k;
      ASSERT_LE(std::fabs(q.w - prev.w), 2.0 * dt * (1.0 + 1e-9)) << k;
      ASSERT_LE(std::fabs(s.applied.v - prev_applied_v), 0.3 * dt * (1.0 + 1e-9)) << k;
      ASSERT_LE(std::fabs(q.v), 0.7);
      ASSERT_LE(std::fabs(q.w), 1.5);
      prev = q;
      prev_applied_v = s.applied.v;
    }
  }
}

TEST(Actuator, ResetAndBadParameters) {
  rob::Actuator drive(smallRobot(), 0.01);
  drive.step({0.5, 0.5});
  EXPECT_GT(drive.velocity().v, 0.0);
  drive.reset();
  EXPECT_EQ(drive.velocity().v, 0.0);
  EXPECT_EQ(drive.step({0.5, 0.0}).drive.v, 0.3 * 0.01);
  rob::ActuatorLimits bad = smallRobot();
  bad.tau = -0.1;
  EXPECT_THROW(rob::Actuator(bad, 0.01), std::invalid_argument);
  EXPECT_THROW(rob::Actuator(smallRobot(), 0.0), std::invalid_argument);
}

// Reversals: a row outside the dead zone (|u| > 1e-3) with the sign opposite to the last row
// outside it; rows inside the dead zone are skipped.
TEST(ChatteringStatistics, ReversalsSkipTheDeadZoneAndTotalVariationSumsTheSteps) {
  const auto count = [](std::initializer_list<double> values) {
    sim::ReversalCounter c;
    for (double u : values) c.add(u);
    return c;
  };
  EXPECT_EQ(count({0.5, 0.0, 0.0, -0.5}).reversals, 1);   // + 0 0 -: one
  EXPECT_EQ(count({0.5, 0.0, 0.5}).reversals, 0);         // + 0 +: a stop, not a reversal
  EXPECT_EQ(count({0.5, -0.5, 0.5, -0.5}).reversals, 3);
  EXPECT_EQ(count({0.0009, -0.0009, 0.0009}).reversals, 0);  // all inside the dead zone
  EXPECT_EQ(count({0.002, -0.0009, -0.002}).reversals, 1);
  EXPECT_EQ(count({-1.0, 1e-3, 1.0}).reversals, 1);        // 1e-3 itself is inside
  EXPECT_NEAR(count({0.0, 1.0, -1.0, 0.5}).total_variation, 1.0 + 2.0 + 1.5, 1e-15);
  EXPECT_EQ(count({}).total_variation, 0.0);
  EXPECT_EQ(count({3.0}).total_variation, 0.0);
}

TEST(ChatteringStatistics, RunStatisticsCountWhatTheRobotDidAndWhatTheLawAsked) {
  sim::RunStatistics stats("s", 100.0, sim::OutcomeBounds{});
  sim::StepRecord r;
  const double asked[] = {1.0, -1.0, 1.0, -1.0};
  const double did[] = {0.1, 0.2, 0.3, 0.2};
  for (int k = 0; k < 4; ++k) {
    r.step = k;
    r.commanded = {asked[k], 0.0};
    r.applied = {did[k], -did[k]};
    stats.add(r);
  }
  const sim::RunSummary s = stats.finish();
  EXPECT_EQ(s.commanded_chattering.v.reversals, 3);
  EXPECT_EQ(s.applied_chattering.v.reversals, 0);
  EXPECT_EQ(s.applied_chattering.w.reversals, 0);
  EXPECT_NEAR(s.commanded_chattering.v.total_variation, 6.0, 1e-15);
  EXPECT_NEAR(s.applied_chattering.v.total_variation, 0.3, 1e-15);
}
