// The planar-motion fundamental matrix (planar_fundamental.h): the pattern, the minimal and linear
// solvers, the Sampson distance and its refinement, the relative pose and cheirality, RANSAC.
//
// Ground truth: F = K^-T [t]x R K^-1 from ViSP's frames (geometry::cameraPoseInWorld: X_t = R X_c + t)
// and the epipoles of eq. (5) (geometry::analyticEpipoles). Points are centred pixels. Fixed seeds.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/LU>

#include "episervo/geometry/epipoles.h"
#include "episervo/geometry/pose.h"
#include "episervo/vision/planar_fundamental.h"
#include "room_trials.h"
#include "vision_fixtures.h"

namespace ev = episervo::vision;
namespace eg = episervo::geometry;
using episervo::common::Random;
using namespace episervo::vision::testing;

namespace {

/// X_t = R X_c + t: the current camera's pose in the target (world) frame.
struct TruePose {
  Eigen::Matrix3d R;
  Eigen::Vector3d t;
};
TruePose truePose(const eg::Pose2& pose) {
  const vpHomogeneousMatrix wMc = eg::cameraPoseInWorld(pose);
  TruePose p;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) p.R(r, c) = wMc[r][c];
    p.t(r) = wMc[r][3];
  }
  return p;
}

/// F = K^-T [t]x R K^-1 in centred pixels, K = diag(alpha, alpha, 1), unit Frobenius norm.
Eigen::Matrix3d trueCentredF(const eg::Pose2& pose, double alpha) {
  const TruePose p = truePose(pose);
  Eigen::Matrix3d tx;
  tx << 0.0, -p.t.z(), p.t.y(), p.t.z(), 0.0, -p.t.x(), -p.t.y(), p.t.x(), 0.0;
  const Eigen::Matrix3d Kinv = Eigen::Vector3d(1.0 / alpha, 1.0 / alpha, 1.0).asDiagonal();
  const Eigen::Matrix3d F = Kinv * tx * p.R * Kinv;
  return F / F.norm();
}

/// Centred correspondences of a scene seen from the target and from \p pose by \p camera.
struct Centred {
  std::vector<Eigen::Vector2d> current, target;
  ev::Correspondences matches;  // absolute pixels, with is_outlier
  ev::PlanarPoints points() const { return {current.data(), target.data(), current.size()}; }
};
Centred centredCorrespondences(const ev::Scene& scene, const eg::Pose2& pose, const ev::CameraModel& camera,
                               double sigma_px = 0.0, double outlier_ratio = 0.0, Random* rng = nullptr) {
  Centred c;
  makeCorrespondences(scene, pose, camera, c.matches);
  if (rng) {
    ev::addPixelNoise(c.matches.target, sigma_px, *rng);
    ev::corruptCurrentPoints(c.matches, {sigma_px, outlier_ratio}, camera, *rng);
  }
  for (std::size_t i = 0; i < c.matches.size(); ++i) {
    c.current.push_back(camera.toCentred(c.matches.current[i]));
    c.target.push_back(camera.toCentred(c.matches.target[i]));
  }
  return c;
}

/// |f - f_true| up to the sign of f (both unit vectors).
double distanceUpToSign(const Eigen::Vector4d& f, const Eigen::Vector4d& f_true) {
  return std::min((f - f_true).norm(), (f + f_true).norm());
}

Eigen::Vector4d patternOf(const Eigen::Matrix3d& F) {
  const Eigen::Vector4d f(F(0, 1), F(1, 0), F(1, 2), F(2, 1));
  return f.normalized();
}

/// Sum of squared Sampson distances.
double sampsonCost(const ev::PlanarFundamental& m, const ev::PlanarPoints& p) {
  double sum = 0.0;
  for (std::size_t i = 0; i < p.size; ++i) sum += ev::planarSampsonSquared(m, p.current[i], p.target[i]);
  return sum;
}

}  // namespace

// The lead's derivation, checked against ViSP's frames: for any planar pose and any focal length,
// F = K^-T [t]x R_y K^-1 has exact zeros outside (0,1), (1,0), (1,2), (2,1), and -c/b, -d/a are eq. (5).
TEST(PlanarFundamental, PatternAndEpipolesOfPlanarMotion) {
  Random rng(101, 0);
  for (double alpha : {400.0, 600.0, 900.0}) {
    for (int trial = 0; trial < 50; ++trial) {
      const eg::Pose2 pose{rng.uniform(-8.0, 8.0), rng.uniform(-25.0, -0.5), rng.uniform(-1.2, 1.2)};
      const Eigen::Matrix3d F = trueCentredF(pose, alpha);
      for (const auto& rc : {std::pair<int, int>{0, 0}, {0, 2}, {1, 1}, {2, 0}, {2, 2}})
        EXPECT_LT(std::fabs(F(rc.first, rc.second)), 1e-15) << rc.first << rc.second;
      ev::PlanarFundamental m;
      m.f = patternOf(F);
      const eg::Epipoles e = eg::analyticEpipoles(pose, alpha);
      EXPECT_NEAR(m.ecx(), e.ecx, 1e-9 * (1.0 + std::fabs(e.ecx)));
      EXPECT_NEAR(m.etx(), e.etx, 1e-9 * (1.0 + std::fabs(e.etx)));
      EXPECT_LT((m.centred() - F).norm(), 1e-12);              // the pattern holds the whole matrix
      EXPECT_LT(std::fabs(m.centred().determinant()), 1e-15);  // rank 2 by construction
    }
  }
  // An epipole at infinity (baseline along the image rows: b = 0) is +-inf, not NaN.
  ev::PlanarFundamental sideways;
  sideways.f = patternOf(trueCentredF({4.0, 0.0, 0.0}, 600.0));
  EXPECT_TRUE(std::isinf(sideways.ecx()));
  EXPECT_TRUE(std::isinf(sideways.etx()));
}

// The absolute-pixel matrix satisfies x_t^T F x_c = 0 for absolute (u, v, 1).
TEST(PlanarFundamental, AbsoluteMatrixIsTheCentredOneMoved) {
  const ev::CameraModel camera = paperCamera();
  Random rng(3, 0);
  const ev::Scene scene = randomScene(40, rng);
  const eg::Pose2 pose{-3.0, -8.0, -30.0 * kDeg};
  const Centred c = centredCorrespondences(scene, pose, camera);
  ev::PlanarFundamental m;
  m.f = patternOf(trueCentredF(pose, kAlpha));
  const Eigen::Matrix3d F = m.absolute({camera.u0(), camera.v0()});
  for (std::size_t i = 0; i < c.matches.size(); ++i) {
    const Eigen::Vector3d xc(c.matches.current[i].x(), c.matches.current[i].y(), 1.0);
    const Eigen::Vector3d xt(c.matches.target[i].x(), c.matches.target[i].y(), 1.0);
    const Eigen::Vector3d l = F * xc;
    EXPECT_LT(std::fabs(xt.dot(l)) / l.head<2>().norm(), 1e-9);  // distance to the epipolar line [px]
  }
}

// Three exact correspondences fix f; every other point of the scene then lies on its epipolar line.
// Three points on the horizon (v = 0: rows of zeros) fix nothing.
TEST(PlanarFundamental, MinimalSolverIsExact) {
  const ev::CameraModel camera = paperCamera();
  Random rng(7, 0);
  int solved = 0;
  for (int trial = 0; trial < 100; ++trial) {
    const ev::Scene scene = randomScene(30, rng);
    const eg::Pose2 pose = randomPoseBehind(rng, -20.0, -4.0, 3.0);
    const Centred c = centredCorrespondences(scene, pose, camera);
    ASSERT_GE(c.current.size(), 3u);
    ev::PlanarFundamental m;
    if (!ev::solvePlanarMinimal(c.current.data(), c.target.data(), ev::planarNormalisingScale(c.points()), m)) continue;
    ++solved;
    EXPECT_LT(distanceUpToSign(m.f, patternOf(trueCentredF(pose, kAlpha))), 1e-9);
    const eg::Epipoles e = eg::analyticEpipoles(pose, kAlpha);
    EXPECT_NEAR(m.ecx(), e.ecx, 1e-6);
    EXPECT_NEAR(m.etx(), e.etx, 1e-6);
    for (std::size_t i = 3; i < c.current.size(); ++i)
      EXPECT_LT(ev::planarSampsonSquared(m, c.current[i], c.target[i]), 1e-12);
  }
  EXPECT_GE(solved, 99);  // a random sample is degenerate with probability 0
  const Eigen::Vector2d horizon_c[3] = {{-100.0, 0.0}, {20.0, 0.0}, {150.0, 0.0}};
  const Eigen::Vector2d horizon_t[3] = {{-120.0, 0.0}, {25.0, 0.0}, {170.0, 0.0}};
  ev::PlanarFundamental m;
  EXPECT_FALSE(ev::solvePlanarMinimal(horizon_c, horizon_t, 0.01, m));
}

// Noise-free, the linear fit (and its refinement) recovers eq. (5) to far below 1e-6 px on the room
// scene at the Fig. 2 paths' poses, and with a true focal length the fit is never told (400 and 900 px).
TEST(PlanarFundamental, LinearFitIsExactWithoutNoise) {
  ev::PlanarWorkspace workspace;
  double worst = 0.0;
  for (double alpha : {kAlpha, 400.0, 900.0}) {
    const ev::CameraModel camera(alpha, alpha, kWidth, kHeight);
    for (double d : {1.0, 2.0, 4.0, 6.0, 10.0}) {
      for (const eg::Pose2& pose : fig2PosesAt(d)) {
        const Centred c = centredCorrespondences(roomScene(), pose, camera);
        ASSERT_GE(c.current.size(), 20u);
        const eg::Epipoles e = eg::analyticEpipoles(pose, alpha);
        ev::PlanarFundamental m;
        ASSERT_TRUE(ev::fitPlanarLinear(c.points(), m));
        worst = std::max({worst, std::fabs(m.ecx() - e.ecx), std::fabs(m.etx() - e.etx)});
        EXPECT_LT(ev::refinePlanarSampson(c.points(), m, workspace), 1e-9);
        worst = std::max({worst, std::fabs(m.ecx() - e.ecx), std::fabs(m.etx() - e.etx)});
      }
    }
  }
  EXPECT_LT(worst, 1e-6);
  RecordProperty("worst_px", formatted(worst));
  // All points on the horizon: every f fits, the fit refuses.
  std::vector<Eigen::Vector2d> c, t;
  for (int i = 0; i < 10; ++i) {
    c.emplace_back(-200.0 + 40.0 * i, 0.0);
    t.emplace_back(-220.0 + 44.0 * i, 0.0);
  }
  ev::PlanarFundamental m;
  EXPECT_FALSE(ev::fitPlanarLinear({c.data(), t.data(), c.size()}, m));
  EXPECT_FALSE(ev::fitPlanarLinear({c.data(), t.data(), 2}, m));
}

// planarSampsonSquared is the general Sampson distance r^2 / (|(F x_c)_12|^2 + |(F^T x_t)_12|^2) of the
// 3x3 matrix, on arbitrary (noisy, wrong) correspondences.
TEST(PlanarFundamental, SampsonDistanceIsTheGeneralOne) {
  Random rng(11, 0);
  for (int trial = 0; trial < 200; ++trial) {
    ev::PlanarFundamental m;
    m.f = Eigen::Vector4d(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)).normalized();
    const Eigen::Vector2d c(rng.uniform(-320, 320), rng.uniform(-240, 240)),
        t(rng.uniform(-320, 320), rng.uniform(-240, 240));
    const Eigen::Matrix3d F = m.centred();
    const Eigen::Vector3d xc(c.x(), c.y(), 1.0), xt(t.x(), t.y(), 1.0);
    const double r = xt.dot(F * xc);
    const double g2 = (F * xc).head<2>().squaredNorm() + (F.transpose() * xt).head<2>().squaredNorm();
    EXPECT_NEAR(ev::planarSampsonSquared(m, c, t), r * r / g2, 1e-9 * r * r / g2);
  }
}

// Under noise (sigma = 1 px on both images, room scene), the refinement lowers the Sampson cost of the
// linear fit and ends at a local minimum: no small step on the unit sphere, in any of 8 tangent
// directions, lowers it further (checks the Gauss-Newton derivatives).
TEST(PlanarFundamental, RefinementReachesASampsonMinimum) {
  const ev::CameraModel camera = paperCamera();
  ev::PlanarWorkspace workspace;
  Random rng(17, 0);
  for (double d : {2.0, 4.0, 10.0}) {
    for (const eg::Pose2& pose : fig2PosesAt(d)) {
      const Centred c = centredCorrespondences(roomScene(), pose, camera, 1.0, 0.0, &rng);
      ev::PlanarFundamental linear, refined;
      ASSERT_TRUE(ev::fitPlanarLinear(c.points(), linear));
      refined = linear;
      const double rms = ev::refinePlanarSampson(c.points(), refined, workspace);
      const double cost = sampsonCost(refined, c.points());
      EXPECT_NEAR(rms, std::sqrt(cost / static_cast<double>(c.current.size())), 1e-12);
      EXPECT_LT(cost, sampsonCost(linear, c.points()));
      // The pixel-unit f has entries of very different sizes (a, b ~ 1/alpha^2, c, d ~ 1/alpha): perturb
      // each entry relatively.
      for (int k = 0; k < 8; ++k) {
        ev::PlanarFundamental moved = refined;
        const double sign = (k % 2) ? -1.0 : 1.0;
        moved.f(k / 2) *= 1.0 + sign * 1e-4;
        moved.f.normalize();
        EXPECT_GE(sampsonCost(moved, c.points()), cost * (1.0 - 1e-12)) << "direction " << k;
      }
    }
  }
}

// The closed-form relative pose: theta and t of ViSP's frames (t: the current centre in the target frame),
// every exact point in front of both cameras; a correspondence swapped with another one's mirror image
// (the current point reflected through the epipole) triangulates behind. With a believed focal length off
// by 1/6 (500 px for 600), the baseline direction is off by less than 15 deg and the points stay in front.
TEST(PlanarFundamental, RelativePoseAndCheirality) {
  const ev::CameraModel camera = paperCamera();
  Random rng(23, 0);
  for (int trial = 0; trial < 50; ++trial) {
    const ev::Scene scene = randomScene(60, rng);
    const eg::Pose2 pose = randomPoseBehind(rng, -20.0, -4.0, 3.0);
    const Centred c = centredCorrespondences(scene, pose, camera);
    ev::PlanarFundamental m;
    ASSERT_TRUE(ev::fitPlanarLinear(c.points(), m));
    const TruePose truth = truePose(pose);
    std::vector<std::uint8_t> front(c.current.size());
    ev::PlanarMotion motion;
    EXPECT_EQ(ev::planarRelativePose(m, {kAlpha, kAlpha}, c.points(), nullptr, motion, front.data()), c.current.size());
    EXPECT_LT((motion.R() - truth.R).norm(), 1e-9);
    EXPECT_LT((motion.t - truth.t.normalized()).norm(), 1e-9);
    EXPECT_TRUE(std::all_of(front.begin(), front.end(), [](std::uint8_t f) { return f == 1; }));
    // A point reflected through the current epipole (moves towards it instead of away): behind.
    const Eigen::Vector2d ec(m.ecx(), 0.0);
    const Eigen::Vector2d mirrored = 2.0 * ec - c.current[0];
    EXPECT_LT(ev::planarCheirality(motion, {kAlpha, kAlpha}, mirrored, c.target[0]), 1);

    ev::PlanarMotion believed;
    EXPECT_EQ(ev::planarRelativePose(m, {500.0, 500.0}, c.points(), nullptr, believed), c.current.size());
    EXPECT_LT(std::acos(std::min(1.0, believed.t.dot(truth.t.normalized()))), 15.0 * kDeg);
  }
}

// RANSAC on the room scene without noise and with 20 % outliers (threshold 1 px): every true point is an
// inlier, and an outlier survives only if it lies by chance within 1 px (Sampson) of its epipolar line and
// in front of both cameras: about 2 x 1.4 x 600 / (640 x 480) / 2 = 0.3 % of them (measured: 7 of 6 440,
// bound 1 %). Where none survived, the model is exact. One that did pulls the model by its lever: 0.1-0.7 px
// beyond 1 m, 8.6 px (0.82 deg of bearing) at 1 m, where few near points hold the epipole; bound 2 deg, below
// what sigma = 1 px noise alone costs there (90th percentile 2.7 deg, PlanarEstimator tests). The same input
// gives the same output.
TEST(PlanarFundamental, RansacFindsTheExactModelAmongOutliers) {
  const ev::CameraModel camera = paperCamera();
  ev::PlanarRansacOptions options;
  options.threshold_px = 1.0;
  options.cheirality = {kAlpha, kAlpha};
  ev::PlanarWorkspace workspace;
  Random rng(29, 0);
  std::size_t outliers = 0, kept = 0, exact_frames = 0;
  double worst_exact = 0.0, worst_kept = 0.0;
  for (double d : {1.0, 2.0, 4.0, 6.0, 10.0}) {
    for (const eg::Pose2& pose : fig2PosesAt(d)) {
      for (int k = 0; k < 40; ++k) {
        const Centred c = centredCorrespondences(roomScene(), pose, camera, 0.0, 0.2, &rng);
        ev::PlanarFundamental m;
        const ev::PlanarRansacStats stats = ev::ransacPlanar(c.points(), options, workspace, m);
        ASSERT_TRUE(stats.success);
        EXPECT_GE(stats.iterations, options.min_iterations);
        std::size_t kept_here = 0;
        for (std::size_t i = 0; i < c.current.size(); ++i) {
          if (!c.matches.is_outlier[i]) {
            EXPECT_EQ(workspace.inliers[i], 1) << "true point " << i << " at d " << d;
            continue;
          }
          ++outliers;
          kept_here += workspace.inliers[i];
        }
        kept += kept_here;
        const eg::Epipoles e = eg::analyticEpipoles(pose, kAlpha);
        const double error = std::max(std::fabs(m.ecx() - e.ecx), std::fabs(m.etx() - e.etx));
        if (kept_here == 0) {
          ++exact_frames;
          worst_exact = std::max(worst_exact, error);
          EXPECT_LE(stats.inlier_rms_px, 1e-6);
        } else {
          worst_kept = std::max(worst_kept, std::max(bearingErrorDeg(m.ecx(), e.ecx), bearingErrorDeg(m.etx(), e.etx)));
        }
      }
    }
  }
  EXPECT_LT(worst_exact, 1e-6);
  EXPECT_LT(worst_kept, 2.0);
  EXPECT_LE(kept, outliers / 100);
  EXPECT_GE(exact_frames, 500u);
  RecordProperty("outliers_kept", std::to_string(kept) + " of " + std::to_string(outliers));
  RecordProperty("worst_deg_with_a_kept_outlier", formatted(worst_kept));

  const Centred c = centredCorrespondences(roomScene(), fig2PosesAt(2.0)[0], camera, 1.0, 0.2, &rng);
  ev::PlanarFundamental a, b;
  const ev::PlanarRansacStats sa = ev::ransacPlanar(c.points(), options, workspace, a);
  const std::vector<std::uint8_t> inliers_a = workspace.inliers;
  const ev::PlanarRansacStats sb = ev::ransacPlanar(c.points(), options, workspace, b);
  EXPECT_EQ(a.f, b.f);
  EXPECT_EQ(inliers_a, workspace.inliers);
  EXPECT_EQ(sa.iterations, sb.iterations);
  // Fewer than 3 points: no model, no crash.
  EXPECT_FALSE(ev::ransacPlanar({c.current.data(), c.target.data(), 2}, options, workspace, a).success);
  EXPECT_EQ(workspace.inliers.size(), 2u);
}
