// The scene from the pair (initial, target) and the current camera resected against it
// (vision/planar_reconstruction.h): exact without noise, within the Cramer-Rao spread under noise, robust to outliers,
// refusals.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <vector>

#include "episervo/common/random.h"
#include "episervo/geometry/epipoles.h"
#include "episervo/vision/planar_reconstruction.h"
#include "episervo/vision/scene_refinement.h"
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

namespace {

/// A start turned 22 deg away from the target (one of the room sweep's lateral misses): the initial image sees few of
/// the landmarks the target sees.
const eg::Pose2 kTurnedAway{3.4, -8.3, -22.4 * kDeg};

/// The camera on a straight path from \p start (r = 1) to the goal (r = 0), its heading turned linearly to 0.
eg::Pose2 onPath(const eg::Pose2& start, double r) { return {r * start.x, r * start.z, r * start.phi}; }

struct GrowthRun {
  std::size_t initial = 0, final = 0;  // reconstructed landmarks
  eg::Pose2 goal;                      // resected at the goal [initial distances]
  bool goal_accepted = false;
  eg::Pose2 behind;  // resected 1 m behind the target on its axis, at (0, -1 m, 0), where step 1 leaves the robot
  bool behind_accepted = false;
  eg::Pose2 c0;              // C0 as the scene ends [initial distances]
  int refinements = 0;       // bundle adjustments run (keyframes > 0)
  double worst_point = 0.0;  // largest relative depth error of an added point (see growAlongPath)
};

/// A run along onPath() from \p start in \p frames frames: the reconstruction from (initial, target), then at every
/// frame the resection (warm start) and, with \p views > 0, the growth; finally the resection at the goal. sigma and
/// outliers on every image (the target's drawn once).
GrowthRun growAlongPath(const eg::Pose2& start, int views, double sigma, double outliers, std::uint64_t seed,
                        int frames = 240, int keyframes = 0) {
  const ev::Scene scene = roomScene();
  const ev::CameraModel cam = ev::testing::paperCamera();
  const double d0 = std::hypot(start.x, start.z);
  ec::Random rng(seed, 0), rng_target(seed, 1);
  ev::ImagePoints target;
  ev::projectLandmarks(scene, eg::Pose2{}, cam, target);
  ev::addPixelNoise(target.pixels, sigma, rng_target);
  auto frameAt = [&](const eg::Pose2& pose, ev::Correspondences& m) {
    ev::ImagePoints current;
    ev::projectLandmarks(scene, pose, cam, current);
    ev::matchCorrespondences(current, target, m);
    ev::corruptCurrentPoints(m, {sigma, outliers}, cam, rng);
  };
  GrowthRun out;
  ev::Correspondences m;
  frameAt(start, m);
  ev::ReconstructionOptions ro;
  ro.seed = seed;
  ev::Reconstruction rec;
  EXPECT_TRUE(ev::reconstructPlanar(m, cam, ro, rec).accepted());
  out.initial = rec.size();
  const std::vector<int> initial_ids = rec.ids;
  ev::GrowthOptions go;
  go.views = views;
  ev::ReconstructionGrowth growth;
  growth.reset(go);
  ev::RefinementOptions bo;
  bo.keyframes = keyframes;
  ev::SceneRefinement refinement;
  refinement.reset(bo, m, target.ids.size());
  ev::PlanarResection resection;
  eg::Pose2 p = rec.initial;
  for (int k = 1; k <= frames; ++k) {
    frameAt(onPath(start, 1.0 - static_cast<double>(k) / frames), m);
    if (!resection.resect(rec, m.ids, m.current, cam, {}, p).accepted()) continue;
    growth.observe(p, m, cam, rec);
    refinement.observe(p, m, cam, rec);
  }
  out.refinements = refinement.stats().refinements;
  out.c0 = rec.initial;
  out.final = rec.size();
  EXPECT_EQ(growth.added(), out.final - out.initial);
  EXPECT_TRUE(std::is_sorted(rec.ids.begin(), rec.ids.end()));
  EXPECT_TRUE(std::adjacent_find(rec.ids.begin(), rec.ids.end()) == rec.ids.end()) << "an id twice";
  // Depth along the target ray against the truth: the reconstruction's own error (C0's heading and bearing) distorts
  // every depth alike, so each point is compared with the median of the points from (initial, target).
  std::vector<double> ratio(rec.size()), initial_ratios;
  std::vector<std::uint8_t> from_initial(rec.size(), 0);
  for (std::size_t k = 0; k < rec.size(); ++k) {
    const auto& P = scene.landmarks[static_cast<std::size_t>(rec.ids[k])].position;
    ratio[k] = rec.points[k].z() * d0 / P[2];
    if (std::find(initial_ids.begin(), initial_ids.end(), rec.ids[k]) != initial_ids.end()) {
      from_initial[k] = 1;
      initial_ratios.push_back(ratio[k]);
    }
  }
  std::nth_element(initial_ratios.begin(), initial_ratios.begin() + initial_ratios.size() / 2, initial_ratios.end());
  const double median = initial_ratios[initial_ratios.size() / 2];
  for (std::size_t k = 0; k < rec.size(); ++k)
    if (!from_initial[k]) out.worst_point = std::max(out.worst_point, std::fabs(ratio[k] / median - 1.0));
  frameAt(eg::Pose2{}, m);
  out.goal_accepted = resection.resect(rec, m.ids, m.current, cam, {}, p).accepted();
  out.goal = p;
  frameAt(eg::Pose2{0.0, -1.0, 0.0}, m);
  out.behind_accepted = resection.resect(rec, m.ids, m.current, cam, {}, p).accepted();
  out.behind = p;
  return out;
}

}  // namespace

// Noise-free: the landmarks the turned-away start did not see are added on the way, each exact up to the scale, and the
// resection at the goal stays exact; views = 0 adds nothing.
TEST(ReconstructionGrowth, NoiseFreeAddsTheLandmarksSeenOnTheWayExactly) {
  const GrowthRun off = growAlongPath(kTurnedAway, 0, 0.0, 0.0, 1);
  EXPECT_EQ(off.final, off.initial);
  const GrowthRun on = growAlongPath(kTurnedAway, 8, 0.0, 0.0, 1);
  std::printf("noise-free: %zu landmarks from (initial, target), %zu after the path\n", on.initial, on.final);
  EXPECT_GE(on.final, on.initial + 15);
  EXPECT_LE(on.worst_point, 1e-9);
  ASSERT_TRUE(on.goal_accepted);
  EXPECT_LE(std::hypot(on.goal.x, on.goal.z), 1e-9);
  EXPECT_LE(std::fabs(on.goal.phi), 1e-9);
}

// sigma = 1 px: the resection at the goal, whose error is mostly the target image's noise averaged over the
// reconstructed landmarks, is more accurate with the grown scene. Over 40 runs (the same images with and without
// growth) the RMS lateral error at the goal must shrink by at least 20 %.
TEST(ReconstructionGrowth, UnderOnePixelNoiseTheGoalIsResectedMoreAccurately) {
  const eg::Pose2 start = kTurnedAway;
  const double d0 = std::hypot(start.x, start.z);
  double off2 = 0.0, on2 = 0.0, offphi2 = 0.0, onphi2 = 0.0;
  std::size_t n_off = 0, n_on = 0;
  const int runs = 40;
  for (int t = 0; t < runs; ++t) {
    const GrowthRun off = growAlongPath(start, 0, 1.0, 0.0, 300 + static_cast<std::uint64_t>(t));
    const GrowthRun on = growAlongPath(start, 8, 1.0, 0.0, 300 + static_cast<std::uint64_t>(t));
    off2 += std::pow(off.goal.x * d0, 2);
    on2 += std::pow(on.goal.x * d0, 2);
    offphi2 += std::pow(off.goal.phi, 2);
    onphi2 += std::pow(on.goal.phi, 2);
    n_off += off.final;
    n_on += on.final;
    ASSERT_TRUE(off.goal_accepted && on.goal_accepted) << t;
  }
  const double off = std::sqrt(off2 / runs), on = std::sqrt(on2 / runs);
  std::printf(
      "sigma = 1 px, %d runs: landmarks %.1f -> %.1f; RMS x at the goal %.2f cm -> %.2f cm, phi %.3f -> %.3f deg\n",
      runs, static_cast<double>(n_off) / runs, static_cast<double>(n_on) / runs, 100 * off, 100 * on,
      std::sqrt(offphi2 / runs) / kDeg, std::sqrt(onphi2 / runs) / kDeg);
  EXPECT_LE(on, 0.8 * off);
  EXPECT_LE(std::sqrt(onphi2 / runs), std::sqrt(offphi2 / runs));
}

// 20 % outliers in every current image, no noise: a random point enters a landmark's views at about 1 frame in 5; the
// views that do not agree are dropped. A random point within the 4 px threshold of the true one cannot be told from it
// (measured: one added point in these 5 runs, 1.7 % off in depth; 4 px in one view of 8 at the 0.02 rad parallax of
// 12 px is up to 4 %); a random point farther off would leave the point tens of per cent away. Bounds: every added
// point within 5 %, the goal resected within 1e-3 d0 (the rest are exact, and the goal of 4 runs of 5 within 1e-9).
TEST(ReconstructionGrowth, OutliersAreDroppedFromTheViews) {
  int exact = 0;
  for (std::uint64_t seed = 500; seed < 505; ++seed) {
    const GrowthRun on = growAlongPath(kTurnedAway, 8, 0.0, 0.2, seed);
    EXPECT_GE(on.final, on.initial + 15) << seed;
    EXPECT_LE(on.worst_point, 0.05) << seed;
    ASSERT_TRUE(on.goal_accepted) << seed;
    const double goal = std::hypot(on.goal.x, on.goal.z);
    EXPECT_LE(goal, 1e-3) << seed;
    exact += on.worst_point <= 1e-6 && goal <= 1e-9 ? 1 : 0;
  }
  EXPECT_GE(exact, 4);
}

// sigma = 1 px and 20 % outliers: the goal resected more accurately with the grown scene (RMS x over 20 runs at least
// 20 % smaller, over the runs whose goal resection both accept), and never refused with it.
TEST(ReconstructionGrowth, TwentyPercentOutliersAndOnePixelNoise) {
  const eg::Pose2 start = kTurnedAway;
  const double d0 = std::hypot(start.x, start.z);
  double off2 = 0.0, on2 = 0.0;
  int both = 0, refused_off = 0;
  const int runs = 20;
  for (int t = 0; t < runs; ++t) {
    const GrowthRun off = growAlongPath(start, 0, 1.0, 0.2, 400 + static_cast<std::uint64_t>(t));
    const GrowthRun on = growAlongPath(start, 8, 1.0, 0.2, 400 + static_cast<std::uint64_t>(t));
    EXPECT_TRUE(on.goal_accepted) << t;
    EXPECT_GE(on.final, on.initial + 10) << t;
    refused_off += off.goal_accepted ? 0 : 1;
    if (!off.goal_accepted || !on.goal_accepted) continue;
    ++both;
    off2 += std::pow(off.goal.x * d0, 2);
    on2 += std::pow(on.goal.x * d0, 2);
  }
  ASSERT_GE(both, runs / 2);
  const double off = std::sqrt(off2 / both), on = std::sqrt(on2 / both);
  std::printf(
      "20 %% outliers, sigma = 1 px, %d runs: RMS x at the goal %.2f cm -> %.2f cm (%d runs; without growth "
      "%d goal resections refused)\n",
      runs, 100 * off, 100 * on, both, refused_off);
  EXPECT_LE(on, 0.8 * off);
}

TEST(ReconstructionGrowth, OptionsAreValidated) {
  ev::GrowthOptions bad;
  bad.views = ev::ReconstructionGrowth::kMaxViews + 1;
  EXPECT_THROW(bad.validate(), std::invalid_argument);
  bad.views = -1;
  EXPECT_THROW(ev::ReconstructionGrowth().reset(bad), std::invalid_argument);
  bad = ev::GrowthOptions{};
  bad.threshold_px = 0.0;
  EXPECT_THROW(bad.validate(), std::invalid_argument);
  bad = ev::GrowthOptions{};
  bad.min_angle_rad = -0.1;
  EXPECT_THROW(bad.validate(), std::invalid_argument);
}

// The bundle adjustment of the hand-over's scene over keyframes of the path (vision/scene_refinement.h).

// Noise-free: the refinement starts at the optimum (cost 0) and leaves the scene, C0 and the keyframes exact.
TEST(SceneRefinement, NoiseFreeKeepsTheSceneExact) {
  const eg::Pose2 start = kStarts[0];
  const double d0 = std::hypot(start.x, start.z);
  const GrowthRun on = growAlongPath(start, 8, 0.0, 0.0, 1, 240, ev::SceneRefinement::kMaxKeyframes);
  EXPECT_GE(on.refinements, 10) << "keyframes down the path";
  EXPECT_LE(on.worst_point, 1e-9);
  EXPECT_NEAR(on.c0.x, start.x / d0, 1e-9);
  EXPECT_NEAR(on.c0.z, start.z / d0, 1e-9);
  EXPECT_NEAR(on.c0.phi, start.phi, 1e-9);
  ASSERT_TRUE(on.goal_accepted && on.behind_accepted);
  EXPECT_LE(std::hypot(on.goal.x, on.goal.z), 1e-9);
  EXPECT_LE(std::hypot(on.behind.x, on.behind.z + 1.0 / d0), 1e-9);
}

// sigma = 1 px, the four noise starts of the README (the Fig. 2 poses and (-7, -20, -12 deg)), 10 runs each on the same
// images with and without the refinement. The scene from (initial, target) carries those two images' noise for the
// whole run; the path's keyframes average the initial image's share down, so that the camera is resected nearer the
// truth away from the goal: 1 m behind it on the axis, where step 1 alone leaves the robot (bound: the RMS lateral
// error shrinks by at least 15 %; measured 22 %), and C0's heading (no worse). At the goal itself the resection is
// already at its floor, the current and the target image's noise through the same points: sqrt(2) x the Cramer-Rao
// spread of one image with the true landmarks (0.52 cm); no other view can replace the target image, which defines the
// goal. Bound there: within 25 % of that floor with the refinement, and no worse than 10 % above the run without it.
TEST(SceneRefinement, UnderOnePixelNoiseTheServosEndsAreResectedMoreAccurately) {
  double goal_off = 0.0, goal_on = 0.0, behind_off = 0.0, behind_on = 0.0, c0_off = 0.0, c0_on = 0.0;
  int runs = 0;
  for (const eg::Pose2& start : kStarts) {
    const double d0 = std::hypot(start.x, start.z);
    for (int t = 0; t < 10; ++t, ++runs) {
      const std::uint64_t seed = 500 + static_cast<std::uint64_t>(t);
      const GrowthRun off = growAlongPath(start, 8, 1.0, 0.0, seed, 240, 0);
      const GrowthRun on = growAlongPath(start, 8, 1.0, 0.0, seed, 240, ev::SceneRefinement::kMaxKeyframes);
      ASSERT_TRUE(off.goal_accepted && on.goal_accepted && off.behind_accepted && on.behind_accepted) << t;
      EXPECT_GE(on.refinements, 10);
      goal_off += std::pow(off.goal.x * d0, 2);
      goal_on += std::pow(on.goal.x * d0, 2);
      behind_off += std::pow(off.behind.x * d0, 2);
      behind_on += std::pow(on.behind.x * d0, 2);
      c0_off += std::pow(off.c0.phi - start.phi, 2);
      c0_on += std::pow(on.c0.phi - start.phi, 2);
    }
  }
  const ev::Scene scene = roomScene();
  ev::ImagePoints seen;
  ev::projectLandmarks(scene, eg::Pose2{}, ev::testing::paperCamera(), seen);
  const double floor = std::sqrt(2.0) * cramerRao(scene, seen.ids, eg::Pose2{})(0);
  auto rms = [runs](double sum) { return std::sqrt(sum / runs); };
  std::printf(
      "sigma = 1 px, %d runs: RMS x 1 m behind the goal %.2f -> %.2f cm, at the goal %.2f -> %.2f cm (floor %.2f cm); "
      "C0's heading %.3f -> %.3f deg\n",
      runs, 100 * rms(behind_off), 100 * rms(behind_on), 100 * rms(goal_off), 100 * rms(goal_on), 100 * floor,
      rms(c0_off) / kDeg, rms(c0_on) / kDeg);
  EXPECT_LE(rms(behind_on), 0.85 * rms(behind_off));
  EXPECT_LE(rms(goal_on), 1.25 * floor);
  EXPECT_LE(rms(goal_on), 1.1 * rms(goal_off));
  EXPECT_LE(rms(c0_on), rms(c0_off));
}

// 20 % outliers in every current image and 1 px noise: an outlier in a keyframe is more than the gate (4 px) from its
// point's reprojection and stays out of the adjustment; the scene is not pulled away. Bound: the goal's RMS lateral
// error no worse than without the refinement (5 runs).
TEST(SceneRefinement, OutliersStayOutOfTheAdjustment) {
  const eg::Pose2 start = kStarts[2];
  const double d0 = std::hypot(start.x, start.z);
  double off2 = 0.0, on2 = 0.0;
  for (int t = 0; t < 5; ++t) {
    const std::uint64_t seed = 700 + static_cast<std::uint64_t>(t);
    const GrowthRun off = growAlongPath(start, 8, 1.0, 0.2, seed, 240, 0);
    const GrowthRun on = growAlongPath(start, 8, 1.0, 0.2, seed, 240, ev::SceneRefinement::kMaxKeyframes);
    ASSERT_TRUE(off.goal_accepted && on.goal_accepted) << t;
    off2 += std::pow(off.goal.x * d0, 2);
    on2 += std::pow(on.goal.x * d0, 2);
  }
  std::printf("20 %% outliers, sigma = 1 px: RMS x at the goal %.2f -> %.2f cm\n", 100 * std::sqrt(off2 / 5),
              100 * std::sqrt(on2 / 5));
  EXPECT_LE(on2, off2);
}

// The adjustment's Jacobians and its gauge: noise-free images along the path, the cameras given at their true poses,
// but the scene perturbed (every point moved by up to 2 % of its distance, C0's heading by 0.5 deg and its direction
// by 0.3 deg). With the target at the origin and |C0| = 1 the optimum is the truth, unique; Levenberg-Marquardt with
// exact Jacobians brings every point and C0 back to it (64 iterations over the 16 refinements). Bound: 1e-7 of d0
// for the points, 1e-8 rad for C0's heading (measured: see the printout).
TEST(SceneRefinement, RestoresAPerturbedSceneToTheTruth) {
  const ev::Scene scene = roomScene();
  const ev::CameraModel cam = ev::testing::paperCamera();
  const eg::Pose2 start = kStarts[1];
  const double d0 = std::hypot(start.x, start.z);
  ev::ImagePoints target;
  ev::projectLandmarks(scene, eg::Pose2{}, cam, target);
  auto frameAt = [&](const eg::Pose2& pose, ev::Correspondences& m) {
    ev::ImagePoints current;
    ev::projectLandmarks(scene, pose, cam, current);
    ev::matchCorrespondences(current, target, m);
  };
  ev::Correspondences m;
  frameAt(start, m);
  ev::Reconstruction rec;
  ASSERT_TRUE(ev::reconstructPlanar(m, cam, {}, rec).accepted());
  ec::Random rng(11, 0);
  for (auto& X : rec.points) X *= 1.0 + rng.uniform(-0.02, 0.02);
  const double beta = std::atan2(rec.initial.z, rec.initial.x) + 0.3 * kDeg;
  rec.initial = eg::Pose2{std::cos(beta), std::sin(beta), rec.initial.phi + 0.5 * kDeg};
  ev::SceneRefinement refinement;
  refinement.reset({}, m, target.ids.size());
  for (int k = 1; k <= 240; ++k) {
    const eg::Pose2 truth = onPath(start, 1.0 - static_cast<double>(k) / 240);
    frameAt(truth, m);
    eg::Pose2 p = scaled(truth, d0);
    refinement.observe(p, m, cam, rec);
  }
  double worst = 0.0;
  for (std::size_t j = 0; j < rec.size(); ++j) {
    const auto& P = scene.landmarks[static_cast<std::size_t>(rec.ids[j])].position;
    worst = std::max(worst, (rec.points[j] - Eigen::Vector3d(P[0], P[1], P[2]) / d0).norm());
  }
  std::printf("perturbed scene after %d refinements: worst point %.2e d0, C0 heading %.2e rad, RMS %.2e px\n",
              refinement.stats().refinements, worst, std::fabs(rec.initial.phi - start.phi),
              refinement.stats().rms_after_px);
  EXPECT_EQ(refinement.stats().refinements, ev::SceneRefinement::kMaxKeyframes);
  EXPECT_LE(worst, 1e-7);
  EXPECT_NEAR(rec.initial.phi, start.phi, 1e-8);
  EXPECT_NEAR(rec.initial.x, start.x / d0, 1e-8);
  EXPECT_NEAR(rec.initial.z, start.z / d0, 1e-8);
}

TEST(SceneRefinement, OptionsAreValidated) {
  ev::RefinementOptions bad;
  bad.keyframes = ev::SceneRefinement::kMaxKeyframes + 1;
  EXPECT_THROW(bad.validate(), std::invalid_argument);
  bad = ev::RefinementOptions{};
  bad.min_spacing = -0.1;
  EXPECT_THROW(bad.validate(), std::invalid_argument);
  bad = ev::RefinementOptions{};
  bad.threshold_px = 0.0;
  EXPECT_THROW(bad.validate(), std::invalid_argument);
  bad = ev::RefinementOptions{};
  bad.iterations = 0;
  EXPECT_THROW(bad.validate(), std::invalid_argument);
  EXPECT_THROW(ev::SceneRefinement().reset(bad, ev::Correspondences{}, 0), std::invalid_argument);
}
