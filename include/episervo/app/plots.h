#pragma once
/// \file plots.h
/// \brief Figures of a run in the paper's form (Section VI, Figs. 2 to 6), drawn with gnuplot.
///
/// writeRunPlots() reads a run directory (log.csv; summary.json and config.resolved.yaml
/// when present, for the title, T and the actuator limits) and writes, in `RUN_DIR/plots/`:
///
/// | file | what |
/// |---|---|
/// | `path.png`, `path.svg` | the x–z plane (Fig. 2a): path, target at the origin, start pose, heading marks, equal axes |
/// | `epipoles.png`, `epipoles.svg` | e_cx and e_tx against time with their references (18) dashed (Fig. 2b) |
/// | `states.png`, `states.svg` | x, z, φ against time (Fig. 3a) |
/// | `inputs.png`, `inputs.svg` | v, ω against time (Fig. 3b) |
/// | `law_intervals.dat` | the intervals of the laws other than (14), `t_start_s t_end_s law`, one a line |
/// | `heading_marks.dat` | the heading marks of path.png, comma-separated: `t_s,x_m,z_m,dx_m,dz_m` |
///
/// The time plots shade the intervals where the bounded law (15) is in force (`law` =
/// `bounded`, or `terminal`, episervo's end-game, in a lighter shade) and show `hold` (and
/// `stop`) rows in red (grey); the path is drawn in orange where the bounded law is in force.
///
/// The figures are drawn by the gnuplot script `plot-run.gp` (comparisons: `plot-compare.gp`),
/// found at run time, in this order:
///  1. PlotOptions::script_dir, if set (and then only there);
///  2. the directory named by the environment variable `EPISERVO_SCRIPT_DIR`;
///  3. next to the executable: `DIR/`, `DIR/scripts/`, `DIR/../share/episervo/scripts/`
///     where DIR holds the running program (/proc/self/exe);
///  4. the source tree the library was built from (`<source>/src/scripts/`, compiled in).
/// gnuplot itself is `PlotOptions::gnuplot`, else `$EPISERVO_GNUPLOT`, else `gnuplot` on PATH;
/// PNGs use the `pngcairo` terminal when gnuplot has it, `png` otherwise.

#include <array>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace episervo {
namespace app {

struct PlotOptions {
  bool png = true;               ///< write the .png files
  bool svg = true;               ///< write the .svg files
  double heading_every_s = 0.0;  ///< heading marks along the path every this many seconds; 0: about 12 marks
  int max_points = 20000;        ///< at most this many points per curve: a longer log is drawn from a min/max
                                 ///< envelope (time plots, so chattering keeps its band) and every k-th row (paths)
  std::string gnuplot;           ///< gnuplot executable; empty: $EPISERVO_GNUPLOT, else `gnuplot` on PATH
  std::string script_dir;        ///< directory holding plot-run.gp / plot-compare.gp; empty: search (see above)
};

/// Writes the per-run figures into `run_dir/plots/` (created; older files replaced).
/// Throws std::runtime_error when `run_dir` holds no readable log.csv (or it lacks a
/// needed column), when gnuplot is not installed or fails (the message names gnuplot and
/// quotes its error output), or when the script cannot be found. On failure, the `plots/`
/// directory is removed: the rest of the run directory is never touched.
void writeRunPlots(const std::string& run_dir, const PlotOptions& options = PlotOptions());

/// Several runs on common axes, for `episervo reproduce`: writes `<out_prefix>_paths.png/.svg`
/// (all paths on one x–z plot with the target and the start poses, Figs. 2a, 4a, 5a, 6a) and
/// `<out_prefix>_epipoles.png/.svg` (all e_cx and e_tx against time, references dashed,
/// Figs. 2b, 4b, 5b, 6b). `labels` names the runs in the legend (empty: each run's scenario
/// name; otherwise one per run). The parent directory of out_prefix is created.
/// Throws std::runtime_error as writeRunPlots() does, and std::invalid_argument when there are
/// no runs or labels.size() is neither 0 nor run_dirs.size().
void writeComparisonPlots(const std::vector<std::string>& run_dirs, const std::vector<std::string>& labels,
                          const std::string& out_prefix, const PlotOptions& options = PlotOptions());

/// The camera of a field-of-view figure (writeFovComparisonPlot()).
struct FovPlotCamera {
  double half_fov_deg = 28.0725;  ///< atan(W / 2 / alpha_x) [deg]
  double ecx_bound_px = 280.0;    ///< W / 2 - controller.fov_margin_px [px]
  double image_half_px = 320.0;   ///< W / 2 [px]
  int min_points = 8;             ///< epipoles.min_points
};

/// Keeping the scene in view, several runs of one start (`episervo reproduce`: the paper's law
/// and the FOV-aware servo): writes `<out_prefix>.png/.svg` with src/scripts/plot-fov.gp: (a) the
/// x–z plane with \p landmarks_xz (the scene's landmarks, x and z [m]), the paths and the camera's
/// field of view at a few instants, (b) the landmarks in view (log.csv's `visible`), (c) e_cx at the
/// true pose with the bound and the image border. The first run is drawn solid, the others dashed
/// over it (both show where the paths coincide); the wedges are in lighter tints. The runs' logs
/// need `visible` and `ecx_true_px` (a run with a scene). The x–z range holds every path and
/// landmark. Throws as writeComparisonPlots() does.
void writeFovComparisonPlot(const std::vector<std::string>& run_dirs, const std::vector<std::string>& labels,
                            const std::vector<std::array<double, 2>>& landmarks_xz, const FovPlotCamera& camera,
                            const std::string& out_prefix, const PlotOptions& options = PlotOptions());

/// The texts of a distribution figure (writeCdfPlot()).
struct CdfPlotText {
  std::string xlabel = "value";
  std::string title;
  double xmin = 1e-4;  ///< the log axis starts here; smaller values are drawn at it
  double bound = std::numeric_limits<double>::quiet_NaN();  ///< a dashed vertical line there (NaN: none)
};

/// The empirical distribution of a value per group (`episervo compare`: final |x| per controller):
/// writes `<out_prefix>.png/.svg` with src/scripts/plot-cdf.gp, one step curve per series on a log x
/// axis, the fraction of the \p totals[i] trials at or below each value (values missing from a series,
/// such as runs that could not start, keep its curve below 1). Throws as writeComparisonPlots() does.
void writeCdfPlot(const std::vector<std::vector<double>>& series, const std::vector<std::string>& labels,
                  const std::vector<std::size_t>& totals, const CdfPlotText& text, const std::string& out_prefix,
                  const PlotOptions& options = PlotOptions());

/// Full path of a plot script (`plot-run.gp`, `plot-compare.gp`), searched as described above.
/// Throws std::runtime_error listing the places looked at when it is nowhere.
std::string findPlotScript(const std::string& name, const PlotOptions& options = PlotOptions());

/// True when the gnuplot executable (see PlotOptions::gnuplot) can be started.
bool gnuplotAvailable(const PlotOptions& options = PlotOptions());

}  // namespace app
}  // namespace episervo
