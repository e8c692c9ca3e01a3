#pragma once
/// \file compare_yaml.h
/// \brief Comparison files: several controllers on the same trials (`episervo compare`, app/compare_command.h).
///
/// A comparison file (strict YAML: unknown or repeated keys, `.nan`, wrong types are errors naming
/// the file, line and key; relative paths are relative to the comparison file) names the trials in
/// one of two ways, and the controllers:
/// \code{.yaml}
/// name: fig2_analytic              # optional; default: the file's stem
/// # either a base scenario and its starts (trial k starts at starts[k]) ...
/// base: ../scenarios/analytic.yaml
/// starts: [[-3, -8, -30], [-4, -14, 0], [7, -18, 9]]   # [x_m, z_m, phi_deg]
/// seed: 1                          # base seed of the trials' sim.seed (default 1)
/// success: {max_abs_x_m: 0.02, max_abs_phi_deg: 1}     # required with base
/// # ... or a sweep file (io/sweep_yaml.h): its trials, seeds, set and success criterion
/// # sweep: ../sweeps/room_handover_s1.yaml
/// # trials: 20                     # optional: only the sweep's first N trials
/// # success: {...}                 # optional: replaces the sweep's criterion
/// set: {scene: ../../scenes/default.yaml}              # optional, for every controller
/// controllers:                     # at least one; the first is the reference of the findings
///   - name: smc                    # the label (a folder name; unique)
///     type: epipolar_smc           # controller.type; default: the name
///   - name: two_step
///     set: {controller.two_step_speed_mps: 0.3}        # optional, this controller only
/// \endcode
///
/// Controller c's trial k is the trial k of a sweep whose `set` is the sweep's (or the base's)
/// `set`, then `controller.type=TYPE`, then c's `set`: the draws, the start and `sim.seed` do not
/// depend on the controller (app/sweep_trial.h), so every controller has the same starts and the
/// same noise generator (the draws it takes then follow the controller's path).

#include <array>
#include <string>
#include <vector>

#include "episervo/io/sweep_yaml.h"

namespace episervo {
namespace io {

/// One `controllers` entry.
struct CompareController {
  std::string name;               ///< label, unique, a folder name (app::folderNameFrom() leaves it as is)
  std::string type;               ///< controller.type
  std::vector<SweepSetting> set;  ///< this controller's overrides
  int line = 0;
};

/// A parsed, validated comparison file.
struct CompareDefinition {
  std::string file;  ///< the comparison file, as given
  std::string name;  ///< `name`, default the file's stem
  /// The trials: the sweep file's (with `trials`, `set` and `success` of the comparison file), or,
  /// with `base`, a sweep of starts.size() trials of the base (no `vary`; the start is added per trial).
  SweepDefinition sweep;
  std::string sweep_file;                     ///< the sweep file, absolute ("" with `base`)
  std::vector<std::array<double, 3>> starts;  ///< with `base`: [x_m, z_m, phi_deg] per trial
  std::vector<SweepSetting> set;              ///< the comparison file's `set` (after the sweep's)
  std::vector<CompareController> controllers;
};

/// Controller \p i's trials: CompareDefinition::sweep whose `set` is followed by the comparison's
/// `set`, `controller.type=TYPE` and the controller's `set` (app::drawTrial() of it gives the same
/// draws and seeds for every controller).
SweepDefinition controllerSweep(const CompareDefinition& c, std::size_t i);

/// Loads and validates the comparison file \p path: strict keys and types; exactly one of `base`
/// and `sweep`; with `base`, `starts` (a non-empty list of [x_m, z_m, phi_deg]) and `success`; with
/// `sweep`, no `starts`, `trials` in [1, the sweep's trials], a `set` key may not be one the sweep
/// varies; controller names unique and usable as folder names, `controller.type` and `sim.seed` not
/// in a controller's `set` (use `type`; the seed is the trials'); the base scenario must load for
/// every controller with its overrides (and every start). \throws InputError naming the comparison
/// file, line and key (e.g. `controllers[1].set.controller.kc`). \p overrides (`KEY=VALUE`, the
/// command line's `--set`) follow the file's `set`, for every controller; their errors name them.
CompareDefinition loadCompare(const std::string& path, const std::vector<std::string>& overrides = {});

}  // namespace io
}  // namespace episervo
