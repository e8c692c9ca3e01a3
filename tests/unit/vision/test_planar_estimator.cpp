// EpipoleEstimator with `planar` and `planar_ransac` on the room scene (scenes/default.yaml's landmarks) at
// the Fig. 2 paths' poses: exact without noise, and against fm_8point and usac_accurate under noise and
// outliers. The contract tests (flags, branch, degeneracy, too few points) run every method, these
// included, in test_epipole_estimator.cpp. Fixed seeds; 100 trials per distance.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "episervo/geometry/epipoles.h"
#include "episervo/vision/epipole_estimator.h"
#include "room_trials.h"

namespace ev = episervo::vision;
namespace eg = episervo::geometry;
using namespace ev::testing;

namespace {

const double kDistances[] = {1.0, 2.0, 4.0, 6.0, 10.0};  // [m] from the target

ev::EstimatorOptions optionsFor(const std::string& method, double threshold_px = 1.0) {
  ev::EstimatorOptions o;
  o.method = method;
  o.ransac_threshold_px = threshold_px;
  o.min_parallax_ratio = 2.5;  // the scenario's default
  return o;
}

struct Quantiles {
  double ecx_median, ecx_p90, etx_median, etx_p90;
};
Quantiles quantiles(const BearingErrors& b) {
  return {quantileOf(b.ecx_deg, 0.5), quantileOf(b.ecx_deg, 0.9), quantileOf(b.etx_deg, 0.5),
          quantileOf(b.etx_deg, 0.9)};
}

/// One row of the README's table: median and 90th percentile of the e_cx and e_tx bearing errors [deg].
std::string row(const char* name, const Quantiles& q, const BearingErrors& b) {
  char buffer[160];
  std::snprintf(buffer, sizeof buffer, "%s %.2f / %.2f, %.2f / %.2f (%d of %d accepted)", name, q.ecx_median, q.ecx_p90,
                q.etx_median, q.etx_p90, b.accepted, b.trials);
  return buffer;
}

}  // namespace

// Noise-free: eq. (5) to <= 1e-6 px (measured ~1e-10), with and without the refinement, at every Fig. 2
// distance, every point an inlier, and the estimate accepted except where the room's geometry leaves no
// parallax the degeneracy test can see (none here).
TEST(PlanarEstimator, NoiseFreeMatchesAnalyticEpipoles) {
  const ev::CameraModel camera = paperCamera();
  for (const std::string method : {"planar", "planar_ransac"}) {
    for (bool refine : {true, false}) {
      ev::EstimatorOptions options = optionsFor(method);
      options.refine = refine;
      ev::EpipoleEstimator estimator(options);
      double worst = 0.0;
      for (double d : kDistances) {
        for (const eg::Pose2& pose : fig2PosesAt(d)) {
          ev::Correspondences m;
          makeCorrespondences(roomScene(), pose, camera, m);
          ev::EpipoleEstimate e;
          const ev::EstimatorStats s = estimator.estimate(m, camera, e);
          ASSERT_TRUE(s.accepted()) << method << " d " << d << ": " << s.refusalReason();
          EXPECT_EQ(s.inliers, m.size());
          EXPECT_LT(s.sampson_rms_px, 1e-9);
          const eg::Epipoles a = eg::analyticEpipoles(pose, kAlpha);
          worst = std::max({worst, std::fabs(e.epipoles.ecx - a.ecx), std::fabs(e.epipoles.etx - a.etx)});
          EXPECT_LT((e.F * e.epipole_current).norm(), 1e-12);
          const eg::Branch truth = eg::analyticBranch(pose);
          EXPECT_EQ(e.branch.current_behind_target, truth.current_behind_target);
          EXPECT_EQ(e.branch.target_in_front, truth.target_in_front);
        }
      }
      EXPECT_LT(worst, 1e-6) << method << " refine " << refine;
      RecordProperty(std::string("worst_px_") + method + (refine ? "" : "_unrefined"), formatted(worst));
    }
  }
}

// The measurement, on the room scene (55-66 points): sigma on both images, 100 trials per distance and
// sigma. The planar model has 3 degrees of freedom where the 8-point F has 7, and its refinement minimises the
// Sampson distance: at sigma = 0.5 and 1 px its median and 90th-percentile bearing errors are at most half
// the 8-point ones at every distance (measured ratios 0.02-0.40, the largest at 6-10 m; the older
// linear fit gave 0.25-0.4), and the medians at sigma = 2 px too.
// At sigma = 2 px and 1 m the frames are near-degenerate (a homography explains them; >= 85 % refused, for
// every method), so only the medians are compared there. usac_accurate (threshold 3 sigma) and the linear fit
// alone (refine = false, the older measurement) are measured for the README's table, not asserted.
TEST(PlanarEstimator, SmallerErrorThanTheEightPointUnderNoise) {
  for (double sigma : {0.5, 1.0, 2.0}) {
    for (double d : kDistances) {
      std::vector<ev::EpipoleEstimator> estimators;
      estimators.emplace_back(optionsFor("planar"));
      estimators.emplace_back(optionsFor("fm_8point"));
      estimators.emplace_back(optionsFor("usac_accurate", 3.0 * sigma));
      ev::EstimatorOptions linear = optionsFor("planar");
      linear.refine = false;
      estimators.emplace_back(linear);
      const std::vector<BearingErrors> r = roomTrials(d, sigma, 0.0, 100, estimators, 7);
      const Quantiles planar = quantiles(r[0]), eight = quantiles(r[1]), usac = quantiles(r[2]);
      std::printf("sigma %.1f px, %4.1f m: %s | %s | %s | %s\n", sigma, d, row("planar", planar, r[0]).c_str(),
                  row("fm_8point", eight, r[1]).c_str(), row("usac_accurate", usac, r[2]).c_str(),
                  row("planar linear", quantiles(r[3]), r[3]).c_str());
      const std::string where = "sigma " + formatted(sigma) + " d " + formatted(d);
      RecordProperty("planar_" + where, row("", planar, r[0]));
      RecordProperty("fm_8point_" + where, row("", eight, r[1]));
      RecordProperty("usac_accurate_" + where, row("", usac, r[2]));
      RecordProperty("planar_linear_" + where, row("", quantiles(r[3]), r[3]));
      ASSERT_EQ(r[0].ecx_deg.size(), 100u) << where;  // a model in every trial
      EXPECT_LE(planar.ecx_median, 0.5 * eight.ecx_median) << where;
      EXPECT_LE(planar.etx_median, 0.5 * eight.etx_median) << where;
      if (sigma == 2.0 && d == 1.0) {
        EXPECT_LE(r[0].accepted, 15) << where;
        EXPECT_LE(r[1].accepted, 15) << where;
        continue;
      }
      EXPECT_LE(planar.ecx_p90, 0.5 * eight.ecx_p90) << where;
      EXPECT_LE(planar.etx_p90, 0.5 * eight.etx_p90) << where;
    }
  }
}

// 20 % outliers and sigma = 1 px on the room scene: planar_ransac (threshold 3 px = 3 sigma of the Sampson
// distance, cheirality with the believed K) against usac_accurate as the outlier scenarios use it (threshold
// 2 px; with `refit_threshold_px` = 3 too, measured only), and against the oracle: `planar` on the true inliers
// alone. Measured: within 1.05x (median) and 1.24x (90th percentile) of the oracle, at most 0.45x
// usac_accurate's errors. Bounds: 1.3x and 1.6x of the oracle (as for the refit of the F methods), 0.6x
// usac_accurate; and no more refusals than the oracle's (+5 trials: the inliers differ by the outliers kept).
TEST(PlanarEstimator, RobustVariantWithTwentyPercentOutliers) {
  for (double d : kDistances) {
    std::vector<ev::EpipoleEstimator> estimators;
    estimators.emplace_back(optionsFor("planar_ransac", 3.0));
    estimators.emplace_back(optionsFor("usac_accurate", 2.0));
    ev::EstimatorOptions refit = optionsFor("usac_accurate", 2.0);
    refit.refit_threshold_px = 3.0;
    estimators.emplace_back(refit);
    estimators.emplace_back(optionsFor("planar"));  // sees the true inliers only
    const std::vector<BearingErrors> r = roomTrials(d, 1.0, 0.2, 100, estimators, 11, /*oracle=*/3);
    const Quantiles robust = quantiles(r[0]), usac = quantiles(r[1]), usac_refit = quantiles(r[2]),
                    oracle = quantiles(r[3]);
    std::printf("20%% outliers, %4.1f m: %s | %s | %s | %s\n", d, row("planar_ransac", robust, r[0]).c_str(),
                row("usac_accurate", usac, r[1]).c_str(), row("usac_accurate+refit", usac_refit, r[2]).c_str(),
                row("oracle", oracle, r[3]).c_str());
    const std::string where = "d " + formatted(d);
    RecordProperty("planar_ransac_" + where, row("", robust, r[0]));
    RecordProperty("usac_accurate_" + where, row("", usac, r[1]));
    RecordProperty("usac_accurate_refit_" + where, row("", usac_refit, r[2]));
    RecordProperty("oracle_" + where, row("", oracle, r[3]));
    EXPECT_LE(robust.ecx_median, 1.3 * oracle.ecx_median) << where;
    EXPECT_LE(robust.etx_median, 1.3 * oracle.etx_median) << where;
    EXPECT_LE(robust.ecx_p90, 1.6 * oracle.ecx_p90) << where;
    EXPECT_LE(robust.etx_p90, 1.6 * oracle.etx_p90) << where;
    EXPECT_LE(robust.ecx_median, 0.6 * usac.ecx_median) << where;
    EXPECT_LE(robust.etx_median, 0.6 * usac.etx_median) << where;
    EXPECT_LE(robust.ecx_p90, 0.6 * usac.ecx_p90) << where;
    EXPECT_LE(robust.etx_p90, 0.6 * usac.etx_p90) << where;
    EXPECT_GE(r[0].accepted, r[3].accepted - 5) << where;
  }
}

// Table I's focal-length errors: the true camera at 4 or 8 mm (alpha = 400, 800 px), the controller
// believing 6 mm (600 px). The planar F needs no K: the same F whatever K is believed, and eq. (5) with the
// TRUE alpha; planar_ransac's cheirality test uses the believed K, and keeps every true point (noise-free).
TEST(PlanarEstimator, WrongBelievedFocalLength) {
  const ev::CameraModel believed = paperCamera();
  for (double alpha : {400.0, 800.0}) {
    const ev::CameraModel camera(alpha, alpha, kWidth, kHeight);
    for (const std::string method : {"planar", "planar_ransac"}) {
      ev::EpipoleEstimator estimator(optionsFor(method));
      for (double d : kDistances) {
        for (const eg::Pose2& pose : fig2PosesAt(d)) {
          ev::Correspondences m;
          makeCorrespondences(roomScene(), pose, camera, m);
          ev::EpipoleEstimate with_true_k, with_believed_k;
          estimator.estimate(m, camera, with_true_k);
          const ev::EstimatorStats s = estimator.estimate(m, believed, with_believed_k);
          ASSERT_TRUE(s.accepted()) << method << " alpha " << alpha << " d " << d << ": " << s.refusalReason();
          EXPECT_EQ(s.inliers, m.size());
          if (method == "planar") {
            EXPECT_EQ(with_true_k.F, with_believed_k.F);
          }
          const eg::Epipoles a = eg::analyticEpipoles(pose, alpha);
          EXPECT_NEAR(with_believed_k.epipoles.ecx, a.ecx, 1e-6);
          EXPECT_NEAR(with_believed_k.epipoles.etx, a.etx, 1e-6);
          const eg::Branch truth = eg::analyticBranch(pose);
          EXPECT_EQ(with_believed_k.branch.current_behind_target, truth.current_behind_target);
          EXPECT_EQ(with_believed_k.branch.target_in_front, truth.target_in_front);
        }
      }
    }
  }
}
