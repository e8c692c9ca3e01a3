#pragma once
/// \file compare_command.h
/// \brief `episervo compare`: several controllers on the same trials (io/compare_yaml.h), side by side.
///
/// Runs every controller of the comparison file on every trial (the sweep's trial runner and
/// worker pool, app/sweep_trial.h, app/worker_pool.h) and writes, atomically, into DIR
/// (`--out`, default `out/<name>`):
///  - `compare.md`: the trials, the table of app/compare_report.h per controller, the findings
///    (decided from the table), the figures, and with at most 4 trials the final pose per start;
///  - `compare.csv`: one row per controller × trial (compareCsvColumns());
///  - `compare.json`: the statistics and the findings;
///  - `figures/final_x_cdf.{png,svg}`: the distribution of the final |x| per controller;
///  - with at most 4 trials: `figures/start_K_paths.{png,svg}` and `figures/start_K_epipoles.{png,svg}`
///    (every controller's path from start K, overlaid), and the runs, `runs/<controller>/trial-K/`.

#include <ostream>
#include <string>
#include <vector>

#include "episervo/app/exit_status.h"

namespace episervo {
namespace app {

struct CompareOptions {
  std::string compare_path;            ///< COMPARE.yaml
  std::string out_dir;                 ///< `--out`; empty: out/<name>
  unsigned jobs = 0;                   ///< worker threads; 0: one per core
  std::vector<std::string> overrides;  ///< `--set KEY=VALUE`, for every controller (after the file's `set`)
  bool progress = true;
};

/// The most trials for which compare keeps the runs and draws each start's paths.
constexpr std::size_t kCompareMaxPathStarts = 4;

/// Returns 0 when every row and figure was written (whatever the controllers did), 2 for bad
/// input (the comparison file, its base or sweep, a controller's overrides, `--set`, the output
/// folder), 1 otherwise (a figure gnuplot could not draw: the rest is written, the report says so).
int runCompare(const CompareOptions& options, std::ostream& out, std::ostream& err);

}  // namespace app
}  // namespace episervo
