// Atomic output directories (README "Running a scenario": "after a failure nothing is left in DIR";
// app::AtomicOutputDir): `episervo run` writes into a temporary sibling
// `DIR.tmp-XXXXXXXX` and renames it to DIR when the run is complete.
// - A run killed with SIGKILL mid-way leaves DIR as it was: absent, or the previous complete
//   run, untouched. What it leaves behind is its temporary sibling `DIR.tmp-*` (no destructor
//   runs on SIGKILL), holding config.resolved.yaml and part of log.csv but no summary.json.
//   Such a stale directory is harmless: the next run into DIR makes a new temporary directory
//   of its own and commits normally; it is never read and can be deleted at any time.
// - A second run into DIR replaces the first completely (files of the old DIR do not survive).
// - A run refused for bad input leaves a previous DIR untouched.

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "read_file.h"

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

const std::string kScenario = std::string(EPISERVO_SOURCE_DIR) + "/tests/data/good/scenario_minimal.yaml";

using episervo::test::readFile;

/// Starts `episervo ARGS...` with stdout and stderr into \p log; returns its pid.
pid_t start(const std::vector<std::string>& args, const fs::path& log) {
  std::vector<std::string> text{EPISERVO_BINARY};
  text.insert(text.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : text) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid == 0) {
    // The long run writes about 30 MB/s of log: it must not outlive this test (ctest timeout, crash).
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(127);
    if (!std::freopen(log.c_str(), "w", stdout) || !std::freopen(log.c_str(), "a", stderr)) ::_exit(127);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  return pid;
}

/// Runs to completion (at most 300 s) and returns the exit status (-1: signal or timeout).
int run(const std::vector<std::string>& args, const fs::path& log) {
  const pid_t pid = start(args, log);
  if (pid < 0) return -1;
  int status = 0;
  const auto deadline = Clock::now() + std::chrono::seconds(300);
  while (::waitpid(pid, &status, WNOHANG) == 0) {
    if (Clock::now() > deadline) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      return -1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/// Siblings of \p dir whose name starts with `<name of dir><infix>` (`.tmp-`, `.old-`).
std::vector<fs::path> siblings(const fs::path& dir, const std::string& infix) {
  std::vector<fs::path> found;
  std::error_code ec;
  const std::string prefix = dir.filename().string() + infix;
  for (const auto& entry : fs::directory_iterator(dir.parent_path(), ec)) {
    if (entry.path().filename().string().rfind(prefix, 0) == 0) found.push_back(entry.path());
  }
  return found;
}

std::vector<std::string> listing(const fs::path& dir) {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

class AtomicOutput : public testing::Test {
protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("episervo_atomic_" + std::to_string(::getpid()) + "_" +
                                        testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    out_ = dir_ / "run";
  }
  void TearDown() override { fs::remove_all(dir_); }

  /// A short complete run into out_ (2 s of simulated time: 201 rows).
  void completeRun(const std::string& duration = "2") {
    ASSERT_EQ(run({"run", kScenario, "--set", "sim.duration_s=" + duration, "--out", out_.string(), "--no-progress"},
                  dir_ / "complete.log"),
              0)
        << readFile(dir_ / "complete.log");
    ASSERT_TRUE(fs::exists(out_ / "summary.json"));
  }

  /// Starts a long run into out_, waits until its temporary directory holds part of log.csv,
  /// kills it with SIGKILL and returns the temporary directory.
  fs::path killMidWay() {
    // 10^7 control periods: minutes of work, killed within milliseconds of its first log bytes.
    const pid_t pid = start({"run", kScenario, "--set", "sim.duration_s=10000", "--set", "sim.dt_s=0.001", "--out",
                             out_.string(), "--no-progress"},
                            dir_ / "killed.log");
    EXPECT_GT(pid, 0);
    fs::path temp;
    bool writing = false;
    const auto deadline = Clock::now() + std::chrono::seconds(120);
    while (Clock::now() < deadline) {
      int status = 0;
      if (::waitpid(pid, &status, WNOHANG) == pid) {
        ADD_FAILURE() << "the long run ended by itself: " << readFile(dir_ / "killed.log");
        return temp;
      }
      const auto found = siblings(out_, ".tmp-");
      std::error_code ec;
      if (!found.empty() && fs::file_size(found.front() / "log.csv", ec) > 0 && !ec) {
        temp = found.front();
        writing = true;
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    ::kill(pid, SIGKILL);
    int status = 0;
    ::waitpid(pid, &status, 0);
    EXPECT_TRUE(writing) << "no temporary directory with a log appeared within 120 s";
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << "the run was not killed mid-way";
    return temp;
  }

  fs::path dir_;
  fs::path out_;
};

TEST_F(AtomicOutput, KilledRunLeavesNoOutputDirectory) {
  const fs::path temp = killMidWay();
  ASSERT_FALSE(temp.empty());
  // DIR was never created: no summary.json, no partial log.
  EXPECT_FALSE(fs::exists(out_)) << "a killed run must not leave " << out_;
  // What is left: the temporary sibling, with a partial log and no summary.
  ASSERT_TRUE(fs::is_directory(temp)) << temp;
  EXPECT_EQ(temp.parent_path(), out_.parent_path());
  EXPECT_TRUE(fs::exists(temp / "config.resolved.yaml"));
  EXPECT_TRUE(fs::exists(temp / "log.csv"));
  EXPECT_FALSE(fs::exists(temp / "summary.json"));

  // The stale temporary directory is harmless: the next run commits normally and leaves it alone.
  completeRun();
  EXPECT_EQ(listing(out_), (std::vector<std::string>{"config.resolved.yaml", "log.csv", "summary.json"}));
  EXPECT_TRUE(fs::is_directory(temp)) << "a later run does not clean up (nor read) a stale temporary directory";
  EXPECT_EQ(siblings(out_, ".tmp-").size(), 1u);
}

TEST_F(AtomicOutput, KilledRunLeavesThePreviousRunUntouched) {
  completeRun();
  const std::string summary = readFile(out_ / "summary.json");
  const std::string log = readFile(out_ / "log.csv");
  const std::string config = readFile(out_ / "config.resolved.yaml");
  const auto before = listing(out_);

  const fs::path temp = killMidWay();
  ASSERT_FALSE(temp.empty());
  EXPECT_EQ(listing(out_), before);
  EXPECT_EQ(readFile(out_ / "summary.json"), summary);
  EXPECT_EQ(readFile(out_ / "log.csv"), log);
  EXPECT_EQ(readFile(out_ / "config.resolved.yaml"), config);
  EXPECT_NE(readFile(out_ / "config.resolved.yaml").find("duration_s: 2 "), std::string::npos)
      << "DIR must still hold the 2 s run, not the killed 10000 s one";
  EXPECT_FALSE(fs::exists(temp / "summary.json"));
  EXPECT_TRUE(siblings(out_, ".old-").empty());
}

TEST_F(AtomicOutput, SecondRunReplacesThePreviousOneCompletely) {
  completeRun("2");
  std::ofstream(out_ / "notes.txt") << "a file the user put into the run directory\n";
  fs::create_directories(out_ / "extra");
  completeRun("1");
  // Only the new run's files: the old directory was replaced, not merged into.
  EXPECT_EQ(listing(out_), (std::vector<std::string>{"config.resolved.yaml", "log.csv", "summary.json"}));
  const std::string summary = readFile(out_ / "summary.json");
  EXPECT_NE(summary.find("\"steps\": 101"), std::string::npos) << summary;
  std::ifstream in(out_ / "log.csv");
  long lines = 0;
  for (std::string line; std::getline(in, line);) ++lines;
  EXPECT_EQ(lines, 102);  // header + t = 0 .. 1 s at 10 ms
  EXPECT_TRUE(siblings(out_, ".tmp-").empty());
  EXPECT_TRUE(siblings(out_, ".old-").empty());
}

TEST_F(AtomicOutput, RefusedRunLeavesThePreviousRunUntouched) {
  completeRun();
  const std::string summary = readFile(out_ / "summary.json");
  const auto before = listing(out_);
  EXPECT_EQ(run({"run", kScenario, "--set", "controller.kc=-1", "--out", out_.string(), "--no-progress"},
                dir_ / "refused.log"),
            2);
  EXPECT_EQ(listing(out_), before);
  EXPECT_EQ(readFile(out_ / "summary.json"), summary);
  EXPECT_TRUE(siblings(out_, ".tmp-").empty());
}

}  // namespace
