/// \file sweep_trial.cpp
/// \brief One trial of a sweep: its draws, running it, its row; shards.

#include "episervo/app/sweep_trial.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <sstream>

#include "episervo/app/run_folder.h"
#include "episervo/common/random.h"
#include "episervo/common/units.h"
#include "episervo/io/scenario_yaml.h"
#include "episervo/io/scene_yaml.h"

namespace episervo {
namespace app {

namespace {

using common::kRadToDeg;
using io::InputError;

constexpr const char* kSeedKey = "sim.seed";

/// The sweep-file entry an InputError from a trial's overrides belongs to, if any.
InputError attribute(const io::SweepDefinition& sweep, const SweepTrial& trial, const InputError& e) {
  const std::string prefix = "trial " + std::to_string(trial.id) + ": ";
  if (io::isOverrideOrigin(e.file())) {
    const auto matches = [&](const std::string& key) {
      return e.key() == key || (e.key().size() > key.size() && e.key().compare(0, key.size() + 1, key + ".") == 0);
    };
    for (const auto& var : sweep.vary) {
      if (matches(var.key)) return InputError(sweep.file, var.line, "vary." + var.key, prefix + e.message());
    }
    for (const auto& s : sweep.set) {
      if (matches(s.key)) return InputError(sweep.file, s.line, "set." + s.key, prefix + e.message());
    }
  }
  return InputError(e.file(), e.line(), e.key(), prefix + e.message() + " (sweep " + sweep.file + ")");
}

bool shellSafe(const std::string& s) {
  if (s.empty()) return false;
  for (const char c : s) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    std::string("_@%+=:,./-").find(c) != std::string::npos;
    if (!ok) return false;
  }
  return true;
}

std::string shellQuote(const std::string& s) {
  if (shellSafe(s)) return s;
  std::string out = "'";
  for (const char c : s) out += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

bool parseUnsigned(const std::string& text, std::uint64_t& value) {
  if (text.empty() || text.size() > 19) return false;
  value = 0;
  for (const char c : text) {
    if (c < '0' || c > '9') return false;
    value = value * 10 + static_cast<std::uint64_t>(c - '0');
  }
  return true;
}

/// The trial's scenario and scene (bad input is the sweep file's, where it can be attributed).
void loadTrial(const io::SweepDefinition& sweep, const SweepTrial& trial, sim::Scenario& scenario,
               vision::Scene& scene) {
  try {
    io::KeyOrigins origins;
    scenario = io::loadScenario(sweep.base, trial.overrides, origins);
    scene = io::loadScenarioScene(scenario, origins, sweep.base);
  } catch (const InputError& e) {
    throw attribute(sweep, trial, e);
  }
}

bool meetsCriteria(const io::SweepCriteria& c, const geometry::Pose2& f) {
  return std::fabs(f.x) <= c.max_abs_x_m && std::fabs(f.phi * kRadToDeg) <= c.max_abs_phi_deg &&
         (!c.max_abs_z_m || std::fabs(f.z) <= *c.max_abs_z_m);
}

}  // namespace

SweepTrial drawTrial(const io::SweepDefinition& sweep, std::uint64_t id) {
  common::Random rng(sweep.seed, id);
  SweepTrial trial;
  trial.id = id;
  trial.seed = rng.next() >> 11;  // 53 bits: exact in JSON readers and spreadsheets too
  for (const auto& s : sweep.set) trial.overrides.push_back(s.key + "=" + s.value);
  for (const auto& var : sweep.vary) {
    if (var.distribution == io::SweepVariable::Distribution::Uniform) {
      std::vector<double> draw;
      for (std::size_t c = 0; c < var.lo.size(); ++c) draw.push_back(rng.uniform(var.lo[c], var.hi[c]));
      if (var.pose) {
        trial.overrides.push_back(var.key + "=" + io::formatNumbers(draw));
        for (const double v : draw) trial.values.push_back(io::formatNumber(v));
      } else {
        trial.overrides.push_back(var.key + "=" + io::formatNumber(draw[0]));
        trial.values.push_back(io::formatNumber(draw[0]));
      }
    } else {
      const std::size_t k = static_cast<std::size_t>(rng.uniformInt(var.choices.size()));
      trial.overrides.push_back(var.key + "=" + var.choices[k]);
      if (var.pose) {
        for (const double v : var.pose_choices[k]) trial.values.push_back(io::formatNumber(v));
      } else {
        trial.values.push_back(var.choices[k]);
      }
    }
  }
  trial.overrides.push_back(std::string(kSeedKey) + "=" + std::to_string(trial.seed));
  return trial;
}

std::vector<std::string> sweepValueColumns(const io::SweepDefinition& sweep) {
  std::vector<std::string> columns;
  for (const auto& var : sweep.vary) {
    if (var.pose) {
      for (const char* c : {".x_m", ".z_m", ".phi_deg"}) columns.push_back(var.key + c);
    } else {
      columns.push_back(var.key);
    }
  }
  return columns;
}

std::vector<std::string> sweepColumns(const io::SweepDefinition& sweep) {
  std::vector<std::string> columns = {"id", "seed"};
  for (const auto& c : sweepValueColumns(sweep)) columns.push_back(c);
  for (const char* c : {"converged", "final_x_m", "final_z_m", "final_phi_deg", "max_abs_v_mps", "max_abs_w_radps",
                        "law_switches", "outcome", "reversals_v", "reversals_w", "total_variation_v_mps",
                        "total_variation_w_radps", "error"}) {
    columns.push_back(c);
  }
  return columns;
}

std::string rerunCommand(const io::SweepDefinition& sweep, const SweepTrial& trial) {
  std::string command = "episervo run " + shellQuote(sweep.base);
  for (const auto& o : trial.overrides) command += " --set " + shellQuote(o);
  return command;
}

SweepTrialResult runTrial(const io::SweepDefinition& sweep, const SweepTrial& trial, const std::string& keep_dir) {
  const auto start = std::chrono::steady_clock::now();
  SweepTrialResult result;
  result.id = trial.id;
  sim::Scenario scenario;
  vision::Scene scene;
  loadTrial(sweep, trial, scenario, scene);
  std::ostringstream warnings;  // a trial writes no images and no plots: nothing to warn about
  try {
    result.summary = runToFolder(scenario, scene, keep_dir, RunProducts{false, false, false}, warnings).summary;
    result.ran = true;
  } catch (const InputError& e) {
    throw attribute(sweep, trial, e);
  } catch (const std::exception& e) {
    result.error = e.what();  // ConfigError included: the simulation could not start
  }
  result.success = result.ran && meetsCriteria(sweep.success, result.summary.final_pose);
  result.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

std::vector<std::string> trialCells(const SweepTrial& trial, const SweepTrialResult& result) {
  std::vector<std::string> cells = {std::to_string(trial.id), std::to_string(trial.seed)};
  cells.insert(cells.end(), trial.values.begin(), trial.values.end());
  cells.push_back(result.success ? "true" : "false");
  if (result.ran) {
    const sim::RunSummary& s = result.summary;
    cells.push_back(io::formatNumber(s.final_pose.x));
    cells.push_back(io::formatNumber(s.final_pose.z));
    cells.push_back(io::formatNumber(s.final_pose.phi * kRadToDeg));
    cells.push_back(io::formatNumber(s.max_abs_v_mps));
    cells.push_back(io::formatNumber(s.max_abs_w_radps));
    cells.push_back(std::to_string(s.law_switches));
    cells.push_back(s.outcome);
    cells.push_back(std::to_string(s.applied_chattering.v.reversals));
    cells.push_back(std::to_string(s.applied_chattering.w.reversals));
    cells.push_back(io::formatNumber(s.applied_chattering.v.total_variation));
    cells.push_back(io::formatNumber(s.applied_chattering.w.total_variation));
    cells.push_back("");
  } else {
    for (int i = 0; i < 11; ++i) cells.push_back("");
    std::string error = result.error.empty() ? "failed" : result.error;
    std::replace(error.begin(), error.end(), '\n', ' ');
    std::replace(error.begin(), error.end(), '\r', ' ');
    cells.push_back(error);
  }
  return cells;
}

// ---------------------------------------------------------------------------
// Shards.

SweepShard parseShard(const std::string& text) {
  const auto slash = text.find('/');
  SweepShard shard;
  if (slash == std::string::npos || !parseUnsigned(text.substr(0, slash), shard.index) ||
      !parseUnsigned(text.substr(slash + 1), shard.count) || shard.count == 0 || shard.index >= shard.count) {
    throw io::InputError("--shard", 0, "", "expected I/N with 0 <= I < N (e.g. 0/4), got `" + text + "`");
  }
  return shard;
}

std::optional<SweepShard> shardFromEnvironment() {
  const char* id = std::getenv("SLURM_ARRAY_TASK_ID");
  const char* count = std::getenv("SLURM_ARRAY_TASK_COUNT");
  if (!id || !count || !*id || !*count) return std::nullopt;
  const char* min = std::getenv("SLURM_ARRAY_TASK_MIN");
  std::uint64_t i = 0, n = 0, m = 0;
  const bool ok = parseUnsigned(id, i) && parseUnsigned(count, n) && (!min || !*min || parseUnsigned(min, m)) &&
                  n > 0 && i >= m && i - m < n;
  if (!ok) {
    throw io::InputError("SLURM_ARRAY_TASK_ID", 0, "",
                         std::string("cannot make a shard from SLURM_ARRAY_TASK_ID=") + id +
                             ", SLURM_ARRAY_TASK_MIN=" + (min ? min : "(unset)") + ", SLURM_ARRAY_TASK_COUNT=" + count +
                             " (use --array=0-(N-1) with step 1, or pass --shard I/N)");
  }
  return SweepShard{i - m, n};
}

std::string shardText(const SweepShard& s) { return std::to_string(s.index) + "/" + std::to_string(s.count); }

}  // namespace app
}  // namespace episervo
