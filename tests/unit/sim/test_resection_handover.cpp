// The near-goal hand-over (sim/resection_handover.h): frame 0's measurement is the reconstructed C0's,
// every measurement from the resected pose is eq. (5) (and the third view, and the heading) at the true
// pose, and the switching condition with its hysteresis; a refused resection is never used.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "../vision/vision_fixtures.h"
#include "episervo/geometry/epipoles.h"
#include "episervo/geometry/third_view.h"
#include "episervo/sim/resection_handover.h"

namespace sim = episervo::sim;
namespace ev = episervo::vision;
namespace eg = episervo::geometry;
using ev::testing::kAlpha;
using ev::testing::kDeg;

namespace {

struct Rig {
  ev::Scene scene;
  ev::CameraModel camera = ev::testing::paperCamera();
  sim::EpipolesConfig config;
  eg::Pose2 start{-4.0, -14.0, 5.0 * kDeg};
  double d0 = std::hypot(-4.0, -14.0);

  Rig() {
    episervo::common::Random rng(11, 0);
    scene = ev::testing::randomScene(80, rng);
    config.handover = sim::EpipolesConfig::Handover::Resection;
    config.handover_distance = 0.2;
  }
  ev::Correspondences frame(const eg::Pose2& pose) const {
    ev::Correspondences m;
    ev::testing::makeCorrespondences(scene, pose, camera, m);
    return m;
  }
  /// A pose on the segment from the target to the start, at \p r initial distances, heading 2 deg.
  eg::Pose2 at(double r) const { return {r * start.x, r * start.z, 2.0 * kDeg}; }
};

void expectMeasurementOf(const eg::Pose2& truth, const eg::Pose2& start, const episervo::control::EpipoleMeasurement& m,
                         const std::string& what) {
  const eg::Epipoles e = eg::analyticEpipoles(truth, kAlpha);
  EXPECT_TRUE(m.valid) << what;
  EXPECT_FALSE(m.rotation_only) << what;
  EXPECT_NEAR(m.e.ecx, e.ecx, 1e-6 * std::max(1.0, std::fabs(e.ecx))) << what;
  EXPECT_NEAR(m.e.etx, e.etx, 1e-6 * std::max(1.0, std::fabs(e.etx))) << what;
  EXPECT_EQ(m.branch.target_in_front, eg::analyticBranch(truth).target_in_front) << what;
  EXPECT_EQ(m.branch.current_behind_target, eg::analyticBranch(truth).current_behind_target) << what;
  EXPECT_TRUE(m.heading_measured) << what;
  EXPECT_NEAR(m.phi, truth.phi, 1e-9) << what;
  const eg::ThirdViewEpipoles tv = eg::thirdViewEpipoles(truth, start, kAlpha);
  EXPECT_TRUE(m.initial.valid) << what;
  EXPECT_NEAR(m.initial.e.ei, tv.ei, 1e-6 * std::max(1.0, std::fabs(tv.ei))) << what;
  EXPECT_NEAR(m.initial.e.eip, tv.eip, 1e-6 * std::max(1.0, std::fabs(tv.eip))) << what;
}

}  // namespace

// Frame 0: the reconstruction's C0 gives eq. (5) at the start (scale-free), so step 1's references
// and step 2's e_cx(0), e_tx(0) are those every later resected measurement is consistent with.
TEST(ResectionHandover, FrameZeroMeasuresTheInitialPose) {
  Rig rig;
  sim::ResectionHandover h(rig.config, rig.camera, 1, true);
  ASSERT_TRUE(h.initialize(rig.frame(rig.start)).accepted());
  ASSERT_TRUE(h.ready());
  episervo::control::EpipoleMeasurement m;
  h.fill(m);
  const eg::Epipoles e = eg::analyticEpipoles(rig.start, kAlpha);
  EXPECT_NEAR(m.e.ecx, e.ecx, 1e-6);
  EXPECT_NEAR(m.e.etx, e.etx, 1e-6);
  EXPECT_TRUE(m.branch.target_in_front);
  EXPECT_TRUE(m.branch.current_behind_target);
  EXPECT_TRUE(h.record().used);
  EXPECT_NEAR(h.reconstruction().initial.x, rig.start.x / rig.d0, 1e-9);
}

// Noise-free: along the path, at the goal (zero baseline to the target) and past its plane, the
// measurement is eq. (5), the branch, the third view and the heading at the true pose.
TEST(ResectionHandover, TheMeasurementIsThatOfTheTruePose) {
  Rig rig;
  sim::ResectionHandover h(rig.config, rig.camera, 1, true);
  ASSERT_TRUE(h.initialize(rig.frame(rig.start)).accepted());
  for (const eg::Pose2& truth :
       {rig.at(0.5), rig.at(0.1), eg::Pose2{0.003, -0.02, -0.4 * kDeg}, eg::Pose2{0.002, 0.004, 0.3 * kDeg}}) {
    const ev::Correspondences f = rig.frame(truth);
    ASSERT_TRUE(h.update(f, false, true)) << truth.z;  // degenerate epipolar estimate: hand over
    episervo::control::EpipoleMeasurement m;
    h.fill(m);
    const eg::Pose2 scaled{truth.x / rig.d0, truth.z / rig.d0, truth.phi};
    EXPECT_NEAR(h.record().pose.x, scaled.x, 1e-9);
    EXPECT_NEAR(h.record().pose.z, scaled.z, 1e-9);
    expectMeasurementOf(truth, rig.start, m, "z = " + std::to_string(truth.z));
  }
}

// The switching condition: hand over below handover_distance (0.2 d0) or on a frame without parallax,
// back only above twice it with an accepted epipolar estimate; a refused resection is never used and
// leaves the state as it was.
TEST(ResectionHandover, SwitchingConditionWithHysteresis) {
  Rig rig;
  sim::ResectionHandover h(rig.config, rig.camera, 1, false);
  ASSERT_TRUE(h.initialize(rig.frame(rig.start)).accepted());
  struct Step {
    double r;         // resected distance [initial distances]
    bool accepted;    // the epipolar estimate was accepted
    bool degenerate;  // ... or refused for lack of parallax
    bool expect_used;
    const char* why;
  };
  const Step steps[] = {
      {0.60, true, false, false, "far, epipolar estimate accepted: no hand-over"},
      {0.55, false, false, false, "far, refused for another reason (e.g. outliers): the task holds, no hand-over"},
      {0.50, false, true, true, "far but no parallax: the resection bridges the frame"},
      {0.48, true, false, false, "accepted again beyond twice the distance: back to the epipoles"},
      {0.30, true, false, false, "between the distance and twice it, not handed over: stays epipolar"},
      {0.19, true, false, true, "below the distance: hand over"},
      {0.35, true, false, true, "between the distance and twice it, handed over: stays (hysteresis)"},
      {0.45, false, false, true, "beyond twice it but the epipolar estimate refused: stays"},
      {0.45, true, false, false, "beyond twice it and accepted: back"},
  };
  for (const Step& s : steps) {
    EXPECT_EQ(h.update(rig.frame(rig.at(s.r)), s.accepted, s.degenerate), s.expect_used) << s.why;
    EXPECT_EQ(h.record().used, s.expect_used) << s.why;
    EXPECT_TRUE(h.record().valid) << s.why;
  }
  // Hand over again, then a frame of garbage: refused, not used, the state kept.
  ASSERT_TRUE(h.update(rig.frame(rig.at(0.1)), true, false));
  const eg::Pose2 last = h.record().pose;
  ev::Correspondences garbage = rig.frame(rig.at(0.09));
  episervo::common::Random rng(3, 0);
  for (auto& p : garbage.current) p = {rng.uniform(0, 640), rng.uniform(0, 480)};
  EXPECT_FALSE(h.update(garbage, false, true));
  EXPECT_FALSE(h.record().valid);
  EXPECT_STRNE(h.record().refusal, "");
  EXPECT_TRUE(h.record().active) << "a refused resection changes nothing";
  EXPECT_EQ(h.record().pose.x, last.x);
  EXPECT_TRUE(h.update(rig.frame(rig.at(0.08)), false, true)) << "the next good frame is used";
}

// Without an accepted reconstruction (here: 7 points), the hand-over is unavailable and never used.
TEST(ResectionHandover, UnavailableWithoutAReconstruction) {
  Rig rig;
  sim::ResectionHandover h(rig.config, rig.camera, 1, false);
  ev::Correspondences f = rig.frame(rig.start);
  f.ids.resize(7);
  f.current.resize(7);
  f.target.resize(7);
  f.is_outlier.resize(7);
  EXPECT_FALSE(h.initialize(f).accepted());
  EXPECT_FALSE(h.ready());
  EXPECT_FALSE(h.record().used);
  EXPECT_FALSE(h.update(rig.frame(rig.at(0.05)), false, true));
}

// The scene grows from the resected frames (epipoles.resection_growth_views): a start turned away from the target sees
// part of the scene; the landmarks seen on the way in are added, and the measurement stays that of the true pose.
// With 0 views the scene is the reconstruction's.
TEST(ResectionHandover, TheSceneGrowsOnTheWayIn) {
  for (int views : {0, 8}) {
    Rig rig;
    rig.start = {3.0, -9.0, -25.0 * kDeg};
    rig.d0 = std::hypot(rig.start.x, rig.start.z);
    rig.config.resection_growth_views = views;
    sim::ResectionHandover h(rig.config, rig.camera, 1, true);
    ASSERT_TRUE(h.initialize(rig.frame(rig.start)).accepted());
    const std::size_t initial = h.reconstruction().size();
    for (int k = 1; k <= 60; ++k) {
      const double r = 1.0 - k / 60.0 * 0.9;
      h.update(rig.frame({r * rig.start.x, r * rig.start.z, r * rig.start.phi}), true, false);
      ASSERT_TRUE(h.record().valid) << k;
    }
    const eg::Pose2 truth{0.004, -0.01, 0.2 * kDeg};
    ASSERT_TRUE(h.update(rig.frame(truth), false, true));
    episervo::control::EpipoleMeasurement m;
    h.fill(m);
    expectMeasurementOf(truth, rig.start, m, "views " + std::to_string(views));
    const ev::Correspondences goal = rig.frame(truth);
    std::printf("views %d: %zu landmarks reconstructed, %zu after the path, %zu seen at the goal\n", views, initial,
                h.reconstruction().size(), goal.size());
    if (views == 0) {
      EXPECT_EQ(h.reconstruction().size(), initial);
    } else {
      EXPECT_GE(h.reconstruction().size(), initial + 10);
    }
  }
}
