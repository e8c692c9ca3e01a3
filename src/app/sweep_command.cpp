/// \file sweep_command.cpp
/// \brief `episervo sweep`: the output directory, resume, the trials in parallel, the results.

#include "episervo/app/sweep_command.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <stdexcept>
#include <system_error>

#include "episervo/app/atomic_output_dir.h"
#include "episervo/app/progress.h"
#include "episervo/app/worker_pool.h"
#include "episervo/io/csv.h"
#include "episervo/io/files.h"
#include "sweep_results.h"

namespace fs = std::filesystem;

namespace episervo {
namespace app {

namespace {

using io::InputError;

/// An exclusive lock on DIR/.lock, so that two processes never write one directory.
class DirLock {
public:
  explicit DirLock(const fs::path& dir) {
    const std::string path = (dir / ".lock").string();
    fd_ = ::open(path.c_str(), O_CREAT | O_RDWR, 0644);
    if (fd_ < 0) throw InputError("--out", 0, "", "cannot write in '" + dir.string() + "'");
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      ::close(fd_);
      fd_ = -1;
      throw std::runtime_error("another episervo sweep is writing '" + dir.string() + "'");
    }
  }
  ~DirLock() {
    if (fd_ >= 0) ::close(fd_);
  }
  DirLock(const DirLock&) = delete;
  DirLock& operator=(const DirLock&) = delete;

private:
  int fd_ = -1;
};

std::string trialDirName(std::uint64_t id) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "trial-%06llu", static_cast<unsigned long long>(id));
  return buf;
}

/// `2/20 trials (10%), 0.5 trials/s, ETA 0:36`.
std::string progressText(const Progress& progress, std::size_t done, std::size_t total) {
  char buf[128];
  std::snprintf(buf, sizeof buf, "%zu/%zu trials (%d%%), %.1f trials/s, ETA %s", done, total,
                static_cast<int>(100 * done / total), progress.rate(done),
                durationText(progress.secondsLeft(done)).c_str());
  return buf;
}

/// The sweep, its shard and its directory, as the command line and the environment give them.
struct SweepPlan {
  io::SweepDefinition sweep;
  SweepShard shard;
  fs::path dir;
  unsigned jobs = 1;
  std::vector<std::uint64_t> ids;  ///< the shard's trials
};

SweepPlan planSweep(const SweepOptions& options) {
  SweepPlan p;
  p.sweep = io::loadSweep(options.sweep_path);
  if (!options.shard.empty()) {
    p.shard = parseShard(options.shard);
  } else if (const auto env = shardFromEnvironment()) {
    p.shard = *env;
  }
  p.jobs = workerCount(options.jobs);
  if (options.out_dir.empty()) {
    const std::string folder = folderNameFrom(p.sweep.name);
    if (folder.empty())
      throw InputError(p.sweep.file, 0, "name",
                       "`" + p.sweep.name +
                           "` makes no folder name (the default output folder "
                           "is out/<name>); give a name with a "
                           "letter or a digit, or --out DIR");
    p.dir = fs::path("out") / (p.shard.count == 1 ? folder
                                                  : folder + ".shard-" + std::to_string(p.shard.index) + "-of-" +
                                                        std::to_string(p.shard.count));
  } else {
    p.dir = fs::path(options.out_dir);
  }
  for (std::uint64_t k = p.shard.index; k < p.sweep.trials; k += p.shard.count) p.ids.push_back(k);
  return p;
}

void printPlan(const SweepPlan& p, std::ostream& out) {
  out << p.sweep.name << ": " << p.sweep.trials << " trials of " << p.sweep.base << ", seed " << p.sweep.seed
      << "; shard " << shardText(p.shard) << ": " << p.ids.size() << " trials -> " << p.dir.string() << "\n";
  out << "columns: " << headerLine(sweepColumns(p.sweep)) << "\n";
  if (p.sweep.trials > 0) out << "trial 0: " << rerunCommand(p.sweep, drawTrial(p.sweep, 0)) << "\n";
}

/// Creates DIR (or checks that episervo may write it: app/atomic_output_dir.h)
/// and marks it: a sweep's folder is written in place (resume) and holds these
/// entries only.
void prepareDirectory(const SweepPlan& p) {
  prepareFolderInPlace(p.dir.string(), "sweep",
                       {kSweepJson, kTrialsCsv, kTimingCsv, kSummaryJson, kPartialCsv, ".lock", "runs/"});
}

void checkDirectoryHoldsThisSweep(const SweepPlan& p) {
  SweepDirInfo info;
  if (!readSweepFile(p.dir.string(), info)) {
    io::writeTextFileAtomically((p.dir / kSweepJson).string(), sweepFileText(p.sweep, p.shard));
    return;
  }
  if (info.definition.dump() != definitionJson(p.sweep).dump()) {
    throw InputError("--out", 0, "",
                     "'" + p.dir.string() +
                         "' holds the results of another sweep (or the base scenario changed); "
                         "choose another --out or remove it");
  }
  if (info.shard.index != p.shard.index || info.shard.count != p.shard.count) {
    throw InputError("--out", 0, "",
                     "'" + p.dir.string() + "' holds shard " + shardText(info.shard) + ", not " + shardText(p.shard));
  }
}

/// The rows already in DIR (of this shard only), and the shard's trials still to run.
std::vector<std::uint64_t> pendingTrials(const SweepPlan& p, Rows& rows) {
  readRows(p.dir.string(), sweepColumns(p.sweep), rows);
  for (const auto& [id, row] : rows) {
    if (id >= p.sweep.trials || id % p.shard.count != p.shard.index) {
      throw InputError((p.dir / kTrialsCsv).string(), 0, "",
                       "trial " + std::to_string(id) + " is not of shard " + shardText(p.shard));
    }
  }
  std::vector<std::uint64_t> pending;
  for (const auto id : p.ids) {
    if (!rows.count(id)) pending.push_back(id);
  }
  return pending;
}

/// Runs the pending trials on the worker pool, appending each row to trials.partial.csv as it
/// finishes (flushed), after rewriting that file with the rows known so far (which drops a line
/// cut by an interruption).
void runPending(const SweepPlan& p, const SweepOptions& options, const std::vector<std::uint64_t>& pending, Rows& rows,
                std::ostream& err) {
  const std::vector<std::string> columns = sweepColumns(p.sweep);
  const std::string partial_path = (p.dir / kPartialCsv).string();
  std::string text = headerLine(columns) + ",wall_time_s\n";
  for (const auto& [id, row] : rows) {
    std::vector<std::string> cells = row.cells;
    cells.push_back(row.wall);
    text += io::csvLine(cells);
  }
  io::writeTextFileAtomically(partial_path, text);
  std::FILE* partial = std::fopen(partial_path.c_str(), "ab");
  if (!partial) throw std::runtime_error("cannot write '" + partial_path + "'");
  Progress progress(options.progress, p.sweep.name, p.ids.size(), true, rows.size());
  std::mutex mutex;
  bool reported_error = false;
  const auto runOne = [&](std::size_t i) {
    const SweepTrial trial = drawTrial(p.sweep, pending[i]);
    const std::string keep = options.keep_runs ? (p.dir / "runs" / trialDirName(trial.id)).string() : "";
    const SweepTrialResult result = runTrial(p.sweep, trial, keep);
    Row row{trialCells(trial, result), io::formatNumber(result.wall_time_s)};
    std::vector<std::string> line_cells = row.cells;
    line_cells.push_back(row.wall);
    const std::string line = io::csvLine(line_cells);
    std::lock_guard<std::mutex> guard(mutex);
    if (std::fputs(line.c_str(), partial) < 0 || std::fflush(partial) != 0) {
      throw std::runtime_error("cannot write '" + partial_path + "'");
    }
    rows[trial.id] = std::move(row);
    if (!result.ran && !reported_error) {
      reported_error = true;
      err << p.sweep.name << ": trial " << trial.id << " could not run: " << result.error
          << " (further errors: see the error column of trials.csv)\n";
    }
    progress.update(rows.size(), [&](std::size_t done) { return progressText(progress, done, p.ids.size()); });
  };
  try {
    runParallel(pending.size(), p.jobs, runOne);
  } catch (...) {
    progress.finish();
    std::fclose(partial);
    throw;
  }
  progress.finish();
  if (std::fclose(partial) != 0) throw std::runtime_error("cannot write '" + partial_path + "'");
}

}  // namespace

int runSweep(const SweepOptions& options, std::ostream& out, std::ostream& err) {
  return withExitStatus(err, [&]() -> int {
    const SweepPlan plan = planSweep(options);
    if (options.check_only) {
      printPlan(plan, out);
      return kExitOk;
    }
    prepareDirectory(plan);
    DirLock lock(plan.dir);
    checkDirectoryHoldsThisSweep(plan);
    Rows rows;
    const std::vector<std::uint64_t> pending = pendingTrials(plan, rows);
    if (rows.size() > 0) {
      err << plan.sweep.name << ": resuming, " << rows.size() << " of " << plan.ids.size() << " trials already done\n";
    }
    const auto start = std::chrono::steady_clock::now();
    if (!pending.empty()) runPending(plan, options, pending, rows, err);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    writeResults(plan.dir.string(), plan.sweep, plan.shard, rows);
    std::error_code ec;
    fs::remove(plan.dir / kPartialCsv, ec);

    const std::uint64_t successes = countSuccesses(plan.sweep, rows);
    const std::size_t threads = std::min<std::size_t>(plan.jobs, std::max<std::size_t>(pending.size(), 1));
    out << plan.sweep.name << (plan.shard.count > 1 ? " shard " + shardText(plan.shard) : std::string()) << ": "
        << rows.size() << " trials, " << successes << " succeeded (" << percentText(successes, rows.size()) << "; "
        << outcomesText(plan.sweep, rows) << "); " << pending.size() << " run now in " << wall << " s on " << threads
        << (threads == 1 ? " thread" : " threads") << " ("
        << (wall > 0.0 ? static_cast<double>(pending.size()) / wall : 0.0) << " trials/s) -> " << plan.dir.string()
        << "\n";
    return kExitOk;
  });
}

}  // namespace app
}  // namespace episervo
