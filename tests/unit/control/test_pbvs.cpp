// The PBVS baseline's polar law (control/pbvs_controller.h) against values worked by hand.
// Default gains k_rho = 0.2, k_alpha = 0.5, k_beta = -0.1 [1/s]; frames: alpha = atan2(x, -z) - phi,
// beta = -phi - alpha, v = k_rho rho, w = k_alpha alpha + k_beta beta.
#include <gtest/gtest.h>

#include <cmath>

#include "episervo/common/config_error.h"
#include "episervo/control/pbvs_controller.h"
#include "episervo/geometry/pose.h"

namespace control = episervo::control;

namespace {

// 1e-12: the hand values are atan2 of small integers to 16 digits; the law is three products.
constexpr double kTol = 1e-12;

// The measurement an analytic source gives at (x, z, phi): R, t = c / |c|, distance |c|.
control::EpipoleMeasurement measurementAt(double x, double z, double phi, double distance_m) {
  control::EpipoleMeasurement m;
  const vpHomogeneousMatrix w_M_c = episervo::geometry::cameraPoseInWorld({x, z, phi});
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m.pose.R(i, j) = w_M_c[i][j];
  const double n = std::hypot(x, z);
  m.pose.t = Eigen::Vector3d(x / n, 0.0, z / n);
  m.pose.distance_m = distance_m;
  m.pose.valid = true;
  return m;
}

}  // namespace

TEST(PbvsLaw, OnTheAxisFacingTheGoalDrivesStraight) {
  // (0, -10, 0): bearing atan2(0, 10) = 0, alpha = beta = 0; v = 0.2 * 10 = 2, w = 0.
  const control::PolarState s = control::polarState(0.0, -10.0, 0.0, 10.0);
  EXPECT_EQ(s.direction, 1);
  EXPECT_NEAR(s.alpha, 0.0, kTol);
  EXPECT_NEAR(s.beta, 0.0, kTol);
  const episervo::robot::Twist u = control::polarLaw(s, control::PbvsParams());
  EXPECT_NEAR(u.v, 2.0, kTol);
  EXPECT_NEAR(u.w, 0.0, kTol);
}

TEST(PbvsLaw, GoalToTheRightTurnsRight) {
  // (-3, -4, 0), rho = 5: alpha = atan2(-3, 4) = -0.6435011087932844, beta = +0.6435011087932844;
  // v = 0.2 * 5 = 1, w = (0.5 - (-0.1) * -1) alpha = 0.6 * alpha = -0.3861006652759706.
  // Physics: x' = -v sin(phi), so reaching x = 0 from x = -3 needs phi < 0, i.e. w < 0.
  const control::PolarState s = control::polarState(-3.0, -4.0, 0.0, 5.0);
  EXPECT_NEAR(s.alpha, -0.6435011087932844, kTol);
  EXPECT_NEAR(s.beta, 0.6435011087932844, kTol);
  const episervo::robot::Twist u = control::polarLaw(s, control::PbvsParams());
  EXPECT_NEAR(u.v, 1.0, kTol);
  EXPECT_NEAR(u.w, -0.3861006652759706, kTol);
}

TEST(PbvsLaw, HeadedAndOffsetPose) {
  // (4, -3, 30 deg), rho = 5: atan2(4, 3) = 0.9272952180016122, alpha = 0.927295218 - pi/6 =
  // 0.40369644240331337, beta = -pi/6 - alpha = -0.9272952180016122;
  // w = 0.5 * 0.40369644240331337 - 0.1 * (-0.9272952180016122) = 0.29457774300181794.
  const control::PolarState s = control::polarState(4.0, -3.0, M_PI / 6, 5.0);
  EXPECT_NEAR(s.alpha, 0.40369644240331337, kTol);
  EXPECT_NEAR(s.beta, -0.9272952180016122, kTol);
  const episervo::robot::Twist u = control::polarLaw(s, control::PbvsParams());
  EXPECT_NEAR(u.v, 1.0, kTol);
  EXPECT_NEAR(u.w, 0.29457774300181794, kTol);
}

TEST(PbvsLaw, GoalBehindDrivesBackward) {
  // (0, +2, 0): past the goal, facing away. Bearing atan2(0, -2) = pi, |alpha| > pi/2: backward,
  // alpha = pi + pi -> 0, beta = wrap(-pi) + pi = pi + pi -> 0; v = -0.2 * 2 = -0.4, w = 0.
  const control::PolarState s = control::polarState(0.0, 2.0, 0.0, 2.0);
  EXPECT_EQ(s.direction, -1);
  EXPECT_NEAR(s.alpha, 0.0, kTol);
  EXPECT_NEAR(std::sin(s.beta), 0.0, kTol);
  const episervo::robot::Twist u = control::polarLaw(s, control::PbvsParams());
  EXPECT_NEAR(u.v, -0.4, kTol);
  EXPECT_NEAR(u.w, 0.0, kTol);
}

TEST(PbvsController, ReadsTheHeadingFromRAndTheScaleFromTheMeasurementOrD) {
  control::PbvsController c(control::PbvsParams(), 12.0);
  // Same pose as HeadedAndOffsetPose through R, t: phi = atan2(-R(0,2), R(2,2)) = 30 deg.
  control::EpipoleMeasurement m = measurementAt(4.0, -3.0, M_PI / 6, 5.0);
  c.initialize(m);
  episervo::robot::Twist u = c.update(0.0, m);
  EXPECT_NEAR(u.v, 1.0, kTol);
  EXPECT_NEAR(u.w, 0.29457774300181794, kTol);
  EXPECT_EQ(c.state().law, control::Law::Pbvs);
  // No scale in the pose (estimated): rho = the believed d = 12 m, v = 0.2 * 12 = 2.4; w unchanged.
  m.pose.distance_m = 0.0;
  u = c.update(0.01, m);
  EXPECT_NEAR(u.v, 2.4, kTol);
  EXPECT_NEAR(u.w, 0.29457774300181794, kTol);
  // Rotation only (no parallax) with phi = 0.1: the law at rho = 0, v = 0, w = -0.5 * 0.1.
  control::EpipoleMeasurement r;
  r.rotation_only = true;
  r.phi = 0.1;
  u = c.update(0.02, r);
  EXPECT_EQ(u.v, 0.0);
  EXPECT_NEAR(u.w, -0.05, kTol);
}

TEST(PbvsController, HoldsWithoutAPoseAndStopsForGood) {
  control::PbvsController c(control::PbvsParams(), 12.0);
  control::EpipoleMeasurement m = measurementAt(-3.0, -4.0, 0.0, 5.0);
  c.initialize(m);
  control::EpipoleMeasurement bad = m;
  bad.pose.valid = false;
  episervo::robot::Twist u = c.update(0.0, bad);
  EXPECT_EQ(u.v, 0.0);
  EXPECT_EQ(u.w, 0.0);
  EXPECT_EQ(c.state().law, control::Law::Hold);
  bad = m;
  bad.pose.t.x() = std::nan("");
  u = c.update(0.0, bad);
  EXPECT_EQ(u.v, 0.0);
  EXPECT_EQ(c.state().law, control::Law::Hold);
  c.stop();
  u = c.update(0.01, m);
  EXPECT_EQ(u.v, 0.0);
  EXPECT_EQ(u.w, 0.0);
  EXPECT_EQ(c.state().law, control::Law::Stop);
  // A first measurement without a pose cannot start the servo.
  control::PbvsController d(control::PbvsParams(), 12.0);
  EXPECT_THROW(d.initialize(control::EpipoleMeasurement()), std::invalid_argument);
}

TEST(PbvsParams, RefusesGainsOutsideTheStabilityConditions) {
  control::PbvsParams p;
  EXPECT_NO_THROW(p.validate());
  p.k_beta = 0.0;  // k_beta < 0
  EXPECT_THROW(p.validate(), episervo::ConfigError);
  p = control::PbvsParams();
  p.k_alpha = p.k_rho;  // k_alpha - k_rho > 0
  EXPECT_THROW(p.validate(), episervo::ConfigError);
  p = control::PbvsParams();
  p.k_rho = -0.1;
  EXPECT_THROW(p.validate(), episervo::ConfigError);
}
