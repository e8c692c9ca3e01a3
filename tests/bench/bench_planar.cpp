// Cost of the planar-motion estimator: the pure solvers (planar_fundamental.h) and the whole
// EpipoleEstimator::estimate per frame, next to fm_8point, on the room scene; and the near-goal hand-over's
// reconstruction (once per run) and resection (per frame), vision/planar_reconstruction.h.
//
//   build/tests/bench/bench_planar [--benchmark_filter=Ransac]
//
// 16 prepared frames: the room scene (scenes/default.yaml's landmarks), the paper's camera, robot
// poses x in [-3, 3] m, z in [-12, -2] m looking at the target within +-10 deg, sigma = 1 px on both
// images; state.range(0) = outlier percentage of the current points. Counter `points`: mean number of
// correspondences per frame (55-66 here: the issue #16 target is stated at 60 points).
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "../unit/vision/scene_landmarks.h"
#include "../unit/vision/vision_fixtures.h"
#include "episervo/common/random.h"
#include "episervo/geometry/epipoles.h"
#include "episervo/vision/camera.h"
#include "episervo/vision/epipole_estimator.h"
#include "episervo/vision/planar_fundamental.h"
#include "episervo/vision/planar_reconstruction.h"
#include "episervo/vision/scene_refinement.h"

namespace ev = episervo::vision;
namespace eg = episervo::geometry;
using ev::testing::kAlpha;
using ev::testing::kDeg;

namespace {

struct Frame {
  ev::Correspondences matches;                   // absolute pixels
  std::vector<Eigen::Vector2d> current, target;  // centred pixels
  ev::PlanarPoints points() const { return {current.data(), target.data(), current.size()}; }
};

std::vector<Frame> makeFrames(int outlier_percent) {
  const ev::CameraModel camera = ev::testing::paperCamera();
  ev::Scene scene;
  for (const auto& p : ev::testing::defaultSceneLandmarks()) scene.landmarks.push_back({{p[0], p[1], p[2]}, {1, 0, 0}});
  episervo::common::Random rng(42, static_cast<std::uint64_t>(outlier_percent));
  ev::ImagePoints target_image, current_image;
  ev::projectLandmarks(scene, eg::Pose2{}, camera, target_image);
  std::vector<Frame> frames(16);
  for (Frame& f : frames) {
    eg::Pose2 pose;
    pose.x = rng.uniform(-3.0, 3.0);
    pose.z = rng.uniform(-12.0, -2.0);
    pose.phi = std::atan2(pose.x, -pose.z) + rng.uniform(-10.0, 10.0) * kDeg;
    ev::projectLandmarks(scene, pose, camera, current_image);
    ev::matchCorrespondences(current_image, target_image, f.matches);
    ev::addPixelNoise(f.matches.target, 1.0, rng);
    ev::corruptCurrentPoints(f.matches, {1.0, outlier_percent / 100.0}, camera, rng);
    for (std::size_t i = 0; i < f.matches.size(); ++i) {
      f.current.push_back(camera.toCentred(f.matches.current[i]));
      f.target.push_back(camera.toCentred(f.matches.target[i]));
    }
  }
  return frames;
}

double meanPoints(const std::vector<Frame>& frames) {
  double n = 0.0;
  for (const Frame& f : frames) n += static_cast<double>(f.current.size());
  return n / static_cast<double>(frames.size());
}

void BM_PlanarLinear(benchmark::State& state) {
  const std::vector<Frame> frames = makeFrames(0);
  ev::PlanarFundamental model;
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(ev::fitPlanarLinear(frames[i++ % frames.size()].points(), model));
    benchmark::ClobberMemory();
  }
  state.counters["points"] = meanPoints(frames);
}
BENCHMARK(BM_PlanarLinear)->Unit(benchmark::kMicrosecond);

// The `planar` estimator's fit: linear, then the Sampson refinement (3 reweighted passes, Gauss-Newton).
void BM_PlanarLinearRefined(benchmark::State& state) {
  const std::vector<Frame> frames = makeFrames(0);
  ev::PlanarFundamental model;
  ev::PlanarWorkspace workspace;
  std::size_t i = 0;
  for (auto _ : state) {
    const ev::PlanarPoints points = frames[i++ % frames.size()].points();
    if (ev::fitPlanarLinear(points, model)) benchmark::DoNotOptimize(ev::refinePlanarSampson(points, model, workspace));
    benchmark::ClobberMemory();
  }
  state.counters["points"] = meanPoints(frames);
}
BENCHMARK(BM_PlanarLinearRefined)->Unit(benchmark::kMicrosecond);

// The `planar_ransac` estimator's fit (threshold 3 px = 3 sigma, cheirality with the true K).
void BM_PlanarRansac(benchmark::State& state) {
  const std::vector<Frame> frames = makeFrames(static_cast<int>(state.range(0)));
  ev::PlanarRansacOptions options;
  options.threshold_px = 3.0;
  options.cheirality = {kAlpha, kAlpha};
  ev::PlanarWorkspace workspace;
  ev::PlanarFundamental model;
  std::size_t i = 0;
  double iterations = 0.0, calls = 0.0;
  for (auto _ : state) {
    const ev::PlanarRansacStats stats =
        ev::ransacPlanar(frames[i++ % frames.size()].points(), options, workspace, model);
    iterations += stats.iterations;
    calls += 1.0;
    benchmark::ClobberMemory();
  }
  state.counters["points"] = meanPoints(frames);
  state.counters["samples"] = iterations / calls;
}
BENCHMARK(BM_PlanarRansac)->Arg(0)->Arg(20)->Unit(benchmark::kMicrosecond);

// The whole estimate (fit, epipoles, residual gate, degeneracy test, branch) per frame.
void BM_Estimate(benchmark::State& state, const char* method) {
  const std::vector<Frame> frames = makeFrames(static_cast<int>(state.range(0)));
  const ev::CameraModel camera = ev::testing::paperCamera();
  ev::EstimatorOptions options;
  options.method = method;
  options.ransac_threshold_px = 3.0;
  ev::EpipoleEstimator estimator(options);
  ev::EpipoleEstimate estimate;
  std::size_t i = 0;
  double accepted = 0.0, calls = 0.0;
  for (auto _ : state) {
    accepted += estimator.estimate(frames[i++ % frames.size()].matches, camera, estimate).accepted();
    calls += 1.0;
    benchmark::ClobberMemory();
  }
  state.counters["points"] = meanPoints(frames);
  state.counters["accepted"] = accepted / calls;
}
BENCHMARK_CAPTURE(BM_Estimate, Planar, "planar")->Arg(0)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Estimate, PlanarRansac, "planar_ransac")->Arg(0)->Arg(20)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Estimate, Fm8Point, "fm_8point")->Arg(0)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Estimate, UsacAccurate, "usac_accurate")->Arg(0)->Arg(20)->Unit(benchmark::kMicrosecond);

// The near-goal hand-over's cost (sim/resection_handover.h): the reconstruction of (initial, target) once per run,
// and the resection of the current camera per frame, on the room from the Fig. 2 start (-3, -8, -30 deg) reached
// 0.2-3 m from the target (z in [-3, -0.2] m, x in [-0.1, 0.1] m, phi within 5 deg), sigma = 1 px on every image;
// warm start 1 cm and 0.5 deg off the true pose (the last accepted pose, a frame earlier). state.range(0) = outlier
// percentage of the current points.
struct ResectionRig {
  ev::CameraModel camera = ev::testing::paperCamera();
  ev::Scene scene;
  ev::Correspondences initial_pair;
  std::vector<ev::Correspondences> frames;
  std::vector<eg::Pose2> poses;
  double d0 = 0.0;
  explicit ResectionRig(int outlier_percent) {
    for (const auto& p : ev::testing::defaultSceneLandmarks())
      scene.landmarks.push_back({{p[0], p[1], p[2]}, {1, 0, 0}});
    episervo::common::Random rng(7, static_cast<std::uint64_t>(outlier_percent));
    ev::ImagePoints target_image, image;
    ev::projectLandmarks(scene, eg::Pose2{}, camera, target_image);
    const eg::Pose2 start{-3.0, -8.0, -30.0 * kDeg};
    d0 = std::hypot(start.x, start.z);
    ev::projectLandmarks(scene, start, camera, image);
    ev::matchCorrespondences(image, target_image, initial_pair);
    ev::addPixelNoise(initial_pair.target, 1.0, rng);
    ev::addPixelNoise(initial_pair.current, 1.0, rng);
    for (int k = 0; k < 16; ++k) {
      const eg::Pose2 pose{rng.uniform(-0.1, 0.1), rng.uniform(-3.0, -0.2), rng.uniform(-5.0, 5.0) * kDeg};
      ev::projectLandmarks(scene, pose, camera, image);
      ev::Correspondences f;
      ev::matchCorrespondences(image, target_image, f);
      ev::corruptCurrentPoints(f, {1.0, outlier_percent / 100.0}, camera, rng);
      frames.push_back(f);
      poses.push_back(pose);
    }
  }
};

void BM_Reconstruction(benchmark::State& state) {
  const ResectionRig rig(0);
  ev::ReconstructionOptions options;
  ev::Reconstruction out;
  double points = 0.0;
  for (auto _ : state) {
    points = static_cast<double>(ev::reconstructPlanar(rig.initial_pair, rig.camera, options, out).triangulated);
    benchmark::ClobberMemory();
  }
  state.counters["points"] = points;
}
BENCHMARK(BM_Reconstruction)->Unit(benchmark::kMicrosecond);

void BM_Resection(benchmark::State& state) {
  const ResectionRig rig(static_cast<int>(state.range(0)));
  ev::Reconstruction scene;
  if (!ev::reconstructPlanar(rig.initial_pair, rig.camera, ev::ReconstructionOptions{}, scene).accepted()) {
    state.SkipWithError("reconstruction refused");
    return;
  }
  ev::PlanarResection resection;
  const ev::ResectionOptions options;
  std::size_t i = 0;
  double accepted = 0.0, calls = 0.0, points = 0.0;
  for (auto _ : state) {
    const std::size_t k = i++ % rig.frames.size();
    eg::Pose2 pose{(rig.poses[k].x + 0.01) / rig.d0, (rig.poses[k].z + 0.01) / rig.d0, rig.poses[k].phi + 0.5 * kDeg};
    const ev::ResectionStats st =
        resection.resect(scene, rig.frames[k].ids, rig.frames[k].current, rig.camera, options, pose);
    accepted += st.accepted();
    calls += 1.0;
    points += static_cast<double>(rig.frames[k].size());
    benchmark::ClobberMemory();
  }
  state.counters["points"] = points / calls;
  state.counters["accepted"] = accepted / calls;
}
BENCHMARK(BM_Resection)->Arg(0)->Arg(20)->Unit(benchmark::kMicrosecond);

// The hand-over's bundle adjustment (vision/scene_refinement.h) over one run: the scene from the rig's (initial,
// target) pair, then state.range(0) keyframes on the straight path from (-3, -8, -30 deg) to the goal, each at 0.8 of
// the last one's distance (the refinement's spacing), sigma = 1 px, each given at its true pose; every keyframe runs
// one refinement (4 Levenberg-Marquardt iterations). Time per run, with the scene's copy and the reset; counter
// `per_refinement` [us] and the observations of the last refinement.
void BM_SceneRefinement(benchmark::State& state) {
  const ResectionRig rig(0);
  const int keyframes = static_cast<int>(state.range(0));
  ev::Reconstruction reconstructed;
  if (!ev::reconstructPlanar(rig.initial_pair, rig.camera, ev::ReconstructionOptions{}, reconstructed).accepted()) {
    state.SkipWithError("reconstruction refused");
    return;
  }
  const eg::Pose2 start{-3.0, -8.0, -30.0 * kDeg};
  episervo::common::Random rng(9, 0);
  ev::ImagePoints target_image, image;
  ev::projectLandmarks(rig.scene, eg::Pose2{}, rig.camera, target_image);
  std::vector<ev::Correspondences> frames;
  std::vector<eg::Pose2> poses;
  for (int k = 1; k <= keyframes; ++k) {
    const double r = std::pow(0.8, k);
    const eg::Pose2 pose{r * start.x, r * start.z, r * start.phi};
    ev::projectLandmarks(rig.scene, pose, rig.camera, image);
    ev::Correspondences f;
    ev::matchCorrespondences(image, target_image, f);
    ev::corruptCurrentPoints(f, {1.0, 0.0}, rig.camera, rng);
    frames.push_back(f);
    poses.push_back({pose.x / rig.d0, pose.z / rig.d0, pose.phi});
  }
  ev::RefinementOptions options;
  options.keyframes = keyframes;
  ev::SceneRefinement refinement;
  double observations = 0.0;
  for (auto _ : state) {
    ev::Reconstruction scene = reconstructed;
    refinement.reset(options, rig.initial_pair, target_image.size());
    for (std::size_t k = 0; k < frames.size(); ++k) {
      eg::Pose2 p = poses[k];
      refinement.observe(p, frames[k], rig.camera, scene);
    }
    observations = static_cast<double>(refinement.stats().observations);
    benchmark::ClobberMemory();
  }
  state.counters["observations"] = observations;
  state.counters["per_refinement"] = benchmark::Counter(static_cast<double>(state.iterations()) * keyframes,
                                                        benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_SceneRefinement)->Arg(4)->Arg(8)->Arg(16)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
