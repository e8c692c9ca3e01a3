/// \file sweep_yaml.cpp
/// \brief Sweep files: strict loading and validation against the base scenario.

#include "episervo/io/sweep_yaml.h"

#include <algorithm>
#include <filesystem>
#include <system_error>

#include "episervo/io/files.h"
#include "episervo/io/scenario_yaml.h"
#include "episervo/sim/scenario.h"

namespace fs = std::filesystem;

namespace episervo {
namespace io {

namespace {

constexpr const char* kPoseKey = "robot.initial_pose";
constexpr const char* kSeedKey = "sim.seed";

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
    YamlValue path = value;
    path.scalar = resolvePath(value.scalar, sweep_dir.string());
    return flowYaml(path, false);
  }
  return flowYaml(value, false);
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
    if (isOverrideOrigin(e.file()) && e.key() == var.key) throw InputError(sweep.file, line, key, e.message() + hint);
    throw InputError(sweep.file, line, key, "with `" + var.key + "=" + value + "`: " + e.what() + hint);
  }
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

/// A `vary` entry: {uniform: [lo, hi]} or {choice: [...]}, with the line of each bound or choice.
struct VaryEntry {
  SweepVariable var;
  std::vector<int> lines;
};

/// Reads `uniform: [lo, hi]` of \p var (one number per bound, or [x_m, z_m, phi_deg] for a pose).
void readUniform(const YamlEntry& dist, const Location& dist_at, VaryEntry& out) {
  SweepVariable& var = out.var;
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
      if (item.kind != YamlValue::Kind::Sequence)
        fail(item_at, "expected " + shape + " (one [x_m, z_m, phi_deg] per bound), got " + describe(item));
      bound = readNumbers(item, item_at, 3, "[x_m, z_m, phi_deg]");
    } else {
      bound.push_back(readNumber(item, item_at));
    }
    (i == 0 ? var.lo : var.hi) = bound;
    out.lines.push_back(item.line ? item.line : (dist.key_line ? dist.key_line : var.line));
  }
  for (std::size_t c = 0; c < var.lo.size(); ++c) {
    if (var.lo[c] > var.hi[c]) {
      fail(dist_at, "expected lo <= hi" + std::string(var.pose ? " in every component" : "") + ", got " +
                        (var.pose ? formatNumbers(var.lo) + " and " + formatNumbers(var.hi)
                                  : formatNumber(var.lo[c]) + " and " + formatNumber(var.hi[c])));
    }
  }
}

/// Reads `choice: [v1, v2, ...]` of \p var (YAML values, or poses [x_m, z_m, phi_deg]).
void readChoices(const YamlEntry& dist, const Location& dist_at, const fs::path& sweep_dir, VaryEntry& out) {
  SweepVariable& var = out.var;
  var.distribution = SweepVariable::Distribution::Choice;
  expectList(dist.value, dist_at);
  if (dist.value.items.empty()) fail(dist_at, "expected a non-empty list of values");
  for (std::size_t i = 0; i < dist.value.items.size(); ++i) {
    const YamlValue& item = dist.value.items[i];
    out.lines.push_back(item.line ? item.line : (dist.key_line ? dist.key_line : var.line));
    if (var.pose) {
      const std::vector<double> p = readNumbers(item, dist_at.item(i, item.line), 3, "[x_m, z_m, phi_deg]");
      var.pose_choices.push_back(p);
      var.choices.push_back(formatNumbers(p));
    } else {
      var.choices.push_back(overrideValue(var.key, item, sweep_dir));
    }
  }
}

VaryEntry readVaryEntry(const YamlEntry& entry, const Location& key_at, const fs::path& sweep_dir) {
  VaryEntry out;
  out.var.key = entry.key;
  out.var.line = entry.key_line;
  out.var.pose = entry.key == kPoseKey;
  const YamlValue& spec = entry.value;
  if (spec.kind != YamlValue::Kind::Map || spec.entries.size() != 1) {
    fail(key_at, "expected {uniform: [lo, hi]} or {choice: [v1, v2, ...]}, got " + describe(spec));
  }
  checkKeys(spec, key_at, {"uniform", "choice"});
  const YamlEntry& dist = spec.entries.front();
  const Location dist_at = key_at.child(dist.key, dist.key_line);
  if (dist.key == "uniform") {
    readUniform(dist, dist_at, out);
  } else {
    readChoices(dist, dist_at, sweep_dir, out);
  }
  return out;
}

/// The sweep file's root map, with a Location for each of its keys.
struct SweepDocument : YamlDocument {
  fs::path dir;
};

std::string readBase(const SweepDocument& d) {
  const std::string raw = readString(d.doc.find("base")->value, d.at("base"));
  if (raw.empty()) fail(d.at("base"), "expected the path of a scenario file, got an empty string");
  const std::string base = resolvePath(raw, d.dir.string());
  std::error_code ec;
  if (!fs::is_regular_file(base, ec)) fail(d.at("base"), "scenario file not found: " + base);
  return base;
}

void readSet(const SweepDocument& d, SweepDefinition& sweep) {
  if (const YamlEntry* e = d.doc.find("set")) sweep.set = readSettings(e->value, d.at("set"), d.dir.string());
}

/// Reads `vary` into \p sweep; returns, per entry, the lines of its bounds or choices.
std::vector<std::vector<int>> readVary(const SweepDocument& d, const std::vector<std::string>& names,
                                       SweepDefinition& sweep) {
  std::vector<std::vector<int>> lines;
  const YamlEntry* e = d.doc.find("vary");
  if (!e) return lines;
  const Location vary_at = d.at("vary");
  expectMap(e->value, vary_at);
  for (const auto& entry : e->value.entries) {
    const Location key_at = vary_at.child(entry.key, entry.key_line);
    checkScenarioKey(entry.key, key_at, names);
    for (const auto& s : sweep.set) {
      if (s.key == entry.key) fail(key_at, "also given in `set` (line " + std::to_string(s.line) + ")");
    }
    VaryEntry v = readVaryEntry(entry, key_at, d.dir);
    sweep.vary.push_back(std::move(v.var));
    lines.push_back(std::move(v.lines));
  }
  return lines;
}

SweepCriteria readSuccess(const SweepDocument& d) {
  return readCriteria(d.doc.find("success")->value, d.at("success"));
}

/// The base scenario with the `set` overrides (a failure is the `set` entry's); returns its hash.
std::string probeBase(const SweepDefinition& sweep) {
  try {
    return fnv1a64Hex(resolvedScenarioYaml(loadScenario(sweep.base, setOverrides(sweep))));
  } catch (const InputError& e) {
    if (isOverrideOrigin(e.file())) {
      for (const auto& s : sweep.set) {
        if (e.key() == s.key) throw InputError(sweep.file, s.line, "set." + s.key, e.message());
      }
    }
    throw;
  }
}

/// Each varied key at its bounds (and one value inside) or at each of its choices.
void probeVary(const SweepDefinition& sweep, const std::vector<std::vector<int>>& probe_lines) {
  for (std::size_t v = 0; v < sweep.vary.size(); ++v) {
    const SweepVariable& var = sweep.vary[v];
    const std::vector<int>& lines = probe_lines[v];
    if (var.distribution == SweepVariable::Distribution::Choice) {
      for (std::size_t i = 0; i < var.choices.size(); ++i) {
        probe(sweep, var, var.choices[i], "choice[" + std::to_string(i) + "]", lines[i]);
      }
    } else if (var.pose) {
      probe(sweep, var, formatNumbers(var.lo), "uniform[0]", lines[0]);
      probe(sweep, var, formatNumbers(var.hi), "uniform[1]", lines[1]);
    } else {
      probe(sweep, var, formatNumber(var.lo[0]), "uniform[0]", lines[0]);
      probe(sweep, var, formatNumber(var.hi[0]), "uniform[1]", lines[1]);
      // A value strictly inside the range too: an integer key refuses it (use a choice).
      const double inside = var.lo[0] + (var.hi[0] - var.lo[0]) * 0.31830988618379067;
      probe(sweep, var, formatNumber(inside), "uniform", lines[0],
            "; a uniform draws non-integer numbers (for an integer key, use {choice: [...]})");
    }
  }
}

}  // namespace

std::vector<SweepSetting> readSettings(const YamlValue& map, const Location& at, const std::string& dir) {
  expectMap(map, at);
  const std::vector<std::string> names = scenarioKeyNames();
  std::vector<SweepSetting> settings;
  for (const auto& entry : map.entries) {
    checkScenarioKey(entry.key, at.child(entry.key, entry.key_line), names);
    settings.push_back(SweepSetting{entry.key, overrideValue(entry.key, entry.value, dir), entry.key_line});
  }
  return settings;
}

SweepCriteria readCriteria(const YamlValue& map, const Location& s_at) {
  expectMap(map, s_at);
  checkKeys(map, s_at, {"max_abs_x_m", "max_abs_phi_deg", "max_abs_z_m"});
  requireKey(map, s_at, "max_abs_x_m");
  requireKey(map, s_at, "max_abs_phi_deg");
  const auto positive = [&](const std::string& name) {
    const YamlEntry* c = map.find(name);
    const Location c_at = s_at.child(name, c->key_line);
    const double v = readNumber(c->value, c_at);
    if (!(v > 0.0)) fail(c_at, "expected a number > 0, got " + c->value.scalar);
    return v;
  };
  SweepCriteria success;
  success.max_abs_x_m = positive("max_abs_x_m");
  success.max_abs_phi_deg = positive("max_abs_phi_deg");
  if (map.find("max_abs_z_m")) success.max_abs_z_m = positive("max_abs_z_m");
  return success;
}

SweepDefinition loadSweep(const std::string& path) {
  SweepDocument d{{parseYamlFile(path), Location{}}, fs::path(path).parent_path()};
  d.root = Location{path, "", d.doc.line};
  if (d.doc.kind != YamlValue::Kind::Map) {
    fail(d.root, "expected a map of sweep keys (base, trials, seed, vary, set, success), got " + describe(d.doc));
  }
  checkKeys(d.doc, d.root, {"name", "base", "trials", "seed", "vary", "set", "success"});
  for (const char* key : {"base", "trials", "success"}) requireKey(d.doc, d.root, key);

  SweepDefinition sweep;
  sweep.file = path;
  sweep.name = fs::path(path).stem().string();
  if (const YamlEntry* e = d.doc.find("name")) sweep.name = readString(e->value, d.at("name"));
  sweep.base = readBase(d);
  const YamlEntry* trials = d.doc.find("trials");
  const std::int64_t n = readInteger(trials->value, d.at("trials"));
  if (n < 1 || n > 1000000000) fail(d.at("trials"), "expected an integer in [1, 1e9], got " + trials->value.scalar);
  sweep.trials = static_cast<std::uint64_t>(n);
  if (const YamlEntry* e = d.doc.find("seed")) sweep.seed = readUnsigned(e->value, d.at("seed"));

  const std::vector<std::string> names = scenarioKeyNames();
  readSet(d, sweep);
  const std::vector<std::vector<int>> probe_lines = readVary(d, names, sweep);
  sweep.success = readSuccess(d);
  sweep.base_hash = probeBase(sweep);
  probeVary(sweep, probe_lines);
  return sweep;
}

}  // namespace io
}  // namespace episervo
