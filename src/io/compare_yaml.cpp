/// \file compare_yaml.cpp
/// \brief Comparison files: strict loading, the trials (a sweep, or a base and its starts), the controllers.

#include "episervo/io/compare_yaml.h"

#include <filesystem>
#include <system_error>

#include "episervo/io/files.h"
#include "episervo/io/scenario_yaml.h"
#include "episervo/sim/controllers.h"

namespace fs = std::filesystem;

namespace episervo {
namespace io {

namespace {

constexpr const char* kTypeKey = "controller.type";

struct CompareDocument : YamlDocument {
  fs::path dir;
};

std::string readFile(const CompareDocument& d, const std::string& key, const std::string& what) {
  const std::string raw = readString(d.doc.find(key)->value, d.at(key));
  if (raw.empty()) fail(d.at(key), "expected the path of " + what + ", got an empty string");
  const std::string path = resolvePath(raw, d.dir.string());
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) fail(d.at(key), what + " not found: " + path);
  return path;
}

bool labelOk(const std::string& s) {
  if (s.empty() || s.size() > 64) return false;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    const bool alnum = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
    if (!alnum && (i == 0 || std::string("_.+-").find(c) == std::string::npos)) return false;
  }
  return true;
}

std::vector<std::array<double, 3>> readStarts(const CompareDocument& d) {
  const YamlValue& list = d.doc.find("starts")->value;
  const Location at = d.at("starts");
  expectList(list, at);
  if (list.items.empty()) fail(at, "expected a non-empty list of [x_m, z_m, phi_deg]");
  std::vector<std::array<double, 3>> starts;
  for (std::size_t i = 0; i < list.items.size(); ++i) {
    const std::vector<double> p = readNumbers(list.items[i], at.item(i, list.items[i].line), 3, "[x_m, z_m, phi_deg]");
    starts.push_back({p[0], p[1], p[2]});
  }
  return starts;
}

CompareController readController(const YamlValue& v, const Location& at, const fs::path& dir) {
  if (v.kind != YamlValue::Kind::Map) fail(at, "expected a map {name, type, set}, got " + describe(v));
  checkKeys(v, at, {"name", "type", "set"});
  requireKey(v, at, "name");
  CompareController c;
  c.line = v.line;
  const Location name_at = at.child("name", v.find("name")->key_line);
  c.name = readString(v.find("name")->value, name_at);
  if (!labelOk(c.name))
    fail(name_at,
         "expected a label of letters, digits, `_`, `.`, `+`, `-` (starting with a letter or digit, "
         "at most 64), got `" +
             c.name + "`");
  c.type = c.name;
  if (const YamlEntry* t = v.find("type")) c.type = readString(t->value, at.child("type", t->key_line));
  if (const YamlEntry* s = v.find("set")) {
    const Location set_at = at.child("set", s->key_line);
    c.set = readSettings(s->value, set_at, dir.string());
    for (const SweepSetting& e : c.set) {
      if (e.key == kTypeKey) fail(set_at.child(e.key, e.line), "give the controller's type as `type`, not in `set`");
    }
  }
  return c;
}

std::vector<CompareController> readControllers(const CompareDocument& d) {
  const YamlValue& list = d.doc.find("controllers")->value;
  const Location at = d.at("controllers");
  expectList(list, at);
  if (list.items.empty()) fail(at, "expected at least one controller");
  std::vector<CompareController> controllers;
  for (std::size_t i = 0; i < list.items.size(); ++i) {
    const Location item_at = at.item(i, list.items[i].line);
    CompareController c = readController(list.items[i], item_at, d.dir);
    for (const CompareController& other : controllers) {
      if (other.name == c.name)
        fail(item_at.child("name", c.line), "`" + c.name + "` names another controller too (line " +
                                                std::to_string(other.line) + "); give each a name of its own");
    }
    controllers.push_back(std::move(c));
  }
  return controllers;
}

/// The `set` of the comparison file, after the sweep's (with `sweep`) or alone (with `base`).
void addSet(const CompareDocument& d, CompareDefinition& c) {
  const YamlEntry* e = d.doc.find("set");
  if (!e) return;
  const Location set_at = d.at("set");
  for (const SweepSetting& s : readSettings(e->value, set_at, d.dir.string())) {
    for (const SweepVariable& v : c.sweep.vary) {
      if (v.key == s.key)
        fail(set_at.child(s.key, s.line), "the sweep varies this key (" + c.sweep_file + ":" + std::to_string(v.line) +
                                              "): it cannot be set for every trial");
    }
    if (s.key == kTypeKey) fail(set_at.child(s.key, s.line), "the controllers' types are given in `controllers`");
    c.set.push_back(s);
  }
}

/// Loads the base with the trials' set, controller \p i's overrides and \p pose; a refusal is the
/// comparison file's, at the entry it can be traced to.
void probe(const CompareDefinition& c, std::size_t i, const std::string& pose) {
  const CompareController& ctrl = c.controllers[i];
  std::vector<std::string> overrides;
  for (const SweepSetting& s : controllerSweep(c, i).set) overrides.push_back(s.key + "=" + s.value);
  if (!pose.empty()) overrides.push_back("robot.initial_pose=" + pose);
  const std::string at = "controllers[" + std::to_string(i) + "]";
  try {
    const sim::Scenario scenario = loadScenario(c.sweep.base, overrides);
    if (sim::controllerNeedsPoints(scenario) && scenario.scene.empty())
      fail(Location{c.file, at, ctrl.line},
           "controller.type: " + ctrl.type + " servos on the scene's landmarks and needs a scene file (set `scene`)");
  } catch (const InputError& e) {
    if (e.file() == c.file) throw;
    if (isOverrideOrigin(e.file())) {
      if (e.key() == kTypeKey) throw InputError(c.file, ctrl.line, at + ".type", e.message());
      for (const SweepSetting& s : ctrl.set)
        if (e.key() == s.key) throw InputError(c.file, s.line, at + ".set." + s.key, e.message());
      for (auto it = c.set.rbegin(); it != c.set.rend(); ++it) {  // the last entry of the key is the one in force
        const SweepSetting& s = *it;
        if (e.key() != s.key) continue;
        if (s.line == 0) throw;  // a --set of the command line: its own error says so
        throw InputError(c.file, s.line, "set." + s.key, e.message());
      }
    }
    throw InputError(c.file, ctrl.line, at, "controller `" + ctrl.name + "`: " + e.what());
  }
}

}  // namespace

SweepDefinition controllerSweep(const CompareDefinition& c, std::size_t i) {
  SweepDefinition s = c.sweep;
  s.set.insert(s.set.end(), c.set.begin(), c.set.end());
  s.set.push_back(SweepSetting{kTypeKey, c.controllers[i].type, c.controllers[i].line});
  s.set.insert(s.set.end(), c.controllers[i].set.begin(), c.controllers[i].set.end());
  return s;
}

CompareDefinition loadCompare(const std::string& path, const std::vector<std::string>& overrides) {
  CompareDocument d{{parseYamlFile(path), Location{}}, fs::path(path).parent_path()};
  d.root = Location{path, "", d.doc.line};
  if (d.doc.kind != YamlValue::Kind::Map)
    fail(d.root,
         "expected a map of comparison keys (name, base or sweep, starts, seed, trials, set, success, "
         "controllers), got " +
             describe(d.doc));
  checkKeys(d.doc, d.root, {"name", "base", "starts", "seed", "sweep", "trials", "set", "success", "controllers"});
  requireKey(d.doc, d.root, "controllers");
  const bool base = d.doc.find("base") != nullptr, sweep = d.doc.find("sweep") != nullptr;
  if (base == sweep)
    fail(d.root, base ? "give `base` or `sweep`, not both" : "expected `base` (with `starts`) or `sweep`");

  CompareDefinition c;
  c.file = path;
  c.name = fs::path(path).stem().string();
  if (const YamlEntry* e = d.doc.find("name")) c.name = readString(e->value, d.at("name"));
  if (base) {
    for (const char* key : {"trials"})
      if (d.doc.find(key)) fail(d.at(key), "only with `sweep` (with `base`, the trials are the starts)");
    requireKey(d.doc, d.root, "starts");
    requireKey(d.doc, d.root, "success");
    c.sweep.file = path;
    c.sweep.name = c.name;
    c.sweep.base = fs::absolute(readFile(d, "base", "a scenario file")).lexically_normal().string();
    c.starts = readStarts(d);
    c.sweep.trials = c.starts.size();
    if (const YamlEntry* e = d.doc.find("seed")) c.sweep.seed = readUnsigned(e->value, d.at("seed"));
  } else {
    for (const char* key : {"starts", "seed"})
      if (d.doc.find(key)) fail(d.at(key), "only with `base` (the sweep file gives its trials and seed)");
    c.sweep_file = fs::absolute(readFile(d, "sweep", "a sweep file")).lexically_normal().string();
    c.sweep = loadSweep(c.sweep_file);
    if (const YamlEntry* e = d.doc.find("trials")) {
      const std::int64_t n = readInteger(e->value, d.at("trials"));
      if (n < 1 || static_cast<std::uint64_t>(n) > c.sweep.trials)
        fail(d.at("trials"), "expected an integer in [1, " + std::to_string(c.sweep.trials) +
                                 "] (the sweep's trials), got " + e->value.scalar);
      c.sweep.trials = static_cast<std::uint64_t>(n);
    }
  }
  addSet(d, c);
  for (const std::string& o : overrides) {
    const auto eq = o.find('=');
    if (eq == std::string::npos || eq == 0) throw InputError(overrideOrigin(o), 0, "", "expected KEY=VALUE");
    c.set.push_back(SweepSetting{o.substr(0, eq), o.substr(eq + 1), 0});
  }
  if (const YamlEntry* e = d.doc.find("success")) c.sweep.success = readCriteria(e->value, d.at("success"));
  c.controllers = readControllers(d);
  for (std::size_t i = 0; i < c.controllers.size(); ++i) {
    if (c.starts.empty()) {
      probe(c, i, "");
    } else {
      for (const auto& s : c.starts) probe(c, i, formatNumbers({s[0], s[1], s[2]}));
    }
  }
  return c;
}

}  // namespace io
}  // namespace episervo
