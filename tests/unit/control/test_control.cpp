// Control: references (18), laws (14) and (15), the commutation of Proposition 1, and the task.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "episervo/control/decoupling.h"
#include "episervo/control/epipolar_smc_task.h"
#include "episervo/control/laws.h"
#include "episervo/control/references.h"
#include "episervo/geometry/epipoles.h"
#include "analytic_measurement.h"

namespace ctl = episervo::control;
namespace geo = episervo::geometry;

namespace {
constexpr double kAlpha = 600.0;
using episervo::test::measure;  // analytic_measurement.h
}  // namespace

TEST(References, Eq18OppositeSignsAndZeroAfterT) {
  // Same-signed start (Fig. 1b): S = -1, the current epipole's reference starts at -e_cx(0).
  const ctl::EpipoleReferenceTrajectory r(100.0, 50.0, 100.0, 0.2, 0.03, 80.0);
  EXPECT_EQ(r.sign(), -1.0);
  EXPECT_DOUBLE_EQ(r.at(0.0).ecx, -100.0);
  EXPECT_DOUBLE_EQ(r.at(0.0).etx, 50.0);
  EXPECT_NEAR(r.at(50.0).ecx, -50.0, 1e-12);  // (1 + cos(pi/2)) / 2 = 1/2
  EXPECT_NEAR(r.at(100.0).etx, 0.0, 1e-12);
  EXPECT_EQ(r.at(100.1).ecx, 0.0);
  EXPECT_EQ(r.at(250.0).etx_dot, 0.0);
  // Opposite-signed start: S = +1, the reference follows e_cx(0).
  const ctl::EpipoleReferenceTrajectory q(-100.0, 50.0, 100.0, 0.2, 0.03, 80.0);
  EXPECT_EQ(q.sign(), 1.0);
  EXPECT_DOUBLE_EQ(q.at(0.0).ecx, -100.0);
}

TEST(References, DerivativeMatchesFiniteDifference) {
  const ctl::EpipoleReferenceTrajectory r(-120.0, 200.0, 100.0, 0.2, 0.03, 80.0);
  for (double t : {1.0, 17.0, 50.0, 83.0, 99.0}) {
    const double h = 1e-4;
    EXPECT_NEAR(r.at(t).ecx_dot, (r.at(t + h).ecx - r.at(t - h).ecx) / (2 * h), 1e-6);
    EXPECT_NEAR(r.at(t).etx_dot, (r.at(t + h).etx - r.at(t - h).etx) / (2 * h), 1e-6);
  }
}

TEST(References, SingularStartGetsTheConfiguredAmplitudeOppositeToTheTargetEpipole) {
  // |atan(e_cx(0)/alpha)| < T_h: the camera axis is on the baseline (Fig. 4).
  const ctl::EpipoleReferenceTrajectory r(1e-9, 250.0, 100.0, 1e-12, 0.03, 100.0);
  EXPECT_TRUE(r.singularStart());
  EXPECT_DOUBLE_EQ(r.at(0.0).ecx, -100.0);
  const ctl::EpipoleReferenceTrajectory s(0.0, -250.0, 100.0, 0.0, 0.03, 100.0);
  EXPECT_DOUBLE_EQ(s.at(0.0).ecx, 100.0);
}

TEST(BoundedLaw, MagnitudesAreMAndN) {
  for (double st : {-30.0, -0.1, 0.2, 40.0})
    for (double sc : {-5.0, 3.0})
      for (double b : {-0.02, 0.01}) {
        const episervo::robot::Twist u = ctl::boundedLaw(0.5, 0.4, ctl::signum(st * b), ctl::signum(sc));
        EXPECT_DOUBLE_EQ(std::fabs(u.v), 0.5);
        EXPECT_DOUBLE_EQ(std::fabs(u.w), 0.4);
        EXPECT_EQ(u.v, -0.5 * ctl::signum(st * b));
        EXPECT_EQ(u.w, -0.4 * ctl::signum(sc));
      }
}

// (16)-(17): b = -sin(phi - psi) has the sign of b1 and b3, and flips across phi - psi = n pi.
TEST(BoundedLaw, SignOfBFlipsAcrossTheSingularityAsEq17Says) {
  const double d = 10.0, psi = 3.0;
  for (double n : {0.0, 1.0, -1.0}) {
    for (double eps : {-0.02, 0.02}) {
      const double pmp = n * M_PI + eps;
      const vpMatrix M = ctl::decouplingMatrix(kAlpha, d, pmp, psi);
      const double b = -std::sin(pmp);
      EXPECT_EQ(ctl::signum(M[0][0]), ctl::signum(b));  // b1
      EXPECT_EQ(ctl::signum(M[1][0]), ctl::signum(b));  // b3
      EXPECT_GT(M[0][1], 0.0);                          // b2 > 0 always
    }
    EXPECT_NE(ctl::signum(-std::sin(n * M_PI - 0.02)), ctl::signum(-std::sin(n * M_PI + 0.02)));
  }
  // And the bounded law reduces |s_t|: s_t * d/dt s_t = s_t b3 v < 0 on both sides.
  for (double eps : {-0.02, 0.02}) {
    const double pmp = M_PI + eps, st = 7.0;
    const vpMatrix M = ctl::decouplingMatrix(kAlpha, d, pmp, psi);
    const double v = ctl::boundedLaw(0.5, 0.4, ctl::signum(st * -std::sin(pmp)), 0.0).v;
    EXPECT_LT(st * M[1][0] * v, 0.0);
  }
}

TEST(DecouplingLaw, EqualsMInverseTimesTheCorrectedReferenceRate) {
  ctl::LawInputs in;
  in.sc = 3.0;
  in.st = -2.0;
  in.ecx_dot_ref = 1.5;
  in.etx_dot_ref = -0.7;
  const double pmp = 2.6, psi = 2.9;
  in.sin_phi_minus_psi = std::sin(pmp);
  in.cos2_phi_minus_psi = std::pow(std::cos(pmp), 2);
  in.cos2_psi = std::pow(std::cos(psi), 2);
  const ctl::DecouplingGains g;
  const episervo::robot::Twist u = ctl::decouplingLaw(in, g, ctl::signum(in.sc), ctl::signum(in.st));
  const vpMatrix Mi = ctl::decouplingMatrixInverse(g.alpha_x, g.d, pmp, psi);
  const double rc = in.ecx_dot_ref - g.kc_sm * 1.0 - g.kc * in.sc;
  const double rt = in.etx_dot_ref - g.kt_sm * -1.0 - g.kt * in.st;
  EXPECT_NEAR(u.v, Mi[0][0] * rc + Mi[0][1] * rt, 1e-12);
  EXPECT_NEAR(u.w, Mi[1][0] * rc + Mi[1][1] * rt, 1e-12);
  // The closed loop of the nominal model then gives d/dt s = -K s - K^sm sign(s) (Section IV-A).
  const vpMatrix M = ctl::decouplingMatrix(g.alpha_x, g.d, pmp, psi);
  EXPECT_NEAR(M[0][0] * u.v + M[0][1] * u.w - in.ecx_dot_ref, -g.kc * in.sc - g.kc_sm, 1e-9);
  EXPECT_NEAR(M[1][0] * u.v + M[1][1] * u.w - in.etx_dot_ref, -g.kt * in.st + g.kt_sm, 1e-9);
}

TEST(Params, ValidateRejectsBadGains) {
  ctl::EpipolarSmcParams p;
  EXPECT_NO_THROW(p.validate());
  using Member = double ctl::EpipolarSmcParams::*;
  for (Member m : std::initializer_list<Member>{&ctl::EpipolarSmcParams::kc, &ctl::EpipolarSmcParams::kt,
                                                &ctl::EpipolarSmcParams::kc_sm, &ctl::EpipolarSmcParams::M,
                                                &ctl::EpipolarSmcParams::T, &ctl::EpipolarSmcParams::d}) {
    ctl::EpipolarSmcParams q;
    q.*m = -1.0;
    EXPECT_THROW(ctl::EpipolarSmcTask{q}, std::invalid_argument);
    q.*m = std::numeric_limits<double>::quiet_NaN();
    EXPECT_THROW(q.validate(), std::invalid_argument);
  }
  ctl::EpipolarSmcParams q;
  q.Th = M_PI / 2.0;
  EXPECT_THROW(q.validate(), std::invalid_argument);
}

TEST(Task, CommutesAtThresholdTh) {
  ctl::EpipolarSmcParams paper;
  paper.switching = ctl::Switching::Sign;  // (15)'s magnitudes M and N are the paper's law
  ctl::EpipolarSmcTask task(paper);
  const geo::Pose2 start{-3.0, -8.0, -30.0 * M_PI / 180.0};
  task.initialize(measure(start));
  // Away from the singularity: (14).
  task.computeControlLaw(0.0, measure(start));
  EXPECT_EQ(task.getLaw(), ctl::Law::Decoupling);
  // Camera axis 1 deg off the baseline (< T_h = 0.03 rad = 1.72 deg): (15), |v| = M, |w| = N.
  const double psi = geo::polarFromPose(start).psi;
  const geo::Pose2 near{start.x, start.z, geo::wrapAngle(psi + M_PI + 1.0 * M_PI / 180.0)};
  const vpColVector& u = task.computeControlLaw(1.0, measure(near));
  EXPECT_EQ(task.getLaw(), ctl::Law::Bounded);
  EXPECT_DOUBLE_EQ(std::fabs(u[0]), 0.5);
  EXPECT_DOUBLE_EQ(std::fabs(u[1]), 0.4);
  // 2 deg off (> T_h): back to (14).
  const geo::Pose2 off{start.x, start.z, geo::wrapAngle(psi + M_PI + 2.0 * M_PI / 180.0)};
  task.computeControlLaw(1.0, measure(off));
  EXPECT_EQ(task.getLaw(), ctl::Law::Decoupling);
}

TEST(Task, SurfacesAreTrackingErrorsOfEq10) {
  ctl::EpipolarSmcTask task;
  const geo::Pose2 p{-3.0, -8.0, -30.0 * M_PI / 180.0};
  task.initialize(measure(p));
  task.computeControlLaw(30.0, measure(p));
  const geo::Epipoles e = geo::analyticEpipoles(p, kAlpha);
  EXPECT_DOUBLE_EQ(task.getError()[0], e.ecx - task.getReference().ecx);
  EXPECT_DOUBLE_EQ(task.getError()[1], e.etx - task.getReference().etx);
}

TEST(Task, HoldsOnAnInvalidOrNonFiniteMeasurement) {
  ctl::EpipolarSmcTask task;
  const geo::Pose2 p{-3.0, -8.0, -0.5};
  task.initialize(measure(p));
  ctl::EpipoleMeasurement bad = measure(p);
  bad.valid = false;
  const vpColVector& u = task.computeControlLaw(5.0, bad);
  EXPECT_EQ(task.getLaw(), ctl::Law::Hold);
  EXPECT_EQ(u[0], 0.0);
  EXPECT_EQ(u[1], 0.0);
  ctl::EpipoleMeasurement nan = measure(p);
  nan.e.ecx = std::numeric_limits<double>::quiet_NaN();
  task.computeControlLaw(5.0, nan);
  EXPECT_EQ(task.getLaw(), ctl::Law::Hold);
  EXPECT_THROW(task.initialize(nan), std::invalid_argument);
}

TEST(Task, RequiresInitialize) {
  ctl::EpipolarSmcTask task;
  EXPECT_THROW(task.computeControlLaw(0.0, measure({-1.0, -5.0, 0.1})), std::logic_error);
}

TEST(Task, TerminalPhaseStopsTranslationAndTurnsTowardPhiZero) {
  ctl::EpipolarSmcTask task;
  task.initialize(measure({-3.0, -8.0, -0.5}));
  // After T, a pose with a residual heading error: v = 0 and w turns phi toward 0.
  for (double phi : {-0.05, 0.05}) {
    const vpColVector& u = task.computeControlLaw(101.0, measure({0.01, -0.5, phi}));
    EXPECT_EQ(task.getLaw(), ctl::Law::Terminal);
    EXPECT_EQ(u[0], 0.0);
    EXPECT_LT(u[1] * phi, 0.0);
    EXPECT_LE(std::fabs(u[1]), 0.4);
  }
}

TEST(Task, ArrivalAtTheTargetPlaneIsLatched) {
  ctl::EpipolarSmcTask task;
  task.initialize(measure({-3.0, -8.0, -0.5}));
  task.computeControlLaw(50.0, measure({0.001, 0.002, 0.01}));  // just past the target plane
  EXPECT_EQ(task.getLaw(), ctl::Law::Terminal);
  const vpColVector& u = task.computeControlLaw(50.01, measure({0.001, -0.002, 0.01}));
  EXPECT_EQ(task.getLaw(), ctl::Law::Terminal);  // latched even when back behind it
  EXPECT_EQ(u[0], 0.0);
}

TEST(Task, CommandsStayFiniteAndBoundedOverManyStates) {
  // Decoupling law v is at most d cos^2(psi) |r_t| / (alpha sin T_h): finite everywhere.
  ctl::EpipolarSmcTask task;
  task.initialize(measure({-4.0, -14.0, 0.0}));
  for (double x = -8.0; x <= 8.0; x += 0.37)
    for (double z = -25.0; z <= -0.5; z += 0.61)
      for (double phi = -1.4; phi <= 1.4; phi += 0.013) {
        const vpColVector& u = task.computeControlLaw(40.0, measure({x, z, phi}));
        ASSERT_TRUE(std::isfinite(u[0]) && std::isfinite(u[1]));
      }
}

TEST(Task, RotationOnlyMeasurementTurnsInPlaceTowardPhiZero) {
  ctl::EpipolarSmcTask task;
  task.initialize(measure({-3.0, -8.0, -0.5}));
  for (double phi : {-0.2, -0.001, 0.003, 0.3}) {
    ctl::EpipoleMeasurement m;
    m.rotation_only = true;
    m.phi = phi;
    const vpColVector& u = task.computeControlLaw(40.0, m);
    EXPECT_EQ(task.getLaw(), ctl::Law::Terminal);
    EXPECT_EQ(u[0], 0.0);
    EXPECT_LT(u[1] * phi, 0.0);
    EXPECT_LE(std::fabs(u[1]), 0.4);
  }
  // Inside the boundary layer the rotation is proportional: one period removes phi (sign: deadbeat
  // for alpha = alpha_e, Phi = alpha N dt) or 1/m of it (saturation: Phi = m alpha N dt, m =
  // controller.layer_margin, 3 by default) instead of overshooting.
  ctl::EpipoleMeasurement m;
  m.rotation_only = true;
  m.phi = 0.001;
  const double w = task.computeControlLaw(40.0, m)[1];
  EXPECT_NEAR(w * 0.01, -0.001 / ctl::EpipolarSmcParams{}.layer_margin, 1e-6);
  ctl::EpipolarSmcParams p;
  p.switching = ctl::Switching::Sign;
  ctl::EpipolarSmcTask sign(p);
  sign.initialize(measure({-3.0, -8.0, -0.5}));
  EXPECT_NEAR(sign.computeControlLaw(40.0, m)[1] * 0.01, -0.001, 1e-6);
}
