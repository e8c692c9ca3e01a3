// The two-step epipolar servo (control/two_step_controller.h) against values worked by hand.
// alpha = 600 px, d_e = 12 m, V = 0.3 m/s, lambda_t = 2, k_c = 1 1/s (the defaults but alpha and d_e):
//   w = (v / d_e) sin(phi - psi) + cos^2(phi - psi) / alpha (e^r' - k_c (e_cx - e^r)),
//   e^r = -lambda_t e_tx, e^r' = lambda_t alpha v sin(phi - psi) / (d_e cos^2 psi).
#include <gtest/gtest.h>

#include <cmath>

#include "episervo/common/config_error.h"
#include "episervo/control/two_step_controller.h"
#include "episervo/vision/camera.h"

namespace control = episervo::control;
namespace geometry = episervo::geometry;

namespace {

// 1e-12: closed forms of a few sines and products of order 1.
constexpr double kTol = 1e-12;
constexpr double kAlpha = 600.0, kD = 12.0;

episervo::robot::Twist law(double ecx, double etx, bool target_in_front, bool behind) {
  const geometry::Epipoles e{ecx, etx};
  const geometry::Branch branch{target_in_front, behind};
  return control::twoStepEpipoleLaw(e, geometry::anglesFromEpipoles(e, branch, kAlpha), target_in_front, kAlpha, kD,
                                    control::TwoStepParams());
}

}  // namespace

TEST(TwoStepLaw, FacingTheTargetRightOfTheAxisTurnsLeft) {
  // e_cx = 0 (the target centre dead ahead), e_tx = -30 px (x > 0: right of the target's axis), target in
  // front, robot behind it: sin(phi - psi) = sin(pi) = 0, so e^r' = 0 and the cancellation term is 0;
  // e^r = -2 * -30 = 60 px, w = (1 / 600) (0 - 1 * (0 - 60)) = 0.1 rad/s. Physics: the axis is at -x,
  // and w > 0 turns the optical axis towards -x. v = +V, towards the target.
  const episervo::robot::Twist u = law(0.0, -30.0, true, true);
  EXPECT_NEAR(u.v, 0.3, kTol);
  EXPECT_NEAR(u.w, 0.1, kTol);
}

TEST(TwoStepLaw, OnTheReferenceOnlyTheFeedforwardAndTheCancellationAct) {
  // e_cx = 60 = e^r (e_tx = -30): phi - psi = atan(0.1) + pi, sin = -0.1 / sqrt(1.01) = -0.09950371902099892,
  // cos^2 = 1 / 1.01; psi = atan(0.05) + pi, cos^2 psi = 1 / 1.0025.
  // e^r' = 2 * 600 * 0.3 * sin * 1.0025 / 12 = 30.075 sin = -2.992574349556534 px/s,
  // w = 0.025 sin + e^r' / (1.01 * 600) = sin (0.025 + 30.075 / 606) = -0.007425834476443337 rad/s.
  const episervo::robot::Twist u = law(60.0, -30.0, true, true);
  EXPECT_NEAR(u.v, 0.3, kTol);
  EXPECT_NEAR(u.w, -0.007425834476443337, kTol);
}

TEST(TwoStepLaw, TargetBehindTheCameraDrivesBackward) {
  // Target behind the current camera: v = -V, phi - psi = atan(20 / 600) (sin = 0.033314830232638475,
  // cos^2 = 1 / (1 + 1/900)), psi = pi - atan(10 / 600) (cos^2 = 1 / (1 + 1/3600)); e^r = -20,
  // e^r' = 2 * 600 * -0.3 * sin / (12 cos^2 psi) = -0.9997225305644264,
  // w = -0.025 sin + cos^2 / 600 (e^r' - (20 - -20)) = -0.06908990049593432 rad/s.
  const episervo::robot::Twist u = law(20.0, 10.0, false, true);
  EXPECT_NEAR(u.v, -0.3, kTol);
  EXPECT_NEAR(u.w, -0.06908990049593432, kTol);
}

TEST(TwoStepController, StepOneUntilTheEpipolesAreWithinTolThenTranslatesOnThePoints) {
  // The points of test_ibvs.cpp: (0.1, 0.1), (-0.1, 0.1), (0, -0.1) at Z* = 10 m, alpha 600 px,
  // principal point (320, 240); the current image 0.9 times the target's (the camera 10 % too far):
  // step 2 is ibvsLaw's translation alone, v = -lambda_z eps Z = -0.3 * -0.1 * 10 = 0.3 m/s, w = 0.
  const control::IbvsCamera cam{kAlpha, kAlpha, 320.0, 240.0};
  control::TwoStepController ctl(control::TwoStepParams(), kAlpha, kD, cam);
  episervo::vision::Correspondences pts;
  const Eigen::Vector2d desired[3] = {{0.1, 0.1}, {-0.1, 0.1}, {0.0, -0.1}};
  for (int i = 0; i < 3; ++i) {
    pts.ids.push_back(i);
    pts.target.emplace_back(320.0 + kAlpha * desired[i].x(), 240.0 + kAlpha * desired[i].y());
    pts.current.emplace_back(320.0 + kAlpha * 0.9 * desired[i].x(), 240.0 + kAlpha * 0.9 * desired[i].y());
    pts.is_outlier.push_back(0);
    pts.target_depths.push_back(10.0);
  }
  control::EpipoleMeasurement m;
  m.e = {0.0, -30.0};
  m.branch = {true, true};
  m.points = &pts;
  m.points_valid = true;
  ctl.initialize(m);
  episervo::robot::Twist u = ctl.update(0.0, m);
  EXPECT_EQ(ctl.state().law, control::Law::TwoStepEpipoles);
  EXPECT_NEAR(u.w, 0.1, kTol);  // the first test's case
  EXPECT_TRUE(ctl.needsTargetParallax());
  m.e = {1.5, -1.9};  // both within 2 px: step 2, latched
  u = ctl.update(0.01, m);
  EXPECT_EQ(ctl.state().law, control::Law::TwoStepPoints);
  EXPECT_FALSE(ctl.needsTargetParallax());
  EXPECT_NEAR(u.v, 0.3, 1e-9);  // pixels round-trip at 1e-13
  EXPECT_EQ(u.w, 0.0);
  m.e = {50.0, -30.0};  // the epipoles no longer matter
  ctl.update(0.02, m);
  EXPECT_EQ(ctl.state().law, control::Law::TwoStepPoints);
  m.points_valid = false;
  u = ctl.update(0.03, m);
  EXPECT_EQ(ctl.state().law, control::Law::Hold);
  EXPECT_EQ(u.v, 0.0);
  ctl.stop();
  ctl.update(0.04, m);
  EXPECT_EQ(ctl.state().law, control::Law::Stop);
}

TEST(TwoStepController, ReachingTheTargetsPlaneEndsStepOneAndNaNHolds) {
  control::TwoStepController ctl(control::TwoStepParams(), kAlpha, kD, control::IbvsCamera{});
  control::EpipoleMeasurement m;
  m.e = {40.0, -30.0};
  ctl.initialize(m);
  m.e.ecx = std::nan("");
  const episervo::robot::Twist held = ctl.update(0.0, m);
  EXPECT_EQ(ctl.state().law, control::Law::Hold);
  EXPECT_EQ(held.v, 0.0);
  EXPECT_EQ(held.w, 0.0);
  EXPECT_FALSE(ctl.translating());
  m.e = {40.0, -30.0};
  m.branch.current_behind_target = false;  // the camera reached the target's plane
  ctl.update(0.01, m);
  EXPECT_TRUE(ctl.translating());
  EXPECT_EQ(ctl.state().law, control::Law::Hold);  // no points given: hold
}

TEST(TwoStepParams, RefusesNonPositiveGains) {
  control::TwoStepParams p;
  p.v = 0.0;
  EXPECT_THROW(p.validate(), episervo::ConfigError);
  p = control::TwoStepParams();
  p.tol_px = -1.0;
  EXPECT_THROW(p.validate(), episervo::ConfigError);
}
