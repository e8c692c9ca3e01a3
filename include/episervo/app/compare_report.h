#pragma once
/// \file compare_report.h
/// \brief `episervo compare`'s numbers: the rows (one per controller × trial), the statistics per
///        controller, the findings decided from them, and the texts of compare.md / compare.csv /
///        compare.json. Pure functions of the rows (no I/O): unit tested on hand-made rows.

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace episervo {
namespace app {

/// One controller on one trial.
struct CompareRow {
  std::string controller;
  std::uint64_t trial = 0, seed = 0;
  double x0_m = 0, z0_m = 0, phi0_deg = 0;  ///< the start
  bool ran = false;                         ///< false: the run could not start or failed (error)
  bool success = false;                     ///< ran and met the comparison's success criterion
  std::string outcome;                      ///< summary.json's outcome ("" if it did not run)
  std::string error;
  double final_x_m = 0, final_z_m = 0, final_phi_deg = 0;
  double path_length_m = 0;
  double settle_time_s = -1;  ///< time to reach (summary.json settle_time_s): -1 if not reached
  double max_abs_v_mps = 0, max_abs_w_radps = 0;
  long reversals_v = 0, reversals_w = 0;
  int min_visible = -1;  ///< -1: no scene
  long steps = 0;
  double wall_time_s = 0;
};

/// Nearest-rank p50 and p90 (as `episervo sweep`'s summary.json), over some of the rows.
struct Quantiles {
  std::size_t n = 0;  ///< values: 0 means none (p50, p90 meaningless)
  double p50 = 0, p90 = 0, min = 0, max = 0;
};
Quantiles quantiles(std::vector<double> values);

/// The statistics of one controller over its rows.
struct ControllerStats {
  std::string controller;
  std::size_t trials = 0, ran = 0, successes = 0;
  std::vector<std::pair<std::string, std::size_t>> outcomes;  ///< sim::kOutcomes order, then `error` (did not run)
  Quantiles abs_x_m, abs_z_m, abs_phi_deg;                    ///< over the rows that ran
  Quantiles failed_abs_x_m;                                   ///< over the rows that ran without success
  Quantiles path_length_m;                                    ///< over the rows that ran
  Quantiles time_to_reach_s;                                  ///< over the rows that reached (settle_time_s >= 0)
  Quantiles reversals_v, reversals_w;                         ///< over the rows that ran
  double max_abs_v_mps = 0, max_abs_w_radps = 0;              ///< over every row that ran
  int min_visible = -1;                                       ///< fewest landmarks in view over the rows (-1: no scene)
  double us_per_step = 0;                                     ///< total wall time / total steps [us]
};

/// The statistics of each controller in \p order (the comparison file's), from \p rows.
std::vector<ControllerStats> controllerStats(const std::vector<CompareRow>& rows,
                                             const std::vector<std::string>& order);

/// What the findings are judged against.
struct FindingContext {
  std::string criterion;  ///< e.g. `|x| <= 0.02 m, |phi| <= 1 deg`
  int min_points = 8;     ///< epipoles.min_points: fewer landmarks in view is a lost view
};

/// One sentence per finding, decided from the numbers; the first controller is the reference.
///  - success: "A and B meet the criterion (CRITERION) on a/N; C on b/N (its misses end |x| = lo–hi m
///    off)", the controllers with the most successes first, then each of the others; all equal:
///    "every controller meets the criterion (...) on a/N";
///  - accuracy: a controller whose p50 final |x| (over the rows that ran) is >= 3x the reference's,
///    or <= 1/3 of it (values under 0.1 mm count as 0.1 mm);
///  - ω and v reversals: p50 >= 2x the reference's (and >= 5 more), or the reference's >= 2x its
///    ("C has N p50 ω reversals, R none" when one of them is 0);
///  - path length: p50 >= 1.25x or <= 0.8x the reference's;
///  - time to reach: p50 >= 1.5x or <= 1/1.5 of the reference's (both reached on at least one row);
///  - view: a controller whose fewest landmarks in view fell below FindingContext::min_points;
///  - cost: time per step >= 2x or <= 1/2 of the reference's.
std::vector<std::string> findings(const std::vector<ControllerStats>& stats, const FindingContext& context);

/// compare.csv: a header and one line per row, in the order given.
std::string compareCsv(const std::vector<CompareRow>& rows);
/// The columns of compare.csv.
std::vector<std::string> compareCsvColumns();

/// compare.md's table (Markdown), one line per controller.
std::string statsTable(const std::vector<ControllerStats>& stats);

/// compare.json: the statistics per controller and the findings.
std::string compareJson(const std::string& name, const std::vector<ControllerStats>& stats,
                        const std::vector<std::string>& findings);

}  // namespace app
}  // namespace episervo
