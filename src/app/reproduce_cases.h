#pragma once
/// \file reproduce_cases.h
/// \brief The cases of `episervo reproduce` (app/reproduce_command.h), their results, and the report.

#include <map>
#include <string>
#include <vector>

#include "episervo/sim/run_summary.h"
#include "episervo/sim/scenario.h"

namespace episervo {
namespace app {

struct ReproduceCase {
  std::string name;                 ///< run directory DIR/runs/<name>
  std::string file;                 ///< stem in config/scenarios/
  std::string group;                ///< comparison figure: fig2, fig2_estimated, fig4, fig5, fig6; or depth, smooth
  bool estimated_override = false;  ///< analytic scenario switched to estimated epipoles
  bool estimated = false;           ///< estimated epipoles (by the file or the override)
  int depth = -1;                   ///< controller.depth_correction: -1 as in the file, 0 off, 1 on
  std::string without;              ///< depth comparison: the case run without step 2 ("" if none)
  /// Switching comparison (group "smooth"): the paper's case this one reruns with the default
  /// controller.switching (defaultSwitching()) instead of the file's sign ("" if none).
  std::string sign_case;
  bool plots = true;  ///< write the run's plots (output.plots)
  /// Keeping the scene in view (group "fov"): the start (robot.initial_pose, "" as in the file),
  /// controller.fov_aware (0 the paper's references, 1 the FOV-aware servo), on the room scene.
  std::string pose = "";
  int fov = -1;
};

struct ReproduceCaseResult {
  int status = 1;  ///< exit status of the run
  bool ran = false;
  sim::RunSummary summary;
  sim::Scenario scenario;
  double wall_s = 0.0;
};

/// A comparison figure: its file prefix in DIR/figures/, its title, its cases.
struct ReproduceFigure {
  std::string prefix, title;
  std::vector<std::string> members;
};

/// Keeping the scene in view: a start run with the paper's law and with the FOV-aware servo,
/// drawn side by side in DIR/figures/<prefix>.png.
struct FovComparison {
  std::string prefix, title;  ///< figure file prefix in DIR/figures/, its title
  std::string file, pose;     ///< the scenario (stem) and its start override ("" as in the file)
  std::string paper, aware;   ///< the two cases: controller.fov_aware false and true
};

/// The FOV comparisons: the same-sign start (6, -12, -15 deg) and the Fig. 2 poses.
const std::vector<FovComparison>& fovComparisons();

/// Every case, slow (estimated) ones first: they start first when the runs go in parallel.
std::vector<ReproduceCase> reproduceCases();
/// The comparison figures (Figs. 2, 4, 5, 6 and Fig. 2 on estimated epipoles).
const std::vector<ReproduceFigure>& reproduceFigures();
/// The `--set` overrides of a case: estimated epipoles on \p scene, fig6's seed, step 2 on or
/// off, the default switching for the smooth comparison, and with \p quick the coarser steps.
std::vector<std::string> caseOverrides(const ReproduceCase& c, bool quick, const std::string& scene);

/// Everything the report is written from.
struct Reproduction {
  bool quick = false;
  unsigned jobs = 1;
  std::vector<ReproduceCase> cases;
  std::vector<ReproduceCaseResult> results;  ///< one per case
  std::map<std::string, bool> figure_ok;     ///< per ReproduceFigure::prefix
  bool fig3_ok = false;
  std::map<std::string, bool> fov_ok;     ///< per FovComparison::prefix
  std::vector<std::string> figure_notes;  ///< why a figure is missing
  double total_s = 0.0;

  /// The result of the case \p name if it ran, else nullptr.
  const ReproduceCaseResult* ran(const std::string& name) const;
};

/// The value of controller.switching the comparison runs with: the default of
/// control::EpipolarSmcParams::switching (saturation).
const char* defaultSwitching();

/// report.md. \p shown receives the number of the paper's claims these runs show (of 4).
std::string reproduceReport(const Reproduction& r, int& shown);

/// index.html of the reproduction in \p dir: a link to report.md, the comparison figures, and
/// a table of every case (outcome, final x and phi) with links to its run page (index.html, when
/// the case wrote images), path plot, summary and log (those that exist in \p dir/runs/<case>).
std::string reproduceIndexHtml(const Reproduction& r, const std::string& dir);

}  // namespace app
}  // namespace episervo
