/// \file reproduce_command.cpp
/// \brief `episervo reproduce`: every case through `episervo run`, in parallel; the comparison
///        figures; report.md (reproduce_report.cpp); index.html (reproduce_index.cpp).

#include "episervo/app/reproduce_command.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <exception>
#include <filesystem>
#include <mutex>
#include <sstream>
#include <system_error>

#include "episervo/app/atomic_output_dir.h"
#include "episervo/app/interrupt.h"
#include "episervo/app/plots.h"
#include "episervo/app/run_command.h"
#include "episervo/app/worker_pool.h"
#include "episervo/common/units.h"
#include "episervo/io/files.h"
#include "episervo/io/scene_yaml.h"
#include "episervo/io/yaml_strict.h"
#include "reproduce_cases.h"
#include "text_format.h"

#ifndef EPISERVO_REPRO_SOURCE_DIR
#define EPISERVO_REPRO_SOURCE_DIR ""
#endif

namespace episervo {
namespace app {

namespace fs = std::filesystem;

namespace {

/// Where the scenarios are read and the runs written.
struct ReproducePaths {
  fs::path scenarios, scene;
  fs::path dir, figures;  ///< the folder being written (AtomicOutputDir's
                          ///< temporary) and its figures/
  std::string final_dir;  ///< where it goes when complete
};

/// The source tree's scenarios and scene. \throws io::InputError
/// (`--source-dir`) without them.
void sourcePaths(const ReproduceOptions& options, ReproducePaths& p) {
  const std::string source = options.source_dir.empty() ? std::string(EPISERVO_REPRO_SOURCE_DIR) : options.source_dir;
  std::error_code ec;
  const fs::path src = fs::absolute(source.empty() ? fs::path(".") : fs::path(source), ec).lexically_normal();
  p.scenarios = src / "config" / "scenarios";
  p.scene = src / "scenes" / "default.yaml";
  if (!fs::is_directory(p.scenarios, ec))
    throw io::InputError("--source-dir", 0, "",
                         "'" + p.scenarios.string() + "': no such folder (give the source tree with --source-dir)");
}

/// Runs every case with `episervo run`; each run's output lines are printed whole.
void runCases(const ReproducePaths& p, Reproduction& r, std::ostream& out, std::ostream& err) {
  r.results.assign(r.cases.size(), ReproduceCaseResult{});
  std::mutex io_mutex;
  runParallel(r.cases.size(), r.jobs, [&](std::size_t i) {
    const ReproduceCase& c = r.cases[i];
    ReproduceCaseResult& res = r.results[i];
    RunOptions ro;
    ro.scenario_path = (p.scenarios / (c.file + ".yaml")).string();
    ro.overrides = caseOverrides(c, r.quick, p.scene.string());
    ro.out_dir = (p.dir / "runs" / c.name).string();
    ro.progress = false;
    ro.where_to_look = false;  // the index page links every case's products
    std::ostringstream o, e;
    const auto t0 = std::chrono::steady_clock::now();
    res.status = runScenario(ro, o, e, &res.summary, &res.scenario);
    if (res.status == kExitInterrupted) throw Interrupted{};  // the other workers' runs stop too
    res.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    res.ran = res.status == kExitOk;
    if (res.ran && c.group != "depth" && c.plots && !fs::exists(fs::path(ro.out_dir) / "plots" / "path.png")) {
      e << "episervo: reproduce: " << c.name << ": the run's plots were not written\n";
      res.status = kExitFailure;
    }
    std::lock_guard<std::mutex> lock(io_mutex);
    // The run line names its folder where it will be once the whole
    // reproduction is complete.
    std::string line = o.str();
    for (auto at = line.find(p.dir.string()); at != std::string::npos; at = line.find(p.dir.string(), at))
      line.replace(at, p.dir.string().size(), p.final_dir);
    out << "[" << c.name << "] " << line;
    if (!line.empty() && line.back() != '\n') out << "\n";
    err << e.str();
    out.flush();
  });
}

/// Keeping the scene in view: each start's paper's path beside its FOV-aware path, with the room's
/// landmarks (plot-fov.gp).
void drawFovFigures(const ReproducePaths& p, Reproduction& r, std::ostream& err) {
  std::vector<std::array<double, 2>> landmarks;
  try {
    for (const vision::Landmark& l : io::loadScene(p.scene.string()).landmarks)
      landmarks.push_back({l.position[0], l.position[2]});
  } catch (const std::exception& e) {
    err << "episervo: reproduce: " << p.scene.string() << ": " << e.what() << "\n";
  }
  for (const FovComparison& f : fovComparisons()) {
    r.fov_ok[f.prefix] = false;
    const ReproduceCaseResult* aware = r.ran(f.aware);
    if (!aware || !r.ran(f.paper)) {
      r.figure_notes.push_back(f.prefix + ": not drawn (a run failed)");
      continue;
    }
    const sim::Scenario& sc = aware->scenario;
    FovPlotCamera camera;
    camera.image_half_px = 0.5 * sc.camera.image_size_px[0];
    camera.half_fov_deg = std::atan(camera.image_half_px / sc.camera.alphaX()) * common::kRadToDeg;
    camera.ecx_bound_px = camera.image_half_px - sc.controller.smc.fov_margin;
    camera.min_points = sc.epipoles.estimator.min_points;
    try {
      writeFovComparisonPlot({(p.dir / "runs" / f.aware).string(), (p.dir / "runs" / f.paper).string()},
                             {"FOV-aware (controller.fov_aware: true)", "the paper's law (fov_aware: false)"},
                             landmarks, camera, (p.figures / f.prefix).string());
      r.fov_ok[f.prefix] = true;
    } catch (const std::exception& e) {
      err << "episervo: reproduce: " << f.prefix << " figure: " << e.what() << "\n";
      r.figure_notes.push_back(f.prefix + ": not drawn: " + e.what());
    }
  }
}

/// The comparison figures, and Fig. 3 (fig2_c's own time plots, copied).
void drawFigures(const ReproducePaths& p, Reproduction& r, std::ostream& err) {
  for (const ReproduceFigure& g : reproduceFigures()) {
    std::vector<std::string> run_dirs;
    bool all = true;
    for (const auto& m : g.members) {
      all = all && r.ran(m);
      run_dirs.push_back((p.dir / "runs" / m).string());
    }
    r.figure_ok[g.prefix] = false;
    if (!all) {
      r.figure_notes.push_back(g.prefix + ": not drawn (a run failed)");
      continue;
    }
    try {
      writeComparisonPlots(run_dirs, g.members, (p.figures / g.prefix).string());
      r.figure_ok[g.prefix] = true;
    } catch (const std::exception& e) {
      err << "episervo: reproduce: " << g.prefix << " figures: " << e.what() << "\n";
      r.figure_notes.push_back(g.prefix + ": not drawn: " + e.what());
    }
  }
  r.fig3_ok = r.ran("fig2_c") != nullptr;
  for (const char* base : {"states", "inputs"}) {
    for (const char* ext : {".png", ".svg"}) {
      if (!r.fig3_ok) break;
      std::error_code ec;
      const fs::path to = p.figures / ("fig3_" + std::string(base) + ext);
      fs::copy_file(p.dir / "runs" / "fig2_c" / "plots" / (std::string(base) + ext), to,
                    fs::copy_options::overwrite_existing, ec);
      if (ec && std::string(ext) == ".png") {
        err << "episervo: reproduce: " << to.string() << ": " << ec.message() << "\n";
        r.fig3_ok = false;
      }
    }
  }
  if (!r.fig3_ok) r.figure_notes.push_back("fig3: not copied");
  drawFovFigures(p, r, err);
}

bool figureFailure(const Reproduction& r) {
  if (!r.fig3_ok) return true;
  if (std::any_of(r.fov_ok.begin(), r.fov_ok.end(), [](const auto& f) { return !f.second; })) return true;
  return std::any_of(r.figure_ok.begin(), r.figure_ok.end(), [](const auto& f) { return !f.second; });
}

}  // namespace

int runReproduce(const ReproduceOptions& options, std::ostream& out, std::ostream& err) {
  return withExitStatus(err, [&]() -> int {
    const auto t_start = std::chrono::steady_clock::now();
    ReproducePaths paths;
    sourcePaths(options, paths);
    if (options.out_dir.empty()) throw io::InputError("--out", 0, "", "empty output folder");
    // The whole reproduction is one atomic folder: an error or an interruption
    // leaves DIR as it was.
    AtomicOutputDir folder(options.out_dir, "reproduce");
    paths.dir = folder.tempPath();
    paths.final_dir = folder.finalPath();
    paths.figures = paths.dir / "figures";
    std::error_code ec;
    fs::create_directories(paths.dir / "runs", ec);
    if (!ec) fs::create_directories(paths.figures, ec);
    if (ec) throw std::runtime_error("cannot create the folders of '" + paths.dir.string() + "': " + ec.message());
    Reproduction r;
    r.quick = options.quick;
    r.cases = reproduceCases();
    r.jobs = std::min<unsigned>(workerCount(options.jobs), static_cast<unsigned>(r.cases.size()));
    runCases(paths, r, out, err);
    drawFigures(paths, r, err);
    throwIfInterrupted();
    r.total_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
    int shown = 0;
    const std::string report = reproduceReport(r, shown);
    io::writeTextFile((paths.dir / "report.md").string(), report);
    // The index links what exists in the folder: the runs, their pages and the figures (relative links).
    io::writeTextFile((paths.dir / "index.html").string(), reproduceIndexHtml(r, paths.dir.string()));
    bool bad = false, failure = figureFailure(r);
    int n_ok = 0, n_converged = 0;
    for (const auto& res : r.results) {
      if (res.ran && std::string(res.summary.outcome) == "converged") ++n_converged;
      if (res.status == kExitBadInput)
        bad = true;
      else if (res.status != kExitOk)
        failure = true;
      if (res.ran) ++n_ok;
    }
    folder.commit();
    out << "reproduce: " << n_ok << " of " << r.cases.size() << " runs, " << n_converged
        << " converged in x, phi and z (" << r.cases.size() - n_converged << " listed in the report), " << shown
        << " of 4 claims shown, " << fixed(r.total_s, 1) << " s -> "
        << (fs::path(folder.finalPath()) / "report.md").string() << "\n";
    if (bad) return kExitBadInput;
    return failure ? kExitFailure : kExitOk;
  });
}
}  // namespace app
}  // namespace episervo
