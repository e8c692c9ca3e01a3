#pragma once
/// \file sweep.h
/// \brief `episervo sweep` and `episervo merge`: many trials of one scenario, in parallel,
///        sharded, resumable, with a table of trials and a summary.
///
/// A sweep file (strict YAML, errors name the file, line and key; relative paths are
/// relative to the sweep file):
/// \code{.yaml}
/// name: poses_analytic            # optional; default: the file's stem
/// base: ../scenarios/default.yaml # the scenario every trial starts from (required)
/// trials: 200                     # number of trials, ids 0 .. trials-1 (required)
/// seed: 1                         # base seed, a non-negative integer (default 1)
/// vary:                           # optional; dotted scenario keys, as `--set` names them
///   robot.initial_pose: {uniform: [[-8, -25, -30], [8, -6, 30]]}   # per component [x_m, z_m, phi_deg]
///   camera.focal_mm: {uniform: [5, 7]}                             # numbers: [lo, hi)
///   epipoles.estimator: {choice: [fm_8point, fm_ransac]}           # any YAML values
/// set:                            # optional fixed overrides, applied before the varied values
///   camera.noise_px: 1
/// success:                        # the sweep's success criterion on the final pose (required)
///   max_abs_x_m: 0.01
///   max_abs_phi_deg: 0.5
///   max_abs_z_m: 0.5              # optional
/// \endcode
///
/// Trial k is fully determined by (seed, k): a sim::Random(seed, k) draws first the trial's
/// `sim.seed` (the top 53 bits of one 64-bit draw), then each `vary` entry in file order (a
/// pose: x, z, phi; a choice: one uniformInt). The trial's scenario is
/// io::loadScenario(base, overrides) with overrides = the `set` entries, then the drawn
/// values, then `sim.seed`, each as `KEY=VALUE` text that reads back exactly (so
/// `episervo run BASE --set ...` reproduces the trial bit for bit). Results therefore do
/// not depend on the number of threads, the shard or the standard library.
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
///  - `runs/trial-NNNNNN/` with `--keep-runs`: the trial's run directory, as `episervo run`.

#include <cstdint>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "episervo/io/yaml_strict.h"
#include "episervo/sim/run_summary.h"

namespace episervo {
namespace io {

/// One `vary` entry.
struct SweepVariable {
  enum class Distribution { Uniform, Choice };
  std::string key;                     ///< dotted scenario key, e.g. `camera.focal_mm`
  Distribution distribution = Distribution::Uniform;
  bool pose = false;                   ///< `robot.initial_pose`: three components [x_m, z_m, phi_deg]
  std::vector<double> lo, hi;          ///< Uniform: bounds, one number (three for a pose); draws in [lo, hi)
  std::vector<std::string> choices;    ///< Choice: the values as YAML flow text
  std::vector<std::vector<double>> pose_choices;  ///< Choice on a pose: the poses [x_m, z_m, phi_deg]
  int line = 0;                        ///< line of the entry in the sweep file (0: unknown)
};

/// One `set` entry: a fixed override.
struct SweepSetting {
  std::string key;    ///< dotted scenario key (or section)
  std::string value;  ///< YAML flow text (a relative `scene` path is made absolute against the sweep file)
  int line = 0;
};

/// The sweep's success criterion: |final x| <= max_abs_x_m, |final phi| <= max_abs_phi_deg
/// and, if given, |final z| <= max_abs_z_m. A trial that could not run fails.
struct SweepCriteria {
  double max_abs_x_m = 0.0;                 ///< [m], > 0
  double max_abs_phi_deg = 0.0;             ///< [deg], > 0
  std::optional<double> max_abs_z_m;        ///< [m], > 0
};

/// A parsed, validated sweep file.
struct SweepDefinition {
  std::string file;                    ///< the sweep file, as given
  std::string name;                    ///< `name`, default the file's stem
  std::string base;                    ///< the base scenario, absolute and lexically normal
  std::string base_hash;               ///< FNV-1a 64 of resolvedScenarioYaml(loadScenario(base)), hex
  std::uint64_t trials = 0;            ///< >= 1
  std::uint64_t seed = 1;
  std::vector<SweepVariable> vary;
  std::vector<SweepSetting> set;
  SweepCriteria success;
};

/// Loads and validates the sweep file \p path: strict keys and types; every varied and set
/// key must be a scenario key (with a "did you mean"); `sim.seed` may not be set or varied
/// (it is derived per trial); a key may not appear twice; the base scenario must load with
/// the `set` overrides, and with each varied key at its `lo`, its `hi` and each of its
/// choices (errors are reported at the line of that entry).
/// \throws InputError naming the sweep file, line and key (e.g. `vary.camera.noise_px.uniform`).
SweepDefinition loadSweep(const std::string& path);

/// One trial's draws.
struct SweepTrial {
  std::uint64_t id = 0;
  std::uint64_t seed = 0;               ///< the trial's `sim.seed`
  std::vector<std::string> overrides;   ///< `KEY=VALUE`: the set entries, the drawn values, `sim.seed=...`
  std::vector<std::string> values;      ///< CSV cells of the drawn values (three for a pose)
};

/// The draws of trial \p id (a pure function of the definition and the id).
SweepTrial drawTrial(const SweepDefinition& sweep, std::uint64_t id);

/// Column names of the drawn values: the key, or `KEY.x_m`, `KEY.z_m`, `KEY.phi_deg` for a pose.
std::vector<std::string> sweepValueColumns(const SweepDefinition& sweep);

/// Every column of trials.csv, in order: id, seed, the value columns, converged,
/// final_x_m, final_z_m, final_phi_deg, max_abs_v_mps, max_abs_w_radps, law_switches, error.
std::vector<std::string> sweepColumns(const SweepDefinition& sweep);

/// The shell command that reruns trial \p trial alone:
/// `episervo run BASE --set KEY=VALUE ...` (arguments shell-quoted where needed).
std::string rerunCommand(const SweepDefinition& sweep, const SweepTrial& trial);

/// What a trial produced.
struct SweepTrialResult {
  std::uint64_t id = 0;
  bool ran = false;           ///< false: the simulation could not start or failed (see error)
  std::string error;          ///< why it did not run, "" if it ran
  sim::RunSummary summary;    ///< valid if ran
  bool success = false;       ///< ran and met the sweep's criterion
  double wall_time_s = 0.0;   ///< load + simulation (+ writing, with keep_dir)
};

/// Runs trial \p trial: loadScenario(base, overrides), the scene if any, sim::Simulation::run.
/// With a non-empty \p keep_dir, also writes the trial's run directory there (as `episervo run`).
/// \throws InputError if the trial's scenario or scene is bad input (the sweep is then bad input);
///         a failure of the simulation itself is returned in `error`.
SweepTrialResult runTrial(const SweepDefinition& sweep, const SweepTrial& trial, const std::string& keep_dir = "");

/// The trials.csv cells of a result (without the wall time), matching sweepColumns().
std::vector<std::string> trialCells(const SweepDefinition& sweep, const SweepTrial& trial,
                                    const SweepTrialResult& result);

/// A shard: the trials with id mod count == index.
struct SweepShard {
  std::uint64_t index = 0;
  std::uint64_t count = 1;
};

/// Parses `I/N` (0 <= I < N). \throws InputError (key `--shard`).
SweepShard parseShard(const std::string& text);

/// The shard of a Slurm job array: I = SLURM_ARRAY_TASK_ID - SLURM_ARRAY_TASK_MIN (MIN
/// defaults to 0), N = SLURM_ARRAY_TASK_COUNT; nullopt when ID or COUNT is not set.
/// \throws InputError (key `SLURM_ARRAY_TASK_ID`) for values that do not make a shard.
std::optional<SweepShard> shardFromEnvironment();

struct SweepOptions {
  std::string sweep_path;        ///< SWEEP.yaml
  std::string out_dir;           ///< `--out`; empty: out/<name>, or out/<name>.shard-I-of-N for a shard
  unsigned jobs = 0;             ///< worker threads; 0: std::thread::hardware_concurrency()
  std::string shard;             ///< `--shard I/N`; empty: the Slurm array's, else 0/1
  bool keep_runs = false;        ///< also write DIR/runs/trial-NNNNNN/
  bool progress = true;          ///< progress on stderr (a bar on a terminal, a line per 10% otherwise)
  bool check_only = false;       ///< validate the sweep file, print the plan, run nothing
};

/// `episervo sweep`: runs the shard's trials not yet in DIR, then writes trials.csv,
/// timing.csv and summary.json. Returns 0 when every trial of the shard has a row (whatever
/// the success rate), 2 for bad input (sweep file, base scenario, a drawn value the scenario
/// refuses, arguments, an output directory holding another sweep), 1 otherwise.
int runSweep(const SweepOptions& options, std::ostream& out, std::ostream& err);

struct MergeOptions {
  std::vector<std::string> inputs;  ///< shard output directories
  std::string out_dir;              ///< `--out`
};

/// `episervo merge`: combines shard directories of one sweep into the trials.csv,
/// summary.json (and timing.csv, sweep.json) that one unsharded run writes. Rows present in
/// several inputs must be equal. Exit 2 if the inputs are of different sweeps or a trial is missing.
int mergeSweeps(const MergeOptions& options, std::ostream& out, std::ostream& err);

}  // namespace io
}  // namespace episervo
