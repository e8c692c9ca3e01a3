#include "episervo/io/run_command.h"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <memory>

#include "episervo/io/plots.h"
#include "episervo/io/run_images.h"
#include "episervo/io/run_writer.h"
#include "episervo/io/scenario_yaml.h"
#include "episervo/io/scene_yaml.h"
#include "episervo/io/yaml_strict.h"
#include "episervo/sim/epipole_sensor.h"  // lastCorrespondences() for run images
#include "episervo/sim/scenario.h"
#include "episervo/sim/simulation.h"

namespace episervo {
namespace io {

namespace {

/// One-line progress bar on a terminal, redrawn at most every 0.1 s.
class Progress {
public:
  Progress(bool enabled, long total) : enabled_(enabled && isatty(STDERR_FILENO)), total_(total) {}
  void update(long done, double t) {
    if (!enabled_) return;
    const auto now = std::chrono::steady_clock::now();
    if (done + 1 < total_ && now - last_ < std::chrono::milliseconds(100)) return;
    last_ = now;
    const int width = 30;
    const double f = total_ > 0 ? static_cast<double>(done + 1) / static_cast<double>(total_) : 1.0;
    const int filled = static_cast<int>(f * width);
    std::fprintf(stderr, "\r[%.*s%*s] %3d%%  t = %.1f s", filled, "##############################",
                 width - filled, "", static_cast<int>(f * 100.0), t);
    std::fflush(stderr);
  }
  void finish() {
    if (enabled_) std::fprintf(stderr, "\r%60s\r", "");
  }

private:
  bool enabled_;
  long total_;
  std::chrono::steady_clock::time_point last_{};
};

}  // namespace

int withExitStatus(std::ostream& err, const std::function<int()>& body) {
  try {
    return body();
  } catch (const InputError& e) {
    err << "episervo: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const ConfigError& e) {
    err << "episervo: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    err << "episervo: error: " << e.what() << "\n";
    return kExitFailure;
  }
}

int runScenario(const RunOptions& options, std::ostream& out, std::ostream& err, sim::RunSummary* summary_out,
                sim::Scenario* scenario_out) {
  return withExitStatus(err, [&]() -> int {
    KeyOrigins origins;
    const sim::Scenario scenario = loadScenario(options.scenario_path, options.overrides, origins);
    const vision::Scene scene = loadScenarioScene(scenario, origins, options.scenario_path);
    const std::string out_dir =
        options.out_dir.empty() ? (std::filesystem::path("out") / scenario.name).string() : options.out_dir;
    AtomicOutputDir dir(out_dir);
    saveScenario(scenario, dir.file("config.resolved.yaml"));

    const auto start = std::chrono::steady_clock::now();
    std::unique_ptr<sim::Simulation> sim_ptr;
    try {
      sim_ptr = std::make_unique<sim::Simulation>(scenario, scenario.scene.empty() ? nullptr : &scene);
    } catch (const ConfigError& e) {
      throw locateConfigError(e, options.scenario_path, origins);
    }
    sim::Simulation& simulation = *sim_ptr;
    std::unique_ptr<RunImageWriter> images;  // output.images: images/, composites, video.mp4
    if (scenario.output.images != sim::OutputConfig::Images::Off)
      images = std::make_unique<RunImageWriter>(scenario, scene, dir.tempPath(), scenario.scene, err);
    LogWriter log(dir.file("log.csv"));
    Progress progress(options.progress, simulation.stepCount());
    const sim::RunSummary summary = simulation.run([&](const sim::StepRecord& r) {
      log.write(r);
      progress.update(r.step, r.t);
      if (images) images->record(r, simulation.sensor() ? &simulation.sensor()->lastCorrespondences() : nullptr);
    });
    log.close();
    if (images) images->finish();
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    progress.finish();
    writeTextFile(dir.file("summary.json"), summaryJson(summary, wall));
    if (scenario.output.plots) {
      // The run is complete: a plot failure (e.g. no gnuplot) is a warning, not a lost run.
      try {
        writeRunPlots(dir.tempPath(), PlotOptions());
      } catch (const std::exception& e) {
        err << "episervo: warning: no plots: " << e.what() << "\n";
      }
    }
    dir.commit();

    out << scenario.name << ": " << (summary.converged ? "converged" : "did not converge")
        << ", final (x, z, phi) = (" << summary.final_pose.x << " m, " << summary.final_pose.z << " m, "
        << summary.final_pose.phi * 180.0 / M_PI << " deg), " << summary.steps << " steps in " << wall
        << " s -> " << dir.finalPath() << "\n";
    if (summary_out) *summary_out = summary;
    if (scenario_out) *scenario_out = scenario;
    return kExitOk;
  });
}

}  // namespace io
}  // namespace episervo
