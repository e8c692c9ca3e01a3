// Whole runs: sim::Simulation::run on the analytic Fig. 2 case (-3, -8, -30 deg), dt = 10 ms,
// 120 s (12001 periods), reported as a real-time factor: counter `rtf` = simulated seconds per
// wall second (README target with full logging: >= 2000). Each benchmark is registered twice:
// `/real_time` divides by the wall time (the figure to quote on an idle machine), the other by
// the process's CPU time (the figure that survives a loaded machine).
//   - NoLog: the loop and its statistics only (what `episervo sweep` does per trial);
//   - FullLog: plus io::LogWriter writing every row of log.csv to a file in /tmp;
//   - RunCommand: `episervo run` end to end (app::runScenario on config/scenarios/fig2_a.yaml:
//     YAML, resolved config, log.csv, summary.json, atomic output directory in /tmp).
//
//   build/tests/bench/episervo_bench_run [--benchmark_repetitions=5]
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>

#include "episervo/app/run_command.h"
#include "episervo/io/log_csv.h"
#include "episervo/io/scene_yaml.h"
#include "episervo/sim/scenario.h"
#include "episervo/sim/simulation.h"

namespace es = episervo::sim;
namespace eio = episervo::io;
namespace fs = std::filesystem;

namespace {

es::Scenario fig2a() {
  es::Scenario sc;
  sc.name = "fig2_a";
  sc.robot.initial_pose = {-3.0, -8.0, -30.0 * episervo::common::kDegToRad};
  sc.sim.dt_s = 0.01;
  sc.sim.duration_s = 120.0;
  return sc;
}

std::string tempPath(const std::string& name) {
  return (fs::temp_directory_path() / ("episervo_bench_" + std::to_string(::getpid()) + "_" + name)).string();
}

void setCounters(benchmark::State& state, const es::Scenario& sc, long steps) {
  state.counters["rtf"] = benchmark::Counter(sc.sim.duration_s, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["steps_per_s"] = benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsIterationInvariantRate);
}

void BM_Run_Fig2a_NoLog(benchmark::State& state) {
  const es::Scenario sc = fig2a();
  long steps = 0;
  for (auto _ : state) {
    es::Simulation sim(sc);
    const es::RunSummary s = sim.run();
    benchmark::DoNotOptimize(s.final_pose.x);
    steps = s.steps;
  }
  setCounters(state, sc, steps);
}
BENCHMARK(BM_Run_Fig2a_NoLog)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Run_Fig2a_NoLog)->Unit(benchmark::kMillisecond);

void BM_Run_Fig2a_FullLog(benchmark::State& state) {
  const es::Scenario sc = fig2a();
  const std::string path = tempPath("log.csv");
  long steps = 0;
  for (auto _ : state) {
    es::Simulation sim(sc);
    eio::LogWriter log(path);
    const es::RunSummary s = sim.run([&](const es::StepRecord& r) { log.write(r); });
    log.close();
    benchmark::DoNotOptimize(s.final_pose.x);
    steps = s.steps;
  }
  state.counters["log_bytes"] = static_cast<double>(fs::file_size(path));
  fs::remove(path);
  setCounters(state, sc, steps);
}
BENCHMARK(BM_Run_Fig2a_FullLog)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Run_Fig2a_FullLog)->Unit(benchmark::kMillisecond);

void BM_RunCommand_Fig2a(benchmark::State& state) {
  episervo::app::RunOptions options;
  options.scenario_path = std::string(EPISERVO_SOURCE_DIR) + "/config/scenarios/fig2_a.yaml";
  options.out_dir = tempPath("run");
  options.progress = false;
  std::ostringstream out, err;
  for (auto _ : state) {
    out.str("");
    if (episervo::app::runScenario(options, out, err) != episervo::app::kExitOk) {
      state.SkipWithError(("episervo run failed: " + err.str()).c_str());
      break;
    }
  }
  fs::remove_all(options.out_dir);
  setCounters(state, fig2a(), 12001);
}
BENCHMARK(BM_RunCommand_Fig2a)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_RunCommand_Fig2a)->Unit(benchmark::kMillisecond);

}  // namespace

// Estimated epipoles: 30 Hz camera, 100 Hz control, FM_8POINT, the default scene (66 landmarks
// seen from the target, ~55-60 correspondences along the path), no noise, full logging off.
void BM_Run_Fig2a_Estimated(benchmark::State& state) {
  es::Scenario sc = fig2a();
  sc.epipoles.source = es::EpipolesConfig::Source::Estimated;
  sc.camera.rate_hz = 30.0;
  sc.scene = std::string(EPISERVO_SOURCE_DIR) + "/scenes/default.yaml";
  const episervo::vision::Scene scene = eio::loadScene(sc.scene);
  long steps = 0;
  for (auto _ : state) {
    es::Simulation sim(sc, &scene);
    const es::RunSummary s = sim.run();
    benchmark::DoNotOptimize(s.final_pose.x);
    steps = s.steps;
  }
  setCounters(state, sc, steps);
}
BENCHMARK(BM_Run_Fig2a_Estimated)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(2);

// The target case (README, Performance): the estimated fig2_a run with full logging (every row of
// log.csv written to /tmp), the room scene, 30 Hz camera, fm_8point; argument: the pixel noise sigma [px].
// The Simulation is built outside the timing (the start-up: its first camera frame), as summary.json's
// real_time_factor excludes it.
void BM_Run_Fig2a_Estimated_FullLog(benchmark::State& state) {
  es::Scenario sc = fig2a();
  sc.epipoles.source = es::EpipolesConfig::Source::Estimated;
  sc.camera.rate_hz = 30.0;
  sc.camera.noise.sigma_px = static_cast<double>(state.range(0));
  sc.scene = std::string(EPISERVO_SOURCE_DIR) + "/scenes/default.yaml";
  const episervo::vision::Scene scene = eio::loadScene(sc.scene);
  const std::string path = tempPath("estimated_log.csv");
  long steps = 0;
  for (auto _ : state) {
    state.PauseTiming();
    es::Simulation sim(sc, &scene);
    state.ResumeTiming();
    eio::LogWriter log(path);
    const es::RunSummary s = sim.run([&](const es::StepRecord& r) { log.write(r); });
    log.close();
    benchmark::DoNotOptimize(s.final_pose.x);
    steps = s.steps;
  }
  fs::remove(path);
  setCounters(state, sc, steps);
}
BENCHMARK(BM_Run_Fig2a_Estimated_FullLog)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Run_Fig2a_Estimated_FullLog)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
