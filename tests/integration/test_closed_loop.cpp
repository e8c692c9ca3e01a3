// Closed loop on analytic epipoles (eq. 5), no noise: the paper's Section VI cases, with the paper's
// law (controller.switching: sign, as the shipped paper scenarios say).
// Bounds (issue "Core"): at T + 20 s, |x| <= 1 cm and |phi| <= 0.5 deg; z <= +1 cm throughout
// (the robot never drives past the target); commands within the actuator limits.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "episervo/sim/simulation.h"
#include "loop_envelope.h"

namespace sim = episervo::sim;

namespace {
constexpr double kDeg = M_PI / 180.0;

struct Case {
  std::string name;
  double x, z, phi_deg;  // initial pose
  double true_focal_mm;  // camera.focal_mm (the controller keeps 6 mm)
  bool crosses;          // e_cx must change sign (Fig. 2: sign(e_cx) = sign(e_tx) at the start)
};

struct Outcome : episervo::test::LoopEnvelope {
  sim::RunSummary summary;
};

Outcome runCase(const Case& c, double dt) {
  sim::Scenario sc;
  sc.name = c.name;
  sc.robot.initial_pose = {c.x, c.z, c.phi_deg * kDeg};
  sc.robot.limits.max_v = 1.2;
  sc.robot.limits.max_w = 2.0;
  sc.controller.smc.switching = episervo::control::Switching::Sign;  // the paper's law (the default: test_smooth_loop.cpp)
  sc.camera.focal_mm = c.true_focal_mm;
  sc.controller.focal_mm = 6.0;
  sc.controller.smc.d = 12.0;
  sc.sim.dt_s = dt;
  sc.sim.duration_s = sc.controller.smc.T + 20.0;
  sim::Simulation s(sc);
  Outcome o;
  o.summary = s.run([&](const sim::StepRecord& r) {
    o.add(r);
  });
  return o;
}

class ClosedLoop : public ::testing::TestWithParam<std::tuple<Case, double>> {};

TEST_P(ClosedLoop, ConvergesWithoutPassingTheTarget) {
  const auto& [c, dt] = GetParam();
  const Outcome o = runCase(c, dt);
  const episervo::geometry::Pose2& f = o.summary.final_pose;
  EXPECT_LE(std::fabs(f.x), 0.01) << "final x [m]";
  EXPECT_LE(std::fabs(f.phi), 0.5 * kDeg) << "final phi [rad]";
  EXPECT_LE(o.max_z, 0.01) << "z must stay <= +1 cm";
  EXPECT_LE(o.max_v, 1.2 + 1e-12);
  EXPECT_LE(o.max_w, 2.0 + 1e-12);
  EXPECT_FALSE(o.nonfinite);
  EXPECT_EQ(o.summary.hold_steps, 0);
  EXPECT_TRUE(o.summary.converged);
  if (c.crosses) {
    EXPECT_TRUE(o.summary.crossed_singularity) << "e_cx should change sign (Fig. 2)";
  }
}

// Fig. 2 (three non-singular starts) and Fig. 4 (camera axis exactly on the baseline: phi = atan2(x, -z)).
const Case kPaperCases[] = {
    {"fig2_a", -3.0, -8.0, -30.0, 6.0, false},
    {"fig2_b", -4.0, -14.0, 0.0, 6.0, true},
    {"fig2_c", 7.0, -18.0, 9.0, 6.0, true},
    {"fig4_a", -5.0, -12.0, std::atan2(5.0, 12.0) / kDeg * -1.0, 6.0, false},
    {"fig4_b", 4.0, -16.0, std::atan2(4.0, 16.0) / kDeg, 6.0, false},
};

// Table I: true focal length 4, 6, 8 mm with the controller at 6 mm; d = 8.54, 14.56, 19.92 m
// with the controller at 12 m.
const Case kTableICases[] = {
    {"table1_f4", 3.0, -8.0, 30.0, 4.0, false},
    {"table1_f6", -3.0, -8.0, -30.0, 6.0, false},
    {"table1_f8", -3.0, -8.0, -30.0, 8.0, false},
    {"table1_d14", -4.0, -14.0, -25.0, 6.0, false},
    {"table1_d20", 6.0, -19.0, 22.0, 6.0, false},
};

std::string caseName(const ::testing::TestParamInfo<std::tuple<Case, double>>& info) {
  const double dt = std::get<1>(info.param);
  const std::string period = dt < 0.005 ? "1ms" : (dt < 0.02 ? "10ms" : "30Hz");
  return std::get<0>(info.param).name + "_" + period;
}

INSTANTIATE_TEST_SUITE_P(PaperFigures, ClosedLoop,
                         ::testing::Combine(::testing::ValuesIn(kPaperCases), ::testing::Values(0.001, 0.01, 1.0 / 30.0)),
                         caseName);
INSTANTIATE_TEST_SUITE_P(TableI, ClosedLoop,
                         ::testing::Combine(::testing::ValuesIn(kTableICases), ::testing::Values(0.001, 0.01, 1.0 / 30.0)),
                         caseName);

TEST(ClosedLoopSingularStart, StartsInTheBoundedLawAndLeavesTheSingularity) {
  sim::Scenario sc;
  sc.robot.initial_pose = {-5.0, -12.0, -std::atan2(5.0, 12.0)};
  sc.sim.duration_s = 10.0;
  sc.controller.smc.fov_aware = false;  // the paper's singular start (a scenario's default keeps the scene in view)
  sim::Simulation s(sc);
  bool first = true, left = false;
  s.run([&](const sim::StepRecord& r) {
    if (first) {
      EXPECT_NEAR(r.measured.ecx, 0.0, 1e-9);
      EXPECT_EQ(r.law, episervo::control::Law::Bounded);
      EXPECT_NEAR(r.reference.ecx, -100.0, 1e-9);  // -sign(e_tx(0)) * singular_ecx_px
      first = false;
    }
    if (r.law == episervo::control::Law::Decoupling) left = true;
  });
  EXPECT_TRUE(left) << "the bounded law should take the robot off the singularity";
}

TEST(ClosedLoopTracking, TableIErrorsStaySmallUnderCalibrationError) {
  // Table I reports mean squared tracking errors of at most 3.23 (units and pixel size not
  // given). Ours, at dt = 1 ms with 10 um pixels, measure 0.01 to 3.8 px^2; the bound 5 px^2
  // (RMS 2.2 px) is below 1 % of every case's initial epipoles (>= 225 px), i.e. "small".
  for (const Case& c : kTableICases) {
    const Outcome o = runCase(c, 0.001);
    EXPECT_LT(o.summary.mse_xi_c_px2, 5.0) << c.name;
    EXPECT_LT(o.summary.mse_xi_t_px2, 5.0) << c.name;
  }
}
}  // namespace
