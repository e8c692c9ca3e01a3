// The default controller (controller.switching: saturation) in closed loop: the bounds of issue #13.
//  - Analytic epipoles at dt = 10 ms and 1/30 s: the Fig. 2 and Fig. 4 poses and 5 other starts end
//    with |x| <= 1 cm, |phi| <= 0.5 deg, never past the target's plane (z <= 0 at every row), with at
//    most 20 reversals of v and 20 of w (what the law asked and what the robot did).
//  - The same poses with the drive of config/scenarios/small_robot.yaml (Kobuki limits, 50 ms lag):
//    |x| <= 2 cm, |phi| <= 0.5 deg, and the robot's acceleration within the limits.
//  - Estimated epipoles, noise-free, 30 Hz camera, room scene: over the last 20 s of the Fig. 2 runs
//    at most 5 reversals of w and |phi| <= 0.2 deg at every row.
//  - sigma = 1 px (fig6_noise_cloud): the terminal heading within +-0.3 deg over the last
//    20 s, without a limit cycle (the heading's frame-to-frame fluctuation is not alternating).
//  - A quarter of the 200-pose sweep at 1/30 s (config/sweeps/poses_analytic_30hz.yaml) succeeds.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <future>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "episervo/io/scenario_yaml.h"
#include "episervo/io/scene_yaml.h"
#include "episervo/sim/simulation.h"
#include "loop_envelope.h"
#include "run_episervo.h"

namespace sim = episervo::sim;
namespace io = episervo::io;
namespace ctl = episervo::control;

namespace {
constexpr double kDeg = M_PI / 180.0;

std::string sourcePath(const std::string& relative) { return std::string(EPISERVO_SOURCE_DIR) + "/" + relative; }

struct Start {
  const char* name;
  double x, z, phi_deg;
};

// Fig. 2 (three starts), Fig. 4 (camera axis on the baseline), and five others over the sweep's
// range: the sweep's worst lateral error at both periods (far, camera turned 30 deg away), Fig. 6's
// start, a far start near the target's axis (most depth left), a near start at a large bearing,
// and a wide one heading away.
const Start kStarts[] = {
    {"fig2_a", -3.0, -8.0, -30.0},          {"fig2_b", -4.0, -14.0, 0.0},
    {"fig2_c", 7.0, -18.0, 9.0},            {"fig4_a", -5.0, -12.0, -22.619864948040426},
    {"fig4_b", 4.0, -16.0, 14.036243467926479}, {"far_turned", 4.7, -24.4, -29.8},
    {"fig6_start", -7.0, -20.0, -12.0},     {"near_axis", -2.0, -25.0, -5.0},
    {"near_wide", 6.0, -7.0, 25.0},         {"wide_away", -8.0, -12.0, 30.0},
};

struct Outcome : episervo::test::LoopEnvelope {
  sim::RunSummary summary;
  double max_dv = 0.0, max_dw = 0.0;  ///< largest change of the applied v, w between rows
  double max_drive_dv = 0.0, max_drive_dw = 0.0;
  long late_w_reversals = 0;          ///< reversals of the applied w over the last 20 s
  double late_max_phi = 0.0;          ///< largest |phi| over the last 20 s [rad]
  std::vector<double> late_frame_phi; ///< phi at the camera frames of the last 20 s [rad]
};

Outcome run(const sim::Scenario& sc, const episervo::vision::Scene* scene = nullptr) {
  sim::Simulation s(sc, scene);
  Outcome o;
  const double late = sc.sim.duration_s - 20.0;
  sim::ReversalCounter late_w;
  bool first = true;
  sim::StepRecord prev;
  o.summary = s.run([&](const sim::StepRecord& r) {
    o.add(r);
    if (!first) {
      o.max_dv = std::max(o.max_dv, std::fabs(r.applied.v - prev.applied.v));
      o.max_dw = std::max(o.max_dw, std::fabs(r.applied.w - prev.applied.w));
      o.max_drive_dv = std::max(o.max_drive_dv, std::fabs(r.drive.v - prev.drive.v));
      o.max_drive_dw = std::max(o.max_drive_dw, std::fabs(r.drive.w - prev.drive.w));
    }
    first = false;
    prev = r;
    if (r.t >= late - 1e-9) {
      late_w.add(r.applied.w);
      o.late_max_phi = std::max(o.late_max_phi, std::fabs(r.pose.phi));
      if (r.estimate.frame) o.late_frame_phi.push_back(r.pose.phi);
    }
  });
  o.late_w_reversals = late_w.reversals;
  return o;
}

sim::Scenario analytic(const Start& s, double dt) {
  sim::Scenario sc;  // the defaults: the paper's gains, controller.switching: saturation
  sc.name = s.name;
  sc.robot.initial_pose = {s.x, s.z, s.phi_deg * kDeg};
  sc.sim.dt_s = dt;
  return sc;
}

std::string periodName(double dt) { return dt < 0.02 ? "10ms" : "30Hz"; }

/// Lag-1 autocorrelation of the fluctuation of \p x about its mean.
double lag1Autocorrelation(const std::vector<double>& x) {
  double mean = 0.0;
  for (double v : x) mean += v / static_cast<double>(x.size());
  double num = 0.0, den = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    den += (x[i] - mean) * (x[i] - mean);
    if (i + 1 < x.size()) num += (x[i] - mean) * (x[i + 1] - mean);
  }
  return den > 0.0 ? num / den : 0.0;
}
}  // namespace

class SmoothAnalytic : public ::testing::TestWithParam<std::tuple<Start, double>> {};

TEST_P(SmoothAnalytic, ConvergesWithoutPassingTheTargetOrChattering) {
  const auto& [start, dt] = GetParam();
  const sim::Scenario sc = analytic(start, dt);
  ASSERT_EQ(sc.controller.smc.switching, episervo::control::Switching::Saturation) << "the default";
  const Outcome o = run(sc);
  const episervo::geometry::Pose2& f = o.summary.final_pose;
  EXPECT_LE(std::fabs(f.x), 0.01) << "final x [m]";
  EXPECT_LE(std::fabs(f.phi), 0.5 * kDeg) << "final phi [rad]";
  EXPECT_LE(o.max_z, 0.0) << "never past the target's plane";
  EXPECT_TRUE(o.summary.converged);
  EXPECT_FALSE(o.nonfinite);
  EXPECT_EQ(o.summary.hold_steps, 0);
  EXPECT_LE(o.summary.applied_chattering.v.reversals, 20);
  EXPECT_LE(o.summary.applied_chattering.w.reversals, 20);
  EXPECT_LE(o.summary.commanded_chattering.v.reversals, 20);
  EXPECT_LE(o.summary.commanded_chattering.w.reversals, 20);
  std::printf("%s %s: x %.2f mm, z %.3f m, phi %.4f deg, reversals v %ld w %ld, TV v %.2f m/s w %.2f rad/s\n",
              start.name, periodName(dt).c_str(), f.x * 1e3, f.z, f.phi / kDeg, o.summary.applied_chattering.v.reversals,
              o.summary.applied_chattering.w.reversals, o.summary.applied_chattering.v.total_variation,
              o.summary.applied_chattering.w.total_variation);
}

std::string startName(const ::testing::TestParamInfo<std::tuple<Start, double>>& info) {
  return std::string(std::get<0>(info.param).name) + "_" + periodName(std::get<1>(info.param));
}

INSTANTIATE_TEST_SUITE_P(TenStarts, SmoothAnalytic,
                         ::testing::Combine(::testing::ValuesIn(kStarts), ::testing::Values(0.01, 1.0 / 30.0)), startName);

// The start of the 200-pose sweep (config/sweeps/poses_analytic.yaml, trial 175) where the scheduled
// distance is furthest from the true one: d_hat / d = 4.5-5 over the last minute, above the 2m = 4
// the layers keep stable with m = 2 (v oscillated with period 2 in (15): 211 reversals at 10 ms, 69
// at 1/30 s). The default m = 3 is stable up to 6 (README, The margin m).
const Start kScheduleError[] = {{"schedule_error", -6.455348485127807, -7.77393224866664, -23.081101378500826}};
INSTANTIATE_TEST_SUITE_P(ScheduleError, SmoothAnalytic,
                         ::testing::Combine(::testing::ValuesIn(kScheduleError), ::testing::Values(0.01, 1.0 / 30.0)),
                         startName);

// The shipped small robot (its file: the drive, the switching), each start, both periods.
class SmallRobot : public ::testing::TestWithParam<std::tuple<Start, double>> {};

TEST_P(SmallRobot, ConvergesWithinTheDrivesLimits) {
  const auto& [start, dt] = GetParam();
  sim::Scenario sc = io::loadScenario(sourcePath("config/scenarios/small_robot.yaml"));
  sc.robot.initial_pose = {start.x, start.z, start.phi_deg * kDeg};
  sc.sim.dt_s = dt;
  const Outcome o = run(sc);
  const episervo::geometry::Pose2& f = o.summary.final_pose;
  EXPECT_LE(std::fabs(f.x), 0.02) << "final x [m]";
  EXPECT_LE(std::fabs(f.phi), 0.5 * kDeg) << "final phi [rad]";
  EXPECT_LE(o.max_z, 0.0) << "never past the target's plane";
  EXPECT_LE(o.max_v, sc.robot.limits.max_v + 1e-12);
  EXPECT_LE(o.max_w, sc.robot.limits.max_w + 1e-12);
  // The drive's input changes by at most a dt per period, and so does the robot's velocity
  // (its mean over a period) behind the lag (robot/actuator.h).
  EXPECT_LE(o.max_drive_dv, sc.robot.limits.max_a * dt * (1.0 + 1e-9));
  EXPECT_LE(o.max_drive_dw, sc.robot.limits.max_alpha * dt * (1.0 + 1e-9));
  EXPECT_LE(o.max_dv, sc.robot.limits.max_a * dt * (1.0 + 1e-9));
  EXPECT_LE(o.max_dw, sc.robot.limits.max_alpha * dt * (1.0 + 1e-9));
  EXPECT_LE(o.summary.applied_chattering.v.reversals, 20);
  EXPECT_LE(o.summary.applied_chattering.w.reversals, 20);
  std::printf("small robot %s %s: x %.2f mm, z %.3f m, phi %.4f deg, reversals v %ld w %ld\n", start.name,
              periodName(dt).c_str(), f.x * 1e3, f.z, f.phi / kDeg, o.summary.applied_chattering.v.reversals,
              o.summary.applied_chattering.w.reversals);
}

INSTANTIATE_TEST_SUITE_P(TenStarts, SmallRobot,
                         ::testing::Combine(::testing::ValuesIn(kStarts), ::testing::Values(0.01, 1.0 / 30.0)), startName);

// Estimated epipoles without noise, 30 Hz camera, dt = 10 ms, the room scene: the terminal
// rotation settles (the paper's sign law: 600 reversals of w in the last 20 s, phi +-0.46 deg).
TEST(SmoothEstimated, Fig2PosesSettleInTheRoomWithoutALimitCycle) {
  const episervo::vision::Scene room = io::loadScene(sourcePath("scenes/default.yaml"));
  std::vector<std::future<Outcome>> runs;
  for (const char* name : {"fig2_a", "fig2_b", "fig2_c"}) {
    const sim::Scenario sc = io::loadScenario(
        sourcePath(std::string("config/scenarios/") + name + ".yaml"),
        {"controller.switching=saturation", "epipoles.source=estimated", "camera.rate_hz=30", "sim.dt_s=0.01"});
    runs.push_back(std::async(std::launch::async, [sc, &room] { return run(sc, &room); }));
  }
  const char* names[] = {"fig2_a", "fig2_b", "fig2_c"};
  for (int i = 0; i < 3; ++i) {
    const Outcome o = runs[i].get();
    EXPECT_LE(o.late_w_reversals, 5) << names[i];
    EXPECT_LE(o.late_max_phi, 0.2 * kDeg) << names[i];
    EXPECT_LE(std::fabs(o.summary.final_pose.x), 0.01) << names[i];
    EXPECT_LE(o.max_z, 0.01) << names[i];
    std::printf("%s estimated (room): x %.2f mm, phi %.3f deg, last 20 s: %ld reversals of w, max |phi| %.3f deg\n",
                names[i], o.summary.final_pose.x * 1e3, o.summary.final_pose.phi / kDeg, o.late_w_reversals,
                o.late_max_phi / kDeg);
  }
}

// sigma = 1 px on the cloud scene (fig6_noise_cloud): the terminal heading stays within +-0.3 deg over
// the last 20 s. No limit cycle: the frame-to-frame fluctuation of phi is positively correlated
// (a first-order loop filtering the measurement noise: 0.56 measured), where a limit cycle at the
// camera rate alternates (lag-1 autocorrelation -0.64 measured with the terminal layer sized on dt).
// The paper's sign law now sizes its terminal layer on the measurement period as well, so it has no
// cycle either (0.22 measured), but its layer has no margin m and it swings wider (0.38 deg measured).
TEST(SmoothEstimated, NoisyTerminalHeadingStaysWithinAThirdOfADegreeWithoutALimitCycle) {
  std::vector<std::future<Outcome>> runs;
  for (const char* switching : {"saturation", "sign"}) {
    const sim::Scenario sc = io::loadScenario(sourcePath("config/scenarios/fig6_noise_cloud.yaml"),
                                              {std::string("controller.switching=") + switching});
    runs.push_back(std::async(std::launch::async, [sc] {
      const episervo::vision::Scene scene = io::loadScene(sc.scene);
      return run(sc, &scene);
    }));
  }
  const Outcome smooth = runs[0].get(), sign = runs[1].get();
  ASSERT_GT(smooth.late_frame_phi.size(), 500u);
  EXPECT_LE(smooth.late_max_phi, 0.3 * kDeg);
  const double ac_smooth = lag1Autocorrelation(smooth.late_frame_phi), ac_sign = lag1Autocorrelation(sign.late_frame_phi);
  EXPECT_GT(ac_smooth, 0.0);
  EXPECT_GT(ac_sign, 0.0);
  std::printf(
      "fig6_noise_cloud, last 20 s: saturation max |phi| %.3f deg, lag-1 autocorrelation %.2f; sign %.3f deg, %.2f\n",
      smooth.late_max_phi / kDeg, ac_smooth, sign.late_max_phi / kDeg, ac_sign);
}

// A 15 s hold during the final approach (frozen analytic frames, refused: zero command from
// t = 70 s): the schedule waits for the robot's measured progress, so the arrival is not latched
// while it is still 0.3 m out (with the time's progress alone it ended 1.14 cm off; sign 1.4 mm).
TEST(SmoothFaults, AHoldInTheFinalApproachDoesNotEndTheServoEarly) {
  const sim::Scenario sc = io::loadScenario(sourcePath("config/scenarios/fig2_a.yaml"),
                                            {"controller.switching=saturation", "faults.freeze_start_s=70",
                                             "faults.freeze_duration_s=15"});
  const Outcome o = run(sc);
  EXPECT_GE(o.summary.hold_steps, 1400);
  EXPECT_LE(std::fabs(o.summary.final_pose.x), 0.01);
  EXPECT_LE(std::fabs(o.summary.final_pose.phi), 0.5 * kDeg);
  EXPECT_LE(o.max_z, 0.0);
}

// A quarter of the 200-pose sweep at dt = 1/30 s (trials 0, 4, 8, ...; the whole sweep: README).
TEST(SmoothSweep, QuarterOfThe200PosesAt30HzSucceeds) {
  const std::string out = (std::filesystem::temp_directory_path() / "episervo_smooth_sweep_30hz").string();
  std::filesystem::remove_all(out);
  const episervo::test::Result r = episervo::test::runEpiservo(
      "sweep " + sourcePath("config/sweeps/poses_analytic_30hz.yaml") + " --shard 0/4 --jobs 2 --no-progress --out " + out);
  ASSERT_EQ(r.status, 0) << r.output;
  std::ifstream in(out + "/summary.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["trials"], 50);
  EXPECT_EQ(j["successes"], 50) << j["failed"].dump(2);
  std::filesystem::remove_all(out);
}
