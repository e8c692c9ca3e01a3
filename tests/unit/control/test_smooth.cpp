// Smooth switching (controller.switching, README "The method", "Smooth switching"): each switching
// function, the layer derivations (the discrete loop factor, simulated), the distance schedule, the
// regularised inverse of the smooth bounded law, super-twisting, and sign = the paper's law exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "episervo/control/epipolar_smc_task.h"
#include "episervo/control/laws.h"
#include "episervo/geometry/epipoles.h"
#include "episervo/robot/actuator.h"
#include "episervo/robot/unicycle.h"
#include "analytic_measurement.h"

namespace ctl = episervo::control;
namespace geo = episervo::geometry;
namespace rob = episervo::robot;

namespace {
constexpr double kAlpha = 600.0;
constexpr double kDeg = M_PI / 180.0;

using episervo::test::measure;  // analytic_measurement.h

/// The scalar loop of one (14) channel with the true gain rho times the believed one, sampled
/// over T (the command held over the period): s_{j+1} = s_j + rho T (-k s_j - k_sm sat(s_j / Phi)).
/// Returns the number of sign changes of s over `periods` periods from s0.
int channelSignChanges(double s0, double k, double k_sm, double T, double Phi, double rho, int periods,
                       double* s_end = nullptr) {
  double s = s0;
  int changes = 0;
  for (int j = 0; j < periods; ++j) {
    const double next = s + rho * T * (-k * s - k_sm * ctl::saturate(s, Phi));
    // A crossing, not the rounding of an exact zero (deadbeat at rho = m).
    if (next * s < 0.0 && std::fabs(next) > 1e-12 * std::fabs(s0)) ++changes;
    s = next;
  }
  if (s_end) *s_end = s;
  return changes;
}
}  // namespace

TEST(Switching, NamesAreTheKeyValues) {
  EXPECT_STREQ(ctl::toString(ctl::Switching::Sign), "sign");
  EXPECT_STREQ(ctl::toString(ctl::Switching::Saturation), "saturation");
  EXPECT_STREQ(ctl::toString(ctl::Switching::SuperTwisting), "super_twisting");
}

// Phi = m k_sm T / (1 - m k T): inside the layer the discrete factor 1 - rho T (k + k_sm / Phi)
// is exactly 1 - rho / m, so 0 at the tolerated mismatch rho = m and 1 - 1/m at rho = 1.
TEST(Switching, DecouplingLayerGivesTheDerivedLoopFactor) {
  const double m = 2.0;
  for (double T : {0.001, 0.01, 1.0 / 30.0, 0.04, 0.1}) {
    for (const auto& [k, k_sm] : {std::pair{0.4, 10.0}, std::pair{0.6, 2.0}}) {
      const double Phi = ctl::decouplingLayer(k, k_sm, T, m);
      EXPECT_NEAR(Phi, m * k_sm * T / (1.0 - m * k * T), 1e-15);
      EXPECT_NEAR(ctl::decouplingLoopFactor(k, k_sm, T, Phi, m), 0.0, 1e-12) << "T " << T;
      EXPECT_NEAR(ctl::decouplingLoopFactor(k, k_sm, T, Phi, 1.0), 1.0 - 1.0 / m, 1e-12);
      EXPECT_GE(ctl::decouplingLoopFactor(k, k_sm, T, Phi, 0.5), 0.0);
    }
  }
  // m k T >= 1/2: the denominator is floored at 1/2 (the proportional gain alone nearly deadbeat).
  EXPECT_NEAR(ctl::decouplingLayer(0.6, 2.0, 1.0, 2.0), 2.0 * 2.0 * 1.0 / 0.5, 1e-12);
}

// The same, simulated: from 50 px the channel reaches the surface without crossing it for every
// mismatch up to the margin (true gain 0.5 to 2 times the believed: Table I's alpha/alpha_e and
// d_e/d, 4/6 to 8/6 and 12/19.9 to 12/8.5, multiply to at most 1.87), and ends inside 1e-6 px.
// A layer a third as wide crosses and keeps crossing: the limit cycle the derivation removes.
TEST(Switching, DecouplingLayerRemovesTheDiscreteLimitCycle) {
  for (double T : {0.01, 1.0 / 30.0, 0.04}) {
    for (const auto& [k, k_sm] : {std::pair{0.4, 10.0}, std::pair{0.6, 2.0}}) {
      const double Phi = ctl::decouplingLayer(k, k_sm, T, 2.0);
      for (double rho : {0.5, 1.0, 1.5, 1.87, 2.0}) {
        for (double s0 : {50.0, -3.0, 0.5 * Phi}) {
          double s_end = 0.0;
          EXPECT_EQ(channelSignChanges(s0, k, k_sm, T, Phi, rho, 20000, &s_end), 0)
              << "T " << T << " k " << k << " rho " << rho << " s0 " << s0;
          EXPECT_LT(std::fabs(s_end), 1e-6);
        }
      }
      EXPECT_GT(channelSignChanges(50.0, k, k_sm, T, Phi / 3.0, 2.0, 20000), 100) << "T " << T;
      // sign() itself: a limit cycle of amplitude about k_sm T.
      EXPECT_GT(channelSignChanges(50.0, k, k_sm, T, 0.0, 1.0, 20000), 1000);
    }
  }
}

TEST(Switching, LoopPeriodAddsTheLagAndTheRateLimit) {
  EXPECT_DOUBLE_EQ(ctl::loopPeriod(0.01, 0.0, 0.0, 0.4, 0.0), 0.01);
  EXPECT_DOUBLE_EQ(ctl::loopPeriod(0.01, 0.04, 0.0, 0.4, 0.0), 0.04);
  EXPECT_NEAR(ctl::loopPeriod(0.01, 0.04, 0.05, 0.4, 2.0), 0.04 + 0.2 + 0.2, 1e-15);
}

// Rotation in place through the real drive (robot::Actuator: lag 50 ms, 2 rad/s^2), the
// terminal law of the task with its layers sized on loopPeriod: the heading goes to 0 without
// crossing it, for a true focal length 0.7 to 1.33 times the believed one (Table I). With the
// layer sized on the sampling alone (the task told of no lag and no rate limit), the same drive
// oscillates: the lag and the rate limit must be part of the derivation.
TEST(Switching, TerminalRotationThroughALaggedRateLimitedDriveDoesNotOvershoot) {
  for (bool told : {true, false}) {
    for (double dt : {0.01, 1.0 / 30.0}) {
      for (double alpha_true : {420.0, 600.0, 800.0}) {
        ctl::EpipolarSmcParams p;
        p.control_period = dt;
        p.measurement_period = dt;
        p.actuator_lag = told ? 0.05 : 0.0;
        p.max_w_rate = told ? 2.0 : 0.0;
        ctl::EpipolarSmcTask task(p);
        geo::Pose2 pose{0.002, -0.05, 4.0 * kDeg};
        task.initialize(measure({-3.0, -8.0, -30.0 * kDeg}, alpha_true));
        rob::ActuatorLimits ap;
        ap.max_v = 0.7;
        ap.max_w = 1.5;
        ap.max_alpha = 2.0;
        ap.tau = 0.05;
        rob::Actuator drive(ap, dt);
        int crossings = 0;
        const double phi_goal = 0.0;  // e_cx = e_tx at phi = 0 (v = 0: the position is fixed)
        for (int k = 0; k < static_cast<int>(20.0 / dt); ++k) {
          const vpColVector& u = task.computeControlLaw(110.0, measure(pose, alpha_true));
          ASSERT_EQ(task.getLaw(), ctl::Law::Terminal);
          const rob::ActuatorStep a = drive.step({u[0], u[1]});
          const geo::Pose2 next = rob::integrate(pose, a.applied, dt);
          if ((next.phi - phi_goal) * (pose.phi - phi_goal) < 0.0 && std::fabs(next.phi) > 1e-6) ++crossings;
          pose = next;
        }
        if (told) {
          EXPECT_EQ(crossings, 0) << "dt " << dt << " alpha " << alpha_true;
          EXPECT_LT(std::fabs(pose.phi), 1e-4 * kDeg);
        } else if (dt < 0.02) {
          EXPECT_GT(crossings, 0) << "dt " << dt << " alpha " << alpha_true << ": expected an overshoot";
        }
      }
    }
  }
}

// The terminal rotation on held measurements (camera frames every T_m = 4 control periods):
// layer m alpha_e N T_m, so one frame removes 1/m of the error at the believed alpha (the true
// alpha 0.7 to 1.33 times it: no crossing).
TEST(Switching, TerminalRotationOnHeldFramesReachesZeroWithoutCrossing) {
  const double dt = 0.01, Tm = 0.04;
  for (double alpha_true : {420.0, 600.0, 800.0}) {
    ctl::EpipolarSmcParams p;
    p.control_period = dt;
    p.measurement_period = Tm;
    ctl::EpipolarSmcTask task(p);
    EXPECT_NEAR(task.terminalBoundaryLayer(), p.layer_margin * kAlpha * 0.4 * Tm, 1e-12);
    task.initialize(measure({-3.0, -8.0, -30.0 * kDeg}, alpha_true));
    geo::Pose2 pose{-0.001, -0.03, -6.0 * kDeg};
    ctl::EpipoleMeasurement held = measure(pose, alpha_true);
    int crossings = 0;
    for (int k = 0; k < 2000; ++k) {
      if (k % 4 == 0) held = measure(pose, alpha_true);
      const vpColVector& u = task.computeControlLaw(110.0, held);
      const geo::Pose2 next = rob::integrate(pose, {u[0], u[1]}, dt);
      if (next.phi * pose.phi < 0.0) ++crossings;
      pose = next;
    }
    EXPECT_EQ(crossings, 0) << alpha_true;
    EXPECT_LT(std::fabs(pose.phi), 1e-6);
  }
  // Sign sizes its terminal layer on the measurement period too, Phi = alpha N T_m (the terminal phase
  // is this project's, not the paper's): the loop factor per held frame is 1 - alpha_true / alpha = 0
  // here, so no limit cycle. Sized on dt (measurement_period 0, the analytic case) with frames held
  // 4 dt, the factor would be -3: the +-0.46 deg cycle at the camera rate of the README.
  ctl::EpipolarSmcParams p;
  p.switching = ctl::Switching::Sign;
  p.control_period = dt;
  p.measurement_period = Tm;
  ctl::EpipolarSmcTask task(p);
  EXPECT_NEAR(task.terminalBoundaryLayer(), kAlpha * 0.4 * Tm, 1e-12);
  task.initialize(measure({-3.0, -8.0, -30.0 * kDeg}));
  geo::Pose2 pose{-0.001, -0.03, -6.0 * kDeg};
  ctl::EpipoleMeasurement held = measure(pose);
  double late_amplitude = 0.0;  // max |phi| over the last 1000 periods (10 s)
  for (int k = 0; k < 2000; ++k) {
    if (k % 4 == 0) held = measure(pose);
    const vpColVector& u = task.computeControlLaw(110.0, held);
    pose = rob::integrate(pose, {u[0], u[1]}, dt);
    if (k >= 1000) late_amplitude = std::max(late_amplitude, std::fabs(pose.phi));
  }
  // 1e-4 rad = 0.006 deg, 80x below the cycle of the dt-sized layer.
  EXPECT_LT(late_amplitude, 1e-4);
}

TEST(Switching, RegularisedInverseIsWithinOnePercentOutsideTenEpsAndBounded) {
  const double eps = 0.1 * std::sin(0.03);
  EXPECT_EQ(ctl::regularisedInverse(0.0, eps), 0.0);
  for (double b = 10.0 * eps; b < 1.0; b *= 1.3) {
    EXPECT_NEAR(ctl::regularisedInverse(b, eps) * b, 1.0, 0.01) << b;
    EXPECT_NEAR(ctl::regularisedInverse(-b, eps) * -b, 1.0, 0.01) << b;
  }
  double largest = 0.0;
  for (double b = -1.0; b <= 1.0; b += 1e-5) largest = std::max(largest, std::fabs(ctl::regularisedInverse(b, eps)));
  EXPECT_NEAR(largest, 1.0 / (2.0 * eps), 1e-3 / eps);
}

// The smooth bounded law: |v| <= M, |w| <= N (as (15)); v continuous through the singularity
// (0 at b = 0, Lipschitz in b with constant d cos^2(psi) |r_t| / (alpha eps^2)) where (15)'s v jumps
// by 2M; equal to (14)'s v within 1 % at the band's edge; and the sign of (15) when the reference
// is still: v = -sign(s_t b) |v|.
TEST(Switching, SmoothBoundedLawIsBoundedContinuousAndHasTheSignOf15) {
  const ctl::DecouplingGains g{kAlpha, 12.0, 0.4, 0.6, 10.0, 2.0};
  const double eps = 0.1 * std::sin(0.03);
  ctl::LawInputs in;
  in.cos2_psi = 0.9;
  in.cos2_phi_minus_psi = 0.999;
  for (double st : {-40.0, -0.3, 0.2, 25.0}) {
    in.st = st;
    double previous = NAN;
    for (double pmp = -0.03; pmp <= 0.03; pmp += 1e-5) {
      in.sin_phi_minus_psi = std::sin(pmp);
      const rob::Twist u = ctl::smoothBoundedLaw(in, g, 0.5, 0.4, eps, ctl::saturate(st, 0.1), 0.7);
      ASSERT_LE(std::fabs(u.v), 0.5);
      ASSERT_NEAR(u.w, -0.4 * 0.7, 1e-15);
      if (std::isfinite(previous)) {
        const double rt = -g.kt * st - g.kt_sm * ctl::saturate(st, 0.1);
        const double lipschitz = g.d * in.cos2_psi * std::fabs(rt) / (g.alpha_x * eps * eps);
        ASSERT_LE(std::fabs(u.v - previous), lipschitz * 1e-5 * 1.0001 + 1e-15) << "jump at " << pmp;
      }
      previous = u.v;
      const double b = -in.sin_phi_minus_psi;
      if (std::fabs(u.v) > 1e-12) {
        ASSERT_EQ(ctl::signum(u.v), -ctl::signum(st * b));
      }
    }
    in.sin_phi_minus_psi = 0.0;
    EXPECT_EQ(ctl::smoothBoundedLaw(in, g, 0.5, 0.4, eps, 1.0, 0.0).v, 0.0);
    // At the band's edge, unclipped: (14)'s v.
    in.st = 0.01 * st / std::fabs(st);
    in.sin_phi_minus_psi = std::sin(0.03);
    const double sigma = ctl::saturate(in.st, 0.1);
    const rob::Twist ub = ctl::smoothBoundedLaw(in, g, 10.0, 0.4, eps, sigma, 0.0);
    const rob::Twist ud = ctl::decouplingLaw(in, g, 0.0, sigma);
    EXPECT_NEAR(ub.v / ud.v, 1.0, 0.01);
  }
}

// d(t) / d(0) = [g sqrt((1 + tau0^2) / (1 + tau0^2 g^2))]^r solves d ln d = -cos^2(psi) de_tx / e_cx
// along the references e = e^d(0) g: checked by integrating that ODE numerically.
TEST(Switching, ScheduledDepthSolvesTheBearingOde) {
  for (const auto& [c0, t0] : {std::pair{-99.8, 225.0}, std::pair{130.0, -233.0}, std::pair{-46.0, 247.6},
                               std::pair{-162.6, 24.4}}) {
    double ln_d = std::log(12.0);
    const int n = 200000;
    for (int i = 0; i < n; ++i) {
      // g from 1 to 0.01, midpoint rule on d ln d = -cos^2(psi) t0 dg / (c0 g)
      const double g0 = 1.0 - 0.99 * i / n, g1 = 1.0 - 0.99 * (i + 1) / n, gm = 0.5 * (g0 + g1);
      const double tpsi = t0 * gm / kAlpha;
      ln_d += -(1.0 / (1.0 + tpsi * tpsi)) * t0 * (g1 - g0) / (c0 * gm);
      if ((i + 1) % 50000 == 0) {
        const double d = ctl::scheduledDepth(12.0, g1, t0, c0, kAlpha, 1e-12);
        EXPECT_NEAR(std::log(d), ln_d, 1e-6) << "c0 " << c0 << " g " << g1;
      }
    }
  }
  // No lateral offset at the start (e^d_tx(0) = 0), or e^d_cx(0) = 0: the believed d itself.
  EXPECT_EQ(ctl::scheduledDepth(12.0, 0.3, 0.0, 50.0, kAlpha, 0.01), 12.0);
  EXPECT_EQ(ctl::scheduledDepth(12.0, 0.3, 40.0, 0.0, kAlpha, 0.01), 12.0);
  EXPECT_EQ(ctl::scheduledDepth(12.0, 0.0, 40.0, -50.0, kAlpha, 0.01), 0.01);  // floored at g = 0
}

// Super-twisting on ds/dt = nu + delta(t), |d delta / dt| <= L: lambda = 1.5 sqrt(L), W = 1.1 L.
// From s = 5 it reaches |s| < 1e-4 and stays there, w tracks -delta; the command is continuous
// (its largest step is small) although sign(s) switches.
TEST(Switching, SuperTwistingRejectsADisturbanceOfBoundedDerivative) {
  const double L = 1.0, dt = 1e-4;
  ctl::SuperTwisting sta;
  double s = 5.0, largest_step = 0.0, previous = NAN, worst_late = 0.0;
  for (int k = 0; k < 200000; ++k) {
    const double t = k * dt, delta = 0.8 * std::sin(t);  // |d delta / dt| <= 0.8 < L
    const double nu = sta.step(s, 1.5 * std::sqrt(L), 1.1 * L, 10.0, dt);
    if (std::isfinite(previous) && t > 10.0) largest_step = std::max(largest_step, std::fabs(nu - previous));
    previous = nu;
    s += (nu + delta) * dt;
    if (t > 15.0) {
      worst_late = std::max(worst_late, std::fabs(s));
      ASSERT_NEAR(sta.w, -delta, 0.02) << t;
    }
  }
  EXPECT_LT(worst_late, 1e-4);
  EXPECT_LT(largest_step, 0.01);
  // The integral is bounded by w_max.
  ctl::SuperTwisting wound;
  for (int k = 0; k < 1000; ++k) wound.step(1.0, 1.0, 1.0, 0.3, 0.01);
  EXPECT_DOUBLE_EQ(wound.w, -0.3);
}

// controller.switching = sign is the paper's law bit for bit: (14) with sign(s), (15) with
// sign(s_t b), the reference at t, d_e in (9), no arrival by schedule; the terminal phase (not the
// paper's) has its layer on the interval between measurements, max(dt, measurement_period).
TEST(Switching, SignIsThePapersLawExactly) {
  ctl::EpipolarSmcParams p;
  p.switching = ctl::Switching::Sign;
  p.measurement_period = 0.04;  // sizes the terminal layer only
  ctl::EpipolarSmcTask task(p);
  const geo::Pose2 start{-3.0, -8.0, -30.0 * kDeg};
  task.initialize(measure(start));
  const ctl::EpipoleReferenceTrajectory& traj = task.getReferenceTrajectory();
  const double psi = geo::polarFromPose(start).psi;
  const geo::Pose2 poses[] = {start, {-1.0, -2.0, -20.0 * kDeg}, {start.x, start.z, geo::wrapAngle(psi + M_PI + 0.01)}};
  for (double t : {5.0, 50.0, 95.0}) {
    for (const geo::Pose2& pose : poses) {
      ctl::EpipoleMeasurement m = measure(pose);
      m.time_s = t - 0.03;  // ignored by sign
      const vpColVector& u = task.computeControlLaw(t, m);
      const ctl::EpipoleReference r = traj.at(t);
      ASSERT_DOUBLE_EQ(task.getReference().ecx, r.ecx);
      const geo::EpipolarAngles a = geo::anglesFromEpipoles(m.e, m.branch, kAlpha);
      ctl::LawInputs in;
      in.sc = m.e.ecx - r.ecx;
      in.st = m.e.etx - r.etx;
      in.ecx_dot_ref = r.ecx_dot;
      in.etx_dot_ref = r.etx_dot;
      in.sin_phi_minus_psi = std::sin(a.phi_minus_psi);
      in.cos2_phi_minus_psi = 1.0 / (1.0 + std::pow(m.e.ecx / kAlpha, 2));
      in.cos2_psi = 1.0 / (1.0 + std::pow(m.e.etx / kAlpha, 2));
      rob::Twist expected;
      if (task.getLaw() == ctl::Law::Bounded) {
        expected = ctl::boundedLaw(0.5, 0.4, ctl::signum(in.st * -in.sin_phi_minus_psi), ctl::signum(in.sc));
      } else {
        ASSERT_EQ(task.getLaw(), ctl::Law::Decoupling);
        expected = ctl::decouplingLaw(in, ctl::DecouplingGains{}, ctl::signum(in.sc), ctl::signum(in.st));
      }
      EXPECT_EQ(u[0], expected.v) << t;
      EXPECT_EQ(u[1], expected.w) << t;
    }
  }
  EXPECT_EQ(task.scheduledDistance(99.9), 12.0);
  EXPECT_DOUBLE_EQ(task.terminalBoundaryLayer(), std::max(2.0, kAlpha * 0.4 * 0.04));
}

// Smooth modes evaluate the references at the measurement's time: a measurement held between
// camera frames gives the same command at every control period until the next frame.
TEST(Switching, SmoothModesHoldTheCommandBetweenFrames) {
  for (ctl::Switching sw : {ctl::Switching::Saturation, ctl::Switching::SuperTwisting}) {
    ctl::EpipolarSmcParams p;
    p.switching = sw;
    p.measurement_period = 0.04;
    ctl::EpipolarSmcTask task(p);
    const geo::Pose2 start{-3.0, -8.0, -30.0 * kDeg};
    task.initialize(measure(start));
    ctl::EpipoleMeasurement m = measure({-2.0, -5.0, -25.0 * kDeg});
    m.time_s = 40.0;
    const double v0 = task.computeControlLaw(40.0, m)[0];
    for (double t : {40.01, 40.02, 40.03}) {
      const vpColVector& u = task.computeControlLaw(t, m);
      EXPECT_DOUBLE_EQ(task.getReference().ecx, task.getReferenceTrajectory().at(40.0).ecx);
      if (sw == ctl::Switching::Saturation) {
        EXPECT_DOUBLE_EQ(u[0], v0) << t;
      }
    }
  }
}

// Arrival by the schedule: the terminal phase starts once the scheduled distance is below
// arrival_distance (smooth modes), latched; sign never arrives this way.
TEST(Switching, ScheduledArrivalStartsTheTerminalPhase) {
  for (ctl::Switching sw : {ctl::Switching::Saturation, ctl::Switching::Sign}) {
    ctl::EpipolarSmcParams p;
    p.switching = sw;
    ctl::EpipolarSmcTask task(p);
    task.initialize(measure({-3.0, -8.0, -30.0 * kDeg}));  // r = 2.25: d_hat = 1 cm near t = 92 s
    double t_arrival = -1.0;
    // Nearly at the target, e_tx = 2 px: the measured progress is ahead of the time's, which decides.
    const geo::Pose2 near{-0.00001, -0.003, 0.1 * kDeg};
    for (double t = 80.0; t < 99.0; t += 0.01) {
      task.computeControlLaw(t, measure(near));
      if (task.getLaw() == ctl::Law::Terminal) {
        t_arrival = t;
        break;
      }
    }
    if (sw == ctl::Switching::Sign) {
      EXPECT_LT(t_arrival, 0.0);
      continue;
    }
    ASSERT_GT(t_arrival, 0.0);
    const double etx = measure(near).e.etx;
    EXPECT_LE(task.scheduledDistance(t_arrival, etx), 0.01);
    EXPECT_GT(task.scheduledDistance(t_arrival - 0.01, etx), 0.01);
    EXPECT_TRUE(task.hasArrived());
    task.computeControlLaw(t_arrival + 1.0, measure({-0.5, -3.0, -10.0 * kDeg}));
    EXPECT_EQ(task.getLaw(), ctl::Law::Terminal);
  }
}

// The schedule's progress is the slower of the time's and the measured e_tx's: a robot that lags
// (held, slow drive) keeps the distance its lateral epipole says; one ahead keeps the time's.
TEST(Switching, ScheduledDistanceFollowsTheSlowerOfTimeAndMeasuredProgress) {
  ctl::EpipolarSmcTask task;
  task.initialize(measure({-3.0, -8.0, -30.0 * kDeg}));
  const double etx0 = task.getReferenceTrajectory().amplitudeTarget();  // 225 px
  const double t = 80.0, g = task.getReferenceTrajectory().at(t).etx / etx0;
  const double by_time = task.scheduledDistance(t);
  EXPECT_NEAR(by_time, ctl::scheduledDepth(12.0, g, etx0, task.getReferenceTrajectory().amplitudeCurrent(), kAlpha, 0.01),
              1e-12);
  EXPECT_EQ(task.scheduledDistance(t, 0.5 * g * etx0), by_time);  // ahead: the time's
  EXPECT_GT(task.scheduledDistance(t, 3.0 * g * etx0), 10.0 * by_time);  // behind: its own
  EXPECT_EQ(task.scheduledDistance(t, -5.0), by_time);            // past zero: the time's
  EXPECT_EQ(task.scheduledDistance(t, 2.0 * etx0), 12.0);         // back at the start: d_e
}

TEST(Switching, ParametersAreValidated) {
  for (auto set : std::vector<void (*)(ctl::EpipolarSmcParams&)>{
           [](ctl::EpipolarSmcParams& p) { p.layer_margin = 0.9; },
           [](ctl::EpipolarSmcParams& p) { p.sta_L = 0.0; },
           [](ctl::EpipolarSmcParams& p) { p.measurement_period = -0.01; },
           [](ctl::EpipolarSmcParams& p) { p.arrival_distance = 0.0; },
           [](ctl::EpipolarSmcParams& p) { p.actuator_lag = -1.0; },
           [](ctl::EpipolarSmcParams& p) { p.max_w_rate = NAN; },
           [](ctl::EpipolarSmcParams& p) { p.switching = static_cast<ctl::Switching>(7); }}) {
    ctl::EpipolarSmcParams p;
    set(p);
    EXPECT_THROW(p.validate(), std::invalid_argument);
  }
}
