// Keeping the scene in view (issue 14) in the closed loop, room scene (scenes/default.yaml):
// visibility reporting with either epipole source, and the FOV-aware servo against the paper's law
// from the same-sign start of the issue, (6, -12, -15 deg).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <future>
#include <string>
#include <vector>

#include "episervo/app/sweep_trial.h"
#include "episervo/io/scenario_yaml.h"
#include "episervo/io/sweep_yaml.h"
#include "episervo/io/scene_yaml.h"
#include "episervo/sim/simulation.h"
#include "episervo/sim/visibility.h"

namespace sim = episervo::sim;
namespace io = episervo::io;
namespace ctl = episervo::control;

namespace {
constexpr double kDeg = M_PI / 180.0;

std::string sourcePath(const std::string& relative) { return std::string(EPISERVO_SOURCE_DIR) + "/" + relative; }

const episervo::vision::Scene& room() {
  static const episervo::vision::Scene scene = io::loadScene(sourcePath("scenes/default.yaml"));
  return scene;
}

struct LoopRun {
  std::vector<sim::StepRecord> rows;
  sim::RunSummary summary;
  double max_abs_ecx_true = 0.0;  ///< largest |e_cx| at the true pose while behind the target, t <= T [px]
};

LoopRun run(const std::vector<std::string>& overrides, bool with_scene, bool keep_rows = true) {
  const sim::Scenario sc = io::loadScenario(sourcePath("config/scenarios/analytic.yaml"), overrides);
  sim::Simulation s(sc, with_scene ? &room() : nullptr);
  LoopRun out;
  out.summary = s.run([&](const sim::StepRecord& r) {
    if (keep_rows) out.rows.push_back(r);
    if (r.pose.z < -0.5 && r.t <= sc.controller.smc.T)
      out.max_abs_ecx_true = std::max(out.max_abs_ecx_true, std::fabs(r.analytic.ecx));
  });
  return out;
}

const std::vector<std::string> kIssueStart = {"robot.initial_pose=[6, -12, -15]"};

std::vector<std::string> with(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}
}  // namespace

// Analytic epipoles with a scene: the trajectory is bit for bit the one without a scene (visibility
// is reported, never acted on), `visible` is the landmarks of the target image inside the current
// image at each row's true pose, and the summary's min_visible and view_lost_s are those of the rows.
// Without a scene: visible = -1, min_visible = -1 (null in summary.json).
TEST(FovVisibility, AnalyticRunsReportWhatACameraWouldHaveLostWithoutChangingTheirPath) {
  for (const bool fov : {false, true}) {
    const std::vector<std::string> ov =
        with(kIssueStart, {std::string("controller.fov_aware=") + (fov ? "true" : "false")});
    const LoopRun plain = run(ov, false);
    const LoopRun seen = run(ov, true);
    ASSERT_EQ(plain.rows.size(), seen.rows.size());
    const sim::Scenario sc = io::loadScenario(sourcePath("config/scenarios/analytic.yaml"), ov);
    const sim::LandmarkVisibility visibility(
        room(), episervo::vision::CameraModel(sc.camera.alphaX(), sc.camera.alphaY(), sc.camera.image_size_px[0],
                                              sc.camera.image_size_px[1]));
    int min_visible = 1 << 30;
    long lost = 0;
    for (std::size_t k = 0; k < plain.rows.size(); ++k) {
      const sim::StepRecord &a = plain.rows[k], &b = seen.rows[k];
      ASSERT_EQ(a.pose.x, b.pose.x);
      ASSERT_EQ(a.pose.z, b.pose.z);
      ASSERT_EQ(a.pose.phi, b.pose.phi);
      ASSERT_EQ(a.applied.v, b.applied.v);
      ASSERT_EQ(a.applied.w, b.applied.w);
      ASSERT_EQ(a.visible, -1);
      ASSERT_EQ(b.visible, visibility.count(b.pose));
      min_visible = std::min(min_visible, b.visible);
      lost += b.visible < sc.epipoles.estimator.min_points;
    }
    EXPECT_EQ(plain.summary.min_visible, -1);
    EXPECT_EQ(seen.summary.min_visible, min_visible);
    EXPECT_NEAR(seen.summary.view_lost_s, static_cast<double>(lost) * sc.sim.dt_s, 1e-9);
    if (fov) {
      EXPECT_GE(min_visible, 20) << "the FOV-aware servo keeps the room in view";
      EXPECT_EQ(lost, 0);
    } else {
      // The paper's law from this start converges with analytic epipoles (they ignore visibility),
      // but a camera would have lost the scene: fewer than 8 landmarks for seconds.
      EXPECT_LE(std::fabs(seen.summary.final_pose.x), 0.01);
      EXPECT_LT(min_visible, 8);
      EXPECT_GT(seen.summary.view_lost_s, 1.0);
    }
  }
}

// The issue's case on noise-free estimated epipoles (room scene, fm_8point, 30 Hz camera, dt = 10 ms,
// 120 s). The paper's law: e^d_cx(0) = +532 px for e_cx(0) = -532 px, the heading swings to about
// +55 deg, the scene leaves the image, every later estimate is refused (too_few_points) and the robot
// holds 13 m from the target. The FOV-aware servo: |e_cx| never above max(|e_cx(0)|, e_max) and inside
// e_max = 280 px once the turn is over, at least 20 landmarks in view, and it converges (bounds of the
// issue: |x| <= 2 cm, |phi| <= 0.5 deg). At every camera frame, `visible` equals the estimator's
// `points` (noise-free, no faults: the same correspondences).
TEST(FovLoop, TheSameSignStartOfTheIssueConvergesOnEstimatedEpipoles) {
  const std::vector<std::string> estimated = {"epipoles.source=estimated",
                                              "scene=" + sourcePath("scenes/default.yaml")};
  auto job = [&](bool fov) {
    return run(with(with(kIssueStart, estimated), {std::string("controller.fov_aware=") + (fov ? "true" : "false")}),
               true);
  };
  auto fa = std::async(std::launch::async, job, true);
  auto pa = std::async(std::launch::async, job, false);
  const LoopRun fov = fa.get(), paper = pa.get();

  long frames = 0;
  for (const LoopRun* r : {&fov, &paper})
    for (const sim::StepRecord& row : r->rows)
      if (row.estimate.frame) {
        ++frames;
        ASSERT_EQ(row.visible, row.estimate.points) << "t " << row.t;
      }
  EXPECT_GT(frames, 7000);

  EXPECT_FALSE(paper.summary.converged);
  EXPECT_GT(std::hypot(paper.summary.final_pose.x, paper.summary.final_pose.z), 10.0);
  EXPECT_LT(paper.summary.min_visible, 8);
  EXPECT_GT(paper.summary.view_lost_s, 100.0);
  EXPECT_GT(paper.summary.hold_steps, 10000);

  EXPECT_LE(std::fabs(fov.summary.final_pose.x), 0.02);
  EXPECT_LE(std::fabs(fov.summary.final_pose.phi), 0.5 * kDeg);
  EXPECT_GE(fov.summary.min_visible, 20);
  EXPECT_EQ(fov.summary.view_lost_s, 0.0);
  EXPECT_EQ(fov.summary.hold_steps, 0);
  EXPECT_FALSE(fov.summary.passed_target);
  // e_cx(0) = -532 px is outside the bound: the reference brings it inside during the turn and it
  // stays there (3 px: one camera period of the turn at ~alpha N / 2 = 120 px/s is 4 px; measured 0).
  const double ecx0 = fov.rows.front().analytic.ecx;
  EXPECT_NEAR(ecx0, -532.0, 1.0);
  EXPECT_LE(fov.max_abs_ecx_true, std::fabs(ecx0) + 1e-9);  // the guard never lets it move outwards
  bool inside = false;
  double worst = 0.0;
  for (const sim::StepRecord& r : fov.rows) {
    if (r.pose.z > -0.5 || r.t > 100.0) break;
    inside = inside || std::fabs(r.analytic.ecx) <= 280.0;
    if (inside) worst = std::max(worst, std::fabs(r.analytic.ecx) - 280.0);
  }
  EXPECT_TRUE(inside);
  EXPECT_LE(worst, 4.0);
}

// The issue's sweep (config/sweeps/fov_room.yaml: 200 starts x in [-8, 8] m, z in [-25, -6] m,
// phi in [-30, 30] deg, room scene, noise-free estimated epipoles, 30 Hz, dt = 10 ms, 120 s; its
// measured result is in the README), as a subset that fits the CPU budget of a test: its first
// kTrials trials, drawn exactly as `episervo sweep` draws them (app::drawTrial). The issue's bounds,
// per trial, for the starts that see at least 20 landmarks at t = 0: |x| <= 2 cm, |phi| <= 0.5 deg
// at the end, and never fewer than 12 landmarks in view. No tolerance is added to them: they are
// the issue's. (Starts that see fewer than 20 at t = 0 are outside the bound; they only have to
// keep the robot's command finite, which every run checks.) 40 trials, the issue's subset: 3.0 s of CPU (8.6 s wall at
// load 14 on 2 cores), measured 2026-12-15.
TEST(FovSweep, RoomSceneSubsetConvergesWithTheSceneInView) {
  constexpr int kTrials = 40;
  const io::SweepDefinition sweep = io::loadSweep(sourcePath("config/sweeps/fov_room.yaml"));
  struct Outcome {
    int visible0 = -1;
    sim::RunSummary summary;
  };
  auto trial = [&](int id) {
    const episervo::app::SweepTrial t = episervo::app::drawTrial(sweep, static_cast<std::uint64_t>(id));
    const sim::Scenario sc = io::loadScenario(sweep.base, t.overrides);
    sim::Simulation s(sc, &room());
    Outcome o;
    o.summary = s.run([&](const sim::StepRecord& r) {
      if (o.visible0 < 0) o.visible0 = r.visible;
    });
    return o;
  };
  std::vector<Outcome> out(kTrials);
  for (int id = 0; id < kTrials; id += 2) {  // two at a time: the 2 cores of CI
    auto a = std::async(std::launch::async, trial, id);
    auto b = std::async(std::launch::async, trial, id + 1);
    out[id] = a.get();
    out[id + 1] = b.get();
  }
  int eligible = 0;
  for (int id = 0; id < kTrials; ++id) {
    const Outcome& o = out[id];
    if (o.visible0 < 20) continue;
    ++eligible;
    const sim::RunSummary& s = o.summary;
    EXPECT_LE(std::fabs(s.final_pose.x), 0.02) << "trial " << id;
    EXPECT_LE(std::fabs(s.final_pose.phi), 0.5 * kDeg) << "trial " << id;
    EXPECT_GE(s.min_visible, 12) << "trial " << id;
  }
  EXPECT_GE(eligible, kTrials / 2) << "most starts of the workspace see the room at t = 0";
}
