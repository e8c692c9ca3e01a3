// `episervo sweep` and `episervo merge` (issue 6): shards merged equal the unsharded run, the
// thread count changes nothing, resume does not rerun trials, a failed trial's command reruns
// it, bad sweep files exit 2 naming the key, and the 200-pose analytic sweep succeeds.
//
// trials.csv and summary.json hold no wall time (it is in timing.csv), so they are compared
// byte for byte. Most cases call app::runSweep / app::mergeSweeps in this process (starting the
// executable costs more than a 20 s trial); the command-line contract (arguments, exit
// statuses, progress, the rerun command) is tested through the executable.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "episervo/app/merge_command.h"
#include "episervo/app/sweep_command.h"
#include "run_episervo.h"
#include "read_file.h"
#include "scratch_dir.h"

namespace fs = std::filesystem;

namespace {

using episervo::test::Result;
using episervo::test::runEpiservo;

/// `episervo sweep FILE --out OUT [--jobs J] [--shard S]` in this process, without progress output.
Result sweepIn(const std::string& file, const std::string& out, unsigned jobs = 0, const std::string& shard = "",
               bool keep_runs = false) {
  episervo::app::SweepOptions o;
  o.sweep_path = file;
  o.out_dir = out;
  o.jobs = jobs;
  o.shard = shard;
  o.keep_runs = keep_runs;
  o.progress = false;
  std::ostringstream so, se;
  Result r;
  r.status = episervo::app::runSweep(o, so, se);
  r.output = so.str() + se.str();
  return r;
}

/// `episervo merge DIRS... --out OUT` in this process.
Result mergeIn(const std::vector<std::string>& dirs, const std::string& out) {
  episervo::app::MergeOptions o;
  o.inputs = dirs;
  o.out_dir = out;
  std::ostringstream so, se;
  Result r;
  r.status = episervo::app::mergeSweeps(o, so, se);
  r.output = so.str() + se.str();
  return r;
}

/// Sets environment variables for the lifetime of the object.
class ScopedEnv {
public:
  explicit ScopedEnv(std::vector<std::pair<std::string, std::string>> vars) : vars_(std::move(vars)) {
    for (const auto& [k, v] : vars_) ::setenv(k.c_str(), v.c_str(), 1);
  }
  ~ScopedEnv() {
    for (const auto& [k, v] : vars_) ::unsetenv(k.c_str());
  }

private:
  std::vector<std::pair<std::string, std::string>> vars_;
};

using episervo::test::readFile;

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  for (std::string l; std::getline(ss, l);) out.push_back(l);
  return out;
}

/// trials.csv as rows of named cells (no quoted commas in the columns read here).
std::vector<std::map<std::string, std::string>> readTrials(const fs::path& p) {
  const auto ls = lines(readFile(p));
  std::vector<std::map<std::string, std::string>> rows;
  if (ls.empty()) return rows;
  const auto split = [](const std::string& l) {
    std::vector<std::string> cells;
    std::string cell;
    bool quoted = false;
    for (const char c : l) {
      if (c == '"') quoted = !quoted;
      else if (c == ',' && !quoted) {
        cells.push_back(cell);
        cell.clear();
      } else {
        cell += c;
      }
    }
    cells.push_back(cell);
    return cells;
  };
  const auto header = split(ls[0]);
  for (std::size_t i = 1; i < ls.size(); ++i) {
    const auto cells = split(ls[i]);
    std::map<std::string, std::string> row;
    for (std::size_t c = 0; c < header.size() && c < cells.size(); ++c) row[header[c]] = cells[c];
    rows.push_back(row);
  }
  return rows;
}

const std::string kBase = std::string(EPISERVO_SOURCE_DIR) + "/config/scenarios/analytic.yaml";

/// A small, fast sweep: 13 trials of 20 s, a pose, a number and two kinds of choices
/// (one with commas, quoted in the CSV).
std::string smallSweep(const std::string& extra = "", int trials = 13) {
  return "name: small\n"
         "base: " + kBase + "\n"
         "trials: " + std::to_string(trials) + "\n"
         "seed: 7\n"
         "vary:\n"
         "  robot.initial_pose: {uniform: [[-6, -20, -25], [6, -8, 25]]}\n"
         "  controller.kc: {uniform: [0.3, 0.5]}\n"
         "  camera.image_size_px: {choice: [[640, 480], [800, 600]]}\n"
         "  epipoles.estimator: {choice: [fm_8point, fm_ransac, essential]}\n"
         "set:\n"
         "  sim.duration_s: 20\n" + extra +
         "success:\n"
         "  max_abs_x_m: 0.5\n"
         "  max_abs_phi_deg: 10\n";
}

class Sweep : public episervo::test::ScratchDirTest {
protected:
  Sweep() : ScratchDirTest("episervo_sweep_", /*keep_on_failure=*/true) {}
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
};

void expectSameResults(const fs::path& a, const fs::path& b) {
  for (const char* f : {"trials.csv", "summary.json", "sweep.json"}) {
    ASSERT_TRUE(fs::exists(a / f)) << a / f;
    ASSERT_TRUE(fs::exists(b / f)) << b / f;
    EXPECT_EQ(readFile(a / f), readFile(b / f)) << f;
  }
}

TEST_F(Sweep, WritesTheTrialsTableAndTheSummary) {
  const std::string sweep = write("s.yaml", smallSweep());
  const Result r = runEpiservo("sweep " + sweep + " --jobs 2 --out " + path("out"));
  ASSERT_EQ(r.status, 0) << r.output;
  const auto rows = readTrials(path("out") + "/trials.csv");
  ASSERT_EQ(rows.size(), 13u);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(rows[i].at("id"), std::to_string(i));
    for (const char* c : {"seed", "robot.initial_pose.x_m", "robot.initial_pose.z_m", "robot.initial_pose.phi_deg",
                          "controller.kc", "camera.image_size_px", "epipoles.estimator", "converged", "final_x_m",
                          "final_z_m", "final_phi_deg", "max_abs_v_mps", "max_abs_w_radps", "law_switches",
                          "outcome", "reversals_v", "reversals_w", "total_variation_v_mps", "total_variation_w_radps",
                          "error"})
      EXPECT_TRUE(rows[i].count(c)) << c;
    EXPECT_EQ(rows[i].at("error"), "");
    const std::string outcome = rows[i].at("outcome");
    EXPECT_TRUE(outcome == "converged" || outcome == "lateral_only" || outcome == "stopped" || outcome == "lost" ||
                outcome == "failed")
        << outcome;
    const double x = std::stod(rows[i].at("robot.initial_pose.x_m"));
    const double kc = std::stod(rows[i].at("controller.kc"));
    EXPECT_TRUE(x >= -6 && x < 6) << x;
    EXPECT_TRUE(kc >= 0.3 && kc < 0.5) << kc;
    const std::string size = rows[i].at("camera.image_size_px");
    EXPECT_TRUE(size == "[640, 480]" || size == "[800, 600]") << size;
  }
  EXPECT_EQ(lines(readFile(path("out") + "/timing.csv")).size(), 14u);
  EXPECT_FALSE(fs::exists(path("out") + "/trials.partial.csv"));
  std::ifstream js(path("out") + "/summary.json");
  const nlohmann::json j = nlohmann::json::parse(js);
  EXPECT_EQ(j["trials"], 13);
  // Trials per outcome: the five words, summing to the trials, as trials.csv says.
  std::uint64_t total = 0;
  for (const char* o : {"converged", "lateral_only", "stopped", "lost", "failed"}) {
    ASSERT_TRUE(j["outcomes"].contains(o)) << o;
    std::uint64_t n = 0;
    for (const auto& row : rows) n += row.at("outcome") == o ? 1 : 0;
    EXPECT_EQ(j["outcomes"][o].get<std::uint64_t>(), n) << o;
    total += n;
  }
  EXPECT_EQ(total, 13u);
  EXPECT_NE(r.output.find(" succeeded ("), std::string::npos) << r.output;
  for (const char* k : {"successes", "success_rate", "failed_ids", "failed", "percentiles"}) EXPECT_TRUE(j.contains(k)) << k;
  for (const char* k : {"abs_final_x_m", "abs_final_phi_deg", "abs_final_z_m"})
    for (const char* p : {"p50", "p90", "p99", "max"}) EXPECT_TRUE(j["percentiles"][k].contains(p)) << k << " " << p;
  EXPECT_EQ(readFile(path("out") + "/summary.json").find("wall"), std::string::npos) << "no wall time in summary.json";
}

TEST_F(Sweep, TwoShardsMergedEqualTheUnshardedRunTrialForTrial) {
  const std::string sweep = write("s.yaml", smallSweep());
  ASSERT_EQ(sweepIn(sweep, path("all")).status, 0);
  for (int i = 0; i < 2; ++i) {
    const Result r = sweepIn(sweep, path("shard" + std::to_string(i)), 0, std::to_string(i) + "/2");
    ASSERT_EQ(r.status, 0) << r.output;
  }
  EXPECT_EQ(readTrials(path("shard0") + "/trials.csv").size(), 7u);  // ids 0, 2, ..., 12
  EXPECT_EQ(readTrials(path("shard1") + "/trials.csv").size(), 6u);
  const Result m = mergeIn({path("shard1"), path("shard0")}, path("merged"));
  ASSERT_EQ(m.status, 0) << m.output;
  expectSameResults(path("all"), path("merged"));
  EXPECT_EQ(lines(readFile(path("merged") + "/timing.csv")).size(), 14u);
}

TEST_F(Sweep, ThreeShardsFromTheSlurmArrayMergeToTheUnshardedRun) {
  const std::string sweep = write("s.yaml", smallSweep());
  ASSERT_EQ(sweepIn(sweep, path("all"), 1).status, 0);
  std::vector<std::string> dirs;
  for (int i = 0; i < 3; ++i) {
    // An array --array=4-6: the shard is ID - MIN.
    const ScopedEnv env({{"SLURM_ARRAY_TASK_ID", std::to_string(4 + i)},
                         {"SLURM_ARRAY_TASK_MIN", "4"},
                         {"SLURM_ARRAY_TASK_COUNT", "3"}});
    const std::string out = path("s" + std::to_string(i));
    const Result r = sweepIn(sweep, out);
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("shard " + std::to_string(i) + "/3"), std::string::npos) << r.output;
    dirs.push_back(out);
  }
  ASSERT_EQ(mergeIn(dirs, path("merged")).status, 0);
  expectSameResults(path("all"), path("merged"));
}

TEST_F(Sweep, OneAndTwoJobsGiveIdenticalFiles) {
  const std::string sweep = write("s.yaml", smallSweep());
  ASSERT_EQ(sweepIn(sweep, path("j1"), 1).status, 0);
  ASSERT_EQ(sweepIn(sweep, path("j2"), 2).status, 0);
  ASSERT_EQ(sweepIn(sweep, path("j5"), 5).status, 0);
  expectSameResults(path("j1"), path("j2"));
  expectSameResults(path("j1"), path("j5"));
}

TEST_F(Sweep, ResumeDoesNotRerunTrials) {
  const std::string sweep = write("s.yaml", smallSweep());
  const std::string out = path("out");
  ASSERT_EQ(sweepIn(sweep, out).status, 0);
  const std::string complete = readFile(out + "/trials.csv");

  // Mark trial 2's row (a rerun would overwrite the mark) and delete trial 4's row.
  auto ls = lines(complete);
  ASSERT_EQ(ls.size(), 14u);
  const std::string original2 = ls[3];
  ASSERT_EQ(ls[3].rfind("2,", 0), 0u);
  ls[3] += "MARK";  // inside the error column: the row now says it did not run
  ls.erase(ls.begin() + 5);  // trial 4
  std::string tampered;
  for (const auto& l : ls) tampered += l + "\n";
  std::ofstream(out + "/trials.csv", std::ios::binary) << tampered;

  const Result r = sweepIn(sweep, out);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("12 of 13 trials already done"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("1 run now"), std::string::npos) << r.output;
  const auto after = lines(readFile(out + "/trials.csv"));
  ASSERT_EQ(after.size(), 14u);
  EXPECT_EQ(after[3], original2 + "MARK") << "trial 2 was run again";
  EXPECT_EQ(after[5], lines(complete)[5]) << "trial 4 was not rerun identically";

  // Nothing left: a third run runs nothing and writes the same files.
  const Result again = sweepIn(sweep, out);
  ASSERT_EQ(again.status, 0) << again.output;
  EXPECT_NE(again.output.find("0 run now"), std::string::npos) << again.output;
}

TEST_F(Sweep, ResumeAfterAnInterruptionKeepsTheFlushedRowsAndDropsACutLine) {
  const std::string sweep = write("s.yaml", smallSweep());
  ASSERT_EQ(sweepIn(sweep, path("ref")).status, 0);

  // What an interrupted run leaves: its marker, sweep.json and a partial file, its last line cut
  // (a SIGKILL; SIGINT and SIGTERM end the trials under way without a row: test_atomic_output.cpp).
  const std::string out = path("out");
  fs::create_directories(out);
  fs::copy_file(path("ref") + "/.episervo.json", out + "/.episervo.json");
  fs::copy_file(path("ref") + "/sweep.json", out + "/sweep.json");
  const auto ref = lines(readFile(path("ref") + "/trials.csv"));
  std::string partial = ref[0] + ",wall_time_s\n";
  for (int id : {0, 5, 9}) partial += ref[static_cast<std::size_t>(id + 1)] + ",0.125\n";
  partial += ref[3].substr(0, 10);  // trial 2, cut in the middle
  std::ofstream(out + "/trials.partial.csv", std::ios::binary) << partial;

  const Result r = sweepIn(sweep, out);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("3 of 13 trials already done"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("10 run now"), std::string::npos) << r.output;
  EXPECT_EQ(readFile(out + "/trials.csv"), readFile(path("ref") + "/trials.csv"));
  EXPECT_EQ(readFile(out + "/summary.json"), readFile(path("ref") + "/summary.json"));
  EXPECT_FALSE(fs::exists(out + "/trials.partial.csv"));
  // The wall times of the trials not rerun are kept.
  const auto timing = lines(readFile(out + "/timing.csv"));
  EXPECT_EQ(timing[1], "0,0.125");
  EXPECT_EQ(timing[6], "5,0.125");
}

TEST_F(Sweep, ResumeRefusesADirectoryOfAnotherSweepOrShard) {
  const std::string out = path("out");
  ASSERT_EQ(sweepIn(write("a.yaml", smallSweep("", 4)), out).status, 0);
  const Result other = sweepIn(write("b.yaml", smallSweep("", 5)), out);
  EXPECT_EQ(other.status, 2) << other.output;
  EXPECT_NE(other.output.find("--out"), std::string::npos) << other.output;
  const Result shard = sweepIn(path("a.yaml"), out, 0, "1/2");
  EXPECT_EQ(shard.status, 2) << shard.output;
  EXPECT_NE(shard.output.find("shard 0/1"), std::string::npos) << shard.output;
}

TEST_F(Sweep, AFailedTrialsCommandRerunsItBitForBit) {
  // An impossible criterion: every trial fails and gets its command.
  std::string text = smallSweep("", 3);
  text.replace(text.find("max_abs_x_m: 0.5"), 16, "max_abs_x_m: 1.0e-12");
  const std::string sweep = write("s.yaml", text);
  ASSERT_EQ(runEpiservo("sweep " + sweep + " --no-progress --out " + path("out")).status, 0);
  std::ifstream js(path("out") + "/summary.json");
  const nlohmann::json j = nlohmann::json::parse(js);
  ASSERT_EQ(j["successes"], 0);
  ASSERT_EQ(j["failed_ids"], nlohmann::json::array({0, 1, 2}));
  const auto rows = readTrials(path("out") + "/trials.csv");
  for (int id = 0; id < 3; ++id) {
    std::string command = j["failed"][id]["command"];
    ASSERT_EQ(command.rfind("episervo run ", 0), 0u) << command;
    const std::string rerun_dir = path("rerun" + std::to_string(id));
    const Result r = runEpiservo(command.substr(std::string("episervo ").size()) + " --no-progress --out " + rerun_dir);
    ASSERT_EQ(r.status, 0) << command << "\n" << r.output;
    std::ifstream rs(rerun_dir + "/summary.json");
    const nlohmann::json s = nlohmann::json::parse(rs);
    EXPECT_EQ(s["final"]["x_m"].get<double>(), std::stod(rows[static_cast<std::size_t>(id)].at("final_x_m"))) << command;
    EXPECT_EQ(s["final"]["z_m"].get<double>(), std::stod(rows[static_cast<std::size_t>(id)].at("final_z_m"))) << command;
    EXPECT_EQ(s["law_switches"].get<long>(), std::stol(rows[static_cast<std::size_t>(id)].at("law_switches")));
  }
}

TEST_F(Sweep, KeepRunsWritesEachTrialsRunDirectory) {
  const std::string sweep = write("s.yaml", smallSweep("", 2));
  ASSERT_EQ(sweepIn(sweep, path("out"), 0, "", true).status, 0);
  for (const char* t : {"trial-000000", "trial-000001"})
    for (const char* f : {"config.resolved.yaml", "log.csv", "summary.json"})
      EXPECT_TRUE(fs::exists(fs::path(path("out")) / "runs" / t / f)) << t << "/" << f;
}

TEST_F(Sweep, PrintsPlainProgressLinesWhenNotOnATerminal) {
  const std::string sweep = write("s.yaml", smallSweep("", 20));
  const Result r = runEpiservo("sweep " + sweep + " --out " + path("out"));
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("small: 2/20 trials (10%)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("small: 20/20 trials (100%)"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find('\r'), std::string::npos) << "no bar when stderr is not a terminal";
}

TEST_F(Sweep, MergeRefusesMissingTrialsAndOtherSweeps) {
  const std::string sweep = write("s.yaml", smallSweep("", 6));
  ASSERT_EQ(sweepIn(sweep, path("s0"), 0, "0/2").status, 0);
  const Result missing = mergeIn({path("s0")}, path("m"));
  EXPECT_EQ(missing.status, 2) << missing.output;
  EXPECT_NE(missing.output.find("3 of 6 trials are missing (1, 3, 5)"), std::string::npos) << missing.output;
  EXPECT_FALSE(fs::exists(path("m")));

  ASSERT_EQ(sweepIn(write("t.yaml", smallSweep("", 7)), path("t1"), 0, "1/2").status, 0);
  const Result other = mergeIn({path("s0"), path("t1")}, path("m"));
  EXPECT_EQ(other.status, 2) << other.output;
  EXPECT_NE(other.output.find("another sweep"), std::string::npos) << other.output;

  const Result none = mergeIn({path("nothing")}, path("m"));
  EXPECT_EQ(none.status, 2) << none.output;
  EXPECT_NE(none.output.find("sweep.json"), std::string::npos) << none.output;
}

struct BadSweep {
  const char* name;
  std::string yaml;  // the sweep file
  const char* key;   // must appear in the message
  const char* line;  // ":LINE:" expected in the message (nullptr: not checked)
};

void PrintTo(const BadSweep& c, std::ostream* os) { *os << c.name; }

class SweepBadInput : public Sweep, public ::testing::WithParamInterface<BadSweep> {};

TEST_P(SweepBadInput, ExitsWithStatus2AndNamesTheKey) {
  const BadSweep& c = GetParam();
  const std::string file = write("bad.yaml", c.yaml);
  const Result r = sweepIn(file, path("out"));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find(c.key), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("bad.yaml"), std::string::npos) << r.output;
  if (c.line) {
    EXPECT_NE(r.output.find(c.line), std::string::npos) << r.output;
  }
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << "one line: " << r.output;
  EXPECT_FALSE(fs::exists(path("out"))) << "nothing may be written for a bad sweep file";
}

const std::string kHead = "base: " + kBase + "\ntrials: 3\n";
const std::string kSuccess = "success: {max_abs_x_m: 0.01, max_abs_phi_deg: 0.5}\n";

const BadSweep kBadSweeps[] = {
    {"unknown_top_key", kHead + "trails: 4\n" + kSuccess, "trails", ":3:"},
    {"missing_base", "trials: 3\n" + kSuccess, "`base`", nullptr},
    {"missing_success", kHead, "`success`", nullptr},
    {"base_not_found", "base: nowhere.yaml\ntrials: 3\n" + kSuccess, "base", ":1:"},
    {"trials_zero", "base: " + kBase + "\ntrials: 0\n" + kSuccess, "trials", ":2:"},
    {"trials_float", "base: " + kBase + "\ntrials: 2.5\n" + kSuccess, "trials", ":2:"},
    {"seed_negative", kHead + "seed: -1\n" + kSuccess, "seed", ":3:"},
    {"duplicate_key", kHead + "seed: 1\nseed: 2\n" + kSuccess, "seed", ":4:"},
    {"vary_unknown_key", kHead + "vary:\n  camera.focal_m: {uniform: [5, 7]}\n" + kSuccess, "vary.camera.focal_m", ":4:"},
    {"vary_did_you_mean", kHead + "vary:\n  camera.focal_m: {uniform: [5, 7]}\n" + kSuccess, "camera.focal_mm", nullptr},
    {"vary_section", kHead + "vary:\n  camera: {uniform: [5, 7]}\n" + kSuccess, "vary.camera", ":4:"},
    {"vary_seed", kHead + "vary:\n  sim.seed: {choice: [1, 2]}\n" + kSuccess, "vary.sim.seed", ":4:"},
    {"vary_unknown_distribution", kHead + "vary:\n  camera.focal_mm: {normal: [6, 1]}\n" + kSuccess, "vary.camera.focal_mm.normal", ":4:"},
    {"vary_two_distributions", kHead + "vary:\n  camera.focal_mm: {uniform: [5, 7], choice: [6]}\n" + kSuccess, "vary.camera.focal_mm", ":4:"},
    {"uniform_lo_above_hi", kHead + "vary:\n  camera.focal_mm: {uniform: [7, 5]}\n" + kSuccess, "vary.camera.focal_mm.uniform", ":4:"},
    {"uniform_three_numbers", kHead + "vary:\n  camera.focal_mm: {uniform: [5, 6, 7]}\n" + kSuccess, "vary.camera.focal_mm.uniform", ":4:"},
    {"uniform_nan", kHead + "vary:\n  camera.focal_mm: {uniform: [5, .nan]}\n" + kSuccess, "vary.camera.focal_mm.uniform[1]", ":4:"},
    {"uniform_string", kHead + "vary:\n  camera.focal_mm: {uniform: [five, 7]}\n" + kSuccess, "vary.camera.focal_mm.uniform[0]", ":4:"},
    {"uniform_out_of_range", kHead + "vary:\n  camera.noise_px: {uniform: [-1, 1]}\n" + kSuccess, "vary.camera.noise_px.uniform", ":4:"},
    {"uniform_on_an_integer_key", kHead + "vary:\n  epipoles.min_points: {uniform: [8, 20]}\n" + kSuccess, "vary.epipoles.min_points.uniform", ":4:"},
    {"uniform_on_an_enum", kHead + "vary:\n  epipoles.source: {uniform: [0, 1]}\n" + kSuccess, "vary.epipoles.source.uniform", ":4:"},
    {"pose_uniform_scalars", kHead + "vary:\n  robot.initial_pose: {uniform: [-8, 8]}\n" + kSuccess, "vary.robot.initial_pose.uniform[0]", ":4:"},
    {"pose_uniform_two_components", kHead + "vary:\n  robot.initial_pose:\n    uniform: [[-8, -25], [8, -6]]\n" + kSuccess, "vary.robot.initial_pose.uniform[0]", ":5:"},
    {"pose_uniform_lo_above_hi", kHead + "vary:\n  robot.initial_pose: {uniform: [[-8, -6, -30], [8, -25, 30]]}\n" + kSuccess, "vary.robot.initial_pose.uniform", ":4:"},
    {"pose_uniform_in_front", kHead + "vary:\n  robot.initial_pose: {uniform: [[-8, -25, -30], [8, 5, 30]]}\n" + kSuccess, "vary.robot.initial_pose.uniform[1]", ":4:"},
    {"choice_empty", kHead + "vary:\n  epipoles.estimator: {choice: []}\n" + kSuccess, "vary.epipoles.estimator.choice", ":4:"},
    {"choice_bad_value", kHead + "vary:\n  epipoles.estimator:\n    choice: [fm_8point, fm_ransak]\n" + kSuccess, "vary.epipoles.estimator.choice[1]", ":5:"},
    {"choice_not_a_list", kHead + "vary:\n  epipoles.estimator: {choice: fm_8point}\n" + kSuccess, "vary.epipoles.estimator.choice", ":4:"},
    {"set_unknown_key", kHead + "set:\n  camera.noise: 1\n" + kSuccess, "set.camera.noise", ":4:"},
    {"set_out_of_range", kHead + "set:\n  sim.dt_s: 0.01\n  camera.noise_px: -1\n" + kSuccess, "set.camera.noise_px", ":5:"},
    {"set_seed", kHead + "set:\n  sim.seed: 3\n" + kSuccess, "set.sim.seed", ":4:"},
    {"set_and_vary", kHead + "set:\n  controller.kc: 0.4\nvary:\n  controller.kc: {uniform: [0.3, 0.5]}\n" + kSuccess, "vary.controller.kc", ":6:"},
    {"success_missing_x", kHead + "success: {max_abs_phi_deg: 0.5}\n", "max_abs_x_m", ":3:"},
    {"success_negative", kHead + "success: {max_abs_x_m: -0.01, max_abs_phi_deg: 0.5}\n", "success.max_abs_x_m", ":3:"},
    {"success_unknown", kHead + "success: {max_abs_x_m: 0.01, max_abs_phi_deg: 0.5, max_abs_y_m: 1}\n", "success.max_abs_y_m", ":3:"},
    {"not_a_map", "- 1\n- 2\n", "expected a map", ":1:"},
};

INSTANTIATE_TEST_SUITE_P(Files, SweepBadInput, ::testing::ValuesIn(kBadSweeps),
                         [](const ::testing::TestParamInfo<BadSweep>& info) { return std::string(info.param.name); });

TEST_F(Sweep, ABadSweepFileExitsWithStatus2OnTheCommandLine) {
  const std::string file = write("bad.yaml", kHead + "vary:\n  camera.noise_px: {uniform: [-1, 1]}\n" + kSuccess);
  const Result r = runEpiservo("sweep " + file + " --out " + path("out"));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("bad.yaml:4: vary.camera.noise_px.uniform[0]: "), std::string::npos) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << "one line: " << r.output;
  EXPECT_FALSE(fs::exists(path("out")));
}

TEST_F(Sweep, BadArgumentsExitWithStatus2) {
  const std::string sweep = write("s.yaml", smallSweep("", 2));
  const Result shard = runEpiservo("sweep " + sweep + " --shard 2/2 --out " + path("out"));
  EXPECT_EQ(shard.status, 2) << shard.output;
  EXPECT_NE(shard.output.find("--shard"), std::string::npos) << shard.output;
  for (const char* text : {"1", "a/b", "0/0", "-1/2", "1/2/3", "0/"}) {
    const Result r = sweepIn(sweep, path("out"), 0, text);
    EXPECT_EQ(r.status, 2) << text << ": " << r.output;
    EXPECT_NE(r.output.find("--shard"), std::string::npos) << r.output;
  }
  const Result jobs = runEpiservo("sweep " + sweep + " --jobs 0 --out " + path("out"));
  EXPECT_EQ(jobs.status, 2) << jobs.output;
  const Result env = runEpiservo("sweep " + sweep + " --out " + path("out"), "SLURM_ARRAY_TASK_ID=5 SLURM_ARRAY_TASK_COUNT=2");
  EXPECT_EQ(env.status, 2) << env.output;
  EXPECT_NE(env.output.find("SLURM_ARRAY_TASK_ID"), std::string::npos) << env.output;
  EXPECT_FALSE(fs::exists(path("out")));
  const Result missing = sweepIn(path("nowhere.yaml"), path("out"));
  EXPECT_EQ(missing.status, 2) << missing.output;
  EXPECT_EQ(runEpiservo("merge --out " + path("m")).status, 2);
}

TEST(ShippedSweeps, AreValid) {
  for (const char* name : {"poses_analytic", "poses_analytic_30hz", "noise_calibration"}) {
    episervo::app::SweepOptions o;
    o.sweep_path = std::string(EPISERVO_SOURCE_DIR) + "/config/sweeps/" + name + ".yaml";
    o.check_only = true;
    std::ostringstream out, err;
    EXPECT_EQ(episervo::app::runSweep(o, out, err), 0) << name << ": " << err.str();
  }
}

// The shipped 200-pose analytic sweep: every pose ends with |x| <= 1 cm and |phi| <= 0.5 deg.
TEST_F(Sweep, PosesAnalyticSucceedsForAll200Poses) {
  const Result r = sweepIn(std::string(EPISERVO_SOURCE_DIR) + "/config/sweeps/poses_analytic.yaml", path("out"));
  ASSERT_EQ(r.status, 0) << r.output;
  std::ifstream js(path("out") + "/summary.json");
  const nlohmann::json j = nlohmann::json::parse(js);
  EXPECT_EQ(j["trials"], 200);
  EXPECT_EQ(j["successes"], 200) << j["failed"].dump(2);
  EXPECT_EQ(j["errors"], 0);
  EXPECT_LE(j["percentiles"]["abs_final_x_m"]["max"].get<double>(), 0.01);
  EXPECT_LE(j["percentiles"]["abs_final_phi_deg"]["max"].get<double>(), 0.5);
  const auto rows = readTrials(path("out") + "/trials.csv");
  ASSERT_EQ(rows.size(), 200u);
  for (const auto& row : rows) {
    const double x = std::stod(row.at("robot.initial_pose.x_m"));
    const double z = std::stod(row.at("robot.initial_pose.z_m"));
    const double phi = std::stod(row.at("robot.initial_pose.phi_deg"));
    EXPECT_TRUE(x >= -8 && x < 8 && z >= -25 && z < -6 && phi >= -30 && phi < 30) << row.at("id");
  }
}

}  // namespace
