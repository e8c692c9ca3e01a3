/// \file compare_command.cpp
/// \brief `episervo compare`: every controller on every trial (the sweep's runner, in parallel), then
///        compare.md, compare.csv, compare.json and the figures (app/compare_report.h, app/plots.h).

#include "episervo/app/compare_command.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <mutex>
#include <sstream>

#include "episervo/app/atomic_output_dir.h"
#include "episervo/app/compare_report.h"
#include "episervo/app/interrupt.h"
#include "episervo/app/plots.h"
#include "episervo/app/progress.h"
#include "episervo/app/sweep_trial.h"
#include "episervo/app/version.h"
#include "episervo/app/worker_pool.h"
#include "episervo/common/units.h"
#include "episervo/io/compare_yaml.h"
#include "episervo/io/files.h"
#include "episervo/io/scenario_yaml.h"
#include "text_format.h"

namespace fs = std::filesystem;

namespace episervo {
namespace app {

namespace {

using io::InputError;

/// Trial \p k of controller sweep \p s: the sweep's draws, or the base with start k.
SweepTrial compareTrial(const io::CompareDefinition& c, const io::SweepDefinition& s, std::uint64_t k) {
  SweepTrial t = drawTrial(s, k);
  if (!c.starts.empty()) {
    const auto& p = c.starts[k];
    t.overrides.insert(t.overrides.end() - 1, "robot.initial_pose=" + io::formatNumbers({p[0], p[1], p[2]}));
    t.values = {io::formatNumber(p[0]), io::formatNumber(p[1]), io::formatNumber(p[2])};
  }
  return t;
}

std::string trialName(std::uint64_t k) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "trial-%03llu", static_cast<unsigned long long>(k));
  return buf;
}

std::string criterionText(const io::SweepCriteria& c) {
  std::string t =
      "|x| <= " + io::formatNumber(c.max_abs_x_m) + " m, |phi| <= " + io::formatNumber(c.max_abs_phi_deg) + " deg";
  if (c.max_abs_z_m) t += ", |z| <= " + io::formatNumber(*c.max_abs_z_m) + " m";
  return t;
}

CompareRow rowOf(const std::string& controller, const SweepTrial& trial, const SweepTrialResult& r,
                 const geometry::Pose2& start) {
  CompareRow row;
  row.controller = controller;
  row.trial = trial.id;
  row.seed = trial.seed;
  row.x0_m = start.x;
  row.z0_m = start.z;
  row.phi0_deg = start.phi * common::kRadToDeg;
  row.ran = r.ran;
  row.success = r.success;
  row.error = r.error;
  row.wall_time_s = r.wall_time_s;
  if (!r.ran) return row;
  const sim::RunSummary& s = r.summary;
  row.outcome = s.outcome;
  row.final_x_m = s.final_pose.x;
  row.final_z_m = s.final_pose.z;
  row.final_phi_deg = s.final_pose.phi * common::kRadToDeg;
  row.path_length_m = s.path_length_m;
  row.settle_time_s = s.settle_time_s;
  row.max_abs_v_mps = s.max_abs_v_mps;
  row.max_abs_w_radps = s.max_abs_w_radps;
  row.reversals_v = s.applied_chattering.v.reversals;
  row.reversals_w = s.applied_chattering.w.reversals;
  row.min_visible = s.min_visible;
  row.steps = s.steps;
  return row;
}

/// The start poses of the trials and the scenario's epipoles.min_points (for the findings).
std::vector<geometry::Pose2> trialStarts(const io::CompareDefinition& c, int& min_points) {
  const io::SweepDefinition s = io::controllerSweep(c, 0);
  std::vector<geometry::Pose2> starts;
  for (std::uint64_t k = 0; k < s.trials; ++k) {
    const sim::Scenario sc = io::loadScenario(s.base, compareTrial(c, s, k).overrides);
    starts.push_back(sc.robot.initial_pose);
    min_points = std::max(8, sc.epipoles.estimator.min_points);
  }
  return starts;
}

std::string todayUtc() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M UTC", &tm);
  return buf;
}

/// The final pose of every controller from each start (with few trials).
std::string perStartTable(const io::CompareDefinition& c, const std::vector<CompareRow>& rows,
                          const std::vector<geometry::Pose2>& starts) {
  std::string t = "| start (x, z, φ) |";
  std::string rule = "|---|";
  for (const auto& ctrl : c.controllers) {
    t += " " + ctrl.name + ": final (x, z, φ), outcome |";
    rule += "---|";
  }
  t += "\n" + rule + "\n";
  for (std::size_t k = 0; k < starts.size(); ++k) {
    t += "| " + std::to_string(k) + ": " + poseText(starts[k]) + " |";
    for (std::size_t i = 0; i < c.controllers.size(); ++i) {
      const CompareRow& r = rows[i * starts.size() + k];
      if (!r.ran) {
        t += " could not run |";
        continue;
      }
      const geometry::Pose2 f{r.final_x_m, r.final_z_m, r.final_phi_deg * common::kDegToRad};
      t += " " + poseText(f) + ", " + r.outcome + (r.success ? " ✓" : "") + " |";
    }
    t += "\n";
  }
  return t;
}

/// The figures of a comparison: PNG only (the SVG of a 12000-row log is megabytes, and slow to write).
PlotOptions pngOnly() {
  PlotOptions o;
  o.svg = false;
  return o;
}

struct Figures {
  std::vector<std::string> files;  ///< relative to DIR, PNGs only
  std::vector<std::string> notes;  ///< what could not be drawn
};

Figures drawFigures(const io::CompareDefinition& c, const std::vector<CompareRow>& rows, std::size_t trials,
                    const fs::path& dir, bool keep_runs) {
  Figures f;
  std::vector<std::string> labels;
  for (const auto& ctrl : c.controllers) labels.push_back(ctrl.name);
  std::vector<std::vector<double>> series(c.controllers.size());
  std::vector<std::size_t> totals(c.controllers.size(), trials);
  for (std::size_t i = 0; i < c.controllers.size(); ++i)
    for (std::size_t k = 0; k < trials; ++k)
      if (rows[i * trials + k].ran) series[i].push_back(std::fabs(rows[i * trials + k].final_x_m));
  CdfPlotText text;
  text.xlabel = "final |x| [m]";
  text.title = c.name + ": final |x| per controller (" + std::to_string(trials) + " trials; dashed: the criterion)";
  text.bound = c.sweep.success.max_abs_x_m;
  try {
    writeCdfPlot(series, labels, totals, text, (dir / "figures" / "final_x_cdf").string(), pngOnly());
    f.files.push_back("figures/final_x_cdf.png");
  } catch (const std::exception& e) {
    f.notes.push_back(std::string("final_x_cdf: not drawn: ") + e.what());
  }
  if (!keep_runs) return f;
  for (std::size_t k = 0; k < trials; ++k) {
    std::vector<std::string> runs;
    std::vector<std::string> run_labels;
    for (std::size_t i = 0; i < c.controllers.size(); ++i) {
      if (!rows[i * trials + k].ran) continue;
      runs.push_back((dir / "runs" / c.controllers[i].name / trialName(k)).string());
      run_labels.push_back(c.controllers[i].name);
    }
    const std::string prefix = "start_" + std::to_string(k);
    if (runs.empty()) {
      f.notes.push_back(prefix + ": not drawn (no controller ran)");
      continue;
    }
    try {
      writeComparisonPlots(runs, run_labels, (dir / "figures" / prefix).string(), pngOnly());
      f.files.push_back("figures/" + prefix + "_paths.png");
      f.files.push_back("figures/" + prefix + "_epipoles.png");
    } catch (const std::exception& e) {
      f.notes.push_back(prefix + ": not drawn: " + e.what());
    }
  }
  return f;
}

std::string markdown(const io::CompareDefinition& c, const std::vector<CompareRow>& rows,
                     const std::vector<ControllerStats>& stats, const std::vector<std::string>& found,
                     const std::vector<geometry::Pose2>& starts, const Figures& figures, double wall,
                     unsigned threads) {
  std::ostringstream md;
  md << "# Comparison `" << c.name << "`\n\n";
  md << "Written " << todayUtc() << " by episervo " << versionText() << " from `" << c.file << "`.\n\n";
  if (c.starts.empty())
    md << "Trials: the first " << c.sweep.trials << " of the sweep `" << c.sweep_file << "` (seed " << c.sweep.seed
       << "), base `" << c.sweep.base << "`.\n";
  else
    md << "Trials: " << c.starts.size() << " starts of the base `" << c.sweep.base << "` (seed " << c.sweep.seed
       << ").\n";
  md << "Success: " << criterionText(c.sweep.success) << " at the end.\n";
  md << "Every trial's overrides, for every controller:";
  std::vector<io::SweepSetting> common = c.sweep.set;
  common.insert(common.end(), c.set.begin(), c.set.end());
  if (common.empty()) md << " none";
  for (const auto& s : common) md << " `" << s.key << "=" << s.value << "`";
  md << ".\n\nControllers (the first is the reference of the findings):\n\n";
  for (const auto& ctrl : c.controllers) {
    md << "- `" << ctrl.name << "`: `controller.type=" << ctrl.type << "`";
    for (const auto& s : ctrl.set) md << ", `" << s.key << "=" << s.value << "`";
    md << "\n";
  }
  md << "\n"
     << rows.size() << " runs in " << fixed(wall, 1) << " s on " << threads << (threads == 1 ? " thread" : " threads")
     << ".\n\n## Results\n\n"
     << "Percentiles: nearest rank over the trials that ran; time to reach: the first time from which |x| and |φ| "
        "stay within sim.converged_x_m and sim.converged_phi_deg to the end (p50 over the trials that reached); "
        "reversals: sign changes of the applied v and ω outside a 1e-3 dead zone; time per step: wall time "
        "(load and simulation) over the simulated steps.\n\n"
     << statsTable(stats) << "\n## Findings\n\n";
  for (const std::string& f : found) md << "- " << f << "\n";
  if (starts.size() <= kCompareMaxPathStarts) md << "\n## Per start\n\n" << perStartTable(c, rows, starts);
  md << "\n## Figures\n\n";
  for (const std::string& f : figures.files) md << "![" << fs::path(f).stem().string() << "](" << f << ")\n\n";
  for (const std::string& n : figures.notes) md << "- " << n << "\n";
  return md.str();
}

}  // namespace

int runCompare(const CompareOptions& options, std::ostream& out, std::ostream& err) {
  return withExitStatus(err, [&]() -> int {
    const io::CompareDefinition c = io::loadCompare(options.compare_path, options.overrides);
    std::string dir_name = options.out_dir;
    if (dir_name.empty()) {
      const std::string folder = folderNameFrom(c.name);
      if (folder.empty())
        throw InputError(c.file, 0, "name",
                         "`" + c.name + "` makes no folder name; give a name with a letter or a digit, or --out DIR");
      dir_name = (fs::path("out") / folder).string();
    }
    int min_points = 8;
    const std::vector<geometry::Pose2> starts = trialStarts(c, min_points);
    const std::size_t trials = starts.size();
    const bool keep_runs = trials <= kCompareMaxPathStarts;
    AtomicOutputDir folder(dir_name, "compare");
    const fs::path dir = folder.tempPath();

    std::vector<io::SweepDefinition> sweeps;
    for (std::size_t i = 0; i < c.controllers.size(); ++i) sweeps.push_back(io::controllerSweep(c, i));
    const std::size_t total = sweeps.size() * trials;
    std::vector<CompareRow> rows(total);
    const unsigned jobs = workerCount(options.jobs);
    Progress progress(options.progress, c.name, total, true);
    std::mutex mutex;
    std::size_t done = 0;
    const auto start = std::chrono::steady_clock::now();
    runParallel(total, jobs, [&](std::size_t n) {
      // Trial-major order: the controllers of one trial run side by side.
      const std::size_t i = n % sweeps.size(), k = n / sweeps.size();
      const SweepTrial trial = compareTrial(c, sweeps[i], k);
      const std::string keep = keep_runs ? (dir / "runs" / c.controllers[i].name / trialName(k)).string() : "";
      const SweepTrialResult result = runTrial(sweeps[i], trial, keep);
      throwIfInterrupted();
      std::lock_guard<std::mutex> lock(mutex);
      rows[i * trials + k] = rowOf(c.controllers[i].name, trial, result, starts[k]);
      ++done;
      progress.update(done, [&](std::size_t d) {
        return std::to_string(d) + "/" + std::to_string(total) + " runs, ETA " + durationText(progress.secondsLeft(d));
      });
    });
    progress.finish();
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    std::vector<std::string> names;
    for (const auto& ctrl : c.controllers) names.push_back(ctrl.name);
    const std::vector<ControllerStats> stats = controllerStats(rows, names);
    const std::vector<std::string> found = findings(stats, FindingContext{criterionText(c.sweep.success), min_points});
    const Figures figures = drawFigures(c, rows, trials, dir, keep_runs);
    throwIfInterrupted();
    const unsigned threads = static_cast<unsigned>(std::min<std::size_t>(jobs, total));
    io::writeTextFileAtomically(folder.file("compare.csv"), compareCsv(rows));
    io::writeTextFileAtomically(folder.file("compare.json"), compareJson(c.name, stats, found));
    io::writeTextFileAtomically(folder.file("compare.md"),
                                markdown(c, rows, stats, found, starts, figures, wall, threads));
    folder.commit();

    out << c.name << ": " << c.controllers.size() << " controllers x " << trials << " trials in " << fixed(wall, 1)
        << " s on " << threads << (threads == 1 ? " thread" : " threads") << " -> " << folder.finalPath()
        << "/compare.md\n";
    for (const ControllerStats& s : stats)
      out << "  " << s.controller << ": " << s.successes << "/" << s.trials << " succeeded\n";
    for (const std::string& f : found) out << "  - " << f << "\n";
    for (const std::string& n : figures.notes) err << "episervo: compare: " << n << "\n";
    return figures.notes.empty() ? kExitOk : kExitFailure;
  });
}

}  // namespace app
}  // namespace episervo
