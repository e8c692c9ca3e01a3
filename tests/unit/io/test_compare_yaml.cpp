// Comparison files (io/compare_yaml.h): a good file's trials and controllers, and each refusal
// naming the file, the line and the key.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "episervo/io/compare_yaml.h"
#include "scratch_dir.h"

namespace fs = std::filesystem;

namespace {

using episervo::io::CompareDefinition;
using episervo::io::InputError;
using episervo::io::loadCompare;

const std::string kSource = EPISERVO_SOURCE_DIR;

/// Writes \p text into a temporary comparison file (removed with the fixture).
class CompareFile : public episervo::test::ScratchDirTest {
 protected:
  CompareFile() : ScratchDirTest("episervo-compare-yaml-") {}
  std::string write(const std::string& text) { return ScratchDirTest::write("cmp.yaml", text); }
  /// The InputError loading \p text gives (fails the test when there is none).
  InputError errorOf(const std::string& text) {
    const std::string path = write(text);
    try {
      (void)loadCompare(path);
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), path) << e.what();
      return e;
    }
    ADD_FAILURE() << "no InputError for:\n" << text;
    return InputError("", 0, "", "");
  }
};

const std::string kBase = "base: " + kSource + "/config/scenarios/analytic.yaml\n";
const std::string kGood = kBase +
                          "starts: [[-3, -8, -30], [-4, -14, 0]]\n"
                          "success: {max_abs_x_m: 0.02, max_abs_phi_deg: 1}\n"
                          "set: {sim.duration_s: 5}\n"
                          "controllers:\n"
                          "  - {name: smc, type: epipolar_smc}\n"
                          "  - name: pbvs\n"
                          "    set: {controller.pbvs_k_rho: 0.3}\n";

TEST_F(CompareFile, GoodFileGivesTrialsAndControllers) {
  const CompareDefinition c = loadCompare(write(kGood));
  EXPECT_EQ(c.name, "cmp");
  EXPECT_EQ(c.sweep.trials, 2u);
  ASSERT_EQ(c.starts.size(), 2u);
  EXPECT_EQ(c.starts[1][1], -14.0);
  ASSERT_EQ(c.controllers.size(), 2u);
  EXPECT_EQ(c.controllers[1].type, "pbvs");  // the name by default
  EXPECT_DOUBLE_EQ(c.sweep.success.max_abs_x_m, 0.02);
  // Controller 1's trials: the file's set, then its type, then its own set.
  const auto s = episervo::io::controllerSweep(c, 1);
  ASSERT_EQ(s.set.size(), 3u);
  EXPECT_EQ(s.set[0].key, "sim.duration_s");
  EXPECT_EQ(s.set[1].key + "=" + s.set[1].value, "controller.type=pbvs");
  EXPECT_EQ(s.set[2].key, "controller.pbvs_k_rho");
}

TEST_F(CompareFile, SweepGivesItsTrialsAndSeed) {
  const CompareDefinition c = loadCompare(write("sweep: " + kSource +
                                                "/config/sweeps/room_handover_s1.yaml\n"
                                                "trials: 5\ncontrollers: [{name: smc, type: epipolar_smc}]\n"));
  EXPECT_EQ(c.sweep.trials, 5u);
  EXPECT_EQ(c.sweep.seed, 7u);
  EXPECT_DOUBLE_EQ(c.sweep.success.max_abs_x_m, 0.03);  // the sweep's criterion without `success`
  EXPECT_TRUE(c.starts.empty());
}

TEST_F(CompareFile, RefusalsNameTheLineAndKey) {
  struct Case {
    std::string text, key;
    int line;
    std::string message;
  };
  const std::string ctrls = "controllers: [{name: smc, type: epipolar_smc}]\n";
  const std::string starts = "starts: [[-3, -8, -30]]\nsuccess: {max_abs_x_m: 0.02, max_abs_phi_deg: 1}\n";
  const Case cases[] = {
      {kBase + starts + ctrls + "controlers: []\n", "controlers", 5, "did you mean `controllers`"},
      {kBase + starts + ctrls + "name: a\nname: b\n", "name", 6, "duplicate"},
      {kBase + "starts: [[-3, .nan, -30]]\nsuccess: {max_abs_x_m: 0.02, max_abs_phi_deg: 1}\n" + ctrls, "starts[0][1]",
       2, ""},
      {kBase + "starts: [[-3, -8]]\nsuccess: {max_abs_x_m: 0.02, max_abs_phi_deg: 1}\n" + ctrls, "starts[0]", 2, ""},
      {kBase + starts + ctrls + "sweep: x.yaml\n", "", 1, "not both"},
      {kBase + starts + "controllers: [{name: smc, type: smcc}]\n", "controllers[0].type", 4, "expected one of"},
      {kBase + starts + "controllers:\n  - name: smc\n    type: epipolar_smc\n    set: {controller.kcc: 1}\n",
       "controllers[0].set.controller.kcc", 7, "did you mean `controller.kc`"},
      {kBase + starts + "controllers:\n  - name: smc\n    type: epipolar_smc\n    set: {controller.kc: -1}\n",
       "controllers[0].set.controller.kc", 7, ""},
      {kBase + starts + "controllers:\n  - {name: smc, type: epipolar_smc}\n  - {name: smc, type: pbvs}\n",
       "controllers[1].name", 6, "another controller"},
      {kBase + starts + "controllers:\n  - {name: x, set: {controller.type: pbvs}}\n",
       "controllers[0].set.controller.type", 5, "as `type`"},
      {kBase + starts + "controllers:\n  - {name: a/b, type: pbvs}\n", "controllers[0].name", 5, "a label"},
      {kBase + starts + "controllers: []\n", "controllers", 4, "at least one"},
      {kBase + "starts: [[-3, -8, -30]]\n" + ctrls, "", 1, "success"},
      {kBase + starts + "set: {sim.seed: 3}\n" + ctrls, "set.sim.seed", 4, "sim.seed"},
      {kBase + starts + "trials: 3\n" + ctrls, "trials", 4, "only with `sweep`"},
      {"sweep: " + kSource + "/config/sweeps/room_handover_s1.yaml\ntrials: 101\n" + ctrls, "trials", 2, "[1, 100]"},
      {"sweep: " + kSource + "/config/sweeps/room_handover_s1.yaml\ntrials: two\n" + ctrls, "trials", 2, ""},
      {"sweep: " + kSource + "/config/sweeps/room_handover_s1.yaml\nset: {robot.initial_pose: [0, -8, 0]}\n" + ctrls,
       "set.robot.initial_pose", 2, "varies"},
      // ibvs servos on landmarks: without a scene the base scenario refuses it, at the controller.
      {kBase + starts + "controllers: [{name: ibvs}]\n", "controllers[0]", 4, "scene"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.text);
    const InputError e = errorOf(c.text);
    EXPECT_EQ(e.key(), c.key) << e.what();
    EXPECT_EQ(e.line(), c.line) << e.what();
    EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos) << e.what();
  }
}

TEST(ShippedComparisons, LoadWithTheIssuesBoundAndEveryController) {
  int files = 0;
  for (const auto& entry : fs::directory_iterator(kSource + "/config/compare")) {
    if (entry.path().extension() != ".yaml") continue;
    SCOPED_TRACE(entry.path().string());
    ++files;
    const CompareDefinition c = loadCompare(entry.path().string());
    EXPECT_DOUBLE_EQ(c.sweep.success.max_abs_x_m, 0.02);
    EXPECT_DOUBLE_EQ(c.sweep.success.max_abs_phi_deg, 1.0);
    ASSERT_EQ(c.controllers.size(), 4u);
    EXPECT_EQ(c.controllers[0].type, "epipolar_smc");                                   // the reference of the findings
    for (const auto& ctrl : c.controllers) EXPECT_TRUE(ctrl.set.empty()) << ctrl.name;  // each with its defaults
  }
  EXPECT_EQ(files, 3);
}

TEST_F(CompareFile, CommandLineSetIsNamedInItsError) {
  const std::string path = write(kGood);
  try {
    (void)loadCompare(path, {"controller.kc=-1"});
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--set controller.kc=-1"), std::string::npos) << e.what();
  }
}

}  // namespace
