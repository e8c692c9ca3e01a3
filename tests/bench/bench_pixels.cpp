// epipoles.source: images (README, Pixels in the loop; Performance): the cost of the loop at 640 x 480 on the
// textured room. BM_ImagesFrame: one camera frame along the Fig. 2 a path, by stage (render with the grey
// conversion, detect and describe, match; the depth check is evaluation and timed apart) plus the estimator
// (planar_ransac). BM_ImagesRun: the whole closed loop (Simulation::run, 30 Hz camera, 100 Hz control) for
// 10 s of the Fig. 2 a scenario: its real-time factor is simulated time / wall time (counter `rt_factor`; the
// issue's measure, 2 cores) and simulated time / the process's CPU time, every thread (`rt_factor_cpu`: the
// renderer's threads included). Both benchmarks report the process's CPU time (MeasureProcessCPUTime).
#include <benchmark/benchmark.h>

#include <cmath>
#include <ctime>
#include <string>

#include "episervo/app/feature_camera.h"
#include "episervo/io/scenario_yaml.h"
#include "episervo/io/scene_yaml.h"
#include "episervo/sim/simulation.h"
#include "episervo/vision/epipole_estimator.h"

namespace {

namespace es = episervo;
const std::string kSource = EPISERVO_SOURCE_DIR;

es::sim::Scenario scenario(int detector) {
  es::sim::Scenario sc = es::io::loadScenario(kSource + "/config/pixels/fig2_a_images.yaml");
  sc.features.detector = static_cast<es::vision::FeatureDetector>(detector);
  return sc;
}

void BM_ImagesFrame(benchmark::State& state) {
  const es::sim::Scenario sc = scenario(static_cast<int>(state.range(0)));
  const es::vision::Scene scene = es::io::loadScene(sc.scene);
  auto camera = es::app::makeRenderedFeatureCamera(sc, scene);
  const es::vision::CameraModel K(sc.believedAlphaX(), sc.believedAlphaX(), sc.camera.image_size_px[0],
                                  sc.camera.image_size_px[1]);
  es::vision::EpipoleEstimator estimator(sc.epipoles.estimator);
  es::vision::EpipoleEstimate e;
  es::vision::Correspondences m;
  es::sim::FeatureFrameStats st;
  double render = 0, detect = 0, match = 0, check = 0, estimate = 0, matches = 0;
  long k = 0;
  for (auto _ : state) {
    // Along the straight line from the Fig. 2 a start towards the target, 100 poses.
    const double s = static_cast<double>(k % 100) / 100.0;
    camera->match(es::geometry::Pose2{-3.0 * (1 - s), -8.0 * (1 - s) - 0.5 * s, -0.5236 * (1 - s)}, m, st);
    const double t0 = camera->now();
    benchmark::DoNotOptimize(estimator.estimate(m, K, e));
    estimate += 1e3 * (camera->now() - t0);
    render += st.render_ms, detect += st.detect_ms, match += st.match_ms, check += st.check_ms;
    matches += st.matches;
    ++k;
  }
  const double n = static_cast<double>(k);
  state.counters["render_ms"] = render / n;
  state.counters["detect_ms"] = detect / n;
  state.counters["match_ms"] = match / n;
  state.counters["estimate_ms"] = estimate / n;
  state.counters["check_ms"] = check / n;
  state.counters["matches"] = matches / n;
}
BENCHMARK(BM_ImagesFrame)
    ->ArgName("detector")
    ->Arg(0)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(100)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

void BM_ImagesRun(benchmark::State& state) {
  es::sim::Scenario sc = scenario(0);
  sc.sim.duration_s = 10.0;
  const es::vision::Scene scene = es::io::loadScene(sc.scene);
  double cpu_s = 0.0;
  for (auto _ : state) {
    state.PauseTiming();
    es::sim::Simulation sim(sc, &scene, es::app::renderedFeatureCameras());
    state.ResumeTiming();
    const std::clock_t c0 = std::clock();  // the process's CPU time, all threads
    benchmark::DoNotOptimize(sim.run());
    cpu_s += static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
  }
  const double simulated = sc.sim.duration_s * static_cast<double>(state.iterations());
  state.counters["rt_factor"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);  // / wall time
  state.counters["rt_factor_cpu"] = simulated / cpu_s;
}
BENCHMARK(BM_ImagesRun)->Unit(benchmark::kMillisecond)->Iterations(2)->MeasureProcessCPUTime()->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
