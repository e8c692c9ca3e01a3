// Depth correction (step 2, issue #8): the third view's geometry (geometry/third_view.h), the
// three-view heading identity, the rate of e_i along (4), the law and the task's step selector.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <visp3/core/vpHomogeneousMatrix.h>

#include "episervo/control/depth_correction.h"
#include "episervo/control/epipolar_smc_task.h"
#include "episervo/geometry/epipoles.h"
#include "episervo/geometry/third_view.h"
#include "episervo/robot/unicycle.h"

namespace ctl = episervo::control;
namespace geo = episervo::geometry;

namespace {
constexpr double kAlpha = 600.0;
constexpr double kDeg = M_PI / 180.0;

// A pose behind the target, facing roughly towards it.
geo::Pose2 randomStart(std::mt19937& rng) {
  std::uniform_real_distribution<double> ux(-10.0, 10.0), uz(-25.0, -4.0), uphi(-40.0 * kDeg, 40.0 * kDeg);
  return {ux(rng), uz(rng), uphi(rng)};
}

// The point (x, 0, z) of the world in the camera at `pose`, through ViSP's frames.
vpColVector inCamera(const geo::Pose2& pose, double x, double z) {
  const vpHomogeneousMatrix cMw = geo::worldPoseInCamera(pose);
  vpColVector p(4);
  p[0] = x;
  p[1] = 0.0;
  p[2] = z;
  p[3] = 1.0;
  return cMw * p;
}

ctl::EpipoleMeasurement measure(const geo::Pose2& pose, const geo::Pose2& initial) {
  ctl::EpipoleMeasurement m;
  m.e = geo::analyticEpipoles(pose, kAlpha);
  m.branch = geo::analyticBranch(pose);
  m.initial.e = geo::thirdViewEpipoles(pose, initial, kAlpha);
  m.initial.valid = true;
  return m;
}
}  // namespace

// e_i and e'_i are each camera's centre seen by the other (ViSP's frames), and at the goal they
// are the initial pair's epipoles e_cx(0), e_tx(0).
TEST(ThirdView, EpipolesAreTheOtherCentresAndEqualTheInitialPairAtTheGoal) {
  std::mt19937 rng(8);
  for (int i = 0; i < 200; ++i) {
    const geo::Pose2 c0 = randomStart(rng), c = randomStart(rng);
    const geo::ThirdViewEpipoles e = geo::thirdViewEpipoles(c, c0, kAlpha);
    const vpColVector in0 = inCamera(c0, c.x, c.z), in_c = inCamera(c, c0.x, c0.z);
    EXPECT_NEAR(e.ei, kAlpha * in0[0] / in0[2], 1e-9 * (1.0 + std::fabs(e.ei)));
    EXPECT_NEAR(e.eip, kAlpha * in_c[0] / in_c[2], 1e-9 * (1.0 + std::fabs(e.eip)));
    const geo::ThirdViewEpipoles goal = geo::thirdViewEpipoles(geo::Pose2{}, c0, kAlpha);
    const geo::Epipoles e0 = geo::analyticEpipoles(c0, kAlpha);
    EXPECT_NEAR(goal.ei, e0.ecx, 1e-9 * (1.0 + std::fabs(e0.ecx)));
    EXPECT_NEAR(goal.eip, e0.etx, 1e-9 * (1.0 + std::fabs(e0.etx)));
  }
}

// The identity phi = [atan(e_cx(0)/a) - atan(e_i/a)] + [atan(e'_i/a) - atan(e_tx(0)/a)] (mod pi),
// at random pairs of poses (not only near the goal).
TEST(ThirdView, HeadingIdentityHoldsModuloPiAtRandomPoses) {
  std::mt19937 rng(88);
  std::uniform_real_distribution<double> uphi(-80.0 * kDeg, 80.0 * kDeg);
  int checked = 0;
  for (int i = 0; i < 1000; ++i) {
    const geo::Pose2 c0 = randomStart(rng);
    geo::Pose2 c = randomStart(rng);
    c.phi = uphi(rng);
    const geo::ThirdViewEpipoles e = geo::thirdViewEpipoles(c, c0, kAlpha);
    const geo::Epipoles e0 = geo::analyticEpipoles(c0, kAlpha);
    if (!std::isfinite(e.ei) || !std::isfinite(e.eip)) continue;
    const double phi_hat = geo::headingFromThreeViews(e, e0.ecx, e0.etx, kAlpha);
    EXPECT_NEAR(std::remainder(phi_hat - c.phi, M_PI), 0.0, 1e-9) << i;
    ++checked;
  }
  EXPECT_GT(checked, 990);
  // Near the goal (|phi| < pi/2) it is phi itself, not phi + pi.
  const geo::Pose2 c0{-7.0, -20.0, -12.0 * kDeg};
  const geo::Epipoles e0 = geo::analyticEpipoles(c0, kAlpha);
  for (double phi : {-0.4, -0.01, 0.0, 0.02, 0.3}) {
    const geo::Pose2 c{0.01, -0.3, phi};
    EXPECT_NEAR(geo::headingFromThreeViews(geo::thirdViewEpipoles(c, c0, kAlpha), e0.ecx, e0.etx, kAlpha), phi, 1e-12);
  }
}

// de_i/dt = b_z v along (4) with b_z = alpha [Z sin(phi0 - phi) - X cos(phi0 - phi)] / Z^2
// (central differences), and on the target's axis (x = 0, phi = 0) the bracket is exactly x0.
TEST(ThirdView, RateOfEiAlongTheUnicycleIsBzTimesV) {
  std::mt19937 rng(888);
  for (int i = 0; i < 200; ++i) {
    const geo::Pose2 c0 = randomStart(rng);
    const geo::Pose2 c{0.3 * c0.x, 0.3 * c0.z, 0.5 * c0.phi};
    const geo::Pose2 rel = geo::relativePose(c0, c);
    const double h = 1e-5, v = 0.7;
    const geo::Pose2 ahead = episervo::robot::integrate(c, {v, 0.0}, h);
    const geo::Pose2 behind = episervo::robot::integrate(c, {v, 0.0}, -h);
    const double rate = (geo::thirdViewEpipoles(ahead, c0, kAlpha).ei - geo::thirdViewEpipoles(behind, c0, kAlpha).ei) /
                        (2.0 * h);
    const double bz = kAlpha * (rel.z * std::sin(c0.phi - c.phi) - rel.x * std::cos(c0.phi - c.phi)) / (rel.z * rel.z);
    EXPECT_NEAR(rate, bz * v, 1e-5 * (1.0 + std::fabs(bz))) << i;
    // On the axis.
    const geo::Pose2 on_axis{0.0, 0.4 * c0.z, 0.0};
    const geo::Pose2 r = geo::relativePose(c0, on_axis);
    EXPECT_NEAR(r.z * std::sin(c0.phi) - r.x * std::cos(c0.phi), c0.x, 1e-12);
  }
}

// |b_z| at the goal from the images and d: alpha |sin(atan(e_tx(0)/a))| / (d cos^2(atan(e_cx(0)/a)))
// equals alpha |x0| / Z^2 with Z the target's depth in the initial camera.
TEST(DepthLaw, GainAtTheGoalFromTheImagesEqualsTheGeometry) {
  for (const geo::Pose2& c0 : {geo::Pose2{-3, -8, -30 * kDeg}, geo::Pose2{7, -18, 9 * kDeg}, geo::Pose2{-2, -25, 0.1}}) {
    const geo::Epipoles e0 = geo::analyticEpipoles(c0, kAlpha);
    const double d0 = std::hypot(c0.x, c0.z);
    const double Z = geo::relativePose(c0, geo::Pose2{}).z;
    EXPECT_NEAR(ctl::depthGainAtGoal(e0.ecx, e0.etx, kAlpha, d0), kAlpha * std::fabs(c0.x) / (Z * Z), 1e-9);
  }
}

// The law drives s_z to zero: sign(ds_z/dt) = sign(b_z v) = -sign(s_z); bounded by M_z and N.
TEST(DepthLaw, SignsAndBounds) {
  for (double sign_bz : {-1.0, 1.0})
    for (double sz : {-50.0, -0.3, 0.0, 0.3, 50.0}) {
      ctl::DepthLawInputs in{sz, sign_bz, 0.0};
      const episervo::robot::Twist u = ctl::depthLaw(in, 0.5, 1.0, 0.4, 2.0);
      EXPECT_LE(sign_bz * u.v * sz, 0.0);
      EXPECT_LE(std::fabs(u.v), 0.5);
      if (std::fabs(sz) < 1.0) {
        EXPECT_NEAR(u.v, -0.5 * sz * sign_bz, 1e-15);
      }
    }
  const episervo::robot::Twist w = ctl::depthLaw({0.0, 1.0, 100.0}, 0.5, 1.0, 0.4, 2.0);
  EXPECT_EQ(w.w, -0.4);
  EXPECT_EQ(ctl::depthLaw({0.0, 1.0, -1.0}, 0.5, 1.0, 0.4, 2.0).w, 0.2);
}

TEST(DepthLaw, ObservabilityThreshold) {
  EXPECT_FALSE(ctl::depthObservable(0.0, kAlpha, 0.05));
  EXPECT_FALSE(ctl::depthObservable(kAlpha * std::tan(0.049), kAlpha, 0.05));
  EXPECT_TRUE(ctl::depthObservable(-kAlpha * std::tan(0.051), kAlpha, 0.05));
}

// The step selector: off by default; with depth_correction, step 2 starts only in the terminal
// phase (t > T) once |phi_hat| <= T_h, then stays (latched); an unobservable start never switches.
TEST(DepthStep, SwitchingConditionAndLatch) {
  const geo::Pose2 c0{-7.0, -20.0, -12.0 * kDeg};
  ctl::EpipolarSmcParams p;
  {
    ctl::EpipolarSmcTask off(p);
    off.initialize(measure(c0, c0));
    off.computeControlLaw(110.0, measure({0.0, -1.0, 0.0}, c0));
    EXPECT_EQ(off.getStep(), ctl::Step::Epipoles);
    EXPECT_EQ(off.getLaw(), ctl::Law::Terminal);
    EXPECT_EQ(off.getParameters().depth_correction, false);
  }
  p.depth_correction = true;
  ctl::EpipolarSmcTask task(p);
  task.initialize(measure(c0, c0));
  EXPECT_EQ(task.getStep(), ctl::Step::Epipoles);
  // Before T, aligned: still step 1.
  task.computeControlLaw(50.0, measure({0.0, -1.0, 0.0}, c0));
  EXPECT_EQ(task.getStep(), ctl::Step::Epipoles);
  // After T but misaligned (2 T_h): terminal rotation, step 1.
  task.computeControlLaw(101.0, measure({0.0, -1.0, 2.0 * p.Th}, c0));
  EXPECT_EQ(task.getStep(), ctl::Step::Epipoles);
  EXPECT_EQ(task.getLaw(), ctl::Law::Terminal);
  EXPECT_EQ(task.getCommand()[0], 0.0);
  // Aligned within T_h: step 2, moving forward (the robot is 1 m short of the target).
  const vpColVector& u = task.computeControlLaw(102.0, measure({0.0, -1.0, 0.5 * p.Th}, c0));
  EXPECT_EQ(task.getStep(), ctl::Step::Depth);
  EXPECT_EQ(task.getLaw(), ctl::Law::Depth);
  EXPECT_DOUBLE_EQ(task.depthStepStartTime(), 102.0);
  EXPECT_DOUBLE_EQ(u[0], p.Mz);
  EXPECT_LT(u[1], 0.0);  // turns back towards phi = 0
  EXPECT_NEAR(task.getThirdViewHeading(), 0.5 * p.Th, 1e-12);
  // Past the target: backward. Latched even when misaligned again.
  task.computeControlLaw(103.0, measure({0.0, 0.5, 3.0 * p.Th}, c0));
  EXPECT_EQ(task.getStep(), ctl::Step::Depth);
  EXPECT_DOUBLE_EQ(task.getCommand()[0], -p.Mz);
  // A refused third view: hold.
  ctl::EpipoleMeasurement refused = measure({0.0, -1.0, 0.0}, c0);
  refused.initial.valid = false;
  const vpColVector& h = task.computeControlLaw(104.0, refused);
  EXPECT_EQ(task.getLaw(), ctl::Law::Hold);
  EXPECT_EQ(h[0], 0.0);
  EXPECT_EQ(h[1], 0.0);
  // initialize() resets the step.
  task.initialize(measure(c0, c0));
  EXPECT_EQ(task.getStep(), ctl::Step::Epipoles);
  EXPECT_LT(task.depthStepStartTime(), 0.0);
}

TEST(DepthStep, ArrivalLatchAlsoOpensStepTwoBeforeT) {
  const geo::Pose2 c0{5.0, -10.0, 20.0 * kDeg};
  ctl::EpipolarSmcParams p;
  p.depth_correction = true;
  ctl::EpipolarSmcTask task(p);
  task.initialize(measure(c0, c0));
  task.computeControlLaw(80.0, measure({0.0, 0.02, 0.0}, c0));  // z > 0: the branch says "arrived"
  EXPECT_TRUE(task.hasArrived());
  EXPECT_EQ(task.getLaw(), ctl::Law::Terminal);
  task.computeControlLaw(80.01, measure({0.0, 0.02, 0.0}, c0));
  EXPECT_EQ(task.getStep(), ctl::Step::Depth);
  EXPECT_LT(task.getCommand()[0], 0.0);  // 2 cm past: back
}

// Initial pose on the target's axis: e_i carries no depth information (b_z = alpha x0 / Z^2 = 0).
TEST(DepthStep, UnobservableStartKeepsStepOne) {
  ctl::EpipolarSmcParams p;
  p.depth_correction = true;
  for (const geo::Pose2& c0 : {geo::Pose2{0.0, -15.0, 10.0 * kDeg}, geo::Pose2{0.5, -15.0, 0.0}}) {
    ctl::EpipolarSmcTask task(p);
    task.initialize(measure(c0, c0));
    EXPECT_EQ(task.getStep(), ctl::Step::DepthUnobservable);
    task.computeControlLaw(110.0, measure({0.0, -3.0, 0.0}, c0));
    EXPECT_EQ(task.getStep(), ctl::Step::DepthUnobservable);
    EXPECT_EQ(task.getLaw(), ctl::Law::Terminal);
    EXPECT_EQ(task.getCommand()[0], 0.0);
    EXPECT_LT(task.depthStepStartTime(), 0.0);
  }
}

// The boundary layer keeps the discrete gain |b_z| M_z dt / Phi_z at most 1/2 with the believed d.
TEST(DepthStep, BoundaryLayerBoundsTheDiscreteGain) {
  const geo::Pose2 c0{-7.0, -20.0, -12.0 * kDeg};
  const geo::Epipoles e0 = geo::analyticEpipoles(c0, kAlpha);
  for (double dt : {0.001, 0.01, 0.1, 1.0}) {
    ctl::EpipolarSmcParams p;
    p.depth_correction = true;
    p.control_period = dt;
    ctl::EpipolarSmcTask task(p);
    task.initialize(measure(c0, c0));
    const double bz = ctl::depthGainAtGoal(e0.ecx, e0.etx, kAlpha, p.d);
    EXPECT_LE(bz * p.Mz * dt / task.depthBoundaryLayer(), 0.5 + 1e-12) << dt;
    EXPECT_GE(task.depthBoundaryLayer(), bz * p.depth_boundary_layer * (1.0 - 1e-12));
  }
}

TEST(DepthStep, ParametersAreValidated) {
  ctl::EpipolarSmcParams p;
  p.Mz = 0.0;
  EXPECT_THROW(p.validate(), std::invalid_argument);
  p = ctl::EpipolarSmcParams();
  p.depth_boundary_layer = -1.0;
  EXPECT_THROW(p.validate(), std::invalid_argument);
  p = ctl::EpipolarSmcParams();
  p.depth_min_bearing = 0.0;
  EXPECT_THROW(p.validate(), std::invalid_argument);
  EXPECT_STREQ(ctl::toString(ctl::Step::DepthUnobservable), "depth_unobservable");
  EXPECT_STREQ(ctl::toString(ctl::Law::Depth), "depth");
}

namespace {
// The measurement of a source that also gives the scaled pose (the resected camera, in units of d0).
ctl::EpipoleMeasurement measureWithPose(const geo::Pose2& pose, const geo::Pose2& initial, double d0) {
  ctl::EpipoleMeasurement m = measure(pose, initial);
  m.position.x = pose.x / d0;
  m.position.z = pose.z / d0;
  m.position.phi = pose.phi;
  m.position.valid = true;
  return m;
}
}  // namespace

// Step 2 on a scaled pose (the hand-over's resected camera): the depth is measured, so a start on the target's axis
// (where e_i carries no depth, b_z = 0) is observable; v = -M_z sat(d_e z / Phi_p); a frame without a pose holds.
TEST(DepthStep, OnAScaledPoseTheDepthIsObservableOnTheAxis) {
  ctl::EpipolarSmcParams p;
  p.depth_correction = true;
  const double d0 = 15.0;
  const geo::Pose2 c0{0.5, -15.0, 0.0};  // unobservable from the third view (UnobservableStartKeepsStepOne)
  ctl::EpipolarSmcTask task(p);
  task.initialize(measureWithPose(c0, c0, d0));
  EXPECT_TRUE(task.depthFromPosition());
  EXPECT_EQ(task.getStep(), ctl::Step::Epipoles);
  task.computeControlLaw(110.0, measureWithPose({0.0, -3.0, 0.0}, c0, d0));
  EXPECT_EQ(task.getStep(), ctl::Step::Depth);
  EXPECT_DOUBLE_EQ(task.getCommand()[0], p.Mz);  // 3 m short (2.4 m at the believed d = 12 m): saturated, forward
  EXPECT_DOUBLE_EQ(task.getMeasuredDepth(), p.d * (-3.0 / d0));
  // Inside the layer the command is proportional: 5 cm short at d0 = d_e.
  task.computeControlLaw(111.0, measureWithPose({0.0, -0.05 * d0 / p.d, 0.0}, c0, d0));
  EXPECT_NEAR(task.getCommand()[0], p.Mz * 0.05 / task.depthPositionLayer(), 1e-12);
  task.computeControlLaw(112.0, measureWithPose({0.0, 1.0, 0.0}, c0, d0));
  EXPECT_DOUBLE_EQ(task.getCommand()[0], -p.Mz);  // past the target: backward
  ctl::EpipoleMeasurement none = measureWithPose({0.0, -1.0, 0.0}, c0, d0);
  none.position.valid = false;
  const vpColVector& h = task.computeControlLaw(113.0, none);
  EXPECT_EQ(task.getLaw(), ctl::Law::Hold);
  EXPECT_EQ(h[0], 0.0);
  EXPECT_EQ(h[1], 0.0);
  // Without a pose at t = 0 the third view decides, as before.
  ctl::EpipolarSmcTask third(p);
  third.initialize(measure(c0, c0));
  EXPECT_FALSE(third.depthFromPosition());
  EXPECT_EQ(third.getStep(), ctl::Step::DepthUnobservable);
}

// The lateral steering of step 2 on a scaled pose, in closed loop on the unicycle (4) with the true pose measured
// (d0 = d_e): from 4 cm off the axis at 10 m, heading 0. Without steering (L = 0) x is kept (x' = -v sin(phi) = 0);
// with L = 2 m the robot heads for the point L beyond the target, x ~ (|z| + L) until the ramp: at most
// 4 cm (0.5 + 2) / (10 + 2) = 0.83 cm is left, and the ramp brings phi back to 0 at the target.
TEST(DepthStep, OnAScaledPoseTheLateralErrorShrinksWithTheDepth) {
  for (double L : {0.0, 2.0}) {
    ctl::EpipolarSmcParams p;
    p.depth_correction = true;
    p.depth_lateral_distance = L;
    const double d0 = p.d;
    const geo::Pose2 c0{-3.0, -20.0, -12.0 * kDeg};
    ctl::EpipolarSmcTask task(p);
    task.initialize(measureWithPose(c0, c0, d0));
    geo::Pose2 pose{0.04, -10.0, 0.0};
    double max_phi = 0.0;
    for (int k = 0; k < 6000; ++k) {  // 60 s from t = T: 10 m at M_z = 0.5 m/s takes 20 s, then the layer
      const vpColVector& u = task.computeControlLaw(p.T + 1.0 + k * p.control_period, measureWithPose(pose, c0, d0));
      ASSERT_EQ(task.getStep(), ctl::Step::Depth);
      pose = episervo::robot::integrate(pose, {u[0], u[1]}, p.control_period);
      max_phi = std::max(max_phi, std::fabs(pose.phi));
    }
    EXPECT_LT(std::fabs(pose.z), 1e-3) << L;  // the layer's time constant Phi_p / M_z = 0.4 s, 40 s of it
    EXPECT_LT(std::fabs(pose.phi), 0.05 * kDeg) << L;
    if (L == 0.0) {
      EXPECT_NEAR(pose.x, 0.04, 1e-9);
      EXPECT_EQ(max_phi, 0.0);
    } else {
      EXPECT_LT(std::fabs(pose.x), 0.04 * (0.25 * L + L) / (10.0 + L)) << L;
      EXPECT_GT(pose.x, -1e-3);                 // no overshoot across the axis
      EXPECT_LT(max_phi, std::atan(0.04 / L));  // the aim's angle, at most x / L
    }
  }
}
