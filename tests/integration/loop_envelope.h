#pragma once
// What the robot received over a closed-loop run, for the safety assertions of the loop tests:
// the largest z (never past the target), the largest applied |v|, |w| (actuator limits), and
// whether the law ever asked a non-finite command. Feed it every StepRecord of Simulation::run().
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "episervo/sim/run_summary.h"
#include "episervo/sim/step_record.h"

namespace episervo {
namespace test {

struct LoopEnvelope {
  double max_z = -1e9;  ///< largest z [m]
  double max_v = 0.0;   ///< largest applied |v| [m/s]
  double max_w = 0.0;   ///< largest applied |w| [rad/s]
  bool nonfinite = false;  ///< a commanded v or w was NaN or infinite

  void add(const sim::StepRecord& r) {
    max_z = std::max(max_z, r.pose.z);
    max_v = std::max(max_v, std::fabs(r.applied.v));
    max_w = std::max(max_w, std::fabs(r.applied.w));
    if (!std::isfinite(r.commanded.v) || !std::isfinite(r.commanded.w)) nonfinite = true;
  }
};

/// The baselines' bounds (issue 18): final |x|, |z| <= 2 cm, |phi| <= 1 deg; z <= \p max_z [m]
/// throughout; the shipped Fig. 2 limits (1.2 m/s, 2 rad/s) respected; every command finite.
inline void expectBaselineConverged(const sim::RunSummary& summary, const LoopEnvelope& env, double max_z) {
  const geometry::Pose2& f = summary.final_pose;
  EXPECT_LE(std::fabs(f.x), 0.02) << "final x [m]";
  EXPECT_LE(std::fabs(f.z), 0.02) << "final z [m]";
  EXPECT_LE(std::fabs(f.phi), M_PI / 180.0) << "final phi [rad]";
  EXPECT_LE(env.max_z, max_z) << "largest z [m]";
  EXPECT_LE(env.max_v, 1.2 + 1e-12);
  EXPECT_LE(env.max_w, 2.0 + 1e-12);
  EXPECT_FALSE(env.nonfinite);
}

}  // namespace test
}  // namespace episervo
