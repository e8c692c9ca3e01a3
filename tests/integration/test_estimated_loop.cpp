// Closed loop on epipoles estimated from images (issue "Vision"): the Fig. 2 poses without
// noise, the paper's noise experiment (Fig. 6) over 10 seeds, and 20 % outliers with a robust
// estimator. Also: a refused estimate never reaches the task as a measurement.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <future>
#include <string>
#include <vector>

#include "episervo/io/scenario_yaml.h"
#include "episervo/io/scene_yaml.h"
#include "episervo/sim/simulation.h"
#include "loop_envelope.h"

namespace sim = episervo::sim;
namespace io = episervo::io;

namespace {
constexpr double kDeg = M_PI / 180.0;

std::string scenarioPath(const std::string& name) {
  return std::string(EPISERVO_SOURCE_DIR) + "/config/scenarios/" + name + ".yaml";
}

struct Outcome : episervo::test::LoopEnvelope {
  sim::RunSummary summary;
  long refused_rows = 0;         // rows whose frame was refused
  long refused_but_moving = 0;   // ... where the robot was nevertheless commanded to move
  bool stopped = false;          // the law `stop` was reached
};

Outcome run(const std::string& scenario, const std::vector<std::string>& overrides) {
  const sim::Scenario sc = io::loadScenario(scenarioPath(scenario), overrides);
  const episervo::vision::Scene scene = io::loadScene(sc.scene);
  sim::Simulation s(sc, &scene);
  Outcome o;
  o.summary = s.run([&](const sim::StepRecord& r) {
    o.add(r);
    if (r.law == episervo::control::Law::Stop) o.stopped = true;
    if (!r.measurement_valid) {
      ++o.refused_rows;
      if (r.applied.v != 0.0 || r.applied.w != 0.0) ++o.refused_but_moving;
    }
  });
  return o;
}

void expectSafe(const Outcome& o, const std::string& what) {
  EXPECT_FALSE(o.nonfinite) << what;
  EXPECT_LE(o.max_v, 1.2 + 1e-12) << what;
  EXPECT_LE(o.max_w, 2.0 + 1e-12) << what;
  EXPECT_LE(o.max_z, 0.01) << what << ": never past the target";
  EXPECT_EQ(o.refused_but_moving, 0) << what << ": a refused estimate must not be acted on";
}

// Runs the 10 seeds two at a time (2 cores).
std::vector<Outcome> runSeeds(const std::string& scenario, const std::vector<std::string>& extra) {
  std::vector<Outcome> out(10);
  for (int s = 0; s < 10; s += 2) {
    auto job = [&](int seed) {
      std::vector<std::string> ov = extra;
      ov.push_back("sim.seed=" + std::to_string(seed));
      return run(scenario, ov);
    };
    auto a = std::async(std::launch::async, job, s + 1);
    auto b = std::async(std::launch::async, job, s + 2);
    out[s] = a.get();
    out[s + 1] = b.get();
  }
  return out;
}

void expectNoiseBounds(const std::vector<Outcome>& runs, const std::string& what, double median_bound = 0.03) {
  std::vector<double> ax;
  double worst_x = 0.0, worst_phi = 0.0;
  for (const Outcome& o : runs) {
    expectSafe(o, what);
    ax.push_back(std::fabs(o.summary.final_pose.x));
    worst_x = std::max(worst_x, ax.back());
    worst_phi = std::max(worst_phi, std::fabs(o.summary.final_pose.phi));
  }
  std::sort(ax.begin(), ax.end());
  const double median = 0.5 * (ax[4] + ax[5]);
  EXPECT_LE(median, median_bound) << what << ": median |x| [m]";
  EXPECT_LE(worst_x, 0.10) << what << ": worst |x| [m]";
  EXPECT_LE(worst_phi, 1.0 * kDeg) << what << ": worst |phi| [rad]";
  std::printf("%s: median |x| = %.4f m, worst |x| = %.4f m, worst |phi| = %.3f deg\n", what.c_str(), median, worst_x,
              worst_phi / kDeg);
}

void expectNoiseFreeConvergence(const std::string& scenario, const std::string& estimator) {
  const Outcome o = run(scenario, {"epipoles.source=estimated", "epipoles.estimator=" + estimator,
                                   "scene=" + std::string(EPISERVO_SOURCE_DIR) + "/scenes/default.yaml"});
  expectSafe(o, scenario + " " + estimator);
  EXPECT_LE(std::fabs(o.summary.final_pose.x), 0.02) << estimator;
  EXPECT_LE(std::fabs(o.summary.final_pose.phi), 1.0 * kDeg) << estimator;
  EXPECT_EQ(o.summary.hold_steps, 0) << estimator << ": noise-free frames are never refused before the end";
}

class EstimatedFig2 : public ::testing::TestWithParam<const char*> {};

TEST_P(EstimatedFig2, NoiseFreeConvergesWithin2cmAnd1Degree) { expectNoiseFreeConvergence(GetParam(), "fm_8point"); }

INSTANTIATE_TEST_SUITE_P(Poses, EstimatedFig2, ::testing::Values("fig2_a", "fig2_b", "fig2_c"));

// The planar-motion estimators in the loop, through the scenario key (measured: both end at x = -5.6 mm,
// the same path as fm_8point's to 1e-11 m; phi -0.18 and +0.46 deg).
class EstimatedFig2Planar : public ::testing::TestWithParam<const char*> {};

TEST_P(EstimatedFig2Planar, NoiseFreeConvergesWithin2cmAnd1Degree) { expectNoiseFreeConvergence("fig2_a", GetParam()); }

INSTANTIATE_TEST_SUITE_P(Estimators, EstimatedFig2Planar, ::testing::Values("planar", "planar_ransac"));

TEST(EstimatedNoise, PaperNoiseExperimentOver10Seeds) {
  // (-7, -20, -12 deg), sigma = 1 px on both images, T = 120 s, FM_8POINT, the cloud scene
  // (config/scenarios/fig6_noise_cloud.yaml).
  expectNoiseBounds(runSeeds("fig6_noise_cloud", {}), "sigma = 1 px");
}

TEST(EstimatedNoise, TwentyPercentOutliersWithARobustEstimator) {
  // GC-RANSAC (USAC_ACCURATE), inlier threshold 2 px, then every point re-classified against the
  // re-fitted F within 3 px Sampson distance (3 sigma), those behind a camera dropped
  // (epipoles.refit_threshold_px). The bounds. Measured: median |x| 1.65 cm, worst 3.45 cm,
  // worst |phi| 0.64 deg (OpenCV's mask alone: 3.7 cm, 4.8 cm, 0.99 deg).
  expectNoiseBounds(runSeeds("fig6_noise_cloud", {"camera.outlier_ratio=0.2", "epipoles.estimator=usac_accurate",
                                                  "epipoles.ransac_threshold_px=2", "epipoles.refit_threshold_px=3"}),
                    "sigma = 1 px + 20 % outliers, USAC_ACCURATE + refit");
}

// The shipped noise scenarios on the room (planar estimators, the hand-over with its scene growth; README, "Noise on
// the room"), seeds 1-10: every run within its file's bounds (3 cm, 0.5 deg, and for the two with step 2 |z| <= 15 cm
// and at most 3 cm past the target), the commands finite and within the limits, no refused frame acted on. Measured
// worst |x| (with the scene's bundle adjustment): fig6_noise 2.64 cm, depth_correction_noise 2.26 cm, outliers_demo
// 1.93 cm, each at seed 4, whose target image itself places the goal 1.46 cm off the axis (README, Noise on the room).
class RoomNoiseScenario : public ::testing::TestWithParam<const char*> {};

TEST_P(RoomNoiseScenario, EverySeedWithinTheFilesBounds) {
  const sim::Scenario sc = io::loadScenario(scenarioPath(GetParam()), {});
  ASSERT_NE(sc.scene.find("scenes/default.yaml"), std::string::npos) << "the room";
  ASSERT_EQ(sc.epipoles.handover, sim::EpipolesConfig::Handover::Resection);
  double worst_x = 0.0;
  int seed = 0;
  for (const Outcome& o : runSeeds(GetParam(), {})) {
    ++seed;
    EXPECT_TRUE(o.summary.converged) << GetParam() << " seed " << seed << ": x " << o.summary.final_pose.x << " m, phi "
                                     << o.summary.final_pose.phi / kDeg << " deg, " << o.summary.outcome;
    if (sc.controller.smc.depth_correction) EXPECT_STREQ(o.summary.outcome, "converged") << "seed " << seed;
    EXPECT_FALSE(o.nonfinite) << seed;
    EXPECT_LE(o.max_v, sc.robot.limits.max_v + 1e-12) << seed;
    EXPECT_LE(o.max_w, sc.robot.limits.max_w + 1e-12) << seed;
    EXPECT_EQ(o.refused_but_moving, 0) << seed;
    worst_x = std::max(worst_x, std::fabs(o.summary.final_pose.x));
  }
  std::printf("%s, seeds 1-10: worst |x| %.2f cm\n", GetParam(), 100.0 * worst_x);
}

INSTANTIATE_TEST_SUITE_P(Shipped, RoomNoiseScenario,
                         ::testing::Values("fig6_noise", "depth_correction_noise", "outliers_demo"));

TEST(EstimatedSafety, OutliersWithoutARobustEstimatorAreRefusedNotActedOn) {
  // FM_8POINT on 20 % outliers fits the garbage: inlier RMS Sampson distance of tens of px,
  // refused by the residual gate (epipoles.max_sampson_rms_px, 8 px; sigma = 1 px gives < 2 px).
  // (a) From the start: the first estimate is refused, so the scenario is refused (exit 2 in the CLI).
  {
    const sim::Scenario sc = io::loadScenario(scenarioPath("fig6_noise_cloud"), {"camera.outlier_ratio=0.2"});
    const episervo::vision::Scene scene = io::loadScene(sc.scene);
    try {
      sim::Simulation s(sc, &scene);
      ADD_FAILURE() << "expected the initial estimate to be refused";
    } catch (const episervo::ConfigError& e) {
      EXPECT_EQ(e.key(), "scene");
      EXPECT_NE(std::string(e.what()).find("high_residual"), std::string::npos) << e.what();
    }
  }
  // (b) A 2 s burst in the run (200 rows at dt = 10 ms): every burst frame refused, zero command
  // while refused, and the servo resumes after it (the gate does not count as degenerate: no stop).
  const Outcome o = run("fig6_noise_cloud", {"sim.duration_s=20", "faults.outlier_burst_start_s=5",
                                             "faults.outlier_burst_duration_s=2", "faults.outlier_burst_ratio=0.2"});
  expectSafe(o, "fm_8point with an outlier burst");
  EXPECT_GE(o.refused_rows, 195) << "the burst's frames must be refused";
  EXPECT_LE(o.refused_rows, 260) << "and little else";
  EXPECT_FALSE(o.stopped) << "outliers are not a lack of parallax";
}

TEST(EstimatedSafety, PlanarSceneIsRefusedAtTheStart) {
  sim::Scenario sc = io::loadScenario(scenarioPath("fig2_a"), {"epipoles.source=estimated"});
  const episervo::vision::Scene planar = io::loadScene(std::string(EPISERVO_SOURCE_DIR) + "/scenes/planar.yaml");
  try {
    sim::Simulation s(sc, &planar);
    FAIL() << "a planar scene must be refused";
  } catch (const episervo::ConfigError& e) {
    EXPECT_EQ(e.key(), "scene");
    EXPECT_NE(std::string(e.what()).find("degenerate"), std::string::npos) << e.what();
  }
}

TEST(EstimatedSafety, NoSceneIsAConfigError) {
  sim::Scenario sc = io::loadScenario(scenarioPath("fig2_a"), {"epipoles.source=estimated"});
  EXPECT_THROW(sim::Simulation(sc, nullptr), episervo::ConfigError);
}

TEST(EstimatedSafety, CameraRateHoldsTheMeasurementBetweenFrames) {
  const sim::Scenario sc = io::loadScenario(
      scenarioPath("fig2_a"), {"epipoles.source=estimated", "scene=" + std::string(EPISERVO_SOURCE_DIR) + "/scenes/default.yaml",
                               "camera.rate_hz=10", "sim.dt_s=0.01", "sim.duration_s=3"});
  const episervo::vision::Scene scene = io::loadScene(sc.scene);
  sim::Simulation s(sc, &scene);
  long frames = 0;
  episervo::geometry::Epipoles last{};
  s.run([&](const sim::StepRecord& r) {
    if (r.estimate.frame) {
      ++frames;
      last = r.measured;
    } else {
      EXPECT_EQ(r.measured.ecx, last.ecx);  // zero-order hold between frames
      EXPECT_EQ(r.measured.etx, last.etx);
    }
  });
  EXPECT_EQ(frames, 31);  // t = 0, 0.1, ..., 3.0 s
}
}  // namespace
