// The fast decisions (fixed-size Eigen: DLT + Gauss-Newton homography, cheirality from one SVD of E) decide
// as the OpenCV reference (cv::findHomography, cv::recoverPose) on recorded frames of shipped
// scenarios: every camera frame of the runs below, regenerated here (the runs are deterministic),
// then estimated twice with the same options, once per EstimatorOptions::decisions.
//
// Agreement asserted, frame by frame: the flags (degenerate, branch_ambiguous, high_residual,
// epipole_at_infinity, too_few_points, wrong_shape, accepted), the branch, the rotation-only decision
// of the sensor (sim::headingFromInfiniteHomography on the degenerate frames), the epipoles, and
// within tolerances the heading of a rotation-only frame and the parallax ratio (tolerances below).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "episervo/io/scenario_yaml.h"
#include "episervo/io/scene_yaml.h"
#include "episervo/sim/epipole_sensor.h"
#include "episervo/sim/simulation.h"
#include "episervo/vision/epipole_estimator.h"
#include "vision_fixtures.h"

namespace ev = episervo::vision;
namespace es = episervo::sim;

namespace {

const std::string kSource = EPISERVO_SOURCE_DIR;

/// The estimator options of the sensor (the scenario's epipoles.estimator), with the given decisions.
ev::EstimatorOptions optionsOf(const es::EpipolesConfig& c, ev::Decisions decisions) {
  ev::EstimatorOptions o = c.estimator;
  o.decisions = decisions;
  return o;
}

struct Recorded {
  std::vector<ev::Correspondences> frames;
  es::Scenario scenario;
};

/// Every \p stride-th camera frame's correspondences of one run (frozen images excluded: they are not estimated).
Recorded record(const std::string& scenario_file, const std::vector<std::string>& overrides, int stride) {
  Recorded rec;
  rec.scenario = episervo::io::loadScenario(kSource + "/config/scenarios/" + scenario_file, overrides);
  const ev::Scene scene = episervo::io::loadScene(rec.scenario.scene);
  es::Simulation sim(rec.scenario, &scene);
  es::StepRecord r;
  for (long frame = 0; sim.step(r);) {
    if (r.estimate.frame && !(r.estimate.flags & es::kFlagFrozenImage) && frame++ % stride == 0)
      rec.frames.push_back(*sim.source().lastCorrespondences());
  }
  return rec;
}

struct Tally {
  int frames = 0, accepted = 0, degenerate = 0, rotation_only = 0, ambiguous = 0, high_residual = 0, near = 0,
      rounding = 0;
  double worst_heading = 0.0, worst_ratio = 0.0, worst_far_ratio = 0.0;
};

/// Estimates every frame both ways (the sensor's options \p epipoles, the \p believed camera) and
/// asserts the agreement.
/// \p branch_defined false: the frames are exact pure rotations, whose E (t = 0) has no branch: the
/// cheirality's count and branch are then not compared (the old fast decisions and OpenCV's differed on
/// 22 of the 120 of DecisionsAgreementNearTheGoal), only the decisions the sensor uses on them.
void compareDecisions(const std::string& name, const std::vector<ev::Correspondences>& frames,
                      const es::EpipolesConfig& epipoles, const ev::CameraModel& believed, Tally& tally,
                      bool branch_defined = true) {
  ev::EpipoleEstimator reference(optionsOf(epipoles, ev::Decisions::OpenCv));
  ev::EpipoleEstimator fast(optionsOf(epipoles, ev::Decisions::Fast));
  const ev::EstimatorOptions& options = epipoles.estimator;
  ev::EpipoleEstimate a, b;
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const ev::EstimatorStats sa = reference.estimate(frames[k], believed, a);
    const ev::EstimatorStats sb = fast.estimate(frames[k], believed, b);
    const std::string where = name + " frame " + std::to_string(k);
    ++tally.frames;
    ASSERT_EQ(sa.too_few_points, sb.too_few_points) << where;
    ASSERT_EQ(sa.wrong_shape, sb.wrong_shape) << where;
    if (sa.too_few_points || sa.wrong_shape) continue;
    EXPECT_EQ(sa.high_residual, sb.high_residual) << where;
    EXPECT_EQ(sa.degenerate, sb.degenerate)
        << where << ": parallax ratio " << sa.parallax_ratio << " vs " << sb.parallax_ratio << ", homography RMS "
        << sa.homography_rms_px << " vs " << sb.homography_rms_px;
    EXPECT_EQ(sa.epipole_at_infinity, sb.epipole_at_infinity) << where;
    if (branch_defined) {
      EXPECT_EQ(sa.branch_ambiguous, sb.branch_ambiguous)
          << where << ": in front " << sa.cheirality_inliers << " vs " << sb.cheirality_inliers << " of " << sa.inliers;
      EXPECT_EQ(sa.cheirality_inliers, sb.cheirality_inliers) << where;
      // The branch of an ambiguous frame is refused, never used: there two losing candidates may tie
      // within one near-threshold pair (one frame near the goal at sigma = 0.5 px, 17 of 43 in front,
      // where the previous fast decisions differed from OpenCV's too).
      if (!sa.branch_ambiguous) {
        EXPECT_EQ(a.branch.target_in_front, b.branch.target_in_front) << where;
        EXPECT_EQ(a.branch.current_behind_target, b.branch.current_behind_target) << where;
      }
      EXPECT_EQ(sa.accepted(), sb.accepted()) << where;
    }
    // The model is the same code in both: the epipoles are bit for bit the same.
    EXPECT_EQ(a.epipoles.ecx, b.epipoles.ecx) << where;
    EXPECT_EQ(a.epipoles.etx, b.epipoles.etx) << where;
    // The parallax ratio. Near the thresholds the fast homography is refined: the minimum of the same
    // transfer error as OpenCV's, on the same float-rounded points; OpenCV's 10 Levenberg-Marquardt
    // iterations stop short of it by a little: 1e-5 relative on the ratio (measured: 2e-8; the frame
    // nearest a threshold is 6.5e-6 from it, fig2_a_room_sigma1). Far from them (the DLT's ratio and RMS
    // at least twice the thresholds) the fast one keeps the DLT: the refinement is then skipped because
    // it cannot move the ratio by a factor 2 (the decision's margin): 0.5 (measured on these frames:
    // at most 33 %, outliers_demo). 1.8 = 2 / 1.1 separates the two cases (the refined ratio below
    // 1.8 x the threshold puts the DLT's below 2 x: refined).
    const bool near =
        sa.parallax_ratio < 1.8 * options.min_parallax_ratio || sa.homography_rms_px < 1.8 * options.min_parallax_px;
    // Noise-free points a homography explains (a rotation, a wall) leave it a residual of the points'
    // rounding to float (~1e-5 px): the minimum is then a matter of rounding, and the two stop at
    // different places in it (up to 40 % of that residual apart, measured). Below 1e-3 px, 500 times
    // under min_parallax_px, only the decisions are compared.
    const bool rounding = sa.homography_rms_px < 1e-3;
    const double ratio_error = std::fabs(sb.parallax_ratio / sa.parallax_ratio - 1.0);
    if (!rounding)
      EXPECT_LT(ratio_error, near ? 1e-5 : 0.5) << where << ": " << sa.parallax_ratio << " vs " << sb.parallax_ratio;
    tally.near += near;
    if (rounding)
      ++tally.rounding;
    else if (near)
      tally.worst_ratio = std::max(tally.worst_ratio, ratio_error);
    else
      tally.worst_far_ratio = std::max(tally.worst_far_ratio, ratio_error);
    tally.accepted += sa.accepted();
    tally.degenerate += sa.degenerate;
    tally.ambiguous += sa.branch_ambiguous;
    tally.high_residual += sa.high_residual;
    if (sa.degenerate && !sa.high_residual) {
      // The sensor's rotation-only measurement (sim/epipole_sensor.cpp) from each homography.
      double phi_a = 0.0, phi_b = 0.0;
      const bool ra = es::headingFromInfiniteHomography(a.H, believed.K(), epipoles.rotation_tolerance, phi_a);
      const bool rb = es::headingFromInfiniteHomography(b.H, believed.K(), epipoles.rotation_tolerance, phi_b);
      EXPECT_EQ(ra, rb) << where;
      if (ra && rb) {
        ++tally.rotation_only;
        // Same reasoning as the ratio: 1e-7 on the entries of K^-1 H K is 1e-7 rad of heading.
        EXPECT_LT(std::fabs(phi_a - phi_b), 1e-6) << where;
        tally.worst_heading = std::max(tally.worst_heading, std::fabs(phi_a - phi_b));
      }
    }
  }
}

void printTally(const std::string& name, const Tally& tally) {
  std::printf(
      "%s: %d frames, %d accepted, %d degenerate (%d rotation-only), %d ambiguous, %d high residual; %d near the "
      "thresholds (homography refined), %d with a homography residual of rounding; worst heading difference %.3g "
      "rad, parallax ratio %.3g relative near the thresholds, %.3g far\n",
      name.c_str(), tally.frames, tally.accepted, tally.degenerate, tally.rotation_only, tally.ambiguous,
      tally.high_residual, tally.near, tally.rounding, tally.worst_heading, tally.worst_ratio, tally.worst_far_ratio);
}

struct Case {
  const char* name;
  const char* scenario;
  std::vector<std::string> overrides;
  int stride = 1;  ///< every stride-th frame (OpenCV's robust methods cost ~1 ms a frame)
};

class DecisionsAgreement : public ::testing::TestWithParam<Case> {};

TEST_P(DecisionsAgreement, FastDecidesAsOpenCv) {
  const Case& c = GetParam();
  const Recorded rec = record(c.scenario, c.overrides, c.stride);
  ASSERT_GT(rec.frames.size(), 100u);
  Tally tally;
  const es::Scenario& sc = rec.scenario;
  const double alpha_e = sc.believedAlphaX();
  const ev::CameraModel believed(alpha_e, alpha_e, sc.camera.image_size_px[0], sc.camera.image_size_px[1]);
  compareDecisions(c.name, rec.frames, sc.epipoles, believed, tally);
  printTally(c.name, tally);
  RecordProperty("frames", tally.frames);
  RecordProperty("degenerate", tally.degenerate);
}

const std::string kRoom = "scene=" + kSource + "/scenes/default.yaml";

INSTANTIATE_TEST_SUITE_P(
    ShippedScenarios, DecisionsAgreement,
    ::testing::Values(
        Case{"fig2_a_room", "fig2_a.yaml", {"epipoles.source=estimated", kRoom}},
        Case{"fig2_c_room", "fig2_c.yaml", {"epipoles.source=estimated", kRoom}},
        Case{"fig2_a_room_sigma1", "fig2_a.yaml", {"epipoles.source=estimated", kRoom, "camera.noise_px=1"}},
        Case{"fig6_noise_cloud", "fig6_noise_cloud.yaml", {}},
        Case{"depth_correction_noise_cloud", "depth_correction_noise_cloud.yaml", {}},
        // A robust method with the re-classification of all points (its cheirality masks).
        Case{"outliers_demo_refit",
             "outliers_demo_cloud.yaml",
             {"epipoles.refit_threshold_px=1.5", "sim.duration_s=60"},
             6},
        Case{"faults_demo", "faults_demo.yaml", {}, 6}),
    [](const ::testing::TestParamInfo<Case>& info) { return std::string(info.param.name); });

// Beyond the shipped runs: synthetic frames near the goal, where the homography is refined on every
// frame and the damped steps of its minimisation may run: camera centres within 0.3 m of the target's
// (a fifth exactly at it: pure rotations), headings within 20 deg, a random non-planar scene and a
// wall (a homography explains the wall at any baseline), sigma 0, 0.5 and 2 px on both images.
TEST(DecisionsAgreementNearTheGoal, FastDecidesAsOpenCv) {
  episervo::common::Random rng(16, 6);
  const ev::CameraModel camera = ev::testing::paperCamera();
  const ev::Scene scenes[2] = {ev::testing::randomScene(60, rng), ev::testing::planarScene(60, 8.0, rng)};
  es::EpipolesConfig epipoles;  // the defaults: fm_8point, the closed loop's thresholds
  Tally tally;
  for (const double sigma : {0.0, 0.5, 2.0}) {
    std::vector<ev::Correspondences> frames[2];  // translated, pure rotations
    for (int k = 0; k < 200; ++k) {
      const bool rotation = k % 5 == 0;
      episervo::geometry::Pose2 pose;
      if (!rotation) {
        pose.x = rng.uniform(-0.3, 0.3);
        pose.z = rng.uniform(-0.3, 0.3);
      }
      pose.phi = rng.uniform(-20.0, 20.0) * ev::testing::kDeg;
      ev::Correspondences m;
      ev::testing::makeCorrespondences(scenes[k % 2], pose, camera, m);
      ev::corruptCurrentPoints(m, {sigma, 0.0}, camera, rng);
      ev::addPixelNoise(m.target, sigma, rng);
      frames[rotation].push_back(std::move(m));
    }
    const std::string name = "near the goal, sigma " + std::to_string(sigma);
    compareDecisions(name, frames[0], epipoles, camera, tally);
    compareDecisions(name + ", pure rotation", frames[1], epipoles, camera, tally, sigma > 0.0);
  }
  printTally("near the goal", tally);
  EXPECT_GT(tally.near, 300);  // the refinement ran on most frames
  EXPECT_GT(tally.degenerate, 100);
}

}  // namespace
