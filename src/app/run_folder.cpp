#include "episervo/app/run_folder.h"

#include <chrono>
#include <cstdio>
#include <memory>
#include <optional>

#include "episervo/app/atomic_output_dir.h"
#include "episervo/app/feature_camera.h"
#include "episervo/app/interrupt.h"
#include "episervo/app/plots.h"
#include "episervo/app/progress.h"
#include "episervo/app/run_images.h"
#include "episervo/app/run_page.h"
#include "episervo/io/files.h"
#include "episervo/io/log_csv.h"
#include "episervo/io/scenario_yaml.h"
#include "episervo/io/summary_json.h"
#include "episervo/sim/simulation.h"

namespace episervo {
namespace app {

namespace {

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// The simulation alone: no folder, no products (a sweep trial without --keep-runs). wall_time_s: the
/// loop alone (Simulation::run), as in runToFolder().
RunResult runWithoutFolder(const sim::Scenario& scenario, const vision::Scene& scene) {
  sim::Simulation simulation(scenario, scenario.scene.empty() ? nullptr : &scene, renderedFeatureCameras());
  RunResult result;
  const auto start = std::chrono::steady_clock::now();
  result.summary = simulation.run([](const sim::StepRecord&) { throwIfInterrupted(); });
  result.wall_time_s = secondsSince(start);
  return result;
}

}  // namespace

RunResult runToFolder(const sim::Scenario& scenario, const vision::Scene& scene, const std::string& out_dir,
                      const RunProducts& products, std::ostream& warnings) {
  if (out_dir.empty()) return runWithoutFolder(scenario, scene);
  AtomicOutputDir dir(out_dir, "run");
  io::saveScenario(scenario, dir.file("config.resolved.yaml"));

  sim::Simulation simulation(scenario, scenario.scene.empty() ? nullptr : &scene, renderedFeatureCameras());
  std::unique_ptr<RunImageWriter> images;  // output.images: images/, composites, video.mp4, index.html
  std::unique_ptr<RunPage> page;
  if (products.images && scenario.output.images != sim::OutputConfig::Images::Off) {
    images = openRunImageWriter(scenario, scene, dir.tempPath(), scenario.scene, warnings);
    page = std::make_unique<RunPage>(scenario, simulation.stepCount());
  }
  io::LogWriter log(dir.file("log.csv"));
  Progress progress(products.progress, "", static_cast<std::size_t>(simulation.stepCount()), false);
  RunResult result;
  // wall_time_s (and summary.json's real_time_factor): the loop alone, every step with its log row (and
  // its image, when on) to the log's close; not the start-up (loading, the Simulation's construction and
  // its first camera frame, the renderer's set-up) nor the video's encoding or the plots.
  const auto start = std::chrono::steady_clock::now();
  result.summary = simulation.run([&](const sim::StepRecord& r) {
    throwIfInterrupted();  // once per control period: SIGINT, SIGTERM (the
                           // temporary folder goes with the unwinding)
    log.write(r);
    progress.update(static_cast<std::size_t>(r.step + 1), [&](std::size_t done) {
      char text[64];
      std::snprintf(text, sizeof text, "%3d%%  t = %.1f s", static_cast<int>(100 * done / simulation.stepCount()), r.t);
      return std::string(text);
    });
    if (images) images->record(r, simulation.source().lastCorrespondences());
    if (page) page->record(r);
  });
  log.close();
  result.wall_time_s = secondsSince(start);
  if (images) images->finish();
  progress.finish();
  io::writeTextFile(dir.file("summary.json"), io::summaryJson(result.summary, result.wall_time_s));
  if (products.plots && scenario.output.plots) {
    // The run is complete: a plot failure (e.g. no gnuplot) is a warning, not a lost run.
    try {
      writeRunPlots(dir.tempPath(), PlotOptions());
    } catch (const std::exception& e) {
      throwIfInterrupted();  // gnuplot ended by the same Ctrl-C: no warning, the
                             // run is interrupted
      warnings << "episervo: warning: no plots: " << e.what() << "\n";
    }
  }
  if (page) page->write(dir.tempPath(), result.summary, result.wall_time_s, *images);  // after plots/: it links them
  throwIfInterrupted();
  dir.commit();
  result.folder = dir.finalPath();
  return result;
}

}  // namespace app
}  // namespace episervo
