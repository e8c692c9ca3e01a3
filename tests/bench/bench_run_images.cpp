// A whole `episervo run` with images on: per output frame, an OSMesa render at 640 x 480, the
// annotated composite (1120 x 480), two PNG writes and (optionally) an H.264 video frame. Reported
// as the real-time factor (simulated time / wall time of the whole run, set-up included) and
// the wall time per output frame; the same run with images off is the baseline.
//   build/tests/bench/episervo_bench_run_images
#include <benchmark/benchmark.h>

#include <chrono>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "episervo/app/run_command.h"

namespace {

namespace fs = std::filesystem;

const std::string kSource = EPISERVO_SOURCE_DIR;

/// One run of fig2_c with the default scene for \p duration_s, with extra \p sets.
double runOnce(double duration_s, const std::vector<std::string>& sets) {
  episervo::app::RunOptions o;
  o.scenario_path = kSource + "/config/scenarios/fig2_c.yaml";
  o.overrides = {"scene=" + kSource + "/scenes/default.yaml", "sim.duration_s=" + std::to_string(duration_s)};
  o.overrides.insert(o.overrides.end(), sets.begin(), sets.end());
  o.out_dir = (fs::temp_directory_path() / "episervo_bench_run_images").string();
  o.progress = false;
  std::ostringstream out, err;
  const auto t0 = std::chrono::steady_clock::now();
  const int status = episervo::app::runScenario(o, out, err);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (status != 0) throw std::runtime_error("episervo run failed: " + err.str());
  return wall;
}

/// Args: {duration [s], every_n (0 = images off), video (0/1), estimated (0/1)}.
void BM_RunWithImages(benchmark::State& state) {
  const double duration = static_cast<double>(state.range(0));
  const long every_n = state.range(1);
  std::vector<std::string> sets;
  if (every_n > 0) {
    sets = {"output.images=every_n", "output.images_every_n=" + std::to_string(every_n),
            std::string("output.video=") + (state.range(2) ? "true" : "false")};
  }
  if (state.range(3)) sets.push_back("epipoles.source=estimated");
  const long steps = static_cast<long>(duration / 0.01 + 1e-9) + 1;
  const long frames = every_n > 0 ? (steps - 1) / every_n + 1 : 0;
  double wall = 0.0;
  long runs = 0;
  for (auto _ : state) {
    wall += runOnce(duration, sets);
    ++runs;
  }
  wall /= static_cast<double>(runs);
  state.counters["real_time_factor"] = duration / wall;
  state.counters["frames"] = static_cast<double>(frames);
  if (frames > 0) state.counters["ms_per_frame"] = 1e3 * wall / static_cast<double>(frames);
  fs::remove_all(fs::temp_directory_path() / "episervo_bench_run_images");
}
// 20 s of fig2_c (2001 control periods at 10 ms):
//   images off; 1 frame / 10 periods (10 fps, 201 frames) with and without video;
//   1 frame / 100 periods (21 frames); the same 10 fps with estimated epipoles.
BENCHMARK(BM_RunWithImages)
    ->ArgNames({"duration_s", "every_n", "video", "estimated"})
    ->Args({20, 0, 0, 0})
    ->Args({20, 10, 1, 0})
    ->Args({20, 10, 0, 0})
    ->Args({20, 100, 1, 0})
    ->Args({20, 10, 1, 1})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->Repetitions(2)
    ->ReportAggregatesOnly(false);

}  // namespace

BENCHMARK_MAIN();
