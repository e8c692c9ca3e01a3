// Depth correction (step 2, issue #8) in closed loop.
// Analytic epipoles: the Fig. 2 poses and 5 others end with |z| <= 5 cm, |x| <= 1 cm, |phi| <= 0.5 deg,
// commands within the limits, z <= +1 cm throughout; step 1 is unchanged until step 2 starts; an
// initial pose on the target's axis keeps step 1 (depth unobservable).
// Estimated epipoles (sigma = 1 px, 10 seeds, (-7, -20, -12 deg)): worst |z| <= 20 cm, |x| <= 5 cm,
// |phi| <= 1 deg.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <future>
#include <string>
#include <vector>

#include "episervo/io/scenario_yaml.h"
#include "episervo/io/scene_yaml.h"
#include "episervo/sim/simulation.h"
#include "loop_envelope.h"

namespace sim = episervo::sim;
namespace io = episervo::io;
namespace ctl = episervo::control;

namespace {
constexpr double kDeg = M_PI / 180.0;

struct Outcome : episervo::test::LoopEnvelope {
  sim::RunSummary summary;
  std::vector<sim::StepRecord> rows;
};

Outcome runScenario(const sim::Scenario& sc, const episervo::vision::Scene* scene = nullptr, bool keep_rows = false) {
  sim::Simulation s(sc, scene);
  Outcome o;
  o.summary = s.run([&](const sim::StepRecord& r) {
    o.add(r);
    if (keep_rows) o.rows.push_back(r);
  });
  return o;
}

sim::Scenario analytic(double x, double z, double phi_deg, bool depth) {
  sim::Scenario sc;
  sc.robot.initial_pose = {x, z, phi_deg * kDeg};
  sc.controller.smc.depth_correction = depth;
  // Step 2 corrects what the paper's references (18) leave: the FOV-aware references of a scenario's
  // default turn earlier and leave, e.g. from (8, -15, -25 deg), 6 cm instead of the metres these cases need.
  sc.controller.smc.fov_aware = false;
  sc.sim.duration_s = sc.controller.smc.T + 20.0;
  return sc;
}

void expectWithinLimits(const Outcome& o, const sim::Scenario& sc, const std::string& what) {
  EXPECT_FALSE(o.nonfinite) << what;
  EXPECT_LE(o.max_v, sc.robot.limits.max_v + 1e-12) << what;
  EXPECT_LE(o.max_w, sc.robot.limits.max_w + 1e-12) << what;
}

struct Pose {
  double x, z, phi_deg;
  bool leaves_depth;  // step 1 alone leaves more than 0.5 m of depth
};
std::string poseName(const ::testing::TestParamInfo<Pose>& info) {
  auto n = [](double v) { return (v < 0 ? "m" : "p") + std::to_string(static_cast<int>(std::lround(std::fabs(v)))); };
  return n(info.param.x) + "_" + n(info.param.z) + "_" + n(info.param.phi_deg);
}
}  // namespace

class DepthAnalytic : public ::testing::TestWithParam<Pose> {};

TEST_P(DepthAnalytic, EndsAtTheTargetWithoutPassingIt) {
  const Pose& p = GetParam();
  const sim::Scenario with = analytic(p.x, p.z, p.phi_deg, true), without = analytic(p.x, p.z, p.phi_deg, false);
  const Outcome a = runScenario(with, nullptr, true), b = runScenario(without, nullptr, true);
  const episervo::geometry::Pose2& f = a.summary.final_pose;
  EXPECT_LE(std::fabs(f.z), 0.05) << "final z [m]";
  EXPECT_LE(std::fabs(f.x), 0.01) << "final x [m]";
  EXPECT_LE(std::fabs(f.phi), 0.5 * kDeg) << "final phi [rad]";
  EXPECT_LE(a.max_z, 0.01) << "z must stay <= +1 cm";
  expectWithinLimits(a, with, "with step 2");
  EXPECT_STREQ(a.summary.depth_correction, "started");
  EXPECT_STREQ(b.summary.depth_correction, "off");
  // Step 2 starts in the terminal phase, and step 1 is the paper's run until then.
  const double t2 = a.summary.depth_step_start_s;
  ASSERT_GT(t2, 0.0);
  ASSERT_EQ(a.rows.size(), b.rows.size());
  for (std::size_t k = 0; k < a.rows.size() && a.rows[k].t < t2; ++k) {
    ASSERT_EQ(a.rows[k].pose.x, b.rows[k].pose.x) << k;
    ASSERT_EQ(a.rows[k].pose.z, b.rows[k].pose.z) << k;
    ASSERT_EQ(a.rows[k].pose.phi, b.rows[k].pose.phi) << k;
    ASSERT_EQ(a.rows[k].third_view.step, ctl::Step::Epipoles) << k;
  }
  for (const sim::StepRecord& r : a.rows) {
    if (r.t >= t2) {
      ASSERT_EQ(r.third_view.step, ctl::Step::Depth) << r.t;
    }
  }
  // Step 2 never makes the depth error worse, and corrects it where step 1 left a real one.
  EXPECT_LE(std::fabs(f.z), std::fabs(b.summary.final_pose.z) + 1e-9);
  // (A precondition, not a bound: step 1 must leave a real depth error for step 2 to correct.
  // The default switching (saturation) leaves 1.6 m at (-2, -25, -5 deg) and 0.89 m at
  // (8, -15, -25 deg); the paper's sign law 2.8 m and more than 1 m.)
  if (p.leaves_depth) {
    EXPECT_GT(std::fabs(b.summary.final_pose.z), 0.5) << "step 1 alone";
  }
  std::printf("(%g, %g, %g deg): final z without step 2 %.4f m, with %.4f m (step 2 from t = %.2f s)\n", p.x, p.z,
              p.phi_deg, b.summary.final_pose.z, f.z, t2);
}

INSTANTIATE_TEST_SUITE_P(Fig2AndOthers, DepthAnalytic,
                         ::testing::Values(Pose{-3, -8, -30, false}, Pose{-4, -14, 0, false}, Pose{7, -18, 9, false},
                                           Pose{-7, -20, -12, false}, Pose{5, -10, 20, false},
                                           // (8, -15, -25): with saturation and the FOV-aware references
                                           // (both defaults) step 1 alone ends at z = -0.0003 m.
                                           Pose{-2, -25, -5, true}, Pose{8, -15, -25, false},
                                           Pose{3, -6, 10, false}),
                         poseName);

// A real depth error left by step 1 (T too short for the distance: the robot arrives late).
TEST(DepthAnalyticShortT, CorrectsTheDepthStepOneLeaves) {
  sim::Scenario with = analytic(8, -15, -25, true), without = analytic(8, -15, -25, false);
  with.controller.smc.T = without.controller.smc.T = 30.0;
  with.sim.duration_s = without.sim.duration_s = 60.0;
  // The paper's references (18): the FOV-aware ones of a scenario's default turn earlier and leave
  // only 0.2 m at T = 30 s from this start, not the depth error this test needs step 1 to leave.
  with.controller.smc.fov_aware = without.controller.smc.fov_aware = false;
  const Outcome a = runScenario(with), b = runScenario(without);
  // Precondition: step 1 leaves a real depth error (saturation 2.08 m, sign 3.25 m).
  EXPECT_GT(std::fabs(b.summary.final_pose.z), 1.5);
  // What is left is the lateral error of step 1 seen along the bearing from C0: |x| |z0 / x0|.
  EXPECT_LE(std::fabs(a.summary.final_pose.z), std::fabs(a.summary.final_pose.x) * 15.0 / 8.0 + 0.01);
  EXPECT_LE(a.max_z, 0.01);
  expectWithinLimits(a, with, "short T");
}

// x0 = 0 (or |atan(e_tx(0)/alpha)| below controller.depth_min_bearing_rad): the three centres are
// collinear with the optical axes, e_i has no depth information. Step 2 never starts, every row
// says depth_unobservable, and the run is step 1's.
TEST(DepthUnobservable, OnTheTargetsAxisKeepsStepOne) {
  for (const Pose& p : {Pose{0, -15, 10, false}, Pose{0.5, -15, 0, false}}) {
    const sim::Scenario with = analytic(p.x, p.z, p.phi_deg, true), without = analytic(p.x, p.z, p.phi_deg, false);
    const Outcome a = runScenario(with, nullptr, true), b = runScenario(without);
    EXPECT_STREQ(a.summary.depth_correction, "unobservable");
    EXPECT_LT(a.summary.depth_step_start_s, 0.0);
    for (const sim::StepRecord& r : a.rows) ASSERT_EQ(r.third_view.step, ctl::Step::DepthUnobservable) << r.t;
    EXPECT_EQ(a.summary.final_pose.x, b.summary.final_pose.x);
    EXPECT_EQ(a.summary.final_pose.z, b.summary.final_pose.z);
    EXPECT_EQ(a.summary.final_pose.phi, b.summary.final_pose.phi);
    EXPECT_LE(std::fabs(a.summary.final_pose.phi), 0.5 * kDeg);
    expectWithinLimits(a, with, "unobservable");
  }
}

// Estimated epipoles: the (current, initial) pair estimated like the (current, target) one.
TEST(DepthEstimated, NoiseOnePixelOverTenSeeds) {
  const std::string path = std::string(EPISERVO_SOURCE_DIR) + "/config/scenarios/depth_correction_noise_cloud.yaml";
  auto job = [&](int seed) {
    const sim::Scenario sc = io::loadScenario(path, {"sim.seed=" + std::to_string(seed)});
    const episervo::vision::Scene scene = io::loadScene(sc.scene);
    Outcome o = runScenario(sc, &scene);
    expectWithinLimits(o, sc, "seed " + std::to_string(seed));
    return o;
  };
  double worst_z = 0.0, worst_x = 0.0, worst_phi = 0.0;
  for (int s = 1; s <= 10; s += 2) {
    auto a = std::async(std::launch::async, job, s);
    auto b = std::async(std::launch::async, job, s + 1);
    for (const Outcome& o : {a.get(), b.get()}) {
      EXPECT_STREQ(o.summary.depth_correction, "started");
      EXPECT_LE(o.max_z, 0.20) << "never more than the depth bound past the target";
      worst_z = std::max(worst_z, std::fabs(o.summary.final_pose.z));
      worst_x = std::max(worst_x, std::fabs(o.summary.final_pose.x));
      worst_phi = std::max(worst_phi, std::fabs(o.summary.final_pose.phi));
    }
  }
  EXPECT_LE(worst_z, 0.20);
  EXPECT_LE(worst_x, 0.05);
  EXPECT_LE(worst_phi, 1.0 * kDeg);
  std::printf("estimated, sigma = 1 px, 10 seeds: worst |z| = %.4f m, |x| = %.4f m, |phi| = %.3f deg\n", worst_z,
              worst_x, worst_phi / kDeg);
}

namespace {

/// A start of the room sweep on the default scenario's pipeline with the sweep's settings (planar, hand-over,
/// sigma = 1 px, step 2, 140 s, seed 7), and the depth-corrected bounds (|x| <= 3 cm, |phi| <= 0.5 deg,
/// |z| <= 15 cm, step 2 started).
Outcome runRoomStartWithinBounds(const std::string& pose) {
  const std::string path = std::string(EPISERVO_SOURCE_DIR) + "/config/scenarios/default.yaml";
  const std::string scene_path = std::string(EPISERVO_SOURCE_DIR) + "/scenes/default.yaml";
  const sim::Scenario sc =
      io::loadScenario(path, {"scene=" + scene_path, "epipoles.source=estimated", "epipoles.estimator=planar",
                              "epipoles.handover=resection", "camera.noise_px=1", "controller.depth_correction=true",
                              "sim.duration_s=140", "sim.seed=7", "robot.initial_pose=" + pose});
  const episervo::vision::Scene scene = io::loadScene(sc.scene);
  Outcome o = runScenario(sc, &scene);
  expectWithinLimits(o, sc, pose);
  EXPECT_STREQ(o.summary.depth_correction, "started") << pose;
  EXPECT_LE(std::fabs(o.summary.final_pose.z), 0.15) << pose;
  EXPECT_LE(std::fabs(o.summary.final_pose.x), 0.03) << pose;
  EXPECT_LE(std::fabs(o.summary.final_pose.phi), 0.5 * kDeg) << pose;
  return o;
}

}  // namespace

// Step 2 on the resected pose (epipoles.handover: resection), the room at sigma = 1 px and 30 Hz: two starts of the
// room sweep (config/sweeps/room_handover_s1.yaml, trials 66 and 25, rounded, seed 7). (0.6, -21.3, -8.6 deg) is
// within depth_min_bearing of the target's axis: with the third view the sweep's trial stayed `depth_unobservable`,
// 18 m short; from (-1.5, -13.9, -13.9 deg) (|x0| = 1.5 m: 1 px of e_i is 0.3 m of depth) the third view's step 2
// stopped 19 cm short. On the resected pose both must meet the depth-corrected bounds (|x| <= 3 cm,
// |phi| <= 0.5 deg, |z| <= 15 cm); measured: |z| <= 1.0 cm, |x| <= 1.6 cm, |phi| <= 0.03 deg.
TEST(DepthEstimated, OnTheResectedPoseTheRoomStartsNearTheAxisConverge) {
  auto a = std::async(std::launch::async, runRoomStartWithinBounds, "[0.6, -21.3, -8.6]");
  auto b = std::async(std::launch::async, runRoomStartWithinBounds, "[-1.5, -13.9, -13.9]");
  a.get();
  b.get();
}

// The hand-over's scene growth (epipoles.resection_growth_views, README "Near the goal"), two starts of the room
// sweep (trials 35 and 47, rounded, seed 7) that missed without it: (3.7, -12.0, -23.8 deg), turned away from the
// target, sees about 21 landmarks at t = 0 and ended 4.4 cm off laterally (the resection's error with few points); from
// (4.7, -7.1, -17.3 deg) the FOV-aware turn left too few reconstructed points in view and the servo stopped 1.6 m
// short (law `stop`). Measured with the growth: |x| = 0.75 and 0.64 cm, |z| = 0.6 and 2.2 cm.
TEST(DepthEstimated, TheGrownSceneBringsTheTurnedAwayRoomStartsHome) {
  auto a = std::async(std::launch::async, runRoomStartWithinBounds, "[3.7, -12.0, -23.8]");
  auto b = std::async(std::launch::async, runRoomStartWithinBounds, "[4.7, -7.1, -17.3]");
  for (const Outcome& o : {a.get(), b.get()}) EXPECT_STREQ(o.summary.outcome, "converged");
}
