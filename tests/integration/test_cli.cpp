// The command line contract (README "Running a scenario"): `episervo run SCENARIO.yaml [--set K=V]... [--out DIR]`,
// its output files, and exit status 2 with a message naming file, line and key for bad input.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "run_episervo.h"
#include "scratch_dir.h"

namespace fs = std::filesystem;

namespace {

using episervo::test::Result;
using episervo::test::runEpiservo;

class Cli : public episervo::test::ScratchDirTest {
protected:
  Cli() : ScratchDirTest("episervo_cli_") {}
  std::string out() const { return (dir_ / "out").string(); }
};

const char* kGood =
    "name: cli_case\n"
    "robot:\n"
    "  initial_pose: [-3, -8, -30]\n"
    "sim:\n"
    "  dt_s: 0.01\n"
    "  duration_s: 20.0\n";

/// The comma-separated fields of one CSV line (a trailing comma ends with an empty field).
std::vector<std::string> csvFields(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream ss(line);
  for (std::string c; std::getline(ss, c, ',');) fields.push_back(c);
  if (!line.empty() && line.back() == ',') fields.push_back("");
  return fields;
}

std::vector<std::string> csvHeader(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  return csvFields(line);
}

TEST_F(Cli, RunWritesTheThreeFilesOfTheContract) {
  const Result r = runEpiservo("run " + write("s.yaml", kGood) + " --out " + out());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(fs::exists(fs::path(out()) / "config.resolved.yaml"));
  const auto cols = csvHeader(out() + "/log.csv");
  for (const char* c : {"t_s", "x_m", "z_m", "phi_rad", "ecx_px", "etx_px", "ecx_ref_px", "etx_ref_px", "v_mps",
                        "w_radps", "law"})
    EXPECT_NE(std::find(cols.begin(), cols.end(), c), cols.end()) << c;
  // One row per control period, t = 0 .. 20 s at 10 ms: 2001 rows + header.
  std::ifstream in(out() + "/log.csv");
  long lines = 0;
  for (std::string l; std::getline(in, l);) ++lines;
  EXPECT_EQ(lines, 2002);
  std::ifstream js(out() + "/summary.json");
  const nlohmann::json j = nlohmann::json::parse(js);
  for (const char* k : {"scenario", "converged", "final", "mse_xi_c_px2", "mse_xi_t_px2", "max_abs_v_mps",
                        "max_abs_w_radps", "bounded_law_fraction", "law_switches", "passed_target", "steps",
                        "wall_time_s"})
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_EQ(j["scenario"], "cli_case");
  EXPECT_EQ(j["steps"], 2001);
  EXPECT_TRUE(j["final"].contains("phi_deg"));
  // No temporary directory left beside the output.
  for (const auto& e : fs::directory_iterator(dir_))
    EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << e.path();
}

TEST_F(Cli, ResolvedConfigReproducesTheRun) {
  ASSERT_EQ(runEpiservo("run " + write("s.yaml", kGood) + " --set robot.initial_pose=[7,-18,9] --out " + out()).status, 0);
  const std::string again = (dir_ / "again").string();
  const Result r = runEpiservo("run " + out() + "/config.resolved.yaml --out " + again);
  ASSERT_EQ(r.status, 0) << r.output;
  std::ifstream a(out() + "/log.csv"), b(again + "/log.csv");
  std::stringstream sa, sb;
  sa << a.rdbuf();
  sb << b.rdbuf();
  EXPECT_EQ(sa.str(), sb.str());
}

TEST_F(Cli, SetOverridesTheInitialPose) {
  const Result r = runEpiservo("run " + write("s.yaml", kGood) + " --set robot.initial_pose=[7,-18,9] --set sim.duration_s=1 --out " + out());
  ASSERT_EQ(r.status, 0) << r.output;
  std::ifstream in(out() + "/log.csv");
  std::string header, row;
  std::getline(in, header);
  std::getline(in, row);
  EXPECT_EQ(row.rfind("0,0,7,-18,", 0), 0u) << row;
}

struct BadCase {
  const char* name;
  std::string yaml;       // scenario text
  std::string extra;      // extra arguments
  const char* key;        // must appear in the message
  const char* line;       // ":LINE:" expected in the message (nullptr: not checked)
};

class CliBadInput : public Cli, public ::testing::WithParamInterface<BadCase> {};

TEST_P(CliBadInput, ExitsWithStatus2AndNamesTheKey) {
  const BadCase& c = GetParam();
  const std::string path = write("bad.yaml", c.yaml);
  const Result r = runEpiservo("run " + path + " " + c.extra + " --out " + out());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find(c.key), std::string::npos) << r.output;
  if (c.line) {
    EXPECT_NE(r.output.find(c.line), std::string::npos) << r.output;
  }
  EXPECT_FALSE(fs::exists(out())) << "nothing may be written for bad input";
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << "one line: " << r.output;
}

const BadCase kBad[] = {
    {"unknown_key", "robot:\n  initial_pose: [-3, -8, -30]\n  max_speed: 1\n", "", "robot.max_speed", ":3:"},
    {"wrong_type", "controller:\n  kc: fast\n", "", "controller.kc", ":2:"},
    {"nan", "sim:\n  dt_s: .nan\n", "", "sim.dt_s", ":2:"},
    {"infinity", "camera:\n  noise_px: .inf\n", "", "camera.noise_px", ":2:"},
    {"negative_gain", "controller:\n  T_s: 100\n  kt_sm: -2\n", "", "controller.kt_sm", ":3:"},
    {"zero_T", "controller:\n  T_s: 0\n", "", "controller.T_s", ":2:"},
    {"zero_dt", "sim:\n  dt_s: 0\n", "", "sim.dt_s", ":2:"},
    {"negative_dt", "sim:\n  dt_s: -0.01\n", "", "sim.dt_s", ":2:"},
    {"pose_at_target", "robot:\n  initial_pose: [0, 0, 0]\n", "", "robot.initial_pose", ":2:"},
    {"pose_in_front", "robot:\n  initial_pose: [1, 3, 0]\n", "", "robot.initial_pose", ":2:"},
    {"duplicate_key", "controller:\n  kc: 0.4\n  kc: 0.5\n", "", "controller.kc", ":3:"},
    {"set_missing_key", "name: x\n", "--set controller.gain=3", "controller.gain", nullptr},
    {"set_wrong_type", "name: x\n", "--set sim.dt_s=abc", "sim.dt_s", nullptr},
};

INSTANTIATE_TEST_SUITE_P(Cases, CliBadInput, ::testing::ValuesIn(kBad),
                         [](const ::testing::TestParamInfo<BadCase>& i) { return std::string(i.param.name); });

TEST_F(Cli, MissingScenarioFileIsBadInput) {
  const Result r = runEpiservo("run " + (dir_ / "nope.yaml").string() + " --out " + out());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("nope.yaml"), std::string::npos) << r.output;
}

TEST_F(Cli, BadArgumentsAreBadInput) {
  EXPECT_EQ(runEpiservo("run").status, 2);
  EXPECT_EQ(runEpiservo("fly").status, 2);
  EXPECT_EQ(runEpiservo("run " + write("s.yaml", kGood) + " --bogus").status, 2);
  EXPECT_EQ(runEpiservo("--help").status, 0);
}

TEST_F(Cli, UnwritableOutputDirectoryIsBadInput) {
  const std::string file = write("plainfile", "x");
  const Result r = runEpiservo("run " + write("s.yaml", kGood) + " --out " + file + "/sub");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("--out"), std::string::npos) << r.output;
}

TEST_F(Cli, KeysListsEveryDesignKey) {
  const Result r = runEpiservo("keys");
  ASSERT_EQ(r.status, 0);
  for (const char* k : {"robot.initial_pose", "robot.max_v_mps", "robot.max_w_radps", "camera.focal_mm", "camera.pixel_mm",
                        "camera.image_size_px", "camera.noise_px", "scene", "epipoles.source", "epipoles.estimator",
                        "controller.focal_mm", "controller.d_m", "controller.T_s", "controller.Th_rad", "controller.kc",
                        "controller.kt", "controller.kc_sm", "controller.kt_sm", "controller.M", "controller.N",
                        "sim.dt_s", "sim.duration_s", "sim.seed"})
    EXPECT_NE(r.output.find(std::string("`") + k + "`"), std::string::npos) << k;
}

TEST_F(Cli, VersionNamesTheProjectVersionAndTheCommit) {
  const Result r = runEpiservo("--version");
  ASSERT_EQ(r.status, 0) << r.output;
  // `episervo 0.1.0 (git abc1234)`: one line; the commit when built from a git checkout (this one).
  EXPECT_EQ(r.output.rfind("episervo 0.", 0), 0u) << r.output;
  EXPECT_NE(r.output.find(" (git "), std::string::npos) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
}

// The case: from (0, -10 m, 10 deg) the lateral criterion is met with the depth left
// (the law corrects x and phi; the depth is the zero dynamics (19)): `converged` stays true (the
// paper's criterion), the outcome says `lateral_only`, and the console line uses the same word.
TEST_F(Cli, ALateralOnlyRunSaysSoInTheSummaryAndTheConsole) {
  const Result r = runEpiservo("run " + write("s.yaml", kGood) +
                               " --set robot.initial_pose=[0,-10,10] --set sim.duration_s=120 --out " + out());
  ASSERT_EQ(r.status, 0) << r.output;
  std::ifstream js(out() + "/summary.json");
  const nlohmann::json j = nlohmann::json::parse(js);
  const double z = j["final"]["z_m"].get<double>();
  ASSERT_GT(std::fabs(z), 0.1) << "the case must leave depth: " << j.dump();
  EXPECT_TRUE(j["converged"].get<bool>()) << j.dump();
  EXPECT_TRUE(j["lateral_converged"].get<bool>()) << j.dump();
  EXPECT_EQ(j["outcome"], "lateral_only") << j.dump();
  EXPECT_NEAR(j["final"]["distance_m"].get<double>(), std::hypot(j["final"]["x_m"].get<double>(), z), 1e-9);
  EXPECT_TRUE(j["stop"].is_null());
  EXPECT_NE(r.output.find("cli_case: lateral_only"), std::string::npos) << r.output;
  // The default start converges in all three (|z| <= sim.converged_z_m = 10 cm at the end).
  const std::string conv = (dir_ / "conv").string();
  const Result c = runEpiservo("run " + write("s.yaml", kGood) + " --set sim.duration_s=120 --out " + conv);
  ASSERT_EQ(c.status, 0) << c.output;
  std::ifstream cs(conv + "/summary.json");
  const nlohmann::json k = nlohmann::json::parse(cs);
  EXPECT_EQ(k["outcome"], "converged") << k.dump();
  EXPECT_NE(c.output.find("cli_case: converged"), std::string::npos) << c.output;
}

// held_s: 0 at the rows that measured both epipoles; during a frozen image (1 s from t = 2 s,
// refused as frozen: the last measurement is held) it grows to about 1 s; elsewhere at most one
// camera period (30 Hz) plus a control period.
TEST_F(Cli, HeldColumnMarksTheRowsWhoseEpipolesWereNotMeasured) {
  const Result r = runEpiservo(
      "run " + write("s.yaml", kGood) +
      " --set sim.duration_s=5 --set faults.freeze_start_s=2 --set faults.freeze_duration_s=1 --out " + out());
  ASSERT_EQ(r.status, 0) << r.output;
  const auto cols = csvHeader(out() + "/log.csv");
  const auto at = [&](const char* name) { return std::find(cols.begin(), cols.end(), name) - cols.begin(); };
  ASSERT_LT(at("held_s"), static_cast<long>(cols.size()));
  std::ifstream in(out() + "/log.csv");
  std::string line;
  std::getline(in, line);
  double max_inside = 0.0, max_outside = 0.0;
  long zeros = 0;
  while (std::getline(in, line)) {
    const std::vector<std::string> f = csvFields(line);
    const double t = std::stod(f[at("t_s")]), held = std::stod(f[at("held_s")]);
    if (held == 0.0) ++zeros;
    if (t >= 2.0 && t < 3.1)
      max_inside = std::max(max_inside, held);
    else
      max_outside = std::max(max_outside, held);
  }
  EXPECT_GT(max_inside, 0.9);
  EXPECT_LE(max_outside, 1.0 / 30.0 + 0.01 + 1e-9);
  EXPECT_GT(zeros, 100);  // one per camera frame outside the freeze: about 30 per second
}

// Convergence only: images and plots off (the default scenario's and camera_rate's images are
// tested by the run page's tests on a shortened run; at full length they cost about 30 s and 3 min of CPU).
TEST_F(Cli, EveryShippedScenarioRunsAndConverges) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(fs::path(EPISERVO_SOURCE_DIR) / "config" / "scenarios")) {
    if (e.path().extension() != ".yaml") continue;
    ++n;
    const std::string o = (dir_ / e.path().stem()).string();
    const Result r =
        runEpiservo("run " + e.path().string() + " --set output.images=off --set output.plots=false --out " + o);
    ASSERT_EQ(r.status, 0) << e.path() << "\n" << r.output;
    std::ifstream js(o + "/summary.json");
    const nlohmann::json j = nlohmann::json::parse(js);
    EXPECT_TRUE(j["converged"].get<bool>()) << e.path();
    EXPECT_FALSE(j["passed_target"].get<bool>()) << e.path();
  }
  EXPECT_GE(n, 11);
}

// The analytic path of the default scenario is one override away (README "The two commands"): the
// default's pixel noise, given for its estimated epipoles, is not applied, and the run says so once,
// naming the file, line and key. (Images off to keep the test short: they do not depend on the source.)
TEST_F(Cli, TheDefaultScenarioRunsAnalyticWithOneSet) {
  const std::string scenario = (fs::path(EPISERVO_SOURCE_DIR) / "config" / "scenarios" / "default.yaml").string();
  const Result r = runEpiservo("run " + scenario +
                               " --set epipoles.source=analytic --set output.images=off --set output.plots=false "
                               "--no-progress --out " +
                               out());
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string warning = "episervo: warning: " + scenario + ":";
  const auto at = r.output.find(warning);
  ASSERT_NE(at, std::string::npos) << r.output;
  EXPECT_NE(r.output.find(": camera.noise_px: pixel noise 0.5 not applied: --set epipoles.source=analytic", at),
            std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find(warning, at + 1), std::string::npos) << "one warning only:\n" << r.output;
  std::ifstream resolved(out() + "/config.resolved.yaml");
  const std::string text((std::istreambuf_iterator<char>(resolved)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("\n  noise_px: 0 "), std::string::npos);
  EXPECT_NE(text.find("\n  source: analytic "), std::string::npos);
  std::ifstream js(out() + "/summary.json");
  const nlohmann::json j = nlohmann::json::parse(js);
  EXPECT_TRUE(j["converged"].get<bool>());
  // Analytic epipoles on the default start converge far inside the default's 3 cm bound (README).
  EXPECT_LT(std::abs(j["final"]["x_m"].get<double>()), 1e-3);
}

/// Total variation of column \p col of a run's log.csv over rows with t_s < \p until [its unit].
double totalVariation(const std::string& log, const std::string& col, double until) {
  const std::vector<std::string> header = csvHeader(log);
  const auto index = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  const std::size_t it = index("t_s"), ic = index(col);
  std::ifstream in(log);
  std::string line;
  std::getline(in, line);
  double tv = 0.0, last = std::nan("");
  while (std::getline(in, line)) {
    const std::vector<std::string> cells = csvFields(line);
    if (std::stod(cells.at(it)) >= until) break;
    const double v = std::stod(cells.at(ic));
    if (!std::isnan(last)) tv += std::fabs(v - last);
    last = v;
  }
  return tv;
}

// epipoles.filter_tau_s on the default scenario (room, sigma = 0.5 px, 30 Hz): the noise that (14)
// passes to v is what the filter removes. A first-order filter at g = 1 - exp(-(1/30) / 0.3) = 0.105
// leaves sqrt(g / (2 - g)) = 0.24 of white noise's amplitude and g / sqrt(2 - g) = 0.076 of its
// frame-to-frame steps, so the total variation of v over step 1 (the first 60 s, noise-dominated: the
// motion itself varies v by about 1 m/s) must fall by well over 3x; measured 5.5x (README).
TEST_F(Cli, FilteringTheEpipolesCalmsTheCommandsOfTheDefaultScenario) {
  const std::string scenario = (fs::path(EPISERVO_SOURCE_DIR) / "config" / "scenarios" / "default.yaml").string();
  double tv[2];
  for (int filtered = 0; filtered < 2; ++filtered) {
    const std::string o = out() + std::to_string(filtered);
    const Result r = runEpiservo("run " + scenario + " --set output.images=off --set output.plots=false " +
                                 "--set sim.duration_s=60 --set epipoles.filter_tau_s=" + (filtered ? "0.3" : "0") +
                                 " --no-progress --out " + o);
    ASSERT_EQ(r.status, 0) << r.output;
    tv[filtered] = totalVariation(o + "/log.csv", "v_cmd_mps", 60.0);
  }
  EXPECT_GT(tv[0], 3.0 * tv[1]) << "total variation of v: " << tv[0] << " m/s unfiltered, " << tv[1] << " filtered";
}

}  // namespace

// Start-up (issue 16, README "Performance"): a run without images does not load the media module
// nor the ~220 libraries it brings (OSMesa, ViSP's io, OpenCV's imgcodecs and videoio); a run with
// images loads the module, and through it OSMesa and the video back-end. The dynamic loader's own
// list of the objects it opens (LD_DEBUG=files: one "file=NAME [0];  needed by ..." or "dynamically
// loaded by ..." line per object) is the evidence, not a timing.
TEST_F(Cli, OnlyARunWithImagesLoadsTheMediaModuleAndItsLibraries) {
  const std::string scenario = write("s.yaml", kGood);
  const char* media[] = {"libepiservo_media.so", "libOSMesa.so", "libvisp_io.so", "libopencv_videoio.so",
                         "libopencv_imgcodecs.so"};
  const Result plain = runEpiservo("run " + scenario + " --out " + out() + " --no-progress", "LD_DEBUG=files");
  ASSERT_EQ(plain.status, 0) << plain.output.substr(0, 2000);
  ASSERT_NE(plain.output.find("file=libvisp_core.so"), std::string::npos) << "LD_DEBUG=files printed no list";
  for (const char* lib : media) EXPECT_EQ(plain.output.find(std::string("file=") + lib), std::string::npos) << lib;

  const Result images = runEpiservo("run " + scenario + " --out " + (dir_ / "images").string() +
                                        " --no-progress --set output.images=every_n --set output.images_every_n=1000",
                                    "LD_DEBUG=files");
  ASSERT_EQ(images.status, 0) << images.output.substr(0, 2000);
  EXPECT_TRUE(fs::exists(dir_ / "images" / "images" / "view_00000.png"));
  for (const char* lib : media) {
    EXPECT_NE(images.output.find(lib), std::string::npos) << lib << " not loaded by a run with images";
  }
}
