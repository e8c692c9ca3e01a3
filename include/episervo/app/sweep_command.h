#pragma once
/// \file sweep_command.h
/// \brief `episervo sweep`: the trials of a sweep file (io/sweep_yaml.h), in parallel, sharded, resumable.
///
/// Output directory (`--out DIR`):
///  - `sweep.json`: the sweep's definition (base absolute, a hash of the resolved base
///    scenario) and the shard; a later run into DIR must have the same definition (resume);
///  - `trials.csv`: one row per trial, sorted by id; deterministic, no wall time;
///  - `timing.csv`: `id,wall_time_s`, sorted by id (the only non-deterministic file);
///  - `summary.json`: counts, success rate, percentiles, failed trials and their commands;
///    deterministic;
///  - `trials.partial.csv` while running (rows appended and flushed as trials finish; with
///    a `wall_time_s` column), removed when the sweep is finalised;
///  - `runs/trial-NNNNNN/` with `--keep-runs`: the trial's run folder, as `episervo run`.

#include <ostream>
#include <string>

#include "episervo/app/exit_status.h"

namespace episervo {
namespace app {

struct SweepOptions {
  std::string sweep_path;   ///< SWEEP.yaml
  std::string out_dir;      ///< `--out`; empty: out/<name>, or out/<name>.shard-I-of-N for a shard
  unsigned jobs = 0;        ///< worker threads; 0: one per core
  std::string shard;        ///< `--shard I/N`; empty: the Slurm array's, else 0/1
  bool keep_runs = false;   ///< also write DIR/runs/trial-NNNNNN/
  bool progress = true;     ///< progress on stderr (a bar on a terminal, a line per 10% otherwise)
  bool check_only = false;  ///< validate the sweep file, print the plan, run nothing
};

/// `episervo sweep`: runs the shard's trials not yet in DIR, then writes trials.csv,
/// timing.csv and summary.json. Returns 0 when every trial of the shard has a row (whatever
/// the success rate), 2 for bad input (sweep file, base scenario, a drawn value the scenario
/// refuses, arguments, an output directory holding another sweep), 1 otherwise.
int runSweep(const SweepOptions& options, std::ostream& out, std::ostream& err);

}  // namespace app
}  // namespace episervo
