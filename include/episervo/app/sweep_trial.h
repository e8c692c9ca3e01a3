#pragma once
/// \file sweep_trial.h
/// \brief One trial of a sweep (io/sweep_yaml.h): its draws, running it, its row of trials.csv; shards.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "episervo/io/sweep_yaml.h"
#include "episervo/sim/run_summary.h"

namespace episervo {
namespace app {

/// One trial's draws.
struct SweepTrial {
  std::uint64_t id = 0;
  std::uint64_t seed = 0;              ///< the trial's `sim.seed`
  std::vector<std::string> overrides;  ///< `KEY=VALUE`: the set entries, the drawn values, `sim.seed=...`
  std::vector<std::string> values;     ///< CSV cells of the drawn values (three for a pose)
};

/// The draws of trial \p id (a pure function of the definition and the id).
SweepTrial drawTrial(const io::SweepDefinition& sweep, std::uint64_t id);

/// Column names of the drawn values: the key, or `KEY.x_m`, `KEY.z_m`, `KEY.phi_deg` for a pose.
std::vector<std::string> sweepValueColumns(const io::SweepDefinition& sweep);

/// Every column of trials.csv, in order: id, seed, the value columns, converged,
/// final_x_m, final_z_m, final_phi_deg, max_abs_v_mps, max_abs_w_radps, law_switches, error.
std::vector<std::string> sweepColumns(const io::SweepDefinition& sweep);

/// The shell command that reruns trial \p trial alone:
/// `episervo run BASE --set KEY=VALUE ...` (arguments shell-quoted where needed).
std::string rerunCommand(const io::SweepDefinition& sweep, const SweepTrial& trial);

/// What a trial produced.
struct SweepTrialResult {
  std::uint64_t id = 0;
  bool ran = false;          ///< false: the simulation could not start or failed (see error)
  std::string error;         ///< why it did not run, "" if it ran
  sim::RunSummary summary;   ///< valid if ran
  bool success = false;      ///< ran and met the sweep's criterion
  double wall_time_s = 0.0;  ///< load + simulation (+ writing, with keep_dir)
};

/// Runs trial \p trial: loadScenario(base, overrides), the scene if any, then the run path of
/// `episervo run` (runToFolder(), without images, plots or progress). With a non-empty
/// \p keep_dir, the trial's run folder is written there.
/// \throws io::InputError if the trial's scenario or scene is bad input (the sweep is then bad
///         input); a failure of the simulation itself is returned in `error`.
SweepTrialResult runTrial(const io::SweepDefinition& sweep, const SweepTrial& trial, const std::string& keep_dir = "");

/// The trials.csv cells of a result (without the wall time), matching sweepColumns().
std::vector<std::string> trialCells(const SweepTrial& trial, const SweepTrialResult& result);

/// A shard: the trials with id mod count == index.
struct SweepShard {
  std::uint64_t index = 0;
  std::uint64_t count = 1;
};

/// Parses `I/N` (0 <= I < N). \throws io::InputError (key `--shard`).
SweepShard parseShard(const std::string& text);

/// The shard of a Slurm job array: I = SLURM_ARRAY_TASK_ID - SLURM_ARRAY_TASK_MIN (MIN
/// defaults to 0), N = SLURM_ARRAY_TASK_COUNT; nullopt when ID or COUNT is not set.
/// \throws io::InputError (key `SLURM_ARRAY_TASK_ID`) for values that do not make a shard.
std::optional<SweepShard> shardFromEnvironment();

/// `I/N`.
std::string shardText(const SweepShard& shard);

}  // namespace app
}  // namespace episervo
