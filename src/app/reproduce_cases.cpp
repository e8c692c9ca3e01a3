/// \file reproduce_cases.cpp
/// \brief The cases of `episervo reproduce`: Section VI of the paper, and step 2 on each.

#include "reproduce_cases.h"

namespace episervo {
namespace app {

std::vector<ReproduceCase> reproduceCases() {
  std::vector<ReproduceCase> c;
  c.push_back({"fig6_noise", "fig6_noise", "fig6", false, true, -1, ""});
  for (const char* s : {"fig2_a", "fig2_b", "fig2_c"})
    c.push_back({std::string(s) + "_estimated", s, "fig2_estimated", true, true, -1, ""});
  for (const char* s : {"fig2_a", "fig2_b", "fig2_c"}) c.push_back({s, s, "fig2", false, false, -1, ""});
  for (const char* s : {"fig4_a", "fig4_b"}) c.push_back({s, s, "fig4", false, false, -1, ""});
  for (const char* s : {"table1_f4_d8", "table1_f6_d8", "table1_f8_d8", "table1_f6_d15", "table1_f6_d20"})
    c.push_back({s, s, "fig5", false, false, -1, ""});
  // Depth correction: every case again with step 2 (no plots), and its own scenario.
  const std::size_t n = c.size();
  for (std::size_t i = 0; i < n; ++i)
    c.push_back({c[i].name + "_depth", c[i].file, "depth", c[i].estimated_override, c[i].estimated, 1, c[i].name});
  c.push_back({"depth_correction_off", "depth_correction", "depth", false, false, 0, ""});
  c.push_back({"depth_correction", "depth_correction", "depth", false, false, -1, "depth_correction_off"});
  // Keeping the scene in view (issue 14): each start with the paper's references and with the
  // FOV-aware servo, analytic epipoles on the room scene (visibility is logged, the path is the
  // analytic one), the file's switching; the figure only (no per-run plots).
  for (const FovComparison& f : fovComparisons())
    for (const int fov : {0, 1}) {
      ReproduceCase fc{fov ? f.aware : f.paper, f.file, "fov", false, false, -1, ""};
      fc.plots = false;
      fc.pose = f.pose;
      fc.fov = fov;
      c.push_back(fc);
    }
  // Switching (issue 13): the paper's cases say controller.switching: sign; each again with the
  // default, side by side in the report (plots for the inputs figures; Table I's without plots).
  // Estimated ones first (slow).
  std::vector<ReproduceCase> slow, fast;
  for (std::size_t i = 0; i < n; ++i) {
    ReproduceCase s{c[i].name + "_smooth", c[i].file, "smooth", c[i].estimated_override, c[i].estimated, -1, ""};
    s.sign_case = c[i].name;
    s.plots = c[i].group != "fig5";
    (s.estimated ? slow : fast).push_back(s);
  }
  c.insert(c.begin(), slow.begin(), slow.end());
  c.insert(c.end(), fast.begin(), fast.end());
  return c;
}

const char* defaultSwitching() { return control::toString(control::EpipolarSmcParams{}.switching); }

const std::vector<FovComparison>& fovComparisons() {
  static const std::vector<FovComparison> f = {
      {"fov_issue", "(6, −12, −15°), the same-sign start of issue 14", "fig2_a", "[6, -12, -15]", "fov_issue_paper",
       "fov_issue_aware"},
      {"fov_fig2_a", "Fig. 2 (a), (−3, −8, −30°)", "fig2_a", "", "fov_fig2_a_paper", "fov_fig2_a_aware"},
      {"fov_fig2_b", "Fig. 2 (b), (−4, −14, 0°)", "fig2_b", "", "fov_fig2_b_paper", "fov_fig2_b_aware"},
      {"fov_fig2_c", "Fig. 2 (c), (7, −18, 9°)", "fig2_c", "", "fov_fig2_c_paper", "fov_fig2_c_aware"},
  };
  return f;
}

const std::vector<ReproduceFigure>& reproduceFigures() {
  static const std::vector<ReproduceFigure> figures = {
      {"fig2", "Fig. 2: analytic epipoles", {"fig2_a", "fig2_b", "fig2_c"}},
      {"fig2_estimated",
       "Fig. 2 on estimated epipoles (scenes/default.yaml)",
       {"fig2_a_estimated", "fig2_b_estimated", "fig2_c_estimated"}},
      {"fig4", "Fig. 4: singular starts", {"fig4_a", "fig4_b"}},
      {"fig5",
       "Fig. 5 / Table I: errors in f and d",
       {"table1_f4_d8", "table1_f6_d8", "table1_f8_d8", "table1_f6_d15", "table1_f6_d20"}},
      {"fig6", "Fig. 6: image noise, σ = 1 px", {"fig6_noise"}},
  };
  return figures;
}

std::vector<std::string> caseOverrides(const ReproduceCase& c, bool quick, const std::string& scene) {
  std::vector<std::string> ov;
  if (c.estimated_override) {
    ov.push_back("epipoles.source=estimated");
    ov.push_back("scene=" + scene);
  }
  if (c.group == "fov") {
    ov.push_back("scene=" + scene);
    if (!c.pose.empty()) ov.push_back("robot.initial_pose=" + c.pose);
    ov.push_back(c.fov ? "controller.fov_aware=true" : "controller.fov_aware=false");
  }
  if (c.file == "fig6_noise") ov.push_back("sim.seed=1");
  if (c.depth >= 0) ov.push_back(c.depth ? "controller.depth_correction=true" : "controller.depth_correction=false");
  if (!c.sign_case.empty()) ov.push_back(std::string("controller.switching=") + defaultSwitching());
  if (quick) {
    ov.push_back("sim.dt_s=0.02");
    if (c.estimated) ov.push_back("camera.rate_hz=10");
  }
  if (c.group != "depth" && c.plots) {
    ov.push_back("output.plots=true");
    // The run page (index.html) of every case of a figure: one frame per simulated second (dt = 10 ms);
    // not in quick mode (about 1.5 s of rendering per case), nor for the switching comparison's reruns.
    if (!quick && c.sign_case.empty()) {
      ov.push_back("output.images=every_n");
      ov.push_back("output.images_every_n=100");
    }
  }
  return ov;
}

const ReproduceCaseResult* Reproduction::ran(const std::string& name) const {
  for (std::size_t i = 0; i < cases.size(); ++i) {
    if (cases[i].name == name) return results[i].ran ? &results[i] : nullptr;
  }
  return nullptr;
}

}  // namespace app
}  // namespace episervo
