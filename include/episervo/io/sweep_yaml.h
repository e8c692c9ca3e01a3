#pragma once
/// \file sweep_yaml.h
/// \brief Sweep files: many trials of one scenario (`episervo sweep`, app/sweep_command.h).
///
/// A sweep file (strict YAML, errors name the file, line and key; relative paths are
/// relative to the sweep file):
/// \code{.yaml}
/// name: poses_analytic            # optional; default: the file's stem
/// base: ../scenarios/analytic.yaml # the scenario every trial starts from (required)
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
/// Trial k is fully determined by (seed, k): a common::Random(seed, k) draws first the trial's
/// `sim.seed` (the top 53 bits of one 64-bit draw), then each `vary` entry in file order (a
/// pose: x, z, phi; a choice: one uniformInt). The trial's scenario is
/// io::loadScenario(base, overrides) with overrides = the `set` entries, then the drawn
/// values, then `sim.seed`, each as `KEY=VALUE` text that reads back exactly (so
/// `episervo run BASE --set ...` reproduces the trial bit for bit). Results therefore do
/// not depend on the number of threads, the shard or the standard library.
///
/// The trials (their draws, app/sweep_trial.h) and the output directory (app/sweep_command.h)
/// are the application's.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "episervo/io/yaml_strict.h"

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

/// The entries of a `set:` map (of a sweep or a comparison file, io/compare_yaml.h): each key a full
/// dotted scenario key other than `sim.seed`, each value as override text (a relative `scene` path
/// made absolute against \p dir). \throws InputError at the entry (with a "did you mean").
std::vector<SweepSetting> readSettings(const YamlValue& map, const Location& at, const std::string& dir);

/// A `success:` map: max_abs_x_m and max_abs_phi_deg (required), max_abs_z_m, each > 0.
/// \throws InputError at the entry.
SweepCriteria readCriteria(const YamlValue& map, const Location& at);

/// Loads and validates the sweep file \p path: strict keys and types; every varied and set
/// key must be a scenario key (with a "did you mean"); `sim.seed` may not be set or varied
/// (it is derived per trial); a key may not appear twice; the base scenario must load with
/// the `set` overrides, and with each varied key at its `lo`, its `hi` and each of its
/// choices (errors are reported at the line of that entry).
/// \throws InputError naming the sweep file, line and key (e.g. `vary.camera.noise_px.uniform`).
SweepDefinition loadSweep(const std::string& path);

}  // namespace io
}  // namespace episervo
