// epipoles.source: images: features detected in rendered images and matched (app/feature_camera.h,
// vision/features.h), on the textured room (scenes/room_textured.yaml) and the repetitive default room.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <string>

#include "episervo/app/feature_camera.h"
#include "episervo/geometry/epipoles.h"
#include "episervo/io/scene_yaml.h"
#include "episervo/sim/resection_handover.h"
#include "episervo/sim/scenario.h"
#include "episervo/vision/camera.h"
#include "episervo/vision/epipole_estimator.h"
#include "episervo/vision/planar_reconstruction.h"

namespace {

namespace es = episervo;
const std::string kSource = EPISERVO_SOURCE_DIR;

es::sim::Scenario imagesScenario() {
  es::sim::Scenario sc;
  sc.epipoles.source = es::sim::EpipolesConfig::Source::Images;
  sc.epipoles.estimator.method = "planar_ransac";
  return sc;
}

// The camera is deterministic (OSMesa's output is), and so its matches: a run can be repeated.
TEST(FeatureCamera, SamePoseTwiceGivesTheSameMatches) {
  const es::vision::Scene scene = es::io::loadScene(kSource + "/scenes/room_textured.yaml");
  const es::sim::Scenario sc = imagesScenario();
  auto camera = es::app::makeRenderedFeatureCamera(sc, scene);
  es::vision::Correspondences a, b;
  es::sim::FeatureFrameStats sa, sb;
  const es::geometry::Pose2 pose{-3.0, -8.0, -30.0 * M_PI / 180.0};
  camera->match(pose, a, sa);
  camera->match(pose, b, sb);
  camera->match(pose, b, sb);
  EXPECT_EQ(sa.features, sb.features);
  EXPECT_EQ(sa.matches, sb.matches);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a.ids[i], b.ids[i]);
    EXPECT_EQ(a.current[i], b.current[i]);
    if (i > 0) {
      EXPECT_LT(a.ids[i - 1], a.ids[i]);  // increasing target feature ids
    }
    EXPECT_EQ(a.target[i], camera->targetFeatures()[static_cast<std::size_t>(a.ids[i])]);
  }
  EXPECT_EQ(camera->targetFeatures().size(), static_cast<std::size_t>(sc.features.max_features));
  EXPECT_EQ(sa.features, sc.features.max_features);
  EXPECT_GE(sa.matches, 50);
}

/// The epipoles of one rendered pair (target at the origin, current at \p pose) from its matched features,
/// by planar_ransac with the true K, against eq. (5). Angles atan(e / alpha_x) [deg].
struct PairResult {
  int matches = 0, inliers = 0;
  double true_share = -1.0;
  bool accepted = false;
  double ecx_error_deg = 0.0, etx_error_deg = 0.0;
};

PairResult estimatePair(const std::string& scene_file, const es::geometry::Pose2& pose,
                        es::vision::FeatureDetector detector = es::vision::FeatureDetector::Orb) {
  const es::vision::Scene scene = es::io::loadScene(kSource + "/scenes/" + scene_file);
  es::sim::Scenario sc = imagesScenario();
  sc.features.detector = detector;
  auto camera = es::app::makeRenderedFeatureCamera(sc, scene);
  es::vision::Correspondences m;
  es::sim::FeatureFrameStats stats;
  camera->match(pose, m, stats);
  const es::vision::CameraModel K(sc.camera.alphaX(), sc.camera.alphaY(), sc.camera.image_size_px[0],
                                  sc.camera.image_size_px[1]);
  es::vision::EpipoleEstimator estimator(sc.epipoles.estimator);
  es::vision::EpipoleEstimate e;
  const es::vision::EstimatorStats st = estimator.estimate(m, K, e);
  PairResult r;
  r.matches = stats.matches;
  r.inliers = static_cast<int>(st.inliers);
  r.accepted = st.accepted();
  int good = 0, n = 0;
  for (std::size_t i = 0; i < m.size(); ++i) {
    if (!e.inliers[i]) continue;
    ++n;
    good += m.is_outlier[i] ? 0 : 1;
  }
  r.true_share = n ? double(good) / n : -1.0;
  const es::geometry::Epipoles truth = es::geometry::analyticEpipoles(pose, sc.camera.alphaX());
  const double a = sc.camera.alphaX(), deg = 180.0 / M_PI;
  r.ecx_error_deg = std::fabs(std::atan(e.epipoles.ecx / a) - std::atan(truth.ecx / a)) * deg;
  r.etx_error_deg = std::fabs(std::atan(e.epipoles.etx / a) - std::atan(truth.etx / a)) * deg;
  return r;
}

constexpr double kDeg = M_PI / 180.0;

// The bounds: the robust estimator's error at sigma = 1 px on the room's 66 landmarks is 0.11-0.24 deg (median)
// and 0.3-0.65 deg (90th percentile) at 4-10 m (README, The planar-motion estimator). ORB's corners lie on the
// pixel grid of their pyramid level (up to 1.2^7 px at full resolution) and matched features spread over the
// image like the landmarks: within 8.5 m of the target, 0.5 deg. SIFT's sub-pixel keypoints: 0.1 deg at every
// Fig. 2 start (measured 0.006-0.052 deg). The depth check's verdict: at least 95 % of the inliers true.
TEST(RenderedPairs, OrbEpipolesAgreeWithTheAnalyticOnesWithinEightMetres) {
  for (const es::geometry::Pose2& p : {es::geometry::Pose2{-3, -8, -30 * kDeg}, es::geometry::Pose2{-1, -4, -10 * kDeg},
                                       es::geometry::Pose2{0.5, -2, 5 * kDeg}}) {
    const PairResult r = estimatePair("room_textured.yaml", p);
    SCOPED_TRACE(testing::Message() << "pose (" << p.x << ", " << p.z << ", " << p.phi / kDeg << ")");
    ASSERT_TRUE(r.accepted);
    EXPECT_GE(r.inliers, 50);
    EXPECT_GE(r.true_share, 0.95);
    EXPECT_LE(r.ecx_error_deg, 0.5);
    EXPECT_LE(r.etx_error_deg, 0.5);
  }
}

TEST(RenderedPairs, SiftEpipolesAgreeWithTheAnalyticOnesAtEveryFig2Start) {
  for (const es::geometry::Pose2& p :
       {es::geometry::Pose2{-3, -8, -30 * kDeg}, es::geometry::Pose2{-4, -14, 0}, es::geometry::Pose2{7, -18, 9 * kDeg},
        es::geometry::Pose2{-7, -20, -12 * kDeg}}) {
    const PairResult r = estimatePair("room_textured.yaml", p, es::vision::FeatureDetector::Sift);
    SCOPED_TRACE(testing::Message() << "pose (" << p.x << ", " << p.z << ", " << p.phi / kDeg << ")");
    ASSERT_TRUE(r.accepted);
    EXPECT_GE(r.true_share, 0.95);
    EXPECT_LE(r.ecx_error_deg, 0.1);
    EXPECT_LE(r.etx_error_deg, 0.1);
  }
}

// ORB beyond 8.5 m (measured, README Pixels in the loop): at (-4, -14, 0) an estimate is accepted 14 deg off
// although 99 % of its inliers are true (the matches are few, mostly on the far walls, and the degeneracy test
// does not see the ambiguity); at (-7, -20, -12) the estimate is refused. This test pins the first (a wrong
// accepted estimate is what the loop then acts on: the README says so) so that a change of it is noticed.
TEST(RenderedPairs, OrbFarFromTheTargetIsInaccurate) {
  const PairResult r = estimatePair("room_textured.yaml", es::geometry::Pose2{-4, -14, 0});
  EXPECT_GE(r.true_share, 0.95);
  EXPECT_GT(std::max(r.ecx_error_deg, r.etx_error_deg), 1.0);
}

TEST(RenderedPairs, AkazeMatchesNearTheTarget) {
  const PairResult r =
      estimatePair("room_textured.yaml", es::geometry::Pose2{-1, -4, -10 * kDeg}, es::vision::FeatureDetector::Akaze);
  ASSERT_TRUE(r.accepted);
  EXPECT_GE(r.true_share, 0.95);
  EXPECT_LE(r.ecx_error_deg, 0.5);
  EXPECT_LE(r.etx_error_deg, 0.5);
}

// The hand-over's reconstruction of the pair (initial, target) sets C0, and with it the references (18) of the
// whole run. Far from the target ORB's matches lie mostly on the far walls, and a wrong planar F fits nearly as
// many of them as the true one: at (7, -18, 9) 58 against 63 inliers (threshold 3 px), C0 at (-0.07, -1.0)
// instead of (0.36, -0.93), e_tx of the wrong sign, and the servo drove the robot 28 m backwards. The adaptive
// stop (10 samples at w = 0.76) ended the search on the wrong model for seed 1; all samples are drawn now. Bound:
// C0's bearing atan(x / -z) within 3 deg and its heading within 2 deg for every seed (ORB's epipoles are 1-2 deg
// off at 18-19 m, README Pixels in the loop; measured 1.8 and 0.9 deg at (7, -18, 9), 0.2 and 0.1 at (-4, -14, 0)).
/// The textured room's rendered camera and the intrinsics of imagesScenario(), for the hand-over's tests.
struct TexturedRoomCamera {
  es::sim::Scenario sc = imagesScenario();
  es::vision::Scene scene = es::io::loadScene(kSource + "/scenes/room_textured.yaml");
  std::unique_ptr<es::sim::FeatureCamera> camera = es::app::makeRenderedFeatureCamera(sc, scene);
  es::vision::CameraModel K{sc.camera.alphaX(), sc.camera.alphaY(), sc.camera.image_size_px[0],
                            sc.camera.image_size_px[1]};
  es::vision::Correspondences matches(const es::geometry::Pose2& pose) {
    es::vision::Correspondences m;
    es::sim::FeatureFrameStats stats;
    camera->match(pose, m, stats);
    return m;
  }
};

TEST(RenderedPairs, TheReconstructionFindsTheInitialCameraFarFromTheTarget) {
  TexturedRoomCamera room;
  for (const es::geometry::Pose2& p : {es::geometry::Pose2{7, -18, 9 * kDeg}, es::geometry::Pose2{-4, -14, 0}}) {
    const es::vision::Correspondences m = room.matches(p);
    for (std::uint64_t seed = 0; seed < 8; ++seed) {
      SCOPED_TRACE(testing::Message() << "pose (" << p.x << ", " << p.z << ", " << p.phi / kDeg << "), seed " << seed);
      const es::vision::ReconstructionOptions o = es::sim::handoverReconstructionOptions(room.sc.epipoles, seed);
      es::vision::Reconstruction r;
      ASSERT_TRUE(es::vision::reconstructPlanar(m, room.K, o, r).accepted());
      EXPECT_NEAR(std::atan2(r.initial.x, -r.initial.z), std::atan2(p.x, -p.z), 3 * kDeg);
      EXPECT_NEAR(r.initial.phi, p.phi, 2 * kDeg);
    }
  }
}

// The resection far from the target, on the pair's own points (measured in the loop from (7, -18, 9), where the
// robot turned to 36 deg as the FOV-aware references ask): 41 matches, 18 of them reconstructed, 16 true (within
// 2 px at the true pose), all on the back wall 39 m away, so x and phi are nearly interchangeable. From the true pose
// as the guess, Huber's linear pull of the two gross outliers (176 and 390 px) dragged the Gauss-Newton iterate
// away from the 16 inliers and the resection was refused; the epipolar estimate there is degenerate, so the loop
// had nothing to act on and held for good. Now least squares on the points the guess explains takes over. Bound:
// 0.05 d0 and 1 deg (the reconstruction's own C0 is 1.8 deg off at this start; measured 0.006 d0, 0.15 deg).
TEST(RenderedPairs, TheResectionFarFromTheTargetOnOneWall) {
  TexturedRoomCamera room;
  const es::vision::CameraModel& K = room.K;
  const es::geometry::Pose2 start{7, -18, 9 * kDeg}, held{7.2102, -19.1509, 36.05 * kDeg};
  es::vision::Reconstruction r;
  ASSERT_TRUE(es::vision::reconstructPlanar(room.matches(start), K,
                                            es::sim::handoverReconstructionOptions(room.sc.epipoles, 0), r)
                  .accepted());
  const es::vision::Correspondences m = room.matches(held);
  const double d0 = std::hypot(start.x, start.z);
  es::geometry::Pose2 pose{held.x / d0, held.z / d0, held.phi};  // the guess: the true pose
  const es::vision::ResectionOptions ro = es::sim::handoverResectionOptions(room.sc.epipoles);
  es::vision::PlanarResection resection;
  const es::vision::ResectionStats st = resection.resect(r, m.ids, m.current, K, ro, pose);
  ASSERT_TRUE(st.accepted()) << st.refusalReason() << ", " << st.inliers << " inliers of " << st.points;
  EXPECT_GE(st.inliers, 12u);
  EXPECT_NEAR(pose.x, held.x / d0, 0.05);
  EXPECT_NEAR(pose.z, held.z / d0, 0.05);
  EXPECT_NEAR(pose.phi, held.phi, 1 * kDeg);
}

// The default room's checkers and stripes repeat every cell: a descriptor matches many cells about equally
// well. The ratio test keeps less than half the textured room's matches, and at (7, -18, 9) the estimator
// accepts a model that only 6 % of its inliers support geometrically (measured: 16 matches, all "inliers").
TEST(RenderedPairs, ARepetitiveTextureGivesFewMatchesAndFalseModels) {
  const es::geometry::Pose2 p{7, -18, 9 * kDeg};
  const PairResult textured = estimatePair("room_textured.yaml", p);
  const PairResult repetitive = estimatePair("default.yaml", p);
  EXPECT_LT(2 * repetitive.matches, textured.matches);
  EXPECT_LT(repetitive.true_share, 0.5);
  EXPECT_GE(textured.true_share, 0.95);
}

}  // namespace
