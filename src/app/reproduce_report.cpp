/// \file reproduce_report.cpp
/// \brief report.md of `episervo reproduce`: the paper's claims decided from the summaries,
///        Table I beside the paper's values, every case, step 2, the figures.

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "episervo/common/units.h"
#include "reproduce_cases.h"
#include "text_format.h"

namespace episervo {
namespace app {

namespace {

using common::kRadToDeg;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

const char* const kTable1[] = {"table1_f4_d8", "table1_f6_d8", "table1_f8_d8", "table1_f6_d15", "table1_f6_d20"};

/// One line per claim: `- (k) what: **shown**. detail`.
class Claims {
public:
  explicit Claims(std::ostringstream& md) : md_(md) {}
  void add(const std::string& what, bool decided, bool holds, const std::string& detail) {
    md_ << "- (" << ++k_ << ") " << what << ": **"
        << (!decided ? "not decided"
            : holds  ? "shown"
                     : "not shown")
        << "**. " << detail << "\n";
    if (decided && holds) ++shown_;
  }
  int shown() const { return shown_; }

private:
  std::ostringstream& md_;
  int k_ = 0, shown_ = 0;
};

void claimSingularityCrossing(const Reproduction& r, Claims& claims) {
  bool decided = true, holds = true;
  std::string detail;
  for (const char* n : {"fig2_b", "fig2_c"}) {
    const ReproduceCaseResult* c = r.ran(n);
    if (!c) {
      decided = false;
      detail += std::string(n) + " did not run. ";
      continue;
    }
    const sim::RunSummary& s = c->summary;
    const sim::RobotConfig& robot = c->scenario.robot;
    holds = holds && s.crossed_singularity && s.max_abs_v_mps <= robot.limits.max_v + 1e-9 &&
            s.max_abs_w_radps <= robot.limits.max_w + 1e-9;
    detail += std::string(n) + ": crossed e_cx = 0: " + yesNo(s.crossed_singularity) +
              ", max |v| = " + fixed(s.max_abs_v_mps, 3) + " m/s (limit " + fixed(robot.limits.max_v, 2) +
              "), max |ω| = " + fixed(s.max_abs_w_radps, 3) + " rad/s (limit " + fixed(robot.limits.max_w, 2) +
              "), converged: " + yesNo(s.converged) + ". ";
  }
  claims.add("Crossing the singularity e_cx = 0 with bounded inputs (Fig. 2)", decided, holds, detail);
}

void claimSingularStart(const Reproduction& r, Claims& claims) {
  bool decided = true, holds = true;
  std::string detail;
  for (const char* n : {"fig4_a", "fig4_b"}) {
    const ReproduceCaseResult* c = r.ran(n);
    if (!c) {
      decided = false;
      detail += std::string(n) + " did not run. ";
      continue;
    }
    holds = holds && c->summary.converged;
    detail += std::string(n) + " converged: " + yesNo(c->summary.converged) + ". ";
  }
  claims.add("Starting on the singularity, e_cx(0) = 0 (Fig. 4)", decided, holds, detail);
}

void claimRobustness(const Reproduction& r, Claims& claims) {
  bool decided = true, holds = true;
  int converged = 0, n = 0;
  for (const char* name : kTable1) {
    ++n;
    const ReproduceCaseResult* c = r.ran(name);
    if (!c) {
      decided = false;
    } else if (c->summary.converged) {
      ++converged;
    } else {
      holds = false;
    }
  }
  claims.add("Robustness to errors in the focal length f and the distance d (Fig. 5, Table I)", decided, holds,
             std::to_string(converged) + " of " + std::to_string(n) + " Table I cases converged.");
}

void claimNoise(const Reproduction& r, Claims& claims) {
  const ReproduceCaseResult* c = r.ran("fig6_noise");
  if (!c) {
    claims.add("Image noise: x and φ corrected, the depth not (Fig. 6)", false, false, "fig6_noise did not run.");
    return;
  }
  const geometry::Pose2& f = c->summary.final_pose;
  const double phi = f.phi * kRadToDeg;
  // Decided at the bounds every other claim uses (sim.converged_x_m, sim.converged_phi_deg of the
  // shipped defaults: 1 cm, 0.5 deg); the looser bound of fig6_noise.yaml (3 cm, 0.5 deg: issue 15's on
  // the room at sigma = 1 px, README "Noise on the room") is named when the claim holds only with it.
  const double strict_x = 0.01, strict_phi = 0.5;
  const bool strict = std::fabs(f.x) <= strict_x && std::fabs(phi) <= strict_phi;
  const bool loose = std::fabs(f.x) <= 0.03 && std::fabs(phi) <= 0.5;
  const std::string bounds = strict  ? "within the bounds of the other claims, 1 cm and 0.5°"
                             : loose ? "**not within 1 cm and 0.5°** (the bounds of the other claims); it holds only "
                                       "with fig6_noise.yaml's looser 3 cm (and 0.5°)"
                                     : "outside 1 cm and 0.5°, and outside fig6_noise.yaml's looser 3 cm and 0.5°";
  claims.add("Image noise: x and φ corrected, the depth not (Fig. 6)", true, strict,
             "final x = " + signedFixed(f.x * 100.0, 2) + " cm, φ = " + signedFixed(phi, 3) + "° (one seed, " +
                 "sim.seed 1; the spread over seeds: README, Noise on the room): " + bounds +
                 "; depth z = " + signedFixed(f.z, 3) + " m, " +
                 (std::fabs(f.z) > 0.03 ? "not corrected, as the paper says (zero dynamics)."
                                        : "small here, although it is not controlled."));
}

/// Table I's trends against f and d and the range of the ratios ours / paper (the five cases ran).
void tableOneTrends(const double* paper_c, const double* paper_t, const double* ours_c, const double* ours_t,
                    std::ostringstream& md) {
  md << "\nTrends (columns 1–3: f = 4, 6, 8 mm at d = 8.54 m; columns 2, 4, 5: d = 8.54, 14.56, 19.92 m at "
        "f = 6 mm):\n";
  const auto trend = [&](const char* what, const double* paper, const double* ours, int a, int b, int c) {
    // The shape of the three values: each step up or down ("rises", "falls", "falls then rises", ...).
    const auto word = [&](const double* v) {
      const std::string first = v[b] > v[a] ? "rises" : "falls", second = v[c] > v[b] ? "rises" : "falls";
      return first == second ? first : first + " then " + second;
    };
    const bool agree = word(paper) == word(ours);
    md << "- " << what << ": the paper's " << word(paper) << ", ours " << word(ours) << " — "
       << (agree ? "the trends agree." : "**the trends do not agree.**") << "\n";
  };
  trend("MSE ξ_c against f", paper_c, ours_c, 0, 1, 2);
  trend("MSE ξ_t against f", paper_t, ours_t, 0, 1, 2);
  trend("MSE ξ_c against d", paper_c, ours_c, 1, 3, 4);
  trend("MSE ξ_t against d", paper_t, ours_t, 1, 3, 4);
  double lo = 1e300, hi = 0.0;
  for (int i = 0; i < 5; ++i)
    for (double q : {ours_c[i] / paper_c[i], ours_t[i] / paper_t[i]}) {
      lo = std::min(lo, q);
      hi = std::max(hi, q);
    }
  md << "- The ratios ours / paper range from " << fixed(lo, 1) << "× to " << fixed(hi, 1)
     << "×: the values are not of one order of magnitude, and the paper's units are not known.\n";
}

void tableOne(const Reproduction& r, std::ostringstream& md) {
  const char* paper_cols[] = {"f=4 d=8.54 (3,-8,30)", "f=6 d=8.54 (-3,-8,-30)", "f=8 d=8.54 (-3,-8,-30)",
                              "f=6 d=14.56 (-4,-14,-25)", "f=6 d=19.92 (6,-19,22)"};
  const double paper_c[] = {0.01, 0.19, 0.41, 0.26, 0.38};
  const double paper_t[] = {0.004, 0.61, 3.23, 0.002, 0.13};
  md << "## Table I: mean squared tracking errors\n\n| | ";
  for (const char* p : paper_cols) md << p << " | ";
  md << "\n|---|---|---|---|---|---|\n| our case | ";
  for (const char* n : kTable1) md << "`" << n << "` | ";
  md << "\n| our f [mm], d [m], start | ";
  for (const char* n : kTable1) {
    const ReproduceCaseResult* c = r.ran(n);
    if (!c) {
      md << "— | ";
      continue;
    }
    const geometry::Pose2& p0 = c->scenario.robot.initial_pose;
    md << fixed(c->scenario.camera.focal_mm, 0) << ", " << fixed(std::hypot(p0.x, p0.z), 2) << ", " << poseText(p0)
       << " | ";
  }
  const auto row = [&](const std::string& label, const double* paper, bool current) {
    md << "| " << label << ", paper | ";
    for (int i = 0; i < 5; ++i) md << paper[i] << " | ";
    md << "\n| " << label << ", ours [px²] | ";
    for (const char* n : kTable1) {
      const ReproduceCaseResult* c = r.ran(n);
      md << (c ? fixed(current ? c->summary.mse_xi_c_px2 : c->summary.mse_xi_t_px2, 3) : std::string("—")) << " | ";
    }
    md << "\n";
  };
  md << "\n";
  row("MSE ξ_c", paper_c, true);
  row("MSE ξ_t", paper_t, false);
  double ours_c[5], ours_t[5];
  bool all = true;
  for (int i = 0; i < 5; ++i) {
    const ReproduceCaseResult* c = r.ran(kTable1[i]);
    all = all && c;
    ours_c[i] = c ? c->summary.mse_xi_c_px2 : kNaN;
    ours_t[i] = c ? c->summary.mse_xi_t_px2 : kNaN;
  }
  const auto ratios = [&](const std::string& label, const double* paper, const double* ours) {
    md << "| " << label << ", ours / paper | ";
    for (int i = 0; i < 5; ++i) md << (std::isfinite(ours[i]) ? fixed(ours[i] / paper[i], 1) + "×" : "—") << " | ";
    md << "\n";
  };
  ratios("MSE ξ_c", paper_c, ours_c);
  ratios("MSE ξ_t", paper_t, ours_t);
  if (all) tableOneTrends(paper_c, paper_t, ours_c, ours_t, md);
  const ReproduceCaseResult* reference = r.ran(kTable1[1]);
  const double pixel_um = reference ? reference->scenario.camera.pixel_mm * 1000.0 : 10.0;
  md << "\nOurs: mean of ξ² over the rows with t ≤ T (summary.json `mse_xi_c_px2`, `mse_xi_t_px2`), in px² with "
     << fixed(pixel_um, 0)
     << " µm pixels. The paper gives neither its pixel size nor the units of Table I, so the values are "
        "compared by their ratios and trends only. f is the true focal length (the controller assumes 6 mm), d "
        "the true distance to the target (the controller assumes 12 m).\n\n";
}

void everyCase(const Reproduction& r, std::ostringstream& md) {
  md << "## Every case\n\n";
  md << "| case | epipoles | start (x, z, φ) | final x [m] | final z [m] | final φ [deg] | max \\|v\\| [m/s] | "
        "max \\|ω\\| [rad/s] | law switches | crossed e_cx = 0 | converged | outcome | wall [s] | plots |\n";
  md << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < r.cases.size(); ++i) {
    const ReproduceCase& c = r.cases[i];
    const ReproduceCaseResult& res = r.results[i];
    if (c.group == "depth" || c.group == "smooth" || c.group == "fov") continue;  // in their own sections
    const std::string epipoles = c.estimated ? "estimated" : "analytic";
    if (!res.ran) {
      md << "| `" << c.name << "` | " << epipoles << " | — | failed (exit " << res.status
         << ") | | | | | | | | | | |\n";
      continue;
    }
    const sim::RunSummary& s = res.summary;
    const std::string rd = "runs/" + c.name;
    md << "| `" << c.name << "` | " << epipoles << " | " << poseText(res.scenario.robot.initial_pose) << " | "
       << signedFixed(s.final_pose.x, 4) << " | " << signedFixed(s.final_pose.z, 4) << " | "
       << signedFixed(s.final_pose.phi * kRadToDeg, 3) << " | " << fixed(s.max_abs_v_mps, 3) << " | "
       << fixed(s.max_abs_w_radps, 3) << " | " << s.law_switches << " | " << yesNo(s.crossed_singularity) << " | "
       << yesNo(s.converged) << " | " << s.outcome << " | " << fixed(res.wall_s, 1) << " | [path](" << rd
       << "/plots/path.png), [epipoles](" << rd << "/plots/epipoles.png), [states](" << rd
       << "/plots/states.png), [inputs](" << rd << "/plots/inputs.png), [summary](" << rd << "/summary.json) |\n";
  }
  md << "\n";
}

/// The paper's law (sign, as its scenario files say) and the default switching, side by side.
void switchingComparison(const Reproduction& r, std::ostringstream& md) {
  md << "## Switching: the paper's sign and the default (" << defaultSwitching() << ") side by side\n\n"
     << "The paper's scenarios say `controller.switching: sign` (its law (12), (15), exactly); each case again "
        "with the default, `"
     << defaultSwitching()
     << "`, the chattering-free version whose boundary layers are sized on the measurement period "
        "(runs `runs/<case>_smooth/`; README, *Smooth switching*). Reversals: sign changes of the command the "
        "robot received, ignoring |u| ≤ 10⁻³; total variation: Σ |u_k − u_(k−1)| (README, summary.json keys).\n\n";
  md << "| case | switching | final x [m] | final z [m] | final φ [deg] | MSE ξ_c [px²] | MSE ξ_t [px²] | "
        "reversals v / ω | total variation v [m/s] / ω [rad/s] | converged |\n"
        "|---|---|---|---|---|---|---|---|---|---|\n";
  for (const ReproduceCase& c : r.cases) {
    if (c.sign_case.empty()) continue;
    for (const std::string& name : {c.sign_case, c.name}) {
      const ReproduceCaseResult* res = r.ran(name);
      const std::string switching = name == c.name ? defaultSwitching() : "sign";
      md << "| `" << c.sign_case << "` | " << switching << " | ";
      if (!res) {
        md << "run failed | | | | | | | |\n";
        continue;
      }
      const sim::RunSummary& s = res->summary;
      md << signedFixed(s.final_pose.x, 4) << " | " << signedFixed(s.final_pose.z, 4) << " | "
         << signedFixed(s.final_pose.phi * kRadToDeg, 3) << " | " << fixed(s.mse_xi_c_px2, 3) << " | "
         << fixed(s.mse_xi_t_px2, 3) << " | " << s.applied_chattering.v.reversals << " / "
         << s.applied_chattering.w.reversals << " | " << fixed(s.applied_chattering.v.total_variation, 1) << " / "
         << fixed(s.applied_chattering.w.total_variation, 1) << " | " << yesNo(s.converged) << " |\n";
    }
  }
  md << "\nThe smooth modes latch the terminal phase once the distance scheduled along the references falls below "
        "`controller.arrival_distance_m`, often before T; the MSE (over t ≤ T) then counts the terminal rotation's "
        "e_cx = e_tx against the references.\n\n### Inputs (v, ω): sign (left) and "
     << defaultSwitching() << " (right)\n\n";
  for (const ReproduceCase& c : r.cases) {
    if (c.sign_case.empty() || !c.plots) continue;
    md << "`" << c.sign_case << "`\n\n";
    for (const std::string& name : {c.sign_case, c.name}) {
      if (r.ran(name)) {
        md << "![" << name << " inputs](runs/" << name << "/plots/inputs.png) ";
      } else {
        md << "(" << name << " did not run) ";
      }
    }
    md << "\n\n";
  }
}

/// Every case whose outcome is not `converged` (summary.json), with its numbers.
void casesShort(const Reproduction& r, std::ostringstream& md) {
  md << "## Cases that did not reach their bounds\n\n"
        "Bounds: each case's sim.converged_x_m, sim.converged_phi_deg and sim.converged_z_m (summary.json "
        "`outcome`; `lateral_only` meets the paper's |x|, |φ| criterion with the depth left).\n\n";
  int n = 0;
  for (std::size_t i = 0; i < r.cases.size(); ++i) {
    const ReproduceCase& c = r.cases[i];
    const ReproduceCaseResult& res = r.results[i];
    if (!res.ran) {
      md << "- `" << c.name << "`: did not run (exit " << res.status << ").\n";
      ++n;
      continue;
    }
    const sim::RunSummary& s = res.summary;
    if (std::string(s.outcome) == "converged") continue;
    ++n;
    const sim::SimConfig& b = res.scenario.sim;
    md << "- `" << c.name << "`: **" << s.outcome << "**, final x = " << signedFixed(s.final_pose.x * 100.0, 2)
       << " cm (bound " << fixed(b.converged_x_m * 100.0, 1)
       << "), φ = " << signedFixed(s.final_pose.phi * kRadToDeg, 3) << "° (bound " << fixed(b.converged_phi_deg, 2)
       << "), z = " << signedFixed(s.final_pose.z, 3) << " m (bound " << fixed(b.converged_z_m, 2) << "), "
       << fixed(s.final_distance_m, 3) << " m from the target" << (s.passed_target ? ", passed the target" : "")
       << (s.stop_t_s >= 0.0 ? std::string(", stopped (") + s.stop_reason + ") at t = " + fixed(s.stop_t_s, 2) + " s"
                             : std::string())
       << ".\n";
  }
  if (n == 0) md << "None: every case converged in x, φ and z.\n";
  md << "\n";
}

/// Keeping the scene in view: the paper's references (18) and the FOV-aware servo from the same starts.
void fovComparison(const Reproduction& r, std::ostringstream& md) {
  md << "## Keeping the scene in view: the paper's law and the FOV-aware servo side by side\n\n"
        "The paper's figures run its references (18) (`controller.fov_aware: false`, as their scenario files "
        "say). Each start again with the FOV-aware servo (`controller.fov_aware: true`, the default), everything "
        "else as in the file: analytic epipoles on the room scene (`scenes/default.yaml`), whose landmarks in the "
        "camera's image are counted at every row (`visible`) although the analytic epipoles do not need them: "
        "what a camera would have lost. Runs `runs/fov_*`.\n\n";
  md << "| start (x, z, φ) | law | fewest landmarks in view | time with fewer than epipoles.min_points [s] | "
        "path [m] | settled at [s] | final x [cm] | final φ [deg] | outcome |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const FovComparison& f : fovComparisons()) {
    for (const std::string& name : {f.paper, f.aware}) {
      const ReproduceCaseResult* res = r.ran(name);
      const std::string law = name == f.paper ? "paper (18)" : "FOV-aware";
      if (!res) {
        md << "| `" << name << "` | " << law << " | run failed | | | | | | |\n";
        continue;
      }
      const sim::RunSummary& s = res->summary;
      md << "| " << poseText(res->scenario.robot.initial_pose) << " | " << law << " | " << s.min_visible << " | "
         << fixed(s.view_lost_s, 2) << " | " << fixed(s.path_length_m, 2) << " | "
         << (s.settle_time_s >= 0.0 ? fixed(s.settle_time_s, 1) : std::string("—")) << " | "
         << signedFixed(s.final_pose.x * 100.0, 2) << " | " << signedFixed(s.final_pose.phi * kRadToDeg, 3) << " | "
         << s.outcome << " |\n";
    }
  }
  md << "\n";
  for (const FovComparison& f : fovComparisons()) {
    md << "### " << f.title << "\n\n";
    const auto ok = r.fov_ok.find(f.prefix);
    if (ok == r.fov_ok.end() || !ok->second)
      md << "(not drawn: see the errors of `episervo reproduce`)\n\n";
    else
      md << "![" << f.prefix << "](figures/" << f.prefix << ".png)\n\n";
  }
}

void depthCorrection(const Reproduction& r, std::ostringstream& md) {
  md << "## Depth correction (step 2, `controller.depth_correction`)\n\n"
        "Every case again with the second step (runs `runs/<case>_depth/`), which drives the robot along its "
        "axis until the epipole of the pair (initial image, current image) equals e_cx(0) (README, *The method*), "
        "and `depth_correction` (config/scenarios/depth_correction.yaml, a start near the target's axis where "
        "step 1 leaves metres of depth).\n\n";
  md << "| case | epipoles | start (x, z, φ) | final z, step 1 only [m] | final z, with step 2 [m] | final x [m] | "
        "final φ [deg] | step 2 | from t [s] | passed target |\n|---|---|---|---|---|---|---|---|---|---|\n";
  for (const ReproduceCase& c : r.cases) {
    if (c.without.empty()) continue;
    // The scenario whose own file asks for step 2 is named by itself, the others by the case without it.
    md << "| `" << (c.depth < 0 ? c.name : c.without) << "` | " << (c.estimated ? "estimated" : "analytic") << " | ";
    const ReproduceCaseResult* with = r.ran(c.name);
    const ReproduceCaseResult* without = r.ran(c.without);
    if (!with || !without) {
      md << "— | run failed | | | | | | |\n";
      continue;
    }
    const sim::RunSummary& a = without->summary;
    const sim::RunSummary& b = with->summary;
    md << poseText(with->scenario.robot.initial_pose) << " | " << signedFixed(a.final_pose.z, 4) << " | "
       << signedFixed(b.final_pose.z, 4) << " | " << signedFixed(b.final_pose.x, 4) << " | "
       << signedFixed(b.final_pose.phi * kRadToDeg, 3) << " | " << b.depth_correction << " | "
       << (b.depth_step_start_s >= 0.0 ? fixed(b.depth_step_start_s, 2) : std::string("—")) << " | "
       << yesNo(b.passed_target) << " |\n";
  }
  md << "\nWhat step 2 leaves: with analytic epipoles, the lateral error of step 1 seen along the bearing from "
        "the initial pose, |x| |z0/x0|; with estimated ones, also the estimation error of e_i against e_cx(0).\n\n";
}

void figures(const Reproduction& r, std::ostringstream& md) {
  md << "## Figures\n\n";
  for (const ReproduceFigure& g : reproduceFigures()) {
    md << "### " << g.title << "\n\n";
    const auto ok = r.figure_ok.find(g.prefix);
    if (ok == r.figure_ok.end() || !ok->second) {
      md << "(not drawn: see the errors of `episervo reproduce`)\n\n";
      continue;
    }
    md << "![" << g.prefix << " paths](figures/" << g.prefix << "_paths.png)\n";
    md << "![" << g.prefix << " epipoles](figures/" << g.prefix << "_epipoles.png)\n\n";
    if (g.prefix != "fig2") continue;
    md << "### Fig. 3: states and inputs of fig2_c\n\n";
    md << (r.fig3_ok ? "![fig3 states](figures/fig3_states.png)\n![fig3 inputs](figures/fig3_inputs.png)\n\n"
                     : "(not written)\n\n");
  }
  if (!r.figure_notes.empty()) {
    md << "Missing figures:\n";
    for (const auto& n : r.figure_notes) md << "- " << n << "\n";
    md << "\n";
  }
}

}  // namespace

std::string reproduceReport(const Reproduction& r, int& shown) {
  std::ostringstream md;
  md << "# episervo: reproduction of Section VI (Becerra & Sagues)\n\n";
  md << "Written by `episervo reproduce" << (r.quick ? " --quick" : "") << "`. Mode: "
     << (r.quick ? "**quick** (sim.dt_s = 0.02 s; estimated cases at camera.rate_hz = 10)"
                 : "full (the scenario files' settings)")
     << ". Runs in `runs/<case>/` (config.resolved.yaml, log.csv, summary.json, plots/); "
        "comparison figures in `figures/`.\n\n";
  md << "## The paper's claims\n\n";
  Claims claims(md);
  claimSingularityCrossing(r, claims);
  claimSingularStart(r, claims);
  claimRobustness(r, claims);
  claimNoise(r, claims);
  shown = claims.shown();
  md << "\n" << shown << " of 4 claims shown by these runs.\n\n";
  tableOne(r, md);
  everyCase(r, md);
  casesShort(r, md);
  switchingComparison(r, md);
  fovComparison(r, md);
  depthCorrection(r, md);
  figures(r, md);
  md << "Total wall time: " << fixed(r.total_s, 1) << " s with " << r.jobs << " parallel run(s).\n";
  return md.str();
}

}  // namespace app
}  // namespace episervo
