// The PBVS baseline (controller.type: pbvs) in closed loop on the paper's Fig. 2 starts, analytic
// epipoles (the analytic source's true relative pose, with its scale), the shipped scenarios'
// limits (1.2 m/s, 2 rad/s), dt = 10 ms, 120 s. Bounds (issue 18): |x| <= 2 cm, |phi| <= 1 deg.
// With the default gains the linearised error decays at 0.1 1/s at worst, so from rho(0) <= 20 m
// the final errors are far below the bounds (measured: README, "Baseline controllers"); the
// bounds fail if the frames were mapped wrong (the robot would diverge) or the limits broke it.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "episervo/io/scenario_yaml.h"
#include "episervo/sim/simulation.h"
#include "loop_envelope.h"

namespace sim = episervo::sim;

namespace {

class PbvsLoop : public ::testing::TestWithParam<std::string> {};

TEST_P(PbvsLoop, ConvergesOnTheFig2Starts) {
  const sim::Scenario sc = episervo::io::loadScenario(
      std::string(EPISERVO_SOURCE_DIR) + "/config/scenarios/" + GetParam() + ".yaml", {"controller.type=pbvs"});
  ASSERT_EQ(sc.controller.type, "pbvs");
  sim::Simulation s(sc);
  episervo::test::LoopEnvelope env;
  const sim::RunSummary summary = s.run([&](const sim::StepRecord& r) { env.add(r); });
  episervo::test::expectBaselineConverged(summary, env, 0.01);  // the polar law approaches from behind: z <= +1 cm
  EXPECT_EQ(summary.hold_steps, 0);
}

INSTANTIATE_TEST_SUITE_P(Fig2, PbvsLoop, ::testing::Values("fig2_a", "fig2_b", "fig2_c"));

}  // namespace
