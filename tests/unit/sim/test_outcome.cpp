// The outcome a run's summary states (sim/run_summary.h, README "Outcomes"): converged,
// lateral_only, stopped, lost, failed, decided from synthetic rows with the bounds of the shipped
// defaults (sim.converged_x_m 1 cm, sim.converged_phi_deg 0.5 deg, sim.converged_z_m 10 cm,
// sim.passed_target_m 1 cm, sim.lost_after_s 1 s).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "episervo/sim/run_summary.h"

namespace {

namespace sim = episervo::sim;
using episervo::control::Law;
using episervo::geometry::Pose2;

constexpr double kDeg = 3.14159265358979323846 / 180.0;
constexpr double kDt = 0.01;

/// Rows from t = 0 to \p duration_s; the pose goes from \p start to \p end linearly; \p at(t, record)
/// may change a row (its law, its measurement).
template <class F>
sim::RunSummary runOf(Pose2 start, Pose2 end, double duration_s, F at) {
  sim::RunStatistics stats("synthetic", 30.0, sim::OutcomeBounds{});
  const long n = std::lround(duration_s / kDt);
  for (long k = 0; k <= n; ++k) {
    sim::StepRecord r;
    r.step = k;
    r.t = k * kDt;
    const double a = static_cast<double>(k) / static_cast<double>(n);
    r.pose = Pose2{start.x + a * (end.x - start.x), start.z + a * (end.z - start.z), start.phi + a * (end.phi - start.phi)};
    r.law = Law::Decoupling;
    r.measurement_valid = true;
    at(r.t, r);
    stats.add(r);
  }
  return stats.finish();
}

sim::RunSummary runOf(Pose2 start, Pose2 end, double duration_s = 60.0) {
  return runOf(start, end, duration_s, [](double, sim::StepRecord&) {});
}

TEST(Outcome, AtTheTargetInAllThreeIsConverged) {
  const sim::RunSummary s = runOf({2.0, -10.0, 20 * kDeg}, {0.002, -0.05, 0.1 * kDeg});
  EXPECT_STREQ(s.outcome, "converged");
  EXPECT_TRUE(s.converged);
  EXPECT_NEAR(s.final_distance_m, std::hypot(0.002, 0.05), 1e-12);
  EXPECT_LT(s.stop_t_s, 0.0);
}

// The case: --set robot.initial_pose=[0,-10,10] said `converged: true` 10 m from the target.
TEST(Outcome, LateralCriterionMetTenMetresAwayIsLateralOnly) {
  const sim::RunSummary s = runOf({0.0, -10.0, 10 * kDeg}, {0.001, -10.0, 0.0});
  EXPECT_STREQ(s.outcome, "lateral_only");
  EXPECT_TRUE(s.converged) << "the paper's criterion (lateral_converged) is still met";
  EXPECT_NEAR(s.final_distance_m, 10.0, 1e-3);
  // Just outside the depth bound: still lateral_only; just inside: converged.
  EXPECT_STREQ(runOf({1.0, -5.0, 0.0}, {0.0, -0.1001, 0.0}).outcome, "lateral_only");
  EXPECT_STREQ(runOf({1.0, -5.0, 0.0}, {0.0, -0.0999, 0.0}).outcome, "converged");
}

TEST(Outcome, PassingTheTargetIsNeitherConvergedNorLateral) {
  // Ends on the axis, but went 5 cm past the target on the way (z > sim.passed_target_m).
  const sim::RunSummary s = runOf({0.5, -5.0, 0.0}, {0.0, -0.02, 0.0}, 60.0, [](double t, sim::StepRecord& r) {
    if (t > 20.0 && t < 21.0) r.pose.z = 0.05;
  });
  EXPECT_TRUE(s.passed_target);
  EXPECT_FALSE(s.converged);
  EXPECT_STREQ(s.outcome, "failed");
}

// The estimated run that ended in law `stop` at 47.6 s, 1.86 m away at -16.8 deg.
TEST(Outcome, ALatchedStopIsStoppedWithItsTimeReasonAndPose) {
  const Pose2 at_stop{0.5, -1.79, -16.8 * kDeg};
  const sim::RunSummary s = runOf({3.0, -12.0, 20 * kDeg}, at_stop, 47.6, [&](double t, sim::StepRecord& r) {
    if (t >= 47.6 - 1e-9) r.law = Law::Stop;
  });
  EXPECT_STREQ(s.outcome, "stopped");
  EXPECT_STREQ(s.stop_reason, "degenerate_frames");
  EXPECT_NEAR(s.stop_t_s, 47.6, 1e-9);
  EXPECT_NEAR(s.stop_pose.z, at_stop.z, 1e-9);
  EXPECT_NEAR(s.stop_pose.phi, at_stop.phi, 1e-9);
  EXPECT_NEAR(s.final_distance_m, std::hypot(0.5, 1.79), 1e-9);
}

TEST(Outcome, NoValidMeasurementInTheLastSecondIsLost) {
  const auto heldFrom = [](double t0) {
    return runOf({3.0, -12.0, 20 * kDeg}, {1.0, -4.0, 5 * kDeg}, 60.0, [t0](double t, sim::StepRecord& r) {
      if (t > t0) {
        r.measurement_valid = false;
        r.law = Law::Hold;
      }
    });
  };
  EXPECT_STREQ(heldFrom(58.5).outcome, "lost");    // 1.5 s without a measurement
  EXPECT_STREQ(heldFrom(59.5).outcome, "failed");  // 0.5 s: a short gap, not lost
  // Never a valid measurement (a start with too few points): lost.
  EXPECT_STREQ(heldFrom(-1.0).outcome, "lost");
}

TEST(Outcome, AnythingElseIsFailed) {
  const sim::RunSummary s = runOf({3.0, -12.0, 20 * kDeg}, {0.3, -2.0, 3 * kDeg});
  EXPECT_STREQ(s.outcome, "failed");
  EXPECT_FALSE(s.converged);
}

}  // namespace
