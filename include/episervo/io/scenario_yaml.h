#pragma once
/// \file scenario_yaml.h
/// \brief Strict loading and saving of scenario files (sim::Scenario as YAML).
///
/// A scenario file is a YAML map of dotted keys, written either nested (`controller: {kc: 0.4}`)
/// or flat (`controller.kc: 0.4`), with units as suffixes. One key table in scenario_yaml.cpp
/// declares every key: its name, the member of sim::Scenario it maps onto (a component's own
/// parameter: `controller.d_m` is `scenario.controller.smc.d`), its unit and meaning with its
/// range; the default is the member's. It drives reading, writing, unknown-key detection, the
/// key of a validate() error (scenarioKeyOf()) and scenarioKeyDocs() (`episervo keys`, README).
/// All errors are io::InputError (yaml_strict.h) naming the file, line and key.

#include <map>
#include <string>
#include <vector>

#include "episervo/io/yaml_strict.h"
#include "episervo/sim/scenario.h"

namespace episervo {
namespace io {

/// The documentation of one scenario key, for the README table and `episervo keys`.
struct KeyDoc {
  std::string name;           ///< dotted name, e.g. `controller.kc`
  std::string default_value;  ///< the default as YAML text (`0.4`, `[-3, -8, -30]`, `analytic`), or in
                              ///< parentheses when it depends on the file: `(the file's stem)`
  std::string unit;           ///< unit (`m/s`, `px`, ...), `-` for enums, strings and booleans, `1` for pure numbers
  std::string description;    ///< one line
};

/// Loads the scenario file \p path: the defaults, then the file, then \p overrides
/// (strings `KEY=VALUE`, KEY a dotted name, VALUE parsed as YAML), then
/// sim::Scenario::validate().
///
/// - `name` defaults to the file's stem.
/// - `scene` is resolved against the scenario file's directory (an override's
///   relative path against the current directory) and stored absolute and
///   lexically normal; the file must exist.
/// - A validate() failure becomes an InputError at the line where the key was
///   written, at `--set` (line 0) if an override set it, or at the file with
///   line 0 and "(the default value)" if it was left at its default.
///
/// \throws InputError for a missing or unreadable file, invalid YAML, an unknown,
///         duplicate or mistyped key, NaN or infinity, an out-of-range value, or a
///         malformed override (file `--set`, line 0).
sim::Scenario loadScenario(const std::string& path, const std::vector<std::string>& overrides = {});

/// Where each key of a loaded scenario was set (file `--set` with line 0 for an override).
struct KeyOrigin {
  std::string file;
  int line = 0;
};
/// Dotted key -> where it was set; keys left at their default are absent.
using KeyOrigins = std::map<std::string, KeyOrigin>;

/// loadScenario() that also reports where each key was set, so that a ConfigError raised
/// later (by the simulation, e.g. about the scene) can still name the file and line.
sim::Scenario loadScenario(const std::string& path, const std::vector<std::string>& overrides, KeyOrigins& origins);

/// loadScenario() that also returns, in \p notes (one line each, `file:line: key: ...`), what it did
/// that no file or override said. One rule does that: an override of `epipoles.source` to `analytic`
/// or `images` on a file that gives pixel noise or outliers (`camera.noise_px`, `camera.outlier_ratio`)
/// sets them to 0 (those sources add no image noise), so that `--set epipoles.source=analytic` alone
/// turns a noisy scenario into its analytic run. Both set in the file, or both by overrides, remain an
/// error. The run command prints the notes as warnings.
sim::Scenario loadScenario(const std::string& path, const std::vector<std::string>& overrides, KeyOrigins& origins,
                           std::vector<std::string>& notes);

/// The InputError for a ConfigError about a scenario loaded from \p path: at the line where
/// its key was set, or at the file with line 0 when the key was left at its default.
InputError locateConfigError(const ConfigError& error, const std::string& path, const KeyOrigins& origins);

/// The scenario key a ConfigError about \p scenario is about: its key(), or, for an error of a
/// component's validate(), the key whose member holds its member() (the key table maps
/// `&scenario.controller.smc.d` to `controller.d_m`); its name() if no key does.
std::string scenarioKeyOf(const sim::Scenario& scenario, const ConfigError& error);

/// Every key with the value in \p scenario, defaults included, in the input's names
/// and units (`robot.initial_pose` with phi in degrees), one commented line per key.
/// Loading the text again gives back the same Scenario; `scene` is written absolute.
std::string resolvedScenarioYaml(const sim::Scenario& scenario);

/// Writes resolvedScenarioYaml(\p scenario) to \p path (via a temporary file and a rename).
/// \throws std::runtime_error if the file cannot be written.
void saveScenario(const sim::Scenario& scenario, const std::string& path);

/// The documentation of every scenario key, in table order.
std::vector<KeyDoc> scenarioKeyDocs();

/// scenarioKeyDocs() as a Markdown table: | key | default | unit | meaning |.
std::string scenarioKeysMarkdown();

}  // namespace io
}  // namespace episervo
