// Rendering cost per frame: OSMesa (llvmpipe) at 640 x 480 of a scene like the default one
// (floor, walls, boxes, 40 landmarks), PNG writing, and the annotated composite frame.
//   build-release/tests/bench/episervo_bench_render --benchmark_min_time=2
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <visp3/io/vpImageIo.h>

#include "episervo/geometry/pose.h"
#include "episervo/render/composite.h"
#include "episervo/render/osmesa_renderer.h"
#include "render_fixtures.h"  // demoScene(), vispProject()

namespace {

namespace geometry = episervo::geometry;
namespace render = episervo::render;
namespace vision = episervo::vision;

const vpCameraParameters kCamera(800.0, 800.0, 320.0, 240.0);

vision::Scene benchScene() { return render::testing::demoScene(std::string(EPISERVO_SOURCE_DIR) + "/scenes/textures"); }

/// Poses along a path toward the target, so the view changes from frame to frame.
geometry::Pose2 poseAt(std::int64_t k) {
  const double s = (k % 100) / 100.0;
  return geometry::Pose2{-3.0 * (1.0 - s), -8.0 * (1.0 - s), -0.52 * (1.0 - s)};
}

void BM_OsmesaRender(benchmark::State& state) {
  const unsigned int W = static_cast<unsigned int>(state.range(0)), H = static_cast<unsigned int>(state.range(1));
  const vpCameraParameters cam(1.25 * W, 1.25 * W, 0.5 * W, 0.5 * H);
  render::OsmesaRenderer renderer(benchScene(), cam, W, H);
  vpImage<vpRGBa> image(H, W);
  std::int64_t k = 0;
  for (auto _ : state) {
    renderer.render(poseAt(k++), image);
    benchmark::DoNotOptimize(image.bitmap);
  }
  state.SetLabel(renderer.glRenderer());
}
BENCHMARK(BM_OsmesaRender)->Args({320, 240})->Args({640, 480})->Unit(benchmark::kMillisecond);

void BM_OsmesaRenderAndWritePng(benchmark::State& state) {
  render::OsmesaRenderer renderer(benchScene(), kCamera, 640, 480);
  vpImage<vpRGBa> image(480, 640);
  std::int64_t k = 0;
  for (auto _ : state) {
    renderer.render(poseAt(k++), image);
    vpImageIo::write(image, "/tmp/episervo_bench_render.png");
  }
}
BENCHMARK(BM_OsmesaRenderAndWritePng)->Unit(benchmark::kMillisecond);

void BM_WritePng(benchmark::State& state) {
  render::OsmesaRenderer renderer(benchScene(), kCamera, 640, 480);
  const vpImage<vpRGBa> image = renderer.render(poseAt(30));
  for (auto _ : state) vpImageIo::write(image, "/tmp/episervo_bench_render.png");
}
BENCHMARK(BM_WritePng)->Unit(benchmark::kMillisecond);

void BM_ComposeFrame(benchmark::State& state) {
  const vision::Scene scene = benchScene();
  render::OsmesaRenderer renderer(scene, kCamera, 640, 480);
  const geometry::Pose2 pose = poseAt(40);
  const vpImage<vpRGBa> view = renderer.render(pose);
  render::ViewAnnotation a;
  const vpHomogeneousMatrix cMw = geometry::worldPoseInCamera(pose);
  for (const vision::Landmark& lm : scene.landmarks) {
    double u = 0.0, v = 0.0, ut = 0.0, vt = 0.0;
    render::testing::vispProject(kCamera, cMw, lm.position, u, v);
    render::testing::vispProject(kCamera, vpHomogeneousMatrix(), lm.position, ut, vt);
    a.current_points.push_back({u, v});
    a.target_points.push_back({ut, vt});
  }
  a.current_epipole = render::ImageEpipole::atPixel(-150.0, 240.0);
  a.law = "decoupling (14)";
  a.time_s = 12.3;
  std::vector<geometry::Pose2> path;
  for (int k = 0; k <= 40; ++k) path.push_back(poseAt(k));
  const render::MapBounds bounds = render::mapBounds(scene, {path.front()});
  if (state.range(0) == 0) {  // the free function: fonts and buffers built per call
    for (auto _ : state) {
      vpImage<vpRGBa> frame = render::composeFrame(view, a, scene, path, pose, bounds);
      benchmark::DoNotOptimize(frame.bitmap);
    }
  } else {  // a FrameComposer kept across frames
    render::FrameComposer composer;
    for (auto _ : state) benchmark::DoNotOptimize(composer.compose(view, a, scene, path, pose, bounds).bitmap);
  }
}
BENCHMARK(BM_ComposeFrame)->ArgName("reused_composer")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_NullRender(benchmark::State& state) {
  render::NullRenderer renderer(640, 480);
  vpImage<vpRGBa> image(480, 640);
  for (auto _ : state) {
    renderer.render(poseAt(0), image);
    benchmark::DoNotOptimize(image.bitmap);
  }
}
BENCHMARK(BM_NullRender)->Unit(benchmark::kMicrosecond);

void BM_OsmesaConstruct(benchmark::State& state) {
  const vision::Scene scene = benchScene();
  for (auto _ : state) {
    render::OsmesaRenderer renderer(scene, kCamera, 640, 480);
    benchmark::DoNotOptimize(&renderer);
  }
}
BENCHMARK(BM_OsmesaConstruct)->Unit(benchmark::kMillisecond)->Iterations(10);

}  // namespace

BENCHMARK_MAIN();
