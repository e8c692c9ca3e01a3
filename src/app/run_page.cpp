#include "episervo/app/run_page.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <nlohmann/json.hpp>

#include "episervo/app/run_images.h"
#include "episervo/common/units.h"
#include "episervo/io/files.h"
#include "episervo/io/summary_json.h"
#include "run_page_template.h"
#include "text_format.h"

namespace episervo {
namespace app {

namespace fs = std::filesystem;

namespace {

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path.string());
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// JSON for a <script> element: '<' escaped, so no "</script>" or "<!--" can end it early.
std::string scriptSafe(const nlohmann::json& j) {
  const std::string s = j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    if (c == '<')
      out += "\\u003c";
    else
      out += c;
  }
  return out;
}

/// 6 significant digits (plenty for a plot; log.csv has them all); NaN and infinities are null
/// in JSON (a gap in the page's plots).
nlohmann::json number(double x) {
  if (!std::isfinite(x)) return nullptr;
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", x);
  return std::strtod(buf, nullptr);
}

}  // namespace

std::string outcomeInWords(const sim::Scenario& scenario, const sim::RunSummary& s) {
  const double x_cm = 100.0 * s.final_pose.x, z_cm = 100.0 * s.final_pose.z;
  const double phi_deg = s.final_pose.phi * common::kRadToDeg;
  const std::string pose =
      "x = " + fixed(x_cm, 1) + " cm, z = " + fixed(z_cm, 1) + " cm, phi = " + fixed(phi_deg, 2) + " deg";
  const std::string tolerances = "|x| <= " + fixed(100.0 * scenario.sim.converged_x_m, 1) +
                                 " cm and |phi| <= " + fixed(scenario.sim.converged_phi_deg, 2) + " deg";
  std::string words;
  if (s.converged) {
    words = "Converged: after " + fixed(s.simulated_time_s, 1) + " s the robot is at " + pose + ", within " +
            tolerances + " of the target, which it did not pass.";
  } else {
    std::vector<std::string> why;
    if (std::abs(s.final_pose.x) > scenario.sim.converged_x_m) why.push_back("the lateral error x is too large");
    if (std::abs(phi_deg) > scenario.sim.converged_phi_deg) why.push_back("the heading phi is off");
    if (s.passed_target)
      why.push_back("the robot passed the target (z reached " + fixed(100.0 * s.max_z_m, 1) + " cm)");
    std::string reasons;
    for (std::size_t k = 0; k < why.size(); ++k)
      reasons += (k == 0 ? "" : (k + 1 == why.size() ? " and " : ", ")) + why[k];
    words = "Did not converge: after " + fixed(s.simulated_time_s, 1) + " s the robot is at " + pose + " (tolerances " +
            tolerances + ")" + (reasons.empty() ? "" : ": " + reasons) + ".";
  }
  if (s.hold_steps > 0)
    words += " The task had no valid measurement at " + std::to_string(s.hold_steps) + " of " +
             std::to_string(s.steps) + " control periods (it held the last command).";
  if (std::string(s.depth_correction) != "off")
    words += std::string(" Depth correction (step 2): ") + s.depth_correction +
             (s.depth_step_start_s >= 0.0 ? " at t = " + fixed(s.depth_step_start_s, 2) + " s" : "") + ".";
  return words;
}

struct RunPage::Impl {
  sim::Scenario scenario;
  long stride = 1;
  long last_step = -1;
  sim::StepRecord last;
  std::vector<double> t, ecx, etx, ecx_ref, etx_ref, v, w, x, z, phi_deg;

  void add(const sim::StepRecord& r) {
    t.push_back(r.t);
    ecx.push_back(r.measured.ecx);
    etx.push_back(r.measured.etx);
    ecx_ref.push_back(r.reference.ecx);
    etx_ref.push_back(r.reference.etx);
    v.push_back(r.applied.v);
    w.push_back(r.applied.w);
    x.push_back(r.pose.x);
    z.push_back(r.pose.z);
    phi_deg.push_back(r.pose.phi * common::kRadToDeg);
    last_step = r.step;
  }
};

RunPage::RunPage(const sim::Scenario& scenario, long steps) : impl_(std::make_unique<Impl>()) {
  impl_->scenario = scenario;
  impl_->stride = std::max(1L, (steps + kMaxRows - 2) / (kMaxRows - 1));  // kMaxRows with the last row
}

RunPage::~RunPage() = default;

void RunPage::record(const sim::StepRecord& r) {
  if (r.step % impl_->stride == 0)
    impl_->add(r);
  else
    impl_->last = r;
}

void RunPage::write(const std::string& run_dir, const sim::RunSummary& summary, double wall_time_s,
                    const RunImageWriter& images) const {
  Impl& d = *impl_;
  if (d.last.step > d.last_step) d.add(d.last);  // the series ends at the last row
  const fs::path dir(run_dir);

  nlohmann::json series;
  const std::pair<const char*, const std::vector<double>*> columns[] = {
      {"t", &d.t}, {"ecx", &d.ecx}, {"etx", &d.etx}, {"ecx_ref", &d.ecx_ref}, {"etx_ref", &d.etx_ref}, {"v", &d.v},
      {"w", &d.w}, {"x", &d.x},     {"z", &d.z},     {"phi_deg", &d.phi_deg}};
  for (const auto& [name, values] : columns) {
    nlohmann::json& col = series[name] = nlohmann::json::array();
    for (double y : *values) col.push_back(number(y));
  }

  nlohmann::json data;
  data["name"] = d.scenario.name;
  data["converged"] = summary.converged;
  data["outcome"] = outcomeInWords(d.scenario, summary);
  data["series"] = std::move(series);
  data["frames"] = {{"t", images.frameTimes()},
                    {"pattern", std::string("images/view_%05d.") + imageExtension(d.scenario.output.image_format)}};
  if (images.videoWritten()) {
    const double fps = images.videoFrameRate();
    const long frames = static_cast<long>(images.frameTimes().size());
    data["video"] = {{"file", "video.mp4"},
                     {"fps", fps},
                     {"fourcc", images.videoFourcc()},
                     {"frames", frames},
                     {"duration_s", static_cast<double>(frames) / fps}};
  } else {
    data["video"] = nullptr;
  }
  data["summary"] = nlohmann::json::parse(io::summaryJson(summary, wall_time_s));
  data["config"] = readFile(dir / "config.resolved.yaml");

  nlohmann::json files = nlohmann::json::array();
  const std::pair<const char*, const char*> known[] = {
      {"video.mp4", "the composites as a video"},
      {"log.csv", "one row per control period (README, log.csv columns)"},
      {"summary.json", "the run's statistics"},
      {"config.resolved.yaml", "every key with the value used; `episervo run` it to reproduce the run"},
      {"images/target.png", "the target view"},
      {"images/target.jpg", "the target view"},
      {"images/view_00000.png", "the first composite (images/view_*, images/cam_*: every output frame)"},
      {"images/view_00000.jpg", "the first composite (images/view_*, images/cam_*: every output frame)"},
      {"plots/path.png", "the path (gnuplot)"},
      {"plots/epipoles.png", "the epipoles (gnuplot)"},
      {"plots/states.png", "x, z and phi (gnuplot)"},
      {"plots/inputs.png", "v and omega (gnuplot)"}};
  for (const auto& [file, what] : known)
    if (fs::exists(dir / file)) files.push_back({{"href", file}, {"what", what}});
  data["files"] = std::move(files);

  std::string page = kRunPageTemplate;
  const std::string slot = "{{EPISERVO_RUN_DATA}}";
  const std::size_t at = page.find(slot);
  if (at == std::string::npos) throw std::logic_error("run_page.html has no " + slot);
  page.replace(at, slot.size(), scriptSafe(data));
  io::writeTextFile((dir / "index.html").string(), page);
}

}  // namespace app
}  // namespace episervo
