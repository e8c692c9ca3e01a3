// The IBVS baseline's law (control/ibvs_controller.h) against values worked by hand.
//
// The robot's inputs (v, w) move the camera with the twist (0, 0, v, 0, -w, 0) (README,
// Conventions: w > 0 turns the optical axis towards -x). A point (x, y) at depth Z moves as
// x' = (x / Z) v + (1 + x^2) w, y' = (y / Z) v + x y w (the rows of Chaumette & Hutchinson's L_x
// for v_z and w_y = -w), so with the desired points the law's Jacobian has rows
//   [x*/Z*, 1 + x*^2] and [y*/Z*, x* y*],
// and the law is u = -lambda (J^T J)^-1 J^T e. The three points below, (a, b, Z), (-a, b, Z),
// (0, c, Z), make J^T J diagonal: J^T J = diag(2 (a^2 + b^2) / Z^2 + c^2 / Z^2,
// 2 (1 + a^2)^2 + 2 a^2 b^2 + 1).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "episervo/common/config_error.h"
#include "episervo/control/ibvs_controller.h"
#include "episervo/vision/camera.h"

namespace control = episervo::control;

namespace {

// 1e-12: a 6x2 pseudo-inverse (SVD) of entries of order 1, against closed forms of a few products.
constexpr double kTol = 1e-12;
constexpr double a = 0.1, b = 0.1, c = -0.1, Z = 10.0;

std::vector<Eigen::Vector2d> desired() { return {{a, b}, {-a, b}, {0.0, c}}; }
std::vector<double> depths() { return {Z, Z, Z}; }

control::IbvsParams constantGain(double lambda) {
  control::IbvsParams p;
  p.lambda_0 = p.lambda_inf = lambda;  // vpAdaptiveGain with equal ends: the constant lambda
  p.lambda_slope = 0.0;
  p.min_points = 3;
  return p;
}

}  // namespace

TEST(IbvsLaw, PointsShiftedRightTurnTheCameraRight) {
  // Every current point delta = 0.01 right of its target: e = (delta, 0) per point.
  // J^T e = (a/Z d - a/Z d + 0, (1 + a^2) d + (1 + a^2) d + d) = (0, (2 (1 + a^2) + 1) d), so v = 0 and
  // w = -lambda (2 * 1.01 + 1) * 0.01 / (2 * 1.01^2 + 2 * 0.0001 + 1) = -lambda * 0.0302 / 3.0404.
  // Physics: turning right (w < 0, towards +x) moves the image points left, onto their targets.
  std::vector<Eigen::Vector2d> current = desired();
  for (auto& p : current) p.x() += 0.01;
  const episervo::robot::Twist u = control::ibvsLaw(current, desired(), depths(), constantGain(0.5));
  EXPECT_NEAR(u.v, 0.0, kTol);
  EXPECT_NEAR(u.w, -0.0049664517826601765, kTol);  // -0.5 * 0.0302 / 3.0404
}

TEST(IbvsLaw, TheAdaptiveGainIsTakenAtTheLargestInputOfTheUnitGainLaw) {
  // The same error; vpServo evaluates lambda at |u1|_inf, u1 = J^+ e = (0, 0.0302 / 3.0404):
  // lambda = (0.5 - 0.1) exp(-2 * 0.009932903565320353 / 0.4) + 0.1 = 0.48061943942042173,
  // w = -lambda * 0.009932903565320353.
  std::vector<Eigen::Vector2d> current = desired();
  for (auto& p : current) p.x() += 0.01;
  const double u1 = 0.0302 / 3.0404;
  const double lambda = 0.4 * std::exp(-2.0 * u1 / 0.4) + 0.1;
  const episervo::robot::Twist u = control::ibvsLaw(current, desired(), depths(), control::IbvsParams());
  EXPECT_NEAR(u.v, 0.0, kTol);
  EXPECT_NEAR(u.w, -lambda * u1, kTol);
}

TEST(IbvsLaw, ASmallerImageDrivesForward) {
  // The current image is the target's scaled by 1 + eps, eps = -0.1 (the scene looks smaller: the
  // camera is behind its goal): e = eps (x*, y*). J^T e = ((2 (a^2 + b^2) + c^2) eps / Z,
  // (1 + a^2) a eps + a b^2 eps - (1 + a^2) a eps - a b^2 eps + 0) = (0.05 eps / Z, 0), so w = 0 and
  // v = -lambda (0.05 eps / Z) / (0.05 / Z^2) = -lambda eps Z = -0.5 * -0.1 * 10 = 0.5 m/s.
  std::vector<Eigen::Vector2d> current = desired();
  for (auto& p : current) p *= 0.9;
  const episervo::robot::Twist u = control::ibvsLaw(current, desired(), depths(), constantGain(0.5));
  EXPECT_NEAR(u.v, 0.5, kTol);
  EXPECT_NEAR(u.w, 0.0, kTol);
}

TEST(IbvsLaw, RefusesTooFewOrMismatchedPoints) {
  const std::vector<Eigen::Vector2d> two = {{0.1, 0.1}, {-0.1, 0.1}};
  EXPECT_THROW(control::ibvsLaw(two, two, {Z, Z}, control::IbvsParams()), std::invalid_argument);
  EXPECT_THROW(control::ibvsLaw(desired(), desired(), {Z, Z}, control::IbvsParams()), std::invalid_argument);
}

TEST(IbvsController, ConvertsPixelsWithTheBelievedCameraAndHoldsWithoutFreshPoints) {
  // alpha = 500 px, principal point (320, 240): the pixel (u, v) is x = (u - 320) / 500.
  const control::IbvsCamera cam{500.0, 500.0, 320.0, 240.0};
  control::IbvsController ctl(constantGain(0.5), cam);
  episervo::vision::Correspondences pts;
  int id = 0;
  for (const Eigen::Vector2d& d : desired()) {
    pts.ids.push_back(id++);
    pts.target.emplace_back(320.0 + 500.0 * d.x(), 240.0 + 500.0 * d.y());
    pts.current.emplace_back(320.0 + 500.0 * (d.x() + 0.01), 240.0 + 500.0 * d.y());
    pts.is_outlier.push_back(0);
    pts.target_depths.push_back(Z);
  }
  control::EpipoleMeasurement m;
  m.points = &pts;
  m.points_valid = true;
  m.valid = false;  // a refused epipole estimate: IBVS does not need it
  ctl.initialize(m);
  const episervo::robot::Twist u = ctl.update(0.0, m);
  EXPECT_EQ(ctl.state().law, control::Law::Ibvs);
  EXPECT_NEAR(u.w, -0.0049664517826601765, 1e-9);  // the first test's value (pixels round-trip at 1e-13)
  EXPECT_EQ(ctl.pointsUsed(), 3);
  m.points_valid = false;  // a frozen image
  const episervo::robot::Twist held = ctl.update(0.01, m);
  EXPECT_EQ(ctl.state().law, control::Law::Hold);
  EXPECT_EQ(held.v, 0.0);
  EXPECT_EQ(held.w, 0.0);
  m.points_valid = true;
  pts.target_depths.assign(3, std::nan(""));  // no depth: not usable, fewer than min_points
  ctl.update(0.02, m);
  EXPECT_EQ(ctl.state().law, control::Law::Hold);
  ctl.stop();
  ctl.update(0.03, m);
  EXPECT_EQ(ctl.state().law, control::Law::Stop);
  control::IbvsController fresh(control::IbvsParams(), cam);
  EXPECT_THROW(fresh.initialize(m), std::invalid_argument);
}

TEST(IbvsParams, RefusesGainsOutOfRange) {
  control::IbvsParams p;
  p.lambda_inf = 0.0;
  EXPECT_THROW(p.validate(), episervo::ConfigError);
  p = control::IbvsParams();
  p.lambda_0 = 0.05;  // below lambda_inf
  EXPECT_THROW(p.validate(), episervo::ConfigError);
  p = control::IbvsParams();
  p.min_points = 2;
  EXPECT_THROW(p.validate(), episervo::ConfigError);
}
