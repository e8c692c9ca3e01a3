// EpipoleEstimator: accuracy against eq. (5), the branch, degeneracy and refusal flags.
//
// Scenes: a general non-planar random scene (landmarks in x in [-5, 5], y in [-2, 0.5],
// z in [2, 14] m, target frame), robot poses behind the target (z in [-20, -6] m) looking
// roughly at it, the paper's camera (alpha = 600 px, 640x480). Fixed seeds everywhere.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <stdexcept>
#include <vector>

#include "episervo/geometry/epipoles.h"
#include "episervo/vision/epipole_estimator.h"
#include "vision_fixtures.h"

namespace ev = episervo::vision;
namespace eg = episervo::geometry;
using episervo::common::Random;
using namespace episervo::vision::testing;

namespace {

const std::string kAllMethods[] = {"fm_8point", "fm_ransac", "usac_magsac", "usac_accurate",
                                   "essential", "planar",    "planar_ransac"};

/// Direction error [deg] of the current epipole, atan(ecx / alpha), modulo pi (the epipole
/// is a projective point: +-infinity are the same direction).
double ecxAngleErrorDeg(double ecx, double ecx_true) {
  const double d = std::atan(ecx / kAlpha) - std::atan(ecx_true / kAlpha);
  return std::fabs(eg::wrapAngle(2.0 * d) / 2.0) / kDeg;
}

/// For RecordProperty: the measured figures land in the XML report (--gtest_output=xml).
std::string fmt(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3g", v);
  return buffer;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? NAN : v[v.size() / 2];
}

/// The degeneracy ratio of the estimator tested alone: the degenerate configurations of (e)
/// reach ratios up to 4.1 at sigma = 0.5 and 1 px, so these tests refuse below 5 (the closed
/// loop's default, EstimatorOptions{}, is 2.5: see EstimatorOptions::min_parallax_ratio).
constexpr double kStandaloneParallaxRatio = 5.0;

ev::EstimatorOptions optionsFor(const std::string& method, double threshold_px = 1.0) {
  ev::EstimatorOptions o;
  o.method = method;
  o.ransac_threshold_px = threshold_px;
  o.min_parallax_ratio = kStandaloneParallaxRatio;
  return o;
}

}  // namespace

TEST(EstimatorOptions, ValidateRejectsBadValues) {
  EXPECT_NO_THROW(ev::EstimatorOptions{}.validate());
  auto bad = [](auto mutate) {
    ev::EstimatorOptions o;
    mutate(o);
    return o;
  };
  EXPECT_THROW(ev::EpipoleEstimator(bad([](auto& o) { o.ransac_threshold_px = 0.0; })), std::invalid_argument);
  EXPECT_THROW(ev::EpipoleEstimator(bad([](auto& o) { o.confidence = 1.0; })), std::invalid_argument);
  EXPECT_THROW(ev::EpipoleEstimator(bad([](auto& o) { o.max_iterations = 0; })), std::invalid_argument);
  EXPECT_THROW(ev::EpipoleEstimator(bad([](auto& o) { o.min_parallax_ratio = 0.5; })), std::invalid_argument);
  EXPECT_THROW(ev::EpipoleEstimator(bad([](auto& o) { o.min_parallax_px = -1.0; })), std::invalid_argument);
  EXPECT_THROW(ev::EpipoleEstimator(bad([](auto& o) { o.infinity_angle_rad = 2.0; })), std::invalid_argument);
  EXPECT_THROW(ev::EpipoleEstimator(bad([](auto& o) { o.max_sampson_rms_px = 0.0; })), std::invalid_argument);
  EXPECT_THROW(ev::EpipoleEstimator(bad([](auto& o) { o.min_cheirality_fraction = 1.5; })),
               std::invalid_argument);
  EXPECT_THROW(ev::EpipoleEstimator(bad([](auto& o) { o.method = "fm_9point"; })), std::invalid_argument);
  EXPECT_EQ(ev::estimatorNames(),
            (std::vector<std::string>{"fm_8point", "fm_ransac", "usac_magsac", "usac_accurate", "essential", "planar",
                                      "planar_ransac"}));
  EXPECT_STREQ(ev::toString(ev::Decisions::Fast), "fast");
  EXPECT_STREQ(ev::toString(ev::Decisions::OpenCv), "opencv");
}

// Conventions on one exact configuration: F's null vectors are the projections of the
// other camera's centre, x_t^T F x_c = 0 holds, ecx/etx equal eq. (5) in sign and value.
TEST(EpipoleEstimator, ConventionsOnExactData) {
  const ev::CameraModel camera = paperCamera();
  Random rng(1, 0);
  const ev::Scene scene = randomScene(60, rng);
  const eg::Pose2 pose{-3.0, -8.0, -30.0 * kDeg};  // the paper's first initial pose
  ev::Correspondences m;
  makeCorrespondences(scene, pose, camera, m);
  ev::EpipoleEstimate e;
  const ev::EstimatorStats s = ev::estimateEpipoles(m, camera, optionsFor("fm_8point"), e);
  ASSERT_TRUE(s.accepted()) << s.refusalReason();
  EXPECT_EQ(s.points_given, m.size());
  EXPECT_EQ(s.points_used, m.size());
  EXPECT_EQ(s.inliers, m.size());
  EXPECT_LT(s.sampson_rms_px, 1e-6);
  EXPECT_NEAR(e.F.norm(), 1.0, 1e-12);
  for (std::size_t i = 0; i < m.size(); ++i) {
    const Eigen::Vector3d xc(m.current[i].x(), m.current[i].y(), 1.0), xt(m.target[i].x(), m.target[i].y(), 1.0);
    // |x_t^T F x_c| relative to |F x_c| |x_t|: the distance of x_t to its epipolar line, in px.
    const Eigen::Vector3d l = e.F * xc;
    EXPECT_LT(std::fabs(xt.dot(l)) / l.head<2>().norm(), 1e-6);
  }
  EXPECT_LT((e.F * e.epipole_current).norm(), 1e-12);
  EXPECT_LT((e.F.transpose() * e.epipole_target).norm(), 1e-12);
  EXPECT_NEAR(e.epipole_current.norm(), 1.0, 1e-12);
  EXPECT_GE(e.epipole_current.z(), 0.0);

  // The current epipole is the projection of the target centre, the target epipole that of the current centre.
  Eigen::Vector2d pc, pt;
  double depth = 0.0;
  ASSERT_TRUE(ev::projectPoint(Eigen::Vector3d::Zero(), eg::worldPoseInCamera(pose), camera, pc, depth));
  ASSERT_TRUE(ev::projectPoint({pose.x, 0.0, pose.z}, vpHomogeneousMatrix(), camera, pt, depth));
  EXPECT_NEAR(e.epipole_current.x() / e.epipole_current.z(), pc.x(), 1e-6);
  EXPECT_NEAR(e.epipole_current.y() / e.epipole_current.z(), pc.y(), 1e-6);
  EXPECT_NEAR(e.epipole_target.x() / e.epipole_target.z(), pt.x(), 1e-6);
  const eg::Epipoles a = eg::analyticEpipoles(pose, kAlpha);
  EXPECT_NEAR(e.epipoles.ecx, a.ecx, 1e-6);
  EXPECT_NEAR(e.epipoles.etx, a.etx, 1e-6);
  // The relative pose: t is the direction of the current centre in the target frame.
  EXPECT_NEAR(e.t.norm(), 1.0, 1e-9);
  EXPECT_NEAR(e.t.dot(Eigen::Vector3d(pose.x, 0.0, pose.z).normalized()), 1.0, 1e-9);
  EXPECT_EQ(e.inliers.size(), m.size());
}

// (b) Noise-free, far poses (z in [-20, -8] m): every method, with the default double-precision
// re-fit, recovers eq. (5) to far better than 0.05 px (measured worst: ~4e-9 px). The same with
// refit_threshold_px = 3 (robust F methods): every exact point is within any threshold of the
// true F and in front of both cameras, so all are kept.
TEST(EpipoleEstimator, NoiseFreeFarPosesMatchAnalyticEpipoles) {
  const ev::CameraModel camera = paperCamera();
  for (double refit_px : {0.0, 3.0}) {
  for (const std::string& method : kAllMethods) {
    ev::EstimatorOptions options = optionsFor(method);
    options.refit_threshold_px = refit_px;
    ev::EpipoleEstimator estimator(options);
    Random rng(5, 1);
    double worst = 0.0;
    for (int trial = 0; trial < 30; ++trial) {
      const ev::Scene scene = randomScene(60, rng);
      const eg::Pose2 pose = randomPoseBehind(rng, -20.0, -8.0);
      ev::Correspondences m;
      makeCorrespondences(scene, pose, camera, m);
      ev::EpipoleEstimate e;
      const ev::EstimatorStats s = estimator.estimate(m, camera, e);
      ASSERT_TRUE(s.accepted()) << method << " trial " << trial << ": " << s.refusalReason();
      if (refit_px > 0.0) {
        EXPECT_EQ(s.inliers, m.size()) << method << " with refit";
      }
      const eg::Epipoles a = eg::analyticEpipoles(pose, kAlpha);
      worst = std::max({worst, std::fabs(e.epipoles.ecx - a.ecx), std::fabs(e.epipoles.etx - a.etx)});
    }
    EXPECT_LT(worst, 0.05) << method << " refit " << refit_px;
    RecordProperty(std::string("worst_px_") + method + (refit_px > 0.0 ? "_refit" : ""), fmt(worst));
  }
  }
}

// (b') OpenCV alone (refine = false) works on float points: FM_8POINT and the USAC methods
// still meet 0.05 px (measured ~1e-4 and ~1e-3 px), FM_RANSAC (a 7-point minimal solution,
// ~0.25 px) and findEssentialMat (a 5-point minimal solution, ~2 px) do not: that is why
// `refine` defaults to true. Only the ones that meet it are asserted.
TEST(EpipoleEstimator, NoiseFreeWithoutRefinementForMethodsThatCan) {
  const ev::CameraModel camera = paperCamera();
  for (const std::string method : {"fm_8point", "usac_magsac", "usac_accurate"}) {
    ev::EstimatorOptions o = optionsFor(method);
    o.refine = false;
    ev::EpipoleEstimator estimator(o);
    Random rng(5, 1);
    double worst = 0.0;
    for (int trial = 0; trial < 30; ++trial) {
      const ev::Scene scene = randomScene(60, rng);
      const eg::Pose2 pose = randomPoseBehind(rng, -20.0, -8.0);
      ev::Correspondences m;
      makeCorrespondences(scene, pose, camera, m);
      ev::EpipoleEstimate e;
      ASSERT_TRUE(estimator.estimate(m, camera, e).accepted());
      const eg::Epipoles a = eg::analyticEpipoles(pose, kAlpha);
      worst = std::max({worst, std::fabs(e.epipoles.ecx - a.ecx), std::fabs(e.epipoles.etx - a.etx)});
    }
    EXPECT_LT(worst, 0.05) << method;
  }
}

// (c) sigma = 1 px on the current points, >= 40 correspondences, poses 8 m or more away:
// the median direction error of the current epipole over 100 trials is <= 0.5 deg with
// FM_8POINT (measured: ~0.2 deg). The error of atan(ecx/alpha) is what the law sees.
TEST(EpipoleEstimator, NoisyEightPointMedianDirectionError) {
  const ev::CameraModel camera = paperCamera();
  ev::EpipoleEstimator estimator(optionsFor("fm_8point"));
  Random rng(31, 0);
  std::vector<double> errors_c, errors_t;
  int refused = 0;
  for (int trial = 0; trial < 100; ++trial) {
    const ev::Scene scene = randomScene(150, rng);
    const eg::Pose2 pose = randomPoseBehind(rng, -20.0, -8.0);
    ev::Correspondences m;
    makeCorrespondences(scene, pose, camera, m);
    ASSERT_GE(m.size(), 40u);
    ev::corruptCurrentPoints(m, {1.0, 0.0}, camera, rng);
    ev::EpipoleEstimate e;
    const ev::EstimatorStats s = estimator.estimate(m, camera, e);
    if (!s.accepted()) {
      ++refused;
      continue;
    }
    const eg::Epipoles a = eg::analyticEpipoles(pose, kAlpha);
    errors_c.push_back(ecxAngleErrorDeg(e.epipoles.ecx, a.ecx));
    errors_t.push_back(ecxAngleErrorDeg(e.epipoles.etx, a.etx));
  }
  // Far poses have plenty of parallax (ratio >= 9 in our sampling): nothing should be refused.
  EXPECT_LE(refused, 2);
  EXPECT_LE(median(errors_c), 0.5);
  EXPECT_LE(median(errors_t), 0.5);
  RecordProperty("median_ecx_deg", fmt(median(errors_c)));
  RecordProperty("median_etx_deg", fmt(median(errors_t)));
}

// (d) Planar motion: both epipoles lie on the horizon line v = v0. Noise-free exactly; with
// sigma = 1 px the vertical offset is of the same order as the horizontal error (the noise
// is isotropic and nothing in the estimator knows the motion is planar): its median stays
// below 3 px at 8-20 m (measured ~1 px), i.e. well under a degree of elevation.
TEST(EpipoleEstimator, PlanarMotionEpipolesOnTheHorizon) {
  const ev::CameraModel camera = paperCamera();
  for (double sigma : {0.0, 1.0}) {
    ev::EpipoleEstimator estimator(optionsFor("fm_8point"));
    Random rng(77, 0);
    std::vector<double> dy;
    for (int trial = 0; trial < 50; ++trial) {
      const ev::Scene scene = randomScene(80, rng);
      const eg::Pose2 pose = randomPoseBehind(rng, -20.0, -8.0);
      ev::Correspondences m;
      makeCorrespondences(scene, pose, camera, m);
      ev::corruptCurrentPoints(m, {sigma, 0.0}, camera, rng);
      ev::EpipoleEstimate e;
      if (!estimator.estimate(m, camera, e).accepted()) continue;
      dy.push_back(std::fabs(e.epipole_current.y() / e.epipole_current.z() - camera.v0()));
      dy.push_back(std::fabs(e.epipole_target.y() / e.epipole_target.z() - camera.v0()));
    }
    ASSERT_GE(dy.size(), 96u);
    if (sigma == 0.0) {
      EXPECT_LT(*std::max_element(dy.begin(), dy.end()), 1e-6);
    } else {
      EXPECT_LT(median(dy), 3.0);
      RecordProperty("median_abs_ey_px_sigma1", fmt(median(dy)));
    }
  }
}

// (e) The branch comes from the images. Behind the target looking at it: both flags true;
// in front of the target (z > 0) it is reported as such. Noise of 1 px does not change it.
TEST(EpipoleEstimator, BranchFromCheirality) {
  const ev::CameraModel camera = paperCamera();
  Random rng(8, 0);
  const ev::Scene scene = randomScene(80, rng);
  const std::vector<eg::Pose2> poses = {
      {-3.0, -8.0, -30.0 * kDeg}, {-4.0, -14.0, 0.0}, {7.0, -18.0, 9.0 * kDeg}, {-7.0, -20.0, -12.0 * kDeg},
      {3.0, -8.0, 30.0 * kDeg},   {0.5, -4.0, 5.0 * kDeg},                                    // behind
      {0.0, 1.0, 0.0},            {0.5, 1.5, 10.0 * kDeg},                                    // between target and scene
      {0.0, 17.0, M_PI},          {2.0, 18.0, M_PI - 10.0 * kDeg},                            // beyond the scene, facing back
  };
  for (const std::string& method : kAllMethods) {
    for (double sigma : {0.0, 1.0}) {
      ev::EpipoleEstimator estimator(optionsFor(method, 2.5));
      Random noise(3, 0);
      for (const eg::Pose2& pose : poses) {
        ev::Correspondences m;
        makeCorrespondences(scene, pose, camera, m);
        ev::corruptCurrentPoints(m, {sigma, 0.0}, camera, noise);
        ev::EpipoleEstimate e;
        const ev::EstimatorStats s = estimator.estimate(m, camera, e);
        const eg::Branch truth = eg::analyticBranch(pose);
        ASSERT_TRUE(s.accepted()) << method << " sigma " << sigma << " pose (" << pose.x << ", "
                                  << pose.z << "): " << s.refusalReason() << " ratio " << s.parallax_ratio;
        EXPECT_EQ(e.branch.target_in_front, truth.target_in_front)
            << method << " pose (" << pose.x << ", " << pose.z << ")";
        EXPECT_EQ(e.branch.current_behind_target, truth.current_behind_target)
            << method << " pose (" << pose.x << ", " << pose.z << ")";
        // The law's angles agree with the true ones (modulo the epipole error).
        const eg::EpipolarAngles got = eg::anglesFromEpipoles(e.epipoles, e.branch, kAlpha);
        const eg::Polar polar = eg::polarFromPose(pose);
        EXPECT_LT(std::fabs(eg::wrapAngle(got.psi - polar.psi)), sigma == 0.0 ? 1e-6 : 5.0 * kDeg);
        EXPECT_LT(std::fabs(eg::wrapAngle(got.phi_minus_psi - (pose.phi - polar.psi))),
                  sigma == 0.0 ? 1e-6 : 5.0 * kDeg);
      }
    }
  }
  // Sanity of the pose list: it covers the three cheirality cases.
  EXPECT_TRUE(eg::analyticBranch(poses[0]).current_behind_target);
  EXPECT_FALSE(eg::analyticBranch(poses[6]).target_in_front);
  EXPECT_FALSE(eg::analyticBranch(poses[6]).current_behind_target);
  EXPECT_TRUE(eg::analyticBranch(poses[8]).target_in_front);
  EXPECT_FALSE(eg::analyticBranch(poses[8]).current_behind_target);
}

// (f) Degenerate configurations are refused, with and without noise, by every method:
// pure rotation (non-planar and planar scene), a 1 cm baseline with the scene 2-14 m away,
// and a planar scene seen from far poses.
TEST(EpipoleEstimator, DegenerateConfigurationsAreFlagged) {
  const ev::CameraModel camera = paperCamera();
  Random rng(12, 0);
  struct Case {
    const char* name;
    bool planar;
    eg::Pose2 pose;
  };
  std::vector<Case> cases;
  for (int k = 0; k < 4; ++k) {
    cases.push_back({"rotation", false, {0.0, 0.0, rng.uniform(-20.0, 20.0) * kDeg}});
    cases.push_back({"rotation/planar", true, {0.0, 0.0, rng.uniform(-20.0, 20.0) * kDeg}});
    const double a = rng.uniform(-M_PI, M_PI);
    cases.push_back({"1cm", false, {0.01 * std::sin(a), 0.01 * std::cos(a), rng.uniform(-10.0, 10.0) * kDeg}});
    cases.push_back({"planar", true, randomPoseBehind(rng, -20.0, -6.0)});
  }
  for (const std::string& method : kAllMethods) {
    for (double sigma : {0.0, 0.5, 1.0}) {
      ev::EpipoleEstimator estimator(optionsFor(method, std::max(1.0, 2.5 * sigma)));
      Random local(99, 1);
      for (const Case& c : cases) {
        const ev::Scene scene = c.planar ? planarScene(60, 10.0, local) : randomScene(60, local);
        ev::Correspondences m;
        makeCorrespondences(scene, c.pose, camera, m);
        ASSERT_GE(m.size(), 20u) << c.name;
        ev::corruptCurrentPoints(m, {sigma, 0.0}, camera, local);
        ev::EpipoleEstimate e;
        const ev::EstimatorStats s = estimator.estimate(m, camera, e);
        EXPECT_FALSE(s.accepted()) << method << " " << c.name << " sigma " << sigma;
        EXPECT_TRUE(s.degenerate || s.too_few_points)
            << method << " " << c.name << " sigma " << sigma << ": " << s.refusalReason()
            << " H rms " << s.homography_rms_px << " ratio " << s.parallax_ratio;
      }
    }
  }
}

TEST(EpipoleEstimator, TooFewPointsAreRefusedWithoutCrashing) {
  const ev::CameraModel camera = paperCamera();
  Random rng(4, 0);
  const ev::Scene scene = randomScene(60, rng);
  ev::Correspondences all;
  makeCorrespondences(scene, {-3.0, -10.0, -15.0 * kDeg}, camera, all);
  ASSERT_GE(all.size(), 20u);
  for (const std::string& method : kAllMethods) {
    ev::EpipoleEstimator estimator(optionsFor(method));
    for (std::size_t n : {0u, 1u, 5u, 7u}) {  // 7: OpenCV would return up to 3 stacked solutions
      ev::Correspondences m = all;
      m.ids.resize(n);
      m.current.resize(n);
      m.target.resize(n);
      m.is_outlier.resize(n);
      ev::EpipoleEstimate e;
      const ev::EstimatorStats s = estimator.estimate(m, camera, e);
      EXPECT_TRUE(s.too_few_points) << method << " n = " << n;
      EXPECT_FALSE(s.accepted());
      EXPECT_EQ(e.epipoles.ecx, 0.0);
      EXPECT_EQ(e.inliers.size(), n);
    }
    // 8 exact points are enough, except for FmRansac: below 15 points OpenCV runs LMedS, and
    // with fewer than 14 points a wrong 7-point solution (which fits 7 points exactly) ties
    // with the true F on the median; the estimate is then refused (7 inliers < 8), not wrong.
    for (std::size_t n : {8u, 14u}) {
      ev::Correspondences mn = all;
      mn.ids.resize(n);
      mn.current.resize(n);
      mn.target.resize(n);
      ev::EpipoleEstimate e;
      const ev::EstimatorStats s = estimator.estimate(mn, camera, e);
      EXPECT_FALSE(s.wrong_shape) << method << " n = " << n;
      EXPECT_EQ(s.lmeds_fallback, method == "fm_ransac");
      if (method != "fm_ransac" || n == 14) {
        EXPECT_FALSE(s.too_few_points) << method << " n = " << n;
      }
    }
  }
  // min_points above 8 is honoured; non-finite points are not used.
  ev::EstimatorOptions o;
  o.min_points = 30;
  ev::Correspondences m = all;
  m.ids.resize(25);
  m.current.resize(25);
  m.target.resize(25);
  ev::EpipoleEstimate e;
  EXPECT_TRUE(ev::estimateEpipoles(m, camera, o, e).too_few_points);
  ev::Correspondences bad = all;
  for (std::size_t i = 0; i + 8 < bad.size(); ++i) bad.current[i].x() = NAN;
  const ev::EstimatorStats sb = ev::estimateEpipoles(bad, camera, ev::EstimatorOptions{}, e);
  EXPECT_EQ(sb.points_used, 8u);
  EXPECT_EQ(sb.points_given, all.size());
  EXPECT_EQ(e.inliers[0], 0);
  EXPECT_FALSE(std::isnan(e.epipoles.ecx));
}

// An epipole at infinity (baseline perpendicular to the optical axes) is flagged; a large
// but finite one (|ecx| = 4800 px, 83 deg off axis) is not.
TEST(EpipoleEstimator, EpipoleAtInfinity) {
  const ev::CameraModel camera = paperCamera();
  Random rng(6, 0);
  const ev::Scene scene = randomScene(80, rng);
  for (const std::string& method : kAllMethods) {
    ev::EpipoleEstimator estimator(optionsFor(method));
    ev::Correspondences m;
    makeCorrespondences(scene, {4.0, 0.0, 0.0}, camera, m);
    ev::EpipoleEstimate e;
    const ev::EstimatorStats s = estimator.estimate(m, camera, e);
    EXPECT_TRUE(s.epipole_at_infinity) << method;
    EXPECT_FALSE(s.accepted());
    EXPECT_FALSE(std::isnan(e.epipoles.ecx));
    EXPECT_FALSE(std::isnan(e.epipoles.etx));

    makeCorrespondences(scene, {4.0, -0.5, 0.0}, camera, m);
    const ev::EstimatorStats s2 = estimator.estimate(m, camera, e);
    EXPECT_TRUE(s2.accepted()) << method << ": " << s2.refusalReason();
    EXPECT_NEAR(e.epipoles.ecx, eg::analyticEpipoles({4.0, -0.5, 0.0}, kAlpha).ecx, 1e-3);
  }
}

// (g) 20 % outliers (uniform random points), sigma = 0.5 px, threshold 1.5 px (3 sigma),
// poses 8-20 m away. Tolerance: the median direction error stays within 0.5 deg, the
// outlier-free sigma = 1 px budget of (c) (the 0.5 px noise alone gives ~0.1 deg), and 90 % of
// the trials are within 2 deg: the robust methods must reject the outliers, not just survive.
// FM_8POINT, for contrast, is not robust: its fit is poor, and the parallax test then refuses it
// (or it is far off): at most 10 % of its trials give an accepted estimate within 2 deg.
TEST(EpipoleEstimator, RobustMethodsWithTwentyPercentOutliers) {
  const ev::CameraModel camera = paperCamera();
  int good_8pt = -1;
  for (const std::string method : {"fm_ransac", "usac_magsac", "fm_8point"}) {
    ev::EpipoleEstimator estimator(optionsFor(method, 1.5));
    Random rng(2718, 0);
    std::vector<double> errors;
    std::size_t outliers_total = 0, outliers_rejected = 0;
    int refused = 0;
    for (int trial = 0; trial < 50; ++trial) {
      const ev::Scene scene = randomScene(90, rng);
      const eg::Pose2 pose = randomPoseBehind(rng, -20.0, -8.0);
      ev::Correspondences m;
      makeCorrespondences(scene, pose, camera, m);
      ev::corruptCurrentPoints(m, {0.5, 0.2}, camera, rng);
      ev::EpipoleEstimate e;
      const ev::EstimatorStats s = estimator.estimate(m, camera, e);
      for (std::size_t i = 0; i < m.size(); ++i) {
        if (!m.is_outlier[i]) continue;
        ++outliers_total;
        outliers_rejected += e.inliers[i] == 0;
      }
      if (!s.accepted()) {
        ++refused;
        continue;
      }
      errors.push_back(ecxAngleErrorDeg(e.epipoles.ecx, eg::analyticEpipoles(pose, kAlpha).ecx));
    }
    std::sort(errors.begin(), errors.end());
    RecordProperty(std::string("median_deg_") + method, fmt(median(errors)));
    if (method == "fm_8point") {
      good_8pt = static_cast<int>(std::count_if(errors.begin(), errors.end(), [](double e) { return e <= 2.0; }));
      RecordProperty("fm_8point_refused", refused);
      continue;
    }
    EXPECT_LE(refused, 2) << method;
    ASSERT_FALSE(errors.empty());
    EXPECT_LE(median(errors), 0.5) << method;
    EXPECT_LE(errors[errors.size() * 9 / 10], 2.0) << method;
    // A random point lies within 1.5 px of its epipolar line with probability ~ 2 * 1.5 / 640:
    // nearly all outliers must be rejected.
    EXPECT_GE(static_cast<double>(outliers_rejected), 0.9 * static_cast<double>(outliers_total))
        << method;
  }
  EXPECT_LE(good_8pt, 5);
}

// (h) The residual gate (max_sampson_rms_px, default 8 px). The RMS Sampson distance of a
// correct F to points with noise sigma on both images is about sqrt(2) sigma times
// sqrt((n - 7) / n) (7 degrees of freedom fitted): with sigma = 1 px, below 2.5 px in every
// trial. A non-robust 8-point fit to 20 % uniform outliers leaves residuals of the order of the
// image size (tens of px): refused as high_residual, not as degenerate geometry. A robust method's
// inliers are within its threshold: never gated.
TEST(EpipoleEstimator, ResidualGateRefusesNonRobustFitsOfOutliers) {
  const ev::CameraModel camera = paperCamera();
  ev::EpipoleEstimator eight(optionsFor("fm_8point"));
  ev::EpipoleEstimator robust(optionsFor("usac_accurate", 2.0));
  Random rng(1618, 0);
  double worst_clean = 0.0, least_outliers = 1e9;
  for (int trial = 0; trial < 40; ++trial) {
    const ev::Scene scene = randomScene(90, rng);
    const eg::Pose2 pose = randomPoseBehind(rng, -20.0, -6.0);
    ev::Correspondences clean;
    makeCorrespondences(scene, pose, camera, clean);
    ev::Correspondences dirty = clean;
    ev::corruptCurrentPoints(clean, {1.0, 0.0}, camera, rng);
    ev::corruptCurrentPoints(dirty, {1.0, 0.2}, camera, rng);
    ev::EpipoleEstimate e;
    const ev::EstimatorStats sc = eight.estimate(clean, camera, e);
    EXPECT_FALSE(sc.high_residual) << "trial " << trial << ": rms " << sc.sampson_rms_px;
    worst_clean = std::max(worst_clean, sc.sampson_rms_px);
    const ev::EstimatorStats sd = eight.estimate(dirty, camera, e);
    EXPECT_TRUE(sd.high_residual) << "trial " << trial << ": rms " << sd.sampson_rms_px;
    EXPECT_FALSE(sd.accepted());
    if (!sd.too_few_points && !sd.wrong_shape) {
      EXPECT_STREQ(sd.refusalReason(), "high_residual");
    }
    least_outliers = std::min(least_outliers, sd.sampson_rms_px);
    const ev::EstimatorStats sr = robust.estimate(dirty, camera, e);
    EXPECT_FALSE(sr.high_residual) << "trial " << trial << ": rms " << sr.sampson_rms_px;
  }
  RecordProperty("worst_clean_rms_px", fmt(worst_clean));
  RecordProperty("least_outlier_rms_px", fmt(least_outliers));
  EXPECT_LE(worst_clean, 2.5);
  EXPECT_GE(least_outliers, 8.0);
}

// The same input gives the same output (OpenCV's RANSAC/USAC use fixed internal seeds), and
// a different believed focal length changes neither F nor the epipoles of the F methods.
TEST(EpipoleEstimator, DeterministicAndIndependentOfBelievedFocalForFMethods) {
  const ev::CameraModel camera = paperCamera();
  const ev::CameraModel believed(500.0, 500.0, kWidth, kHeight);  // the controller's focal is off by 17 %
  Random rng(10, 0);
  const ev::Scene scene = randomScene(80, rng);
  const eg::Pose2 pose{7.0, -18.0, 9.0 * kDeg};
  ev::Correspondences m;
  makeCorrespondences(scene, pose, camera, m);
  ev::corruptCurrentPoints(m, {1.0, 0.0}, camera, rng);
  for (const std::string& method : kAllMethods) {
    ev::EpipoleEstimator estimator(optionsFor(method, 2.5));
    ev::EpipoleEstimate a, b, c;
    const ev::EstimatorStats sa = estimator.estimate(m, camera, a);
    const ev::EstimatorStats sb = estimator.estimate(m, camera, b);
    EXPECT_TRUE(sa.accepted()) << method << ": " << sa.refusalReason();
    EXPECT_EQ(a.F, b.F) << method;
    EXPECT_EQ(a.epipoles.ecx, b.epipoles.ecx);
    EXPECT_EQ(sa.inliers, sb.inliers);
    EXPECT_EQ(a.inliers, b.inliers);
    const ev::EstimatorStats sc = estimator.estimate(m, believed, c);
    ASSERT_TRUE(sc.accepted()) << method << ": " << sc.refusalReason();
    const eg::Branch truth = eg::analyticBranch(pose);
    EXPECT_EQ(c.branch.target_in_front, truth.target_in_front) << method;
    EXPECT_EQ(c.branch.current_behind_target, truth.current_behind_target) << method;
    if (method != "essential") {
      EXPECT_EQ(a.F, c.F) << method;
      EXPECT_EQ(a.epipoles.ecx, c.epipoles.ecx) << method;
    }
  }
}

// Never NaN, whatever comes in (random poses anywhere, noise, outliers, few points).
TEST(EpipoleEstimator, NeverNaN) {
  const ev::CameraModel camera = paperCamera();
  Random rng(13, 0);
  for (const std::string& method : kAllMethods) {
    ev::EpipoleEstimator estimator(optionsFor(method, 2.0));
    for (int trial = 0; trial < 30; ++trial) {
      const ev::Scene scene = randomScene(static_cast<std::size_t>(rng.uniformInt(60)) + 5, rng);
      const eg::Pose2 pose{rng.uniform(-8.0, 8.0), rng.uniform(-20.0, 1.5), rng.uniform(-1.0, 1.0)};
      ev::Correspondences m;
      makeCorrespondences(scene, pose, camera, m);
      ev::corruptCurrentPoints(m, {rng.uniform(0.0, 2.0), rng.uniform(0.0, 0.4)}, camera, rng);
      ev::EpipoleEstimate e;
      const ev::EstimatorStats s = estimator.estimate(m, camera, e);
      EXPECT_FALSE(std::isnan(e.epipoles.ecx));
      EXPECT_FALSE(std::isnan(e.epipoles.etx));
      if (s.accepted()) {
        EXPECT_TRUE(std::isfinite(e.epipoles.ecx));
        EXPECT_TRUE(std::isfinite(e.epipoles.etx));
        EXPECT_TRUE(e.F.allFinite());
      }
    }
  }
}

// ---------------------------------------------------------------------------
// EstimatorOptions::refit_threshold_px: after a robust method, every point re-classified against
// the re-fitted F, the points behind a camera dropped, F fitted again (exact data: see (b)).
// At the servo's end (short baselines, sigma = 1 px on both images, 20 % outliers) the
// estimate comes close to the one an oracle gets from the true inliers alone.

namespace {

double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v.empty() ? NAN : v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
}

ev::EstimatorOptions robustWithRefit(double refit_px) {
  ev::EstimatorOptions o = optionsFor("usac_accurate", 2.0);
  o.min_parallax_ratio = 2.5;  // the scenario's default
  o.refit_threshold_px = refit_px;
  return o;
}

}  // namespace

TEST(EpipoleRefit, NegativeThresholdIsRejected) {
  ev::EstimatorOptions o;
  o.refit_threshold_px = -1.0;
  EXPECT_THROW(ev::EpipoleEstimator{o}, std::invalid_argument);
  o.refit_threshold_px = NAN;
  EXPECT_THROW(ev::EpipoleEstimator{o}, std::invalid_argument);
}

// Short baselines (0.8-3 m from the target): only the few near points (large disparity)
// locate the epipole. OpenCV's mask (threshold 2 px on its own model) drops some of them and
// keeps ~1 outlier per frame lying near its epipolar line; either can move the epipole far more
// than the 20 % of points lost. Oracle: the 8-point fit on the true inliers. "plain": the
// same USAC_ACCURATE (threshold 2 px, confidence 0.999) with OpenCV's mask. Measured (60 trials,
// |e_cx error| median / 90th percentile): oracle 4.4 / 9.5 px, plain 5.0 / 23.8 px, refit
// 4.4 / 11.0 px; outliers kept 0.82 -> 0.18 per frame. Bounds: median within 1.3x and 90th
// percentile within 1.6x the oracle's, the 90th percentile below 0.7x plain's.
TEST(EpipoleRefit, ShortBaselineWithOutliersComesCloseToTheOracle) {
  const ev::CameraModel camera = paperCamera();
  ev::EpipoleEstimator oracle([] {
    ev::EstimatorOptions o;
    o.min_parallax_ratio = 2.5;
    return o;
  }());
  ev::EpipoleEstimator plain(robustWithRefit(0.0)), refit(robustWithRefit(3.0));
  Random rng(4242, 0);
  std::vector<double> err_oracle, err_plain, err_refit;
  double kept_plain = 0.0, kept_refit = 0.0, dropped_refit = 0.0;
  int refused = 0;
  const int trials = 60;
  for (int trial = 0; trial < trials; ++trial) {
    const ev::Scene scene = randomScene(160, rng);
    eg::Pose2 pose = randomPoseBehind(rng, -3.0, -0.8, 0.3, 8.0 * kDeg);
    ev::Correspondences m;
    makeCorrespondences(scene, pose, camera, m);
    ev::addPixelNoise(m.target, 1.0, rng);
    ev::corruptCurrentPoints(m, {1.0, 0.2}, camera, rng);
    ev::Correspondences truth_only;
    trueInliersOf(m, truth_only);
    const double ecx_true = eg::analyticEpipoles(pose, kAlpha).ecx;
    ev::EpipoleEstimate eo, ep, er;
    const ev::EstimatorStats so = oracle.estimate(truth_only, camera, eo);
    const ev::EstimatorStats sp = plain.estimate(m, camera, ep);
    const ev::EstimatorStats sr = refit.estimate(m, camera, er);
    if (!so.accepted() || !sp.accepted() || !sr.accepted()) {
      ++refused;
      continue;
    }
    err_oracle.push_back(std::fabs(eo.epipoles.ecx - ecx_true));
    err_plain.push_back(std::fabs(ep.epipoles.ecx - ecx_true));
    err_refit.push_back(std::fabs(er.epipoles.ecx - ecx_true));
    for (std::size_t i = 0; i < m.size(); ++i) {
      kept_plain += m.is_outlier[i] && ep.inliers[i];
      kept_refit += m.is_outlier[i] && er.inliers[i];
      dropped_refit += !m.is_outlier[i] && !er.inliers[i];
    }
  }
  ASSERT_LE(refused, trials / 10);
  const double n = static_cast<double>(err_refit.size());
  RecordProperty("median_px_oracle", fmt(quantile(err_oracle, 0.5)));
  RecordProperty("median_px_plain", fmt(quantile(err_plain, 0.5)));
  RecordProperty("median_px_refit", fmt(quantile(err_refit, 0.5)));
  RecordProperty("outliers_kept_plain", fmt(kept_plain / n));
  RecordProperty("outliers_kept_refit", fmt(kept_refit / n));
  std::printf("median |ecx err| oracle %.2f plain %.2f refit %.2f px; p90 %.2f %.2f %.2f px; "
              "outliers kept %.2f -> %.2f, inliers dropped %.2f per frame\n",
              quantile(err_oracle, 0.5), quantile(err_plain, 0.5), quantile(err_refit, 0.5), quantile(err_oracle, 0.9),
              quantile(err_plain, 0.9), quantile(err_refit, 0.9), kept_plain / n, kept_refit / n, dropped_refit / n);
  EXPECT_LE(quantile(err_refit, 0.5), 1.3 * quantile(err_oracle, 0.5));
  EXPECT_LE(quantile(err_refit, 0.9), 1.6 * quantile(err_oracle, 0.9));
  EXPECT_LT(quantile(err_refit, 0.9), 0.7 * quantile(err_plain, 0.9));
  // Outliers within 3 px of their epipolar line and in front of both cameras: ~2 x 3 x 700 /
  // (640 x 480) x 32 / 2 = 0.2 per frame; OpenCV's mask keeps ~4x that.
  EXPECT_LE(kept_refit / n, 0.5);
  EXPECT_LT(kept_refit, kept_plain);
  // A 3-sigma threshold drops 0.3 % of the true points (~0.3 of ~95), plus a few behind a camera.
  EXPECT_LE(dropped_refit / n, 3.0);
}
