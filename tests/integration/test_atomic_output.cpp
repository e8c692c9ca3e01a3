
// Output folders (README "Output folders"; app/atomic_output_dir.h) and
// interrupts (app/interrupt.h).
// What episervo may write: a folder that is absent, empty, or marked
// (.episervo.json) by an earlier command of the same kind and holding nothing
// but what its marker lists. Anything else is refused (exit 2, one line naming
// the folder and what to do), and `.`, `/`, the home folder and the ancestors
// of the working folder whatever they hold. `episervo run` writes into a
// temporary sibling `DIR.tmp-XXXXXXXX` and renames it to DIR when the run is
// complete:
// - a run killed with SIGKILL mid-way leaves DIR as it was (absent, or the
// previous run); what it
//   leaves is its temporary sibling (no destructor runs on SIGKILL), marked as
//   a folder being written; the next run into DIR makes its own and commits
//   normally;
// - SIGINT or SIGTERM end the run at the next control period: the temporary
// folder is removed,
//   one line `episervo: interrupted`, exit 130; a sweep keeps the trials
//   already written (and resumes), `reproduce` (one atomic folder too) leaves
//   nothing.
// The children are started with fork/exec and sent the signal by pid.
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
#include <functional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "episervo/app/atomic_output_dir.h"
#include "read_file.h"
#include "scratch_dir.h"

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

const std::string kScenario = std::string(EPISERVO_SOURCE_DIR) + "/tests/data/good/scenario_minimal.yaml";

using episervo::test::readFile;

/// How a child is started: its working folder and extra environment
/// (NAME=VALUE).
struct ChildSetup {
  fs::path cwd;
  std::vector<std::string> env;
};
/// Starts `episervo ARGS...` with stdout and stderr into \p log; returns its pid.
pid_t start(const std::vector<std::string>& args, const fs::path& log, const ChildSetup& setup = {}) {
  std::vector<std::string> text{EPISERVO_BINARY};
  text.insert(text.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : text) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::vector<std::string> env = setup.env;
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid == 0) {
    // The long runs write about 30 MB/s of log: they must not outlive this test
    // (ctest timeout, crash).
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(127);
    // One open file for both (stderr a duplicate of stdout): two opens would
    // overwrite each other.
    if (!std::freopen(log.c_str(), "w", stdout) || ::dup2(::fileno(stdout), ::fileno(stderr)) < 0) ::_exit(127);
    if (!setup.cwd.empty() && ::chdir(setup.cwd.c_str()) != 0) ::_exit(127);
    for (auto& e : env) ::putenv(e.data());
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  return pid;
}

/// Waits for \p pid (at most \p seconds, then SIGKILL); its exit status, -1 for
/// a signal or the timeout.
int finish(pid_t pid, int seconds = 300) {
  int status = 0;
  const auto deadline = Clock::now() + std::chrono::seconds(seconds);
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

/// Runs to completion (at most 300 s) and returns the exit status (-1: signal
/// or timeout).
int run(const std::vector<std::string>& args, const fs::path& log, const ChildSetup& setup = {}) {
  const pid_t pid = start(args, log, setup);
  return pid < 0 ? -1 : finish(pid);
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

/// The entries of \p dir, the marker left out.
std::vector<std::string> listing(const fs::path& dir) {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec))
    if (entry.path().filename() != episervo::app::kFolderMarker) names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  for (std::string l; std::getline(ss, l);) out.push_back(l);
  return out;
}

/// Polls \p ready every 2 ms for at most 120 s; false if the child \p pid ended
/// first or time ran out.
bool waitFor(pid_t pid, const std::function<bool()>& ready) {
  const auto deadline = Clock::now() + std::chrono::seconds(120);
  while (Clock::now() < deadline) {
    int status = 0;
    if (::waitpid(pid, &status, WNOHANG) == pid) return false;
    if (ready()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return false;
}

class AtomicOutput : public episervo::test::ScratchDirTest {
protected:
  AtomicOutput() : ScratchDirTest("episervo_atomic_") {}
  void SetUp() override {
    ScratchDirTest::SetUp();
    out_ = dir_ / "run";
  }

  /// A short complete run into out_ (2 s of simulated time: 201 rows).
  void completeRun(const std::string& duration = "2") {
    ASSERT_EQ(run({"run", kScenario, "--set", "sim.duration_s=" + duration, "--out", out_.string(), "--no-progress"},
                  dir_ / "complete.log"),
              0)
        << readFile(dir_ / "complete.log");
    ASSERT_TRUE(fs::exists(out_ / "summary.json"));
  }

  /// `episervo run ... --out DIR` that must be refused: exit 2, one line naming
  /// DIR and \p why.
  void expectRefused(const std::string& dir, const std::string& why, const ChildSetup& setup = {}) {
    const fs::path log = dir_ / "refused.log";
    EXPECT_EQ(run({"run", kScenario, "--set", "sim.duration_s=1", "--out", dir, "--no-progress"}, log, setup), 2)
        << readFile(log);
    const std::string text = readFile(log);
    EXPECT_EQ(lines(text).size(), 1u) << text;
    EXPECT_EQ(text.rfind("episervo: --out: '", 0), 0u) << text;
    EXPECT_NE(text.find(why), std::string::npos) << text;
    EXPECT_NE(text.find("give --out"), std::string::npos) << "the line says what to do: " << text;
  }

  /// Starts a long run into out_, waits until its temporary directory holds
  /// part of log.csv and returns its pid (and the temporary directory in \p
  /// temp).
  pid_t startLongRun(fs::path& temp, const std::string& log_name = "long.log") {
    // 10^7 control periods: minutes of work, signalled within milliseconds of
    // its first log bytes.
    const pid_t pid = start({"run", kScenario, "--set", "sim.duration_s=10000", "--set", "sim.dt_s=0.001", "--out",
                             out_.string(), "--no-progress"},
                            dir_ / log_name);
    EXPECT_GT(pid, 0);
    const bool writing = waitFor(pid, [&]() {
      const auto found = siblings(out_, ".tmp-");
      std::error_code ec;
      if (found.empty() || fs::file_size(found.front() / "log.csv", ec) == 0 || ec) return false;
      temp = found.front();
      return true;
    });
    EXPECT_TRUE(writing) << "no temporary directory with a log appeared within 120 s: " << readFile(dir_ / log_name);
    return pid;
  }
  /// Kills a long run with SIGKILL mid-way and returns its temporary directory.
  fs::path killMidWay() {
    fs::path temp;
    const pid_t pid = startLongRun(temp, "killed.log");
    ::kill(pid, SIGKILL);
    int status = 0;
    ::waitpid(pid, &status, 0);
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << "the run was not killed mid-way";
    return temp;
  }

  /// Interrupts a long run with \p signal mid-way: exit 130 within 10 s, one
  /// line `episervo: interrupted`, its temporary directory gone.
  void interruptMidWay(int signal) {
    fs::path temp;
    const pid_t pid = startLongRun(temp, "interrupted.log");
    ASSERT_FALSE(temp.empty());
    const auto sent = Clock::now();
    ::kill(pid, signal);
    // The loop polls the flag every control period (10^-3 s of simulated time,
    // microseconds of work); 10 s is for the removal of the temporary folder
    // and a loaded machine.
    EXPECT_EQ(finish(pid, 60), 130);
    EXPECT_LT(std::chrono::duration<double>(Clock::now() - sent).count(), 10.0);
    EXPECT_EQ(readFile(dir_ / "interrupted.log"), "episervo: interrupted\n");
    EXPECT_FALSE(fs::exists(temp)) << "the temporary folder must go: " << temp;
    EXPECT_TRUE(siblings(out_, ".tmp-").empty());
  }

  fs::path out_;
};

TEST_F(AtomicOutput, KilledRunLeavesNoOutputDirectory) {
  const fs::path temp = killMidWay();
  ASSERT_FALSE(temp.empty());
  // DIR was never created: no summary.json, no partial log.
  EXPECT_FALSE(fs::exists(out_)) << "a killed run must not leave " << out_;
  // What is left: the temporary sibling, with a partial log and no summary,
  // marked as being written.
  ASSERT_TRUE(fs::is_directory(temp)) << temp;
  EXPECT_EQ(temp.parent_path(), out_.parent_path());
  EXPECT_TRUE(fs::exists(temp / "config.resolved.yaml"));
  EXPECT_TRUE(fs::exists(temp / "log.csv"));

  EXPECT_FALSE(fs::exists(temp / "summary.json"));
  const auto marker = nlohmann::json::parse(readFile(temp / episervo::app::kFolderMarker));
  EXPECT_FALSE(marker.at("complete").get<bool>());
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

TEST_F(AtomicOutput, TheMarkerRecordsTheCommandTheVersionAndEveryFile) {
  completeRun();
  const auto marker = nlohmann::json::parse(readFile(out_ / episervo::app::kFolderMarker));
  EXPECT_EQ(marker.at("written_by"), "episervo");
  EXPECT_EQ(marker.at("kind"), "run");
  EXPECT_TRUE(marker.at("complete").get<bool>());
  EXPECT_EQ(marker.at("version").get<std::string>().rfind("0.", 0), 0u) << marker.dump();
  const auto command = marker.at("command").get<std::vector<std::string>>();
  ASSERT_GE(command.size(), 4u);
  EXPECT_EQ(command[0], EPISERVO_BINARY);
  EXPECT_EQ(command[1], "run");
  EXPECT_EQ(command[2], kScenario);
  EXPECT_EQ(marker.at("files").get<std::vector<std::string>>(), listing(out_));
}

// The case of issue 12: `--out .` in a folder holding a thesis and a data
// folder deleted both.
TEST_F(AtomicOutput, AFolderEpiservoDidNotWriteIsRefusedAndUntouched) {
  const fs::path thesis = dir_ / "thesis";
  fs::create_directories(thesis / "sub");
  std::ofstream(thesis / "thesis.tex") << "\\documentclass{article}\n";
  std::ofstream(thesis / "sub" / "data.csv") << "1,2\n";
  expectRefused(thesis.string(), "was not written by episervo");
  expectRefused(".", "is the working folder", {thesis, {}});  // --out . from inside it
  EXPECT_EQ(readFile(thesis / "thesis.tex"), "\\documentclass{article}\n");
  EXPECT_EQ(readFile(thesis / "sub" / "data.csv"), "1,2\n");
  EXPECT_EQ(listing(thesis), (std::vector<std::string>{"sub", "thesis.tex"}));
  EXPECT_TRUE(siblings(thesis, ".tmp-").empty());
  // An empty folder is writable.
  fs::create_directories(dir_ / "empty");
  out_ = dir_ / "empty";
  completeRun();
}

TEST_F(AtomicOutput, RootHomeWorkingFolderAndItsAncestorsAreRefusedWhateverTheyHold) {
  const fs::path work = dir_ / "a" / "b";
  fs::create_directories(work);
  expectRefused("/", "is the root folder");
  // HOME points at a folder of this test (an empty one: refused all the same).
  fs::create_directories(dir_ / "home");
  expectRefused((dir_ / "home").string(), "is the home folder", {work, {"HOME=" + (dir_ / "home").string()}});
  expectRefused(".", "is the working folder", {work, {}});
  expectRefused("..", "holds the working folder", {work, {}});
  expectRefused(dir_.string(), "holds the working folder", {work, {}});
  EXPECT_TRUE(fs::is_empty(work));
  EXPECT_TRUE(fs::is_empty(dir_ / "home"));
}

TEST_F(AtomicOutput, AUserFileInAnOldRunFolderMakesTheRunRefuseAndSurvives) {
  completeRun("2");
  const std::string summary = readFile(out_ / "summary.json");
  std::ofstream(out_ / "notes.txt") << "a file the user put into the run folder\n";
  expectRefused(out_.string(), "holds files episervo did not write (notes.txt)");
  EXPECT_EQ(readFile(out_ / "notes.txt"), "a file the user put into the run folder\n");
  EXPECT_EQ(readFile(out_ / "summary.json"), summary);
  // In a subfolder too, and a folder of its own.
  fs::remove(out_ / "notes.txt");
  fs::create_directories(out_ / "extra");
  std::ofstream(out_ / "extra" / "x.txt") << "x\n";
  expectRefused(out_.string(), "extra/");
  EXPECT_TRUE(fs::exists(out_ / "extra" / "x.txt"));
  // A file of episervo's replaced by the user's is still a listed name: the
  // rule is about what is there, not its content. Removing the user's entries
  // makes the folder writable again.
  fs::remove_all(out_ / "extra");
  completeRun("1");
}

TEST_F(AtomicOutput, AFolderOfAnotherKindIsRefused) {
  // A sweep's folder (written in place) is not a run's: `run --out SWEEP_DIR`
  // is refused.
  const fs::path sweep = dir_ / "s.yaml";
  std::ofstream(sweep) << "base: " << kScenario
                       << "\ntrials: 1\nset: {sim.duration_s: 1}\n"
                          "success: {max_abs_x_m: 0.01, max_abs_phi_deg: 0.5}\n";
  ASSERT_EQ(run({"sweep", sweep.string(), "--out", (dir_ / "sweep").string(), "--no-progress"}, dir_ / "sweep.log"), 0)
      << readFile(dir_ / "sweep.log");
  expectRefused((dir_ / "sweep").string(), "holds the output of `episervo sweep`, not of `episervo run`");
  EXPECT_TRUE(fs::exists(dir_ / "sweep" / "trials.csv"));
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

TEST_F(AtomicOutput, NameIsTextAndTheDefaultFolderASanitizedName) {
  // `name` with separators and spaces: out/<sanitized name>, in the working
  // folder.
  const fs::path work = dir_ / "work";
  fs::create_directories(work);
  ASSERT_EQ(run({"run", kScenario, "--set", "sim.duration_s=1", "--set", "name=../fig 2/(a)", "--no-progress"},
                dir_ / "named.log", {work, {}}),
            0)
      << readFile(dir_ / "named.log");
  EXPECT_EQ(listing(work), (std::vector<std::string>{"out"}));
  EXPECT_EQ(listing(work / "out"), (std::vector<std::string>{"fig_2_a"}));
  EXPECT_NE(readFile(work / "out" / "fig_2_a" / "summary.json").find("\"scenario\": \"../fig 2/(a)\""),
            std::string::npos);
  // `--set name=..` deleted the working folder's files: now bad input, located
  // at the override.
  std::ofstream(work / "keep.txt") << "keep\n";
  for (const char* name : {"..", ".", "/", "---"}) {
    ASSERT_EQ(run({"run", kScenario, "--set", std::string("name=") + name, "--no-progress"}, dir_ / "bad.log",
                  {work, {}}),
              2)
        << readFile(dir_ / "bad.log");
    const std::string text = readFile(dir_ / "bad.log");
    EXPECT_EQ(text.rfind(std::string("episervo: --set name=") + name + ": name: ", 0), 0u) << text;
    EXPECT_EQ(lines(text).size(), 1u) << text;
  }
  EXPECT_EQ(readFile(work / "keep.txt"), "keep\n");
  EXPECT_EQ(listing(work), (std::vector<std::string>{"keep.txt", "out"}));
}

TEST(FolderName, SeparatorsDotsAndControlCharactersNeverMakeAPath) {
  using episervo::app::folderNameFrom;
  EXPECT_EQ(folderNameFrom("fig2_c"), "fig2_c");
  EXPECT_EQ(folderNameFrom("fig2 (a)"), "fig2_a");
  EXPECT_EQ(folderNameFrom("../x"), "x");
  EXPECT_EQ(folderNameFrom("a/b\\c"), "a_b_c");
  EXPECT_EQ(folderNameFrom(".hidden"), "hidden");
  EXPECT_EQ(folderNameFrom("-rf"), "rf");
  EXPECT_EQ(folderNameFrom("v1.2+exp"), "v1.2+exp");
  EXPECT_EQ(folderNameFrom("essai été"), "essai_été");
  EXPECT_EQ(folderNameFrom("a\nb\tc"), "a_b_c");
  for (const char* none : {"", ".", "..", "/", "//", "---", "_", " ", "\n"})
    EXPECT_EQ(folderNameFrom(none), "") << none;
  const std::string longest = folderNameFrom(std::string(300, 'a'));
  EXPECT_EQ(longest.size(), 100u);
  // Cut on a character boundary: 99 ASCII bytes then 'é' (2 bytes) gives the 99
  // bytes.
  EXPECT_EQ(folderNameFrom(std::string(99, 'a') + "éé"), std::string(99, 'a'));
}

TEST_F(AtomicOutput, SigintEndsTheRunRemovesItsFolderAndSaysInterrupted) { interruptMidWay(SIGINT); }

TEST_F(AtomicOutput, SigtermEndsTheRunRemovesItsFolderAndSaysInterrupted) {
  completeRun();
  const std::string summary = readFile(out_ / "summary.json");
  interruptMidWay(SIGTERM);
  EXPECT_EQ(readFile(out_ / "summary.json"), summary) << "the previous run stays as it was";
}

TEST_F(AtomicOutput, AnInterruptedSweepKeepsItsTrialsAndResumes) {
  // 6 trials of 300 s at dt = 1 ms (about 1 s of work each), one job:
  // interrupted after the first row.
  const fs::path sweep = dir_ / "s.yaml";
  std::ofstream(sweep) << "name: resumable\nbase: " << kScenario
                       << "\ntrials: 6\nseed: 3\nvary: {robot.initial_pose: {uniform: [[-4, "
                          "-12, -20], [4, -8, 20]]}}\n"
                          "set: {sim.duration_s: 300, sim.dt_s: 0.001}\n"
                          "success: {max_abs_x_m: 0.01, max_abs_phi_deg: 0.5}\n";
  const fs::path out = dir_ / "sweep";
  const std::vector<std::string> args = {"sweep", sweep.string(), "--jobs",       "1",
                                         "--out", out.string(),   "--no-progress"};
  const pid_t pid = start(args, dir_ / "sweep1.log");
  ASSERT_TRUE(waitFor(pid, [&]() { return lines(readFile(out / "trials.partial.csv")).size() >= 2; }))
      << readFile(dir_ / "sweep1.log");
  ::kill(pid, SIGINT);
  EXPECT_EQ(finish(pid, 60), 130);
  EXPECT_EQ(lines(readFile(dir_ / "sweep1.log")).back(), "episervo: interrupted");
  const std::size_t kept = lines(readFile(out / "trials.partial.csv")).size() - 1;
  EXPECT_GE(kept, 1u);
  EXPECT_LT(kept, 6u) << "interrupted before the end";
  EXPECT_FALSE(fs::exists(out / "trials.csv")) << "an interrupted sweep is not finalised";
  // The same command resumes: only the missing trials run.
  ASSERT_EQ(run(args, dir_ / "sweep2.log"), 0) << readFile(dir_ / "sweep2.log");
  EXPECT_NE(readFile(dir_ / "sweep2.log").find("resuming, " + std::to_string(kept) + " of 6 trials already done"),
            std::string::npos)
      << readFile(dir_ / "sweep2.log");
  EXPECT_EQ(lines(readFile(out / "trials.csv")).size(), 7u);
}

TEST_F(AtomicOutput, AnInterruptedReproductionLeavesNothing) {
  const fs::path out = dir_ / "repro";
  const pid_t pid = start({"reproduce", "--quick", "--jobs", "2", "--out", out.string()}, dir_ / "repro.log");
  // Interrupted once a first case folder is being written.
  ASSERT_TRUE(waitFor(pid, [&]() {
    for (const auto& t : siblings(out, ".tmp-")) {
      std::error_code ec;
      for (const auto& e : fs::directory_iterator(t / "runs", ec))
        if (e.path().filename().string().find(".tmp-") != std::string::npos) return true;
    }
    return false;
  })) << readFile(dir_ / "repro.log");
  ::kill(pid, SIGINT);
  EXPECT_EQ(finish(pid, 120), 130);
  EXPECT_EQ(lines(readFile(dir_ / "repro.log")).back(), "episervo: interrupted") << readFile(dir_ / "repro.log");
  EXPECT_FALSE(fs::exists(out));
  EXPECT_TRUE(siblings(out, ".tmp-").empty()) << "the partial cases go with the reproduction's temporary folder";
}
}  // namespace
