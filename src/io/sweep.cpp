/// \file sweep.cpp
/// \brief Sweep files (strict loading), the draws of a trial, running one trial, shards.
///
/// The directory side (trials.csv, summary.json, resume, threads, merge) is in sweep_run.cpp.

#include "episervo/io/sweep.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <memory>
#include <system_error>

#include "episervo/io/run_writer.h"
#include "episervo/io/scenario_yaml.h"
#include "episervo/io/scene_yaml.h"
#include "episervo/sim/random.h"
#include "episervo/sim/scenario.h"
#include "episervo/sim/simulation.h"

namespace fs = std::filesystem;

namespace episervo {
namespace io {

namespace {

constexpr const char* kPoseKey = "robot.initial_pose";
constexpr const char* kSeedKey = "sim.seed";
constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;

bool containsAny(const std::string& text, const char* chars) { return text.find_first_of(chars) != std::string::npos; }

/// \p value as YAML text that parses back to the same value, in flow style (one line).
std::string flowYaml(const YamlValue& value, bool nested) {
  switch (value.kind) {
    case YamlValue::Kind::Null:
      return "~";
    case YamlValue::Kind::Scalar: {
      const std::string& s = value.scalar;
      if (!value.plain || s.empty()) return quoteString(s);
      // A plain scalar from block context may hold characters that mean something in flow
      // context (or after `KEY=`); quote those. Numbers and booleans never do.
      const bool risky = (nested && containsAny(s, ",[]{}")) || s.find(" #") != std::string::npos ||
                         s.find(": ") != std::string::npos || s.front() == ' ' || s.back() == ' ' ||
                         containsAny(s, "\n\t");
      return risky ? quoteString(s) : s;
    }
    case YamlValue::Kind::Sequence: {
      std::string out = "[";
      for (std::size_t i = 0; i < value.items.size(); ++i) out += (i ? ", " : "") + flowYaml(value.items[i], true);
      return out + "]";
    }
    case YamlValue::Kind::Map: {
      std::string out = "{";
      for (std::size_t i = 0; i < value.entries.size(); ++i) {
        YamlValue key;
        key.kind = YamlValue::Kind::Scalar;
        key.scalar = value.entries[i].key;
        out += (i ? ", " : "") + flowYaml(key, true) + ": " + flowYaml(value.entries[i].value, true);
      }
      return out + "}";
    }
  }
  return "~";
}

/// The override text of a `set` or `choice` value for \p key. A relative `scene` path is
/// made absolute against the sweep file's directory (an override's relative path would
/// otherwise be taken against the current directory).
std::string overrideValue(const std::string& key, const YamlValue& value, const fs::path& sweep_dir) {
  if (key == "scene" && value.kind == YamlValue::Kind::Scalar && !value.scalar.empty()) {
    fs::path p(value.scalar);
    if (p.is_relative()) {
      std::error_code ec;
      const fs::path absolute = fs::absolute(sweep_dir / p, ec);
      p = (ec ? sweep_dir / p : absolute).lexically_normal();
    }
    YamlValue path = value;
    path.scalar = p.string();
    return flowYaml(path, false);
  }
  return flowYaml(value, false);
}

std::string poseText(const std::vector<double>& p) {
  return "[" + formatNumber(p[0]) + ", " + formatNumber(p[1]) + ", " + formatNumber(p[2]) + "]";
}

std::vector<std::string> scenarioKeyNames() {
  std::vector<std::string> names;
  for (const auto& doc : scenarioKeyDocs()) names.push_back(doc.name);
  return names;
}

/// Checks that \p key is a scenario key that a sweep may set.
void checkScenarioKey(const std::string& key, const Location& at, const std::vector<std::string>& names) {
  if (key == kSeedKey) {
    fail(at, "`sim.seed` is derived from (seed, trial id) for every trial; set the sweep's `seed` instead");
  }
  if (std::find(names.begin(), names.end(), key) != names.end()) return;
  const bool section = std::any_of(names.begin(), names.end(), [&](const std::string& n) {
    return n.size() > key.size() && n.compare(0, key.size(), key) == 0 && n[key.size()] == '.';
  });
  if (section) fail(at, "expected a full dotted scenario key such as `" + key + ".…`, got the section `" + key + "`");
  const std::string suggestion = suggestKey(key, names);
  fail(at, suggestion.empty() ? "unknown scenario key (see `episervo keys`)"
                              : "unknown scenario key; did you mean `" + suggestion + "`?");
}

std::vector<std::string> setOverrides(const SweepDefinition& sweep) {
  std::vector<std::string> overrides;
  for (const auto& s : sweep.set) overrides.push_back(s.key + "=" + s.value);
  return overrides;
}

/// `base` with the set overrides and one more: attributes a failure to the sweep file, at \p line.
void probe(const SweepDefinition& sweep, const SweepVariable& var, const std::string& value, const std::string& what,
           int line, const std::string& hint = "") {
  std::vector<std::string> overrides = setOverrides(sweep);
  overrides.push_back(var.key + "=" + value);
  try {
    (void)loadScenario(sweep.base, overrides);
  } catch (const InputError& e) {
    const std::string key = "vary." + var.key + "." + what;
    if (e.file() == "--set" && e.key() == var.key) throw InputError(sweep.file, line, key, e.message() + hint);
    throw InputError(sweep.file, line, key, "with `" + var.key + "=" + value + "`: " + e.what() + hint);
  }
}

/// The sweep-file entry an InputError from a trial's overrides belongs to, if any.
InputError attribute(const SweepDefinition& sweep, const SweepTrial& trial, const InputError& e) {
  const std::string prefix = "trial " + std::to_string(trial.id) + ": ";
  if (e.file() == "--set") {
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

std::string fnv1a64Hex(const std::string& text) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const unsigned char c : text) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  static const char* digits = "0123456789abcdef";
  std::string out(16, '0');
  for (int i = 15; i >= 0; --i, h >>= 4) out[static_cast<std::size_t>(i)] = digits[h & 0xF];
  return out;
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

}  // namespace

// ---------------------------------------------------------------------------
// The sweep file.

SweepDefinition loadSweep(const std::string& path) {
  const YamlValue doc = parseYamlFile(path);
  const Location root{path, "", doc.line};
  if (doc.kind != YamlValue::Kind::Map) {
    fail(root, "expected a map of sweep keys (base, trials, seed, vary, set, success), got " + describe(doc));
  }
  checkKeys(doc, root, {"name", "base", "trials", "seed", "vary", "set", "success"});
  requireKey(doc, root, "base");
  requireKey(doc, root, "trials");
  requireKey(doc, root, "success");

  SweepDefinition sweep;
  sweep.file = path;
  const fs::path sweep_dir = fs::path(path).parent_path();
  const auto at = [&](const std::string& name) {
    const YamlEntry* e = doc.find(name);
    return root.child(name, e ? e->key_line : 0);
  };

  sweep.name = fs::path(path).stem().string();
  if (const YamlEntry* e = doc.find("name")) sweep.name = readString(e->value, at("name"));

  {
    const YamlEntry* e = doc.find("base");
    const std::string raw = readString(e->value, at("base"));
    if (raw.empty()) fail(at("base"), "expected the path of a scenario file, got an empty string");
    fs::path p(raw);
    if (p.is_relative()) p = sweep_dir / p;
    std::error_code ec;
    const fs::path absolute = fs::absolute(p, ec);
    sweep.base = (ec ? p : absolute).lexically_normal().string();
    if (!fs::is_regular_file(sweep.base, ec)) fail(at("base"), "scenario file not found: " + sweep.base);
  }
  {
    const YamlEntry* e = doc.find("trials");
    const std::int64_t n = readInteger(e->value, at("trials"));
    if (n < 1 || n > 1000000000) fail(at("trials"), "expected an integer in [1, 1e9], got " + e->value.scalar);
    sweep.trials = static_cast<std::uint64_t>(n);
  }
  if (const YamlEntry* e = doc.find("seed")) sweep.seed = readUnsigned(e->value, at("seed"));

  const std::vector<std::string> names = scenarioKeyNames();

  if (const YamlEntry* e = doc.find("set")) {
    const Location set_at = at("set");
    expectMap(e->value, set_at);
    for (const auto& entry : e->value.entries) {
      const Location key_at = set_at.child(entry.key, entry.key_line);
      checkScenarioKey(entry.key, key_at, names);
      sweep.set.push_back(SweepSetting{entry.key, overrideValue(entry.key, entry.value, sweep_dir), entry.key_line});
    }
  }

  std::vector<std::vector<int>> probe_lines;  // per vary entry: the line of each bound or choice
  if (const YamlEntry* e = doc.find("vary")) {
    const Location vary_at = at("vary");
    expectMap(e->value, vary_at);
    for (const auto& entry : e->value.entries) {
      const Location key_at = vary_at.child(entry.key, entry.key_line);
      checkScenarioKey(entry.key, key_at, names);
      for (const auto& s : sweep.set) {
        if (s.key == entry.key) fail(key_at, "also given in `set` (line " + std::to_string(s.line) + ")");
      }
      SweepVariable var;
      var.key = entry.key;
      var.line = entry.key_line;
      var.pose = entry.key == kPoseKey;
      const YamlValue& spec = entry.value;
      if (spec.kind != YamlValue::Kind::Map || spec.entries.size() != 1) {
        fail(key_at, "expected {uniform: [lo, hi]} or {choice: [v1, v2, ...]}, got " + describe(spec));
      }
      checkKeys(spec, key_at, {"uniform", "choice"});
      const YamlEntry& dist = spec.entries.front();
      const Location dist_at = key_at.child(dist.key, dist.key_line);
      std::vector<int> lines;
      const auto lineOf = [&](const YamlValue& v) { return v.line ? v.line : (dist.key_line ? dist.key_line : var.line); };
      if (dist.key == "uniform") {
        var.distribution = SweepVariable::Distribution::Uniform;
        expectList(dist.value, dist_at);
        const std::string shape = var.pose ? "[[x_lo, z_lo, phi_lo], [x_hi, z_hi, phi_hi]]" : "[lo, hi]";
        if (dist.value.items.size() != 2) {
          fail(dist_at, "expected " + shape + ", got a list of " + std::to_string(dist.value.items.size()) + " items");
        }
        for (std::size_t i = 0; i < 2; ++i) {
          const YamlValue& item = dist.value.items[i];
          const Location item_at = dist_at.item(i, item.line);
          std::vector<double> bound;
          if (var.pose) {
            if (item.kind != YamlValue::Kind::Sequence) fail(item_at, "expected " + shape + " (one [x_m, z_m, phi_deg] per bound), got " + describe(item));
            bound = readNumbers(item, item_at, 3, "[x_m, z_m, phi_deg]");
          } else {
            bound.push_back(readNumber(item, item_at));
          }
          (i == 0 ? var.lo : var.hi) = bound;
          lines.push_back(lineOf(item));
        }
        for (std::size_t c = 0; c < var.lo.size(); ++c) {
          if (var.lo[c] > var.hi[c]) {
            fail(dist_at, "expected lo <= hi" + std::string(var.pose ? " in every component" : "") + ", got " +
                              (var.pose ? poseText(var.lo) + " and " + poseText(var.hi)
                                        : formatNumber(var.lo[c]) + " and " + formatNumber(var.hi[c])));
          }
        }
      } else {
        var.distribution = SweepVariable::Distribution::Choice;
        expectList(dist.value, dist_at);
        if (dist.value.items.empty()) fail(dist_at, "expected a non-empty list of values");
        for (std::size_t i = 0; i < dist.value.items.size(); ++i) {
          const YamlValue& item = dist.value.items[i];
          lines.push_back(lineOf(item));
          if (var.pose) {
            const std::vector<double> p = readNumbers(item, dist_at.item(i, item.line), 3, "[x_m, z_m, phi_deg]");
            var.pose_choices.push_back(p);
            var.choices.push_back(poseText(p));
          } else {
            var.choices.push_back(overrideValue(var.key, item, sweep_dir));
          }
        }
      }
      sweep.vary.push_back(std::move(var));
      probe_lines.push_back(lines);
    }
  }

  {
    const YamlEntry* e = doc.find("success");
    const Location s_at = at("success");
    expectMap(e->value, s_at);
    checkKeys(e->value, s_at, {"max_abs_x_m", "max_abs_phi_deg", "max_abs_z_m"});
    requireKey(e->value, s_at, "max_abs_x_m");
    requireKey(e->value, s_at, "max_abs_phi_deg");
    const auto positive = [&](const std::string& name) {
      const YamlEntry* c = e->value.find(name);
      const Location c_at = s_at.child(name, c->key_line);
      const double v = readNumber(c->value, c_at);
      if (!(v > 0.0)) fail(c_at, "expected a number > 0, got " + c->value.scalar);
      return v;
    };
    sweep.success.max_abs_x_m = positive("max_abs_x_m");
    sweep.success.max_abs_phi_deg = positive("max_abs_phi_deg");
    if (e->value.find("max_abs_z_m")) sweep.success.max_abs_z_m = positive("max_abs_z_m");
  }

  // The base scenario with the fixed overrides, then each varied key at its bounds and choices.
  sim::Scenario base;
  try {
    base = loadScenario(sweep.base, setOverrides(sweep));
  } catch (const InputError& e) {
    if (e.file() == "--set") {
      for (const auto& s : sweep.set) {
        if (e.key() == s.key) throw InputError(path, s.line, "set." + s.key, e.message());
      }
    }
    throw;
  }
  sweep.base_hash = fnv1a64Hex(resolvedScenarioYaml(base));
  for (std::size_t v = 0; v < sweep.vary.size(); ++v) {
    const SweepVariable& var = sweep.vary[v];
    const std::vector<int>& lines = probe_lines[v];
    if (var.distribution == SweepVariable::Distribution::Uniform) {
      if (var.pose) {
        probe(sweep, var, poseText(var.lo), "uniform[0]", lines[0]);
        probe(sweep, var, poseText(var.hi), "uniform[1]", lines[1]);
      } else {
        probe(sweep, var, formatNumber(var.lo[0]), "uniform[0]", lines[0]);
        probe(sweep, var, formatNumber(var.hi[0]), "uniform[1]", lines[1]);
        // A value strictly inside the range too: an integer key refuses it (use a choice).
        const double inside = var.lo[0] + (var.hi[0] - var.lo[0]) * 0.31830988618379067;
        probe(sweep, var, formatNumber(inside), "uniform", lines[0],
              "; a uniform draws non-integer numbers (for an integer key, use {choice: [...]})");
      }
    } else {
      for (std::size_t i = 0; i < var.choices.size(); ++i) {
        probe(sweep, var, var.choices[i], "choice[" + std::to_string(i) + "]", lines[i]);
      }
    }
  }
  return sweep;
}

// ---------------------------------------------------------------------------
// Trials.

SweepTrial drawTrial(const SweepDefinition& sweep, std::uint64_t id) {
  sim::Random rng(sweep.seed, id);
  SweepTrial trial;
  trial.id = id;
  trial.seed = rng.next() >> 11;  // 53 bits: exact in JSON readers and spreadsheets too
  for (const auto& s : sweep.set) trial.overrides.push_back(s.key + "=" + s.value);
  for (const auto& var : sweep.vary) {
    if (var.distribution == SweepVariable::Distribution::Uniform) {
      std::vector<double> draw;
      for (std::size_t c = 0; c < var.lo.size(); ++c) draw.push_back(rng.uniform(var.lo[c], var.hi[c]));
      if (var.pose) {
        trial.overrides.push_back(var.key + "=" + poseText(draw));
        for (const double v : draw) trial.values.push_back(formatNumber(v));
      } else {
        trial.overrides.push_back(var.key + "=" + formatNumber(draw[0]));
        trial.values.push_back(formatNumber(draw[0]));
      }
    } else {
      const std::size_t k = static_cast<std::size_t>(rng.uniformInt(var.choices.size()));
      trial.overrides.push_back(var.key + "=" + var.choices[k]);
      if (var.pose) {
        for (const double v : var.pose_choices[k]) trial.values.push_back(formatNumber(v));
      } else {
        trial.values.push_back(var.choices[k]);
      }
    }
  }
  trial.overrides.push_back(std::string(kSeedKey) + "=" + std::to_string(trial.seed));
  return trial;
}

std::vector<std::string> sweepValueColumns(const SweepDefinition& sweep) {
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

std::vector<std::string> sweepColumns(const SweepDefinition& sweep) {
  std::vector<std::string> columns = {"id", "seed"};
  for (const auto& c : sweepValueColumns(sweep)) columns.push_back(c);
  for (const char* c : {"converged", "final_x_m", "final_z_m", "final_phi_deg", "max_abs_v_mps", "max_abs_w_radps",
                        "law_switches", "reversals_v", "reversals_w", "total_variation_v_mps",
                        "total_variation_w_radps", "error"}) {
    columns.push_back(c);
  }
  return columns;
}

std::string rerunCommand(const SweepDefinition& sweep, const SweepTrial& trial) {
  std::string command = "episervo run " + shellQuote(sweep.base);
  for (const auto& o : trial.overrides) command += " --set " + shellQuote(o);
  return command;
}

SweepTrialResult runTrial(const SweepDefinition& sweep, const SweepTrial& trial, const std::string& keep_dir) {
  const auto start = std::chrono::steady_clock::now();
  SweepTrialResult result;
  result.id = trial.id;

  KeyOrigins origins;
  sim::Scenario scenario;
  vision::Scene scene;
  try {
    scenario = loadScenario(sweep.base, trial.overrides, origins);
    scene = loadScenarioScene(scenario, origins, sweep.base);
  } catch (const InputError& e) {
    throw attribute(sweep, trial, e);
  }

  try {
    sim::Simulation simulation(scenario, scenario.scene.empty() ? nullptr : &scene);
    if (keep_dir.empty()) {
      result.summary = simulation.run();
    } else {
      AtomicOutputDir dir(keep_dir);
      saveScenario(scenario, dir.file("config.resolved.yaml"));
      LogWriter log(dir.file("log.csv"));
      result.summary = simulation.run([&](const sim::StepRecord& r) { log.write(r); });
      log.close();
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      writeTextFile(dir.file("summary.json"), summaryJson(result.summary, wall));
      dir.commit();
    }
    result.ran = true;
  } catch (const InputError& e) {
    throw attribute(sweep, trial, e);
  } catch (const ConfigError& e) {
    result.error = e.what();
  } catch (const std::exception& e) {
    result.error = e.what();
  }
  if (result.ran) {
    const geometry::Pose2& f = result.summary.final_pose;
    const double phi_deg = f.phi * kRadToDeg;
    result.success = std::fabs(f.x) <= sweep.success.max_abs_x_m && std::fabs(phi_deg) <= sweep.success.max_abs_phi_deg &&
                     (!sweep.success.max_abs_z_m || std::fabs(f.z) <= *sweep.success.max_abs_z_m);
  }
  result.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

std::vector<std::string> trialCells(const SweepDefinition& sweep, const SweepTrial& trial,
                                    const SweepTrialResult& result) {
  (void)sweep;
  std::vector<std::string> cells = {std::to_string(trial.id), std::to_string(trial.seed)};
  cells.insert(cells.end(), trial.values.begin(), trial.values.end());
  cells.push_back(result.success ? "true" : "false");
  if (result.ran) {
    const sim::RunSummary& s = result.summary;
    cells.push_back(formatNumber(s.final_pose.x));
    cells.push_back(formatNumber(s.final_pose.z));
    cells.push_back(formatNumber(s.final_pose.phi * kRadToDeg));
    cells.push_back(formatNumber(s.max_abs_v_mps));
    cells.push_back(formatNumber(s.max_abs_w_radps));
    cells.push_back(std::to_string(s.law_switches));
    cells.push_back(std::to_string(s.applied_chattering.v.reversals));
    cells.push_back(std::to_string(s.applied_chattering.w.reversals));
    cells.push_back(formatNumber(s.applied_chattering.v.total_variation));
    cells.push_back(formatNumber(s.applied_chattering.w.total_variation));
    cells.push_back("");
  } else {
    for (int i = 0; i < 10; ++i) cells.push_back("");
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
    throw InputError("--shard", 0, "--shard", "expected I/N with 0 <= I < N (e.g. 0/4), got `" + text + "`");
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
    throw InputError("SLURM_ARRAY_TASK_ID", 0, "SLURM_ARRAY_TASK_ID",
                     std::string("cannot make a shard from SLURM_ARRAY_TASK_ID=") + id + ", SLURM_ARRAY_TASK_MIN=" +
                         (min ? min : "(unset)") + ", SLURM_ARRAY_TASK_COUNT=" + count +
                         " (use --array=0-(N-1) with step 1, or pass --shard I/N)");
  }
  return SweepShard{i - m, n};
}

}  // namespace io
}  // namespace episervo
