#include "episervo/io/reproduce.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>
#include <system_error>
#include <thread>
#include <vector>

#include "episervo/io/plots.h"
#include "episervo/io/run_command.h"
#include "episervo/sim/run_summary.h"
#include "episervo/sim/scenario.h"

#ifndef EPISERVO_REPRO_SOURCE_DIR
#define EPISERVO_REPRO_SOURCE_DIR ""
#endif

namespace episervo {
namespace io {

namespace fs = std::filesystem;

namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

struct Case {
  std::string name;   ///< run directory DIR/runs/<name>
  std::string file;   ///< stem in config/scenarios/
  std::string group;  ///< comparison figure: fig2, fig2_estimated, fig4, fig5, fig6
  bool estimated_override = false;  ///< analytic scenario switched to estimated epipoles
  bool estimated = false;           ///< estimated epipoles (by the file or the override)
  int depth = -1;                   ///< controller.depth_correction: -1 as in the file, 0 off, 1 on
  std::string without;              ///< depth comparison: the case run without step 2 ("" if none)
};

struct CaseResult {
  int status = kExitFailure;
  bool ran = false;
  sim::RunSummary summary;
  sim::Scenario scenario;
  std::vector<std::string> overrides;
  double wall_s = 0.0;
};

std::vector<Case> allCases() {
  std::vector<Case> c;
  // Slow (estimated) cases first: they start first when the runs go in parallel.
  c.push_back({"fig6_noise", "fig6_noise", "fig6", false, true, -1, ""});
  for (const char* s : {"fig2_a", "fig2_b", "fig2_c"})
    c.push_back({std::string(s) + "_estimated", s, "fig2_estimated", true, true, -1, ""});
  for (const char* s : {"fig2_a", "fig2_b", "fig2_c"}) c.push_back({s, s, "fig2", false, false, -1, ""});
  for (const char* s : {"fig4_a", "fig4_b"}) c.push_back({s, s, "fig4", false, false, -1, ""});
  for (const char* s : {"table1_f4_d8", "table1_f6_d8", "table1_f8_d8", "table1_f6_d15", "table1_f6_d20"})
    c.push_back({s, s, "fig5", false, false, -1, ""});
  // Depth correction (issue 8): every case again with step 2 (no plots), and its own scenario.
  const std::size_t n = c.size();
  for (std::size_t i = 0; i < n; ++i)
    c.push_back({c[i].name + "_depth", c[i].file, "depth", c[i].estimated_override, c[i].estimated, 1, c[i].name});
  c.push_back({"depth_correction_off", "depth_correction", "depth", false, false, 0, ""});
  c.push_back({"depth_correction", "depth_correction", "depth", false, false, -1, "depth_correction_off"});
  return c;
}

std::string fixed(double v, int prec) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", prec, v);
  return buf;
}
std::string signedFixed(double v, int prec) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%+.*f", prec, v);
  return buf;
}
std::string yesNo(bool b) { return b ? "yes" : "no"; }

std::string poseText(const sim::Scenario& s) {
  return "(" + fixed(s.robot.initial_pose.x, 2) + ", " + fixed(s.robot.initial_pose.z, 2) + ", " +
         fixed(s.robot.initial_pose.phi * kRadToDeg, 2) + "°)";
}

}  // namespace

int runReproduce(const ReproduceOptions& options, std::ostream& out, std::ostream& err) {
  const auto t_start = std::chrono::steady_clock::now();
  const std::string source = options.source_dir.empty() ? std::string(EPISERVO_REPRO_SOURCE_DIR) : options.source_dir;
  std::error_code ec;
  const fs::path src = fs::absolute(source.empty() ? fs::path(".") : fs::path(source), ec).lexically_normal();
  const fs::path scenarios = src / "config" / "scenarios";
  const fs::path scene = src / "scenes" / "default.yaml";
  if (!fs::is_directory(scenarios, ec)) {
    err << "episervo: reproduce: " << scenarios.string()
        << ": no such directory (give the source tree with --source-dir)\n";
    return kExitBadInput;
  }
  if (options.out_dir.empty()) {
    err << "episervo: reproduce: --out: empty output directory\n";
    return kExitBadInput;
  }
  const fs::path dir = fs::path(options.out_dir);
  const fs::path figures = dir / "figures";
  fs::create_directories(dir / "runs", ec);
  if (!ec) fs::create_directories(figures, ec);
  if (ec) {
    err << "episervo: reproduce: " << options.out_dir << ": cannot create the output directory: " << ec.message()
        << "\n";
    return kExitBadInput;
  }

  const std::vector<Case> cases = allCases();
  std::vector<CaseResult> results(cases.size());
  for (std::size_t i = 0; i < cases.size(); ++i) {
    std::vector<std::string>& ov = results[i].overrides;
    if (cases[i].estimated_override) {
      ov.push_back("epipoles.source=estimated");
      ov.push_back("scene=" + scene.string());
    }
    if (cases[i].file == "fig6_noise") ov.push_back("sim.seed=1");
    if (cases[i].depth >= 0) ov.push_back(cases[i].depth ? "controller.depth_correction=true" : "controller.depth_correction=false");
    if (options.quick) {
      ov.push_back("sim.dt_s=0.02");
      if (cases[i].estimated) ov.push_back("camera.rate_hz=10");
    }
  }

  // The runs, in parallel; each one's output lines are printed whole.
  std::mutex io_mutex;
  std::atomic<std::size_t> next{0};
  const auto worker = [&]() {
    for (std::size_t i = next++; i < cases.size(); i = next++) {
      const Case& c = cases[i];
      CaseResult& r = results[i];
      RunOptions ro;
      ro.scenario_path = (scenarios / (c.file + ".yaml")).string();
      ro.overrides = r.overrides;
      const bool plots = c.group != "depth";
      if (plots) ro.overrides.push_back("output.plots=true");
      ro.out_dir = (dir / "runs" / c.name).string();
      ro.progress = false;
      std::ostringstream o, e;
      const auto t0 = std::chrono::steady_clock::now();
      r.status = runScenario(ro, o, e, &r.summary, &r.scenario);
      r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (r.status == kExitOk) {
        r.ran = true;
        if (plots && !fs::exists(fs::path(ro.out_dir) / "plots" / "path.png")) {
          e << "episervo: reproduce: " << c.name << ": the run's plots were not written\n";
          r.status = kExitFailure;
        }
      }
      std::lock_guard<std::mutex> lock(io_mutex);
      out << "[" << c.name << "] " << o.str();
      if (!o.str().empty() && o.str().back() != '\n') out << "\n";
      err << e.str();
      out.flush();
    }
  };
  unsigned jobs = options.jobs ? options.jobs : std::max(1u, std::thread::hardware_concurrency());
  jobs = std::min<unsigned>(jobs, static_cast<unsigned>(cases.size()));
  {
    std::vector<std::thread> threads;
    for (unsigned j = 1; j < jobs; ++j) threads.emplace_back(worker);
    worker();
    for (auto& t : threads) t.join();
  }

  std::map<std::string, const CaseResult*> by_name;
  for (std::size_t i = 0; i < cases.size(); ++i) by_name[cases[i].name] = &results[i];
  const auto okCase = [&](const std::string& n) {
    const auto it = by_name.find(n);
    return it != by_name.end() && it->second->ran;
  };

  bool figure_failure = false;
  std::vector<std::string> figure_notes;
  // Comparison figures.
  struct Group {
    std::string prefix, title;
    std::vector<std::string> members;
  };
  const std::vector<Group> groups = {
      {"fig2", "Fig. 2: analytic epipoles", {"fig2_a", "fig2_b", "fig2_c"}},
      {"fig2_estimated", "Fig. 2 on estimated epipoles (scenes/default.yaml)",
       {"fig2_a_estimated", "fig2_b_estimated", "fig2_c_estimated"}},
      {"fig4", "Fig. 4: singular starts", {"fig4_a", "fig4_b"}},
      {"fig5", "Fig. 5 / Table I: errors in f and d",
       {"table1_f4_d8", "table1_f6_d8", "table1_f8_d8", "table1_f6_d15", "table1_f6_d20"}},
      {"fig6", "Fig. 6: image noise, σ = 1 px", {"fig6_noise"}},
  };
  std::map<std::string, bool> group_ok;
  for (const Group& g : groups) {
    std::vector<std::string> run_dirs;
    bool all = true;
    for (const auto& m : g.members) {
      if (!okCase(m)) all = false;
      run_dirs.push_back((dir / "runs" / m).string());
    }
    if (!all) {
      figure_failure = true;
      group_ok[g.prefix] = false;
      figure_notes.push_back(g.prefix + ": not drawn (a run failed)");
      continue;
    }
    try {
      writeComparisonPlots(run_dirs, g.members, (figures / g.prefix).string());
      group_ok[g.prefix] = true;
    } catch (const std::exception& e) {
      err << "episervo: reproduce: " << g.prefix << " figures: " << e.what() << "\n";
      figure_failure = true;
      group_ok[g.prefix] = false;
      figure_notes.push_back(g.prefix + ": not drawn: " + e.what());
    }
  }
  // Fig. 3: fig2_c's own time plots.
  bool fig3_ok = okCase("fig2_c");
  if (fig3_ok) {
    for (const char* base : {"states", "inputs"})
      for (const char* ext : {".png", ".svg"}) {
        const fs::path from = dir / "runs" / "fig2_c" / "plots" / (std::string(base) + ext);
        const fs::path to = figures / ("fig3_" + std::string(base) + ext);
        fs::copy_file(from, to, fs::copy_options::overwrite_existing, ec);
        if (ec && std::string(ext) == ".png") {
          err << "episervo: reproduce: " << to.string() << ": " << ec.message() << "\n";
          fig3_ok = false;
        }
      }
  }
  if (!fig3_ok) {
    figure_failure = true;
    figure_notes.push_back("fig3: not copied");
  }

  // The report.
  std::ostringstream md;
  md << "# episervo: reproduction of Section VI (Becerra & Sagues)\n\n";
  md << "Written by `episervo reproduce" << (options.quick ? " --quick" : "") << "`. Mode: "
     << (options.quick ? "**quick** (sim.dt_s = 0.02 s; estimated cases at camera.rate_hz = 10)"
                       : "full (the scenario files' settings)")
     << ". Runs in `runs/<case>/` (config.resolved.yaml, log.csv, summary.json, plots/); "
        "comparison figures in `figures/`.\n\n";

  // Claims.
  md << "## The paper's claims\n\n";
  int shown = 0;
  const auto claimLine = [&](int k, const std::string& what, bool decided, bool holds, const std::string& detail) {
    md << "- (" << k << ") " << what << ": **"
       << (!decided ? "not decided" : holds ? "shown" : "not shown") << "**. " << detail << "\n";
    if (decided && holds) ++shown;
  };
  {
    bool decided = true, holds = true;
    std::string detail;
    for (const char* n : {"fig2_b", "fig2_c"}) {
      if (!okCase(n)) {
        decided = false;
        detail += std::string(n) + " did not run. ";
        continue;
      }
      const CaseResult& r = *by_name[n];
      const bool vb = r.summary.max_abs_v_mps <= r.scenario.robot.max_v_mps + 1e-9;
      const bool wb = r.summary.max_abs_w_radps <= r.scenario.robot.max_w_radps + 1e-9;
      holds = holds && r.summary.crossed_singularity && vb && wb;
      detail += std::string(n) + ": crossed e_cx = 0: " + yesNo(r.summary.crossed_singularity) + ", max |v| = " +
                fixed(r.summary.max_abs_v_mps, 3) + " m/s (limit " + fixed(r.scenario.robot.max_v_mps, 2) +
                "), max |ω| = " + fixed(r.summary.max_abs_w_radps, 3) + " rad/s (limit " +
                fixed(r.scenario.robot.max_w_radps, 2) + "), converged: " + yesNo(r.summary.converged) + ". ";
    }
    claimLine(1, "Crossing the singularity e_cx = 0 with bounded inputs (Fig. 2)", decided, holds, detail);
  }
  {
    bool decided = true, holds = true;
    std::string detail;
    for (const char* n : {"fig4_a", "fig4_b"}) {
      if (!okCase(n)) {
        decided = false;
        detail += std::string(n) + " did not run. ";
        continue;
      }
      holds = holds && by_name[n]->summary.converged;
      detail += std::string(n) + " converged: " + yesNo(by_name[n]->summary.converged) + ". ";
    }
    claimLine(2, "Starting on the singularity, e_cx(0) = 0 (Fig. 4)", decided, holds, detail);
  }
  {
    bool decided = true, holds = true;
    int n_conv = 0, n = 0;
    for (const char* c : {"table1_f4_d8", "table1_f6_d8", "table1_f8_d8", "table1_f6_d15", "table1_f6_d20"}) {
      ++n;
      if (!okCase(c)) {
        decided = false;
        continue;
      }
      if (by_name[c]->summary.converged) ++n_conv;
      else holds = false;
    }
    claimLine(3, "Robustness to errors in the focal length f and the distance d (Fig. 5, Table I)", decided, holds,
              std::to_string(n_conv) + " of " + std::to_string(n) + " Table I cases converged.");
  }
  {
    std::string detail;
    bool decided = okCase("fig6_noise"), holds = false;
    if (decided) {
      const CaseResult& r = *by_name["fig6_noise"];
      const double x = r.summary.final_pose.x, z = r.summary.final_pose.z, phi = r.summary.final_pose.phi * kRadToDeg;
      holds = std::fabs(x) <= 0.03 && std::fabs(phi) <= 1.0;
      detail = "final x = " + signedFixed(x * 100.0, 2) + " cm (bound 3 cm), φ = " + signedFixed(phi, 3) +
               "° (bound 1°); depth z = " + signedFixed(z, 3) + " m, " +
               (std::fabs(z) > 0.03 ? "not corrected, as the paper says (zero dynamics)."
                                    : "small here, although it is not controlled.");
    } else {
      detail = "fig6_noise did not run.";
    }
    claimLine(4, "Image noise: x and φ corrected, the depth not (Fig. 6)", decided, holds, detail);
  }
  md << "\n" << shown << " of 4 claims shown by these runs.\n\n";

  // Table I.
  md << "## Table I: mean squared tracking errors\n\n";
  {
    const char* names[] = {"table1_f4_d8", "table1_f6_d8", "table1_f8_d8", "table1_f6_d15", "table1_f6_d20"};
    const char* paper_cols[] = {"f=4 d=8.54 (3,-8,30)", "f=6 d=8.54 (-3,-8,-30)", "f=8 d=8.54 (-3,-8,-30)",
                                "f=6 d=14.56 (-4,-14,-25)", "f=6 d=19.92 (6,-19,22)"};
    const double paper_c[] = {0.01, 0.19, 0.41, 0.26, 0.38};
    const double paper_t[] = {0.004, 0.61, 3.23, 0.002, 0.13};
    md << "| | ";
    for (const char* p : paper_cols) md << p << " | ";
    md << "\n|---|---|---|---|---|---|\n| our case | ";
    for (const char* n : names) md << "`" << n << "` | ";
    md << "\n| our f [mm], d [m], start | ";
    for (const char* n : names) {
      if (!okCase(n)) {
        md << "— | ";
        continue;
      }
      const sim::Scenario& s = by_name[n]->scenario;
      md << fixed(s.camera.focal_mm, 0) << ", " << fixed(std::hypot(s.robot.initial_pose.x, s.robot.initial_pose.z), 2)
         << ", " << poseText(s) << " | ";
    }
    const auto row = [&](const std::string& label, const double* paper, bool c) {
      md << "| " << label << ", paper | ";
      for (int i = 0; i < 5; ++i) md << paper[i] << " | ";
      md << "\n| " << label << ", ours [px²] | ";
      for (const char* n : names) {
        if (!okCase(n)) md << "— | ";
        else md << fixed(c ? by_name[n]->summary.mse_xi_c_px2 : by_name[n]->summary.mse_xi_t_px2, 3) << " | ";
      }
      md << "\n";
    };
    md << "\n";
    row("MSE ξ_c", paper_c, true);
    row("MSE ξ_t", paper_t, false);
    double pixel_um = 10.0;
    if (okCase(names[1])) pixel_um = by_name[names[1]]->scenario.camera.pixel_mm * 1000.0;
    md << "\nOurs: mean of ξ² over the rows with t ≤ T (summary.json `mse_xi_c_px2`, `mse_xi_t_px2`), in px² with "
       << fixed(pixel_um, 0)
       << " µm pixels. The paper gives neither its pixel size nor the units of Table I, so the values compare "
          "in order of magnitude only. f is the true focal length (the controller assumes 6 mm), d the true "
          "distance to the target (the controller assumes 12 m).\n\n";
  }

  // Every case.
  md << "## Every case\n\n";
  md << "| case | epipoles | start (x, z, φ) | final x [m] | final z [m] | final φ [deg] | max \\|v\\| [m/s] | "
        "max \\|ω\\| [rad/s] | law switches | crossed e_cx = 0 | converged | wall [s] | plots |\n";
  md << "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const Case& c = cases[i];
    const CaseResult& r = results[i];
    if (c.group == "depth") continue;  // in the depth section below
    const std::string rd = "runs/" + c.name;
    if (!r.ran) {
      md << "| `" << c.name << "` | " << (c.estimated ? "estimated" : "analytic")
         << " | — | failed (exit " << r.status << ") | | | | | | | | | |\n";
      continue;
    }
    const auto& s = r.summary;
    md << "| `" << c.name << "` | " << (c.estimated ? "estimated" : "analytic") << " | " << poseText(r.scenario)
       << " | " << signedFixed(s.final_pose.x, 4) << " | " << signedFixed(s.final_pose.z, 4) << " | "
       << signedFixed(s.final_pose.phi * kRadToDeg, 3) << " | " << fixed(s.max_abs_v_mps, 3) << " | "
       << fixed(s.max_abs_w_radps, 3) << " | " << s.law_switches << " | " << yesNo(s.crossed_singularity) << " | "
       << yesNo(s.converged) << " | " << fixed(r.wall_s, 1) << " | [path](" << rd << "/plots/path.png), [epipoles]("
       << rd << "/plots/epipoles.png), [states](" << rd << "/plots/states.png), [inputs](" << rd
       << "/plots/inputs.png), [summary](" << rd << "/summary.json) |\n";
  }
  md << "\n";

  // Depth correction.
  md << "## Depth correction (step 2, `controller.depth_correction`)\n\n"
        "Every case again with the second step (runs `runs/<case>_depth/`), which drives the robot along its "
        "axis until the epipole of the pair (initial image, current image) equals e_cx(0) (README, *The method*), "
        "and `depth_correction` (config/scenarios/depth_correction.yaml, a start near the target's axis where "
        "step 1 leaves metres of depth).\n\n";
  md << "| case | epipoles | start (x, z, φ) | final z, step 1 only [m] | final z, with step 2 [m] | final x [m] | "
        "final φ [deg] | step 2 | from t [s] | passed target |\n|---|---|---|---|---|---|---|---|---|---|\n";
  for (const Case& c : cases) {
    if (c.without.empty()) continue;
    // The scenario whose own file asks for step 2 is named by itself, the others by the case without it.
    md << "| `" << (c.depth < 0 ? c.name : c.without) << "` | " << (c.estimated ? "estimated" : "analytic") << " | ";
    if (!okCase(c.name) || !okCase(c.without)) {
      md << "— | run failed | | | | | | |\n";
      continue;
    }
    const sim::RunSummary& a = by_name[c.without]->summary;
    const sim::RunSummary& b = by_name[c.name]->summary;
    md << poseText(by_name[c.name]->scenario) << " | " << signedFixed(a.final_pose.z, 4) << " | "
       << signedFixed(b.final_pose.z, 4) << " | " << signedFixed(b.final_pose.x, 4) << " | "
       << signedFixed(b.final_pose.phi * kRadToDeg, 3) << " | " << b.depth_correction << " | "
       << (b.depth_step_start_s >= 0.0 ? fixed(b.depth_step_start_s, 2) : std::string("—")) << " | "
       << yesNo(b.passed_target) << " |\n";
  }
  md << "\nWhat step 2 leaves: with analytic epipoles, the lateral error of step 1 seen along the bearing from "
        "the initial pose, |x| |z0/x0|; with estimated ones, also the estimation error of e_i against e_cx(0).\n\n";

  // Figures.
  md << "## Figures\n\n";
  for (const Group& g : groups) {
    md << "### " << g.title << "\n\n";
    if (!group_ok[g.prefix]) {
      md << "(not drawn: see the errors of `episervo reproduce`)\n\n";
      continue;
    }
    md << "![" << g.prefix << " paths](figures/" << g.prefix << "_paths.png)\n";
    md << "![" << g.prefix << " epipoles](figures/" << g.prefix << "_epipoles.png)\n\n";
    if (g.prefix == "fig2") {
      md << "### Fig. 3: states and inputs of fig2_c\n\n";
      if (fig3_ok)
        md << "![fig3 states](figures/fig3_states.png)\n![fig3 inputs](figures/fig3_inputs.png)\n\n";
      else
        md << "(not written)\n\n";
    }
  }
  if (!figure_notes.empty()) {
    md << "Missing figures:\n";
    for (const auto& n : figure_notes) md << "- " << n << "\n";
    md << "\n";
  }
  const double total_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  md << "Total wall time: " << fixed(total_s, 1) << " s with " << jobs << " parallel run(s).\n";

  const fs::path report = dir / "report.md";
  const fs::path tmp = dir / "report.md.tmp";
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    f << md.str();
    f.close();
    if (!f) {
      err << "episervo: reproduce: " << tmp.string() << ": cannot write\n";
      return kExitFailure;
    }
  }
  fs::rename(tmp, report, ec);
  if (ec) {
    err << "episervo: reproduce: " << report.string() << ": " << ec.message() << "\n";
    return kExitFailure;
  }

  bool bad_input = false, failure = figure_failure;
  int n_ok = 0;
  for (const auto& r : results) {
    if (r.status == kExitBadInput) bad_input = true;
    else if (r.status != kExitOk) failure = true;
    if (r.ran) ++n_ok;
  }
  out << "reproduce: " << n_ok << " of " << cases.size() << " runs, " << shown << " of 4 claims shown, "
      << fixed(total_s, 1) << " s -> " << report.string() << "\n";
  if (bad_input) return kExitBadInput;
  return failure ? kExitFailure : kExitOk;
}

}  // namespace io
}  // namespace episervo
