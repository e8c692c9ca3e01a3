// Cost of one epipole estimate, per method and number of correspondences (sigma = 0.5 px).
//
//   build-vision/tests/bench/bench_estimator [--benchmark_filter=Essential]
//
// Each benchmark cycles over 16 prepared frames (random non-planar scene, robot 8-20 m
// behind the target looking at it, exactly N correspondences, sigma = 0.5 px on the current
// points). Counters: accepted = fraction of accepted estimates, err_deg_med, err_deg_max = direction
// error of the current epipole, atan(ecx / alpha) modulo pi, median and max over the
// accepted frames.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "episervo/geometry/epipoles.h"
#include "episervo/common/random.h"
#include "episervo/vision/camera.h"
#include "episervo/vision/epipole_estimator.h"

namespace ev = episervo::vision;
namespace eg = episervo::geometry;

namespace {

constexpr double kAlpha = 600.0;
constexpr double kDeg = M_PI / 180.0;

struct Frame {
  eg::Pose2 pose;
  ev::Correspondences matches;
};

/// 16 frames of exactly n correspondences each.
std::vector<Frame> makeFrames(std::size_t n, std::uint64_t seed) {
  const ev::CameraModel camera(kAlpha, kAlpha, 640, 480);
  episervo::common::Random rng(seed, n);
  std::vector<Frame> frames(16);
  for (Frame& f : frames) {
    f.pose.x = rng.uniform(-6.0, 6.0);
    f.pose.z = rng.uniform(-20.0, -8.0);
    f.pose.phi = std::atan2(f.pose.x, -f.pose.z) + rng.uniform(-15.0, 15.0) * kDeg;
    // Draw landmarks until n of them are seen in both images.
    ev::Scene scene;
    ev::ImagePoints current, target;
    while (true) {
      scene.landmarks.push_back({{rng.uniform(-5.0, 5.0), rng.uniform(-2.0, 0.5), rng.uniform(2.0, 14.0)}, {1, 0, 0}});
      ev::projectLandmarks(scene, eg::Pose2{}, camera, target);
      ev::projectLandmarks(scene, f.pose, camera, current);
      ev::matchCorrespondences(current, target, f.matches);
      if (f.matches.size() == n) break;
      if (f.matches.size() < scene.landmarks.size()) scene.landmarks.pop_back();  // keep only useful ones
    }
    ev::corruptCurrentPoints(f.matches, {0.5, 0.0}, camera, rng);
  }
  return frames;
}

void BM_Estimate(benchmark::State& state, const std::string& method) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const std::vector<Frame> frames = makeFrames(n, 42);
  const ev::CameraModel camera(kAlpha, kAlpha, 640, 480);
  ev::EstimatorOptions options;
  options.method = method;
  options.ransac_threshold_px = 1.5;  // 3 sigma
  ev::EpipoleEstimator estimator(options);
  ev::EpipoleEstimate estimate;
  std::size_t i = 0, calls = 0, accepted = 0;
  std::vector<double> errors(frames.size(), -1.0);  // per frame (deterministic estimator)
  for (auto _ : state) {
    const Frame& f = frames[i++ % frames.size()];
    const ev::EstimatorStats stats = estimator.estimate(f.matches, camera, estimate);
    // (The call has side effects on `estimate`; no DoNotOptimize on a double lvalue: with
    // benchmark 1.7 and GCC its "+r,m" constraint can corrupt the value.)
    benchmark::ClobberMemory();
    ++calls;
    if (stats.accepted()) {
      ++accepted;
      const double truth = eg::analyticEpipoles(f.pose, kAlpha).ecx;
      const double d = std::atan(estimate.epipoles.ecx / kAlpha) - std::atan(truth / kAlpha);
      errors[(i - 1) % frames.size()] = std::fabs(eg::wrapAngle(2.0 * d) / 2.0) / kDeg;  // modulo pi
    }
  }
  state.counters["accepted"] = static_cast<double>(accepted) / static_cast<double>(calls);
  std::vector<double> seen;
  for (double e : errors)
    if (e >= 0.0) seen.push_back(e);
  std::sort(seen.begin(), seen.end());
  state.counters["err_deg_med"] = seen.empty() ? -1.0 : seen[seen.size() / 2];
  state.counters["err_deg_max"] = seen.empty() ? -1.0 : seen.back();
  state.SetItemsProcessed(static_cast<std::int64_t>(calls));
}

}  // namespace

BENCHMARK_CAPTURE(BM_Estimate, Fm8Point, "fm_8point")->Arg(20)->Arg(60)->Arg(200)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Estimate, FmRansac, "fm_ransac")->Arg(20)->Arg(60)->Arg(200)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Estimate, UsacMagsac, "usac_magsac")->Arg(20)->Arg(60)->Arg(200)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Estimate, UsacAccurate, "usac_accurate")->Arg(20)->Arg(60)->Arg(200)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Estimate, Essential, "essential")->Arg(20)->Arg(60)->Arg(200)->Unit(benchmark::kMicrosecond);

// Projection of a scene of n landmarks into the current camera (ViSP vpPoint per landmark,
// visibility tests) and matching with the target points: the image side of one camera frame.
void BM_ProjectAndMatch(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const ev::CameraModel camera(kAlpha, kAlpha, 640, 480);
  episervo::common::Random rng(7, n);
  ev::Scene scene;
  for (std::size_t i = 0; i < n; ++i)
    scene.landmarks.push_back({{rng.uniform(-5.0, 5.0), rng.uniform(-2.0, 0.5), rng.uniform(2.0, 14.0)}, {1, 0, 0}});
  ev::ImagePoints target, current;
  ev::projectLandmarks(scene, eg::Pose2{}, camera, target);
  ev::Correspondences matches;
  const eg::Pose2 pose{-3.0, -8.0, -20.0 * kDeg};
  for (auto _ : state) {
    ev::projectLandmarks(scene, pose, camera, current);
    ev::matchCorrespondences(current, target, matches);
    benchmark::ClobberMemory();
  }
  state.counters["matched"] = static_cast<double>(matches.size());
}
BENCHMARK(BM_ProjectAndMatch)->Arg(20)->Arg(60)->Arg(200)->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
