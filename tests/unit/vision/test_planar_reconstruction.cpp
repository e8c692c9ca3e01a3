// The scene from the pair (initial, target) and the current camera resected against it
// (vision/planar_reconstruction.h): exact without noise, within the Cramer-Rao spread under noise, robust to outliers,
// refusals.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/LU>

#include "episervo/common/random.h"
#include "episervo/geometry/epipoles.h"
#include "episervo/vision/planar_reconstruction.h"
#include "scene_landmarks.h"
#include "vision_fixtures.h"

namespace ev = episervo::vision;
namespace eg = episervo::geometry;
namespace ec = episervo::common;
using ev::testing::kDeg;

namespace {

ev::Scene roomScene() {
  ev::Scene scene;
  for (const auto& p : ev::testing::defaultSceneLandmarks()) {
    ev::Landmark l;
    l.position = p;
    scene.landmarks.push_back(l);
  }
  return scene;
}

/// The initial pair of a run starting at \p start: current = the initial image, target = the target image, both with
/// noise sigma (drawn from rng) and, in the initial image, a fraction of outliers.
ev::Correspondences initialPair(const ev::Scene& scene, const eg::Pose2& start, double sigma, double outliers,
                                ec::Random& rng) {
  const ev::CameraModel cam = ev::testing::paperCamera();
  ev::Correspondences pair;
  ev::testing::makeCorrespondences(scene, start, cam, pair);
  ev::addPixelNoise(pair.target, sigma, rng);
  ev::corruptCurrentPoints(pair, {sigma, outliers}, cam, rng);
  return pair;
}

/// The current image at \p pose (ids, pixels), with noise and outliers.
void currentImage(const ev::Scene& scene, const eg::Pose2& pose, double sigma, double outliers, ec::Random& rng,
                  std::vector<int>& ids, std::vector<Eigen::Vector2d>& pixels) {
  const ev::CameraModel cam = ev::testing::paperCamera();
  ev::Correspondences m;
  ev::testing::makeCorrespondences(scene, pose, cam, m);
  ev::corruptCurrentPoints(m, {sigma, outliers}, cam, rng);
  ids = m.ids;
  pixels = m.current;
}

/// A pose scaled to units of the initial distance d0.
eg::Pose2 scaled(const eg::Pose2& p, double d0) { return {p.x / d0, p.z / d0, p.phi}; }

/// Cramer-Rao spread [m, m, rad] of a planar resection at \p pose against the landmarks \p ids (their true positions,
/// known), with sigma = 1 px on both image coordinates: sqrt(diag((J^T J)^-1)), J the Jacobian of the projection with
/// respect to (x, z, phi), by central differences.
Eigen::Vector3d cramerRao(const ev::Scene& scene, const std::vector<int>& ids, const eg::Pose2& pose) {
  const ev::CameraModel cam = ev::testing::paperCamera();
  Eigen::Matrix3d JtJ = Eigen::Matrix3d::Zero();
  for (int id : ids) {
    const auto& P = scene.landmarks[static_cast<std::size_t>(id)].position;
    const Eigen::Vector3d X(P[0], P[1], P[2]);
    Eigen::Matrix<double, 2, 3> J;
    for (int k = 0; k < 3; ++k) {
      const double h = 1e-6;
      eg::Pose2 a = pose, b = pose;
      (k == 0 ? a.x : k == 1 ? a.z : a.phi) += h;
      (k == 0 ? b.x : k == 1 ? b.z : b.phi) -= h;
      Eigen::Vector2d pa, pb;
      if (!ev::projectPlanar(a, X, cam, pa) || !ev::projectPlanar(b, X, cam, pb)) return Eigen::Vector3d::Constant(1e9);
      J.col(k) = (pa - pb) / (2.0 * h);
    }
    JtJ += J.transpose() * J;
  }
  return JtJ.inverse().diagonal().cwiseSqrt();
}

const eg::Pose2 kStarts[] = {{-3, -8, -30 * kDeg}, {-4, -14, 0}, {7, -18, 9 * kDeg}, {-7, -20, -12 * kDeg}};

}  // namespace

TEST(PlanarProjection, EqualsViSPsProjection) {
  const ev::CameraModel cam = ev::testing::paperCamera();
  ec::Random rng(3, 0);
  for (int trial = 0; trial < 200; ++trial) {
    const eg::Pose2 pose = ev::testing::randomPoseBehind(rng);
    const Eigen::Vector3d X(rng.uniform(-5, 5), rng.uniform(-2, 0.5), rng.uniform(2, 14));
    Eigen::Vector2d ours, visp;
    double depth = 0.0;
    ASSERT_TRUE(ev::projectPoint(X, eg::worldPoseInCamera(pose), cam, visp, depth));
    ASSERT_EQ(ev::projectPlanar(pose, X, cam, ours), depth > 0.0);
    if (depth > 0.0) {
      EXPECT_LE((ours - visp).norm(), 1e-9) << trial;
    }
  }
}

// Noise-free: the initial camera's bearing and heading, and every point, exact up to the unknown scale (unit = the
// initial distance d0).
TEST(PlanarReconstruction, NoiseFreeIsExactUpToScale) {
  const ev::Scene scene = roomScene();
  const ev::CameraModel cam = ev::testing::paperCamera();
  for (const eg::Pose2& start : kStarts) {
    ec::Random rng(1, 0);
    const ev::Correspondences pair = initialPair(scene, start, 0.0, 0.0, rng);
    ev::Reconstruction rec;
    const ev::ReconstructionStats st = ev::reconstructPlanar(pair, cam, {}, rec);
    ASSERT_TRUE(st.accepted()) << st.refusalReason();
    const double d0 = std::hypot(start.x, start.z);
    EXPECT_NEAR(rec.initial.x, start.x / d0, 1e-9);
    EXPECT_NEAR(rec.initial.z, start.z / d0, 1e-9);
    EXPECT_NEAR(rec.initial.phi, start.phi, 1e-9);
    EXPECT_EQ(st.inliers, pair.size());
    EXPECT_GE(rec.size(), pair.size() - 4) << "only points with rays closer than 0.01 rad are dropped";
    for (std::size_t k = 0; k < rec.size(); ++k) {
      const auto& P = scene.landmarks[static_cast<std::size_t>(rec.ids[k])].position;
      const Eigen::Vector3d truth(P[0] / d0, P[1] / d0, P[2] / d0);
      EXPECT_LE((rec.points[k] - truth).norm(), 1e-9 * truth.norm()) << k;
    }
    // Its epipoles are eq. (5) at the start (scale-free).
    const eg::Epipoles e = eg::analyticEpipoles(rec.initial, ev::testing::kAlpha);
    const eg::Epipoles t = eg::analyticEpipoles(start, ev::testing::kAlpha);
    EXPECT_NEAR(e.ecx, t.ecx, 1e-6);
    EXPECT_NEAR(e.etx, t.etx, 1e-6);
  }
}

// Noise-free resection: the pose (scaled) within 1e-6 relative from a guess 10 % of d0 and 5 deg off, at the goal (zero
// baseline to the target: the case the epipoles cannot handle) and along the way.
TEST(PlanarResection, NoiseFreeIsExactAtAnyDistanceIncludingTheGoal) {
  const ev::Scene scene = roomScene();
  const ev::CameraModel cam = ev::testing::paperCamera();
  ec::Random rng(2, 0);
  const eg::Pose2 start = kStarts[0];
  const double d0 = std::hypot(start.x, start.z);
  const ev::Correspondences pair = initialPair(scene, start, 0.0, 0.0, rng);
  ev::Reconstruction rec;
  ASSERT_TRUE(ev::reconstructPlanar(pair, cam, {}, rec).accepted());
  ev::PlanarResection resection;
  std::vector<int> ids;
  std::vector<Eigen::Vector2d> px;
  const eg::Pose2 poses[] = {{0, 0, 0}, {0.01, -0.02, 0.3 * kDeg}, {-0.4, -2, -8 * kDeg}, {-2, -6, -25 * kDeg}, start};
  for (const eg::Pose2& truth : poses) {
    currentImage(scene, truth, 0.0, 0.0, rng, ids, px);
    eg::Pose2 p{truth.x / d0 + 0.1, truth.z / d0 - 0.1, truth.phi + 5 * kDeg};
    const ev::ResectionStats st = resection.resect(rec, ids, px, cam, {}, p);
    ASSERT_TRUE(st.accepted()) << st.refusalReason();
    const eg::Pose2 s = scaled(truth, d0);
    EXPECT_LE(std::hypot(p.x - s.x, p.z - s.z), 1e-6 * std::max(1.0, std::hypot(s.x, s.z))) << truth.x;
    EXPECT_LE(std::fabs(p.phi - s.phi), 1e-6) << truth.x;
    EXPECT_EQ(st.inliers, st.points);
    EXPECT_LT(st.rms_px, 1e-6);
  }
}

// sigma = 1 px on every image (the target's and the initial's drawn once per trial, the current's every trial). The
// bound: the current image's noise and the target's (carried by the triangulated points, whose target projections are
// the target's noisy points to first order) add up, so the spread is sqrt(2) times the Cramer-Rao spread of a resection
// against known points with sigma = 1 px (about 5-9 mm in x, 7-12 mm in z, 0.03-0.04 deg in phi here, depending on the
// landmarks the initial camera saw). Bound: the RMS over 100 trials within 1.5 sqrt(2) times it.
TEST(PlanarResection, AtTheGoalUnderOnePixelNoiseWithinTheCramerRaoSpread) {
  const ev::Scene scene = roomScene();
  const ev::CameraModel cam = ev::testing::paperCamera();
  for (const eg::Pose2& start : {kStarts[0], kStarts[3]}) {
    const double d0 = std::hypot(start.x, start.z);
    Eigen::Vector3d sum2 = Eigen::Vector3d::Zero(), cr2 = Eigen::Vector3d::Zero();
    const int trials = 100;
    for (int t = 0; t < trials; ++t) {
      ec::Random rng(100 + static_cast<std::uint64_t>(t), 0);
      const ev::Correspondences pair = initialPair(scene, start, 1.0, 0.0, rng);
      ev::Reconstruction rec;
      ASSERT_TRUE(ev::reconstructPlanar(pair, cam, {}, rec).accepted());
      std::vector<int> ids;
      std::vector<Eigen::Vector2d> px;
      currentImage(scene, {0, 0, 0}, 1.0, 0.0, rng, ids, px);
      eg::Pose2 p = rec.initial;  // a cold start, from the initial pose
      const ev::ResectionStats st = ev::PlanarResection().resect(rec, ids, px, cam, {}, p);
      ASSERT_TRUE(st.accepted()) << st.refusalReason();
      sum2 += Eigen::Vector3d(p.x * d0, p.z * d0, p.phi).cwiseAbs2();
      cr2 += cramerRao(scene, rec.ids, {0, 0, 0}).cwiseAbs2();
    }
    const Eigen::Vector3d rms = (sum2 / trials).cwiseSqrt(), bound = 1.5 * std::sqrt(2.0) * (cr2 / trials).cwiseSqrt();
    EXPECT_LE(rms(0), bound(0)) << "x [m]";
    EXPECT_LE(rms(1), bound(1)) << "z [m]";
    EXPECT_LE(rms(2), bound(2)) << "phi [rad]";
    std::printf(
        "start (%g, %g): RMS error at the goal x %.4f m, z %.4f m, phi "
        "%.4f deg (Cramer-Rao sqrt(2) x: %.4f, "
        "%.4f, %.4f)\n",
        start.x, start.z, rms(0), rms(1), rms(2) / kDeg, bound(0) / 1.5, bound(1) / 1.5, bound(2) / 1.5 / kDeg);
  }
}

// 20 % outliers in the initial image (the reconstruction's RANSAC, then the pairs that triangulate behind a camera
// dropped) and in every current image (the resection's robust weights, then the inliers only). The reconstruction: the
// RMS bearing error of C0 over 50 trials within 1.5 times that of the same trials' true inliers alone (an outlier
// within 3 px of its epipolar line and of its reprojection is indistinguishable from a noisy true point; measured
// 1.1-1.3 times). The resection near the goal: as above, 1.5 sqrt(2) times the Cramer-Rao spread of the landmarks
// reconstructed, times sqrt(1 /
// 0.8) (the current image's outliers are 20 % fewer points).
TEST(PlanarResection, TwentyPercentOutliersInTheInitialAndCurrentImages) {
  const ev::Scene scene = roomScene();
  const ev::CameraModel cam = ev::testing::paperCamera();
  auto bearingError2 = [](const ev::Reconstruction& rec, const eg::Pose2& start) {
    return std::pow(std::remainder(std::atan2(rec.initial.x, rec.initial.z) - std::atan2(start.x, start.z), 2 * M_PI),
                    2);
  };
  for (const eg::Pose2& start : {kStarts[0], kStarts[2], kStarts[3]}) {
    const double d0 = std::hypot(start.x, start.z);
    double sx = 0.0, sz = 0.0, sphi = 0.0, dirty2 = 0.0, oracle2 = 0.0;
    Eigen::Vector3d cr2 = Eigen::Vector3d::Zero();
    const int trials = 50;
    for (int t = 0; t < trials; ++t) {
      ec::Random rng(200 + static_cast<std::uint64_t>(t), 0);
      const ev::Correspondences pair = initialPair(scene, start, 1.0, 0.2, rng);
      ev::Correspondences truth;
      for (std::size_t i = 0; i < pair.size(); ++i) {
        if (pair.is_outlier[i]) continue;
        truth.ids.push_back(pair.ids[i]);
        truth.current.push_back(pair.current[i]);
        truth.target.push_back(pair.target[i]);
        truth.is_outlier.push_back(0);
      }
      ev::ReconstructionOptions ro;
      ro.seed = static_cast<std::uint64_t>(t);
      ev::Reconstruction rec, oracle;
      const ev::ReconstructionStats rs = ev::reconstructPlanar(pair, cam, ro, rec);
      ASSERT_TRUE(rs.accepted()) << rs.refusalReason();
      ASSERT_TRUE(ev::reconstructPlanar(truth, cam, ro, oracle).accepted());
      dirty2 += bearingError2(rec, start);
      oracle2 += bearingError2(oracle, start);
      std::vector<int> ids;
      std::vector<Eigen::Vector2d> px;
      currentImage(scene, {0.01, -0.05, 0.5 * kDeg}, 1.0, 0.2, rng, ids, px);
      eg::Pose2 p{0.0, -0.1 / d0, 0.0};  // warm start: the last pose, 5 cm away
      const ev::ResectionStats st = ev::PlanarResection().resect(rec, ids, px, cam, {}, p);
      ASSERT_TRUE(st.accepted()) << st.refusalReason() << " trial " << t << ": " << st.inliers << " of " << st.points
                                 << " inliers, RMS " << st.rms_px << " px";
      cr2 += cramerRao(scene, rec.ids, {0.01, -0.05, 0.5 * kDeg}).cwiseAbs2();
      sx += std::pow(p.x * d0 - 0.01, 2);
      sz += std::pow(p.z * d0 + 0.05, 2);
      sphi += std::pow(p.phi - 0.5 * kDeg, 2);
    }
    const double dirty = std::sqrt(dirty2 / trials), oracle = std::sqrt(oracle2 / trials);
    EXPECT_LE(dirty, 1.5 * oracle) << "bearing of C0 [rad]";
    const Eigen::Vector3d bound = 1.5 * std::sqrt(2.0 / 0.8) * (cr2 / trials).cwiseSqrt();
    EXPECT_LE(std::sqrt(sx / trials), bound(0)) << "x [m]";
    EXPECT_LE(std::sqrt(sz / trials), bound(1)) << "z [m]";
    EXPECT_LE(std::sqrt(sphi / trials), bound(2)) << "phi [rad]";
    std::printf(
        "start (%g, %g), 20 %% outliers: bearing of C0 RMS %.3f deg "
        "(%.3f on the true inliers alone); "
        "resection RMS x %.4f m, z %.4f m, phi %.4f deg\n",
        start.x, start.z, dirty / kDeg, oracle / kDeg, std::sqrt(sx / trials), std::sqrt(sz / trials),
        std::sqrt(sphi / trials) / kDeg);
  }
}

TEST(PlanarReconstruction, RefusesWithoutBaselineOrPoints) {
  const ev::Scene scene = roomScene();
  const ev::CameraModel cam = ev::testing::paperCamera();
  ec::Random rng(4, 0);
  ev::Reconstruction rec;
  // The initial image is the target image: no baseline, every row of the linear system is 0.
  const ev::Correspondences same = initialPair(scene, {0, 0, 0}, 0.0, 0.0, rng);
  EXPECT_FALSE(ev::reconstructPlanar(same, cam, {}, rec).accepted());
  // Seven points.
  ev::Correspondences few = initialPair(scene, kStarts[0], 0.0, 0.0, rng);
  few.ids.resize(7);
  few.current.resize(7);
  few.target.resize(7);
  few.is_outlier.resize(7);
  const ev::ReconstructionStats st = ev::reconstructPlanar(few, cam, {}, rec);
  EXPECT_TRUE(st.too_few_points);
  EXPECT_STREQ(st.refusalReason(), "too_few_points");
}

TEST(PlanarResection, RefusesTooFewPointsAndGarbage) {
  const ev::Scene scene = roomScene();
  const ev::CameraModel cam = ev::testing::paperCamera();
  ec::Random rng(5, 0);
  ev::Reconstruction rec;
  ASSERT_TRUE(ev::reconstructPlanar(initialPair(scene, kStarts[1], 0.0, 0.0, rng), cam, {}, rec).accepted());
  std::vector<int> ids;
  std::vector<Eigen::Vector2d> px;
  currentImage(scene, {0, 0, 0}, 0.0, 0.0, rng, ids, px);
  ev::PlanarResection resection;
  eg::Pose2 p{};
  std::vector<int> few_ids(ids.begin(), ids.begin() + 5);
  std::vector<Eigen::Vector2d> few_px(px.begin(), px.begin() + 5);
  EXPECT_TRUE(resection.resect(rec, few_ids, few_px, cam, {}, p).too_few_points);
  // Every point replaced by a random one: not a pose (too few inliers, or a high residual).
  for (auto& q : px) q = {rng.uniform(0, 640), rng.uniform(0, 480)};
  const eg::Pose2 before = p;
  EXPECT_FALSE(resection.resect(rec, ids, px, cam, {}, p).accepted());
  EXPECT_EQ(p.x, before.x) << "a refused resection leaves the guess untouched";
  EXPECT_THROW(resection.resect(rec, ids, few_px, cam, {}, p), std::invalid_argument);
  ev::ResectionOptions bad;
  bad.threshold_px = 0.0;
  EXPECT_THROW(bad.validate(), std::invalid_argument);
}
