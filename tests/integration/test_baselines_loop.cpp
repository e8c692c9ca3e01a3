// The image-based baselines (issue 18) in closed loop with analytic epipoles and the exact image
// points of the room scene (scenes/default.yaml): the shipped Fig. 2 scenarios with
// `controller.type` and `scene` set, their limits (1.2 m/s, 2 rad/s), dt = 10 ms, 120 s.
//
// two_step: bounds of issue 18, |x| <= 2 cm, |phi| <= 1 deg, and |z| <= 2 cm. Step 1 decays e_tx at
// |v| lambda_t / d >= 0.3 * 2 / 20 = 0.03 1/s, faster as d shrinks, and ends within 2 px of both
// epipoles (2 px at alpha = 600 px and d <= 2 m: x <= 7 mm, phi <= 0.2 deg); step 2 then removes the
// depth error at lambda_z = 0.3 1/s (measured: README, Baseline controllers, 5 mm and 0.22 deg at worst).
// ibvs: a unicycle cannot be stabilised at a pose by a smooth time-invariant feedback (Brockett), and
// the point-set law stops with a lateral offset from the Fig. 2 starts (README); on the target's axis,
// facing it, only the depth is wrong and the law converges: the same bounds from (0, -8 m, 0).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "episervo/io/scenario_yaml.h"
#include "episervo/io/scene_yaml.h"
#include "episervo/sim/simulation.h"
#include "loop_envelope.h"

namespace sim = episervo::sim;

namespace {
sim::RunSummary runOnRoom(const std::string& scenario, const std::vector<std::string>& sets,
                          episervo::test::LoopEnvelope& env) {
  const std::string scene_path = std::string(EPISERVO_SOURCE_DIR) + "/scenes/default.yaml";
  std::vector<std::string> all = sets;
  all.push_back("scene=" + scene_path);
  const sim::Scenario sc =
      episervo::io::loadScenario(std::string(EPISERVO_SOURCE_DIR) + "/config/scenarios/" + scenario + ".yaml", all);
  const episervo::vision::Scene scene = episervo::io::loadScene(scene_path);
  sim::Simulation s(sc, &scene);
  return s.run([&](const sim::StepRecord& r) { env.add(r); });
}

class TwoStepLoop : public ::testing::TestWithParam<std::string> {};

TEST_P(TwoStepLoop, ConvergesOnTheFig2Starts) {
  episervo::test::LoopEnvelope env;
  const sim::RunSummary summary = runOnRoom(GetParam(), {"controller.type=two_step"}, env);
  episervo::test::expectBaselineConverged(summary, env, 0.02);
}

INSTANTIATE_TEST_SUITE_P(Fig2, TwoStepLoop, ::testing::Values("fig2_a", "fig2_b", "fig2_c"));

TEST(IbvsLoop, ConvergesOnTheTargetsAxis) {
  episervo::test::LoopEnvelope env;
  const sim::RunSummary summary = runOnRoom("fig2_a", {"controller.type=ibvs", "robot.initial_pose=[0, -8, 0]"}, env);
  episervo::test::expectBaselineConverged(summary, env, 0.02);
  EXPECT_EQ(summary.hold_steps, 0);
}

TEST(IbvsLoop, RefusesAScenarioWithoutAScene) {
  const sim::Scenario sc = episervo::io::loadScenario(
      std::string(EPISERVO_SOURCE_DIR) + "/config/scenarios/fig2_a.yaml", {"controller.type=ibvs"});
  EXPECT_THROW(sim::Simulation{sc}, episervo::ConfigError);
}

}  // namespace
