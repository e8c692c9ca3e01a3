#pragma once
// Trials of the epipole estimators on the room scene (scenes/default.yaml, through its generated
// C++ copy scene_landmarks.h) at poses of the Fig. 2 paths: the poses where the analytic closed
// loop (the paper's gains, dt = 10 ms) from (-3, -8, -30 deg), (-4, -14, 0 deg), (7, -18, 9 deg)
// first comes within a distance d of the target. Nothing is read from disk.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "episervo/geometry/epipoles.h"
#include "episervo/sim/scenario.h"
#include "episervo/sim/simulation.h"
#include "episervo/sim/step_record.h"
#include "episervo/vision/epipole_estimator.h"
#include "scene_landmarks.h"
#include "vision_fixtures.h"

namespace episervo {
namespace vision {
namespace testing {

inline const Scene& roomScene() {
  static const Scene scene = [] {
    Scene s;
    s.name = "default";
    for (const auto& p : defaultSceneLandmarks()) s.landmarks.push_back({{p[0], p[1], p[2]}, {1.0, 0.1, 0.1}});
    return s;
  }();
  return scene;
}

/// The Fig. 2 starts.
inline std::vector<geometry::Pose2> fig2Starts() {
  return {{-3.0, -8.0, -30.0 * kDeg}, {-4.0, -14.0, 0.0}, {7.0, -18.0, 9.0 * kDeg}};
}

/// For each Fig. 2 start farther than d from the target: the pose of its analytic path (default
/// scenario, dt = 10 ms) at the first step within d. Cached per d.
inline const std::vector<geometry::Pose2>& fig2PosesAt(double d) {
  static std::map<double, std::vector<geometry::Pose2>> cache;
  auto found = cache.find(d);
  if (found != cache.end()) return found->second;
  std::vector<geometry::Pose2> poses;
  for (const geometry::Pose2& start : fig2Starts()) {
    if (std::hypot(start.x, start.z) <= d) continue;
    sim::Scenario sc;
    sc.robot.initial_pose = start;
    sc.controller.smc.fov_aware = false;  // the paper's law: the Fig. 2 paths (a scenario's default is FOV-aware)
    sim::Simulation s(sc);
    sim::StepRecord record;
    while (s.step(record)) {
      if (std::hypot(record.pose.x, record.pose.z) <= d) {
        poses.push_back(record.pose);
        break;
      }
    }
  }
  return cache.emplace(d, poses).first->second;
}

/// Error [deg] of the bearing atan(e / alpha) of an epipole, modulo pi (+-inf are one direction).
inline double bearingErrorDeg(double e, double e_true) {
  const double d = std::atan(e / kAlpha) - std::atan(e_true / kAlpha);
  return std::fabs(geometry::wrapAngle(2.0 * d) / 2.0) / kDeg;
}

/// For RecordProperty: 3 significant digits.
inline std::string formatted(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3g", v);
  return buffer;
}

inline double quantileOf(std::vector<double> v, double q) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5)];
}

/// Bearing errors of one estimator over trials (whether or not the estimate was accepted: this is
/// the accuracy of the fit; `accepted` counts the estimates the sensor would use).
struct BearingErrors {
  std::vector<double> ecx_deg, etx_deg;                    ///< every trial with a model
  std::vector<double> ecx_accepted_deg, etx_accepted_deg;  ///< the accepted ones
  int accepted = 0, trials = 0;
};

/// `trials` noisy frames at distance d: trial k uses pose k mod (number of poses) of fig2PosesAt(d), the
/// room scene seen by the paper's camera, sigma_px of Gaussian noise on both images (a fresh draw every
/// trial), then a fraction outlier_ratio of the current points replaced by random ones. Every estimator in
/// \p estimators sees the same frames, except estimators[oracle] (if >= 0), which sees only the true inliers.
/// The generator is seeded with (seed, 100 d).
inline std::vector<BearingErrors> roomTrials(double d, double sigma_px, double outlier_ratio, int trials,
                                             std::vector<EpipoleEstimator>& estimators, std::uint64_t seed,
                                             int oracle = -1) {
  const CameraModel camera = paperCamera();
  const std::vector<geometry::Pose2>& poses = fig2PosesAt(d);
  std::vector<BearingErrors> out(estimators.size());
  if (poses.empty()) return out;
  common::Random rng(seed, static_cast<std::uint64_t>(std::lround(100.0 * d)));
  Correspondences clean, m, inliers_only;
  EpipoleEstimate e;
  for (int k = 0; k < trials; ++k) {
    const geometry::Pose2& pose = poses[static_cast<std::size_t>(k) % poses.size()];
    makeCorrespondences(roomScene(), pose, camera, clean);
    m = clean;
    addPixelNoise(m.target, sigma_px, rng);
    corruptCurrentPoints(m, {sigma_px, outlier_ratio}, camera, rng);
    const geometry::Epipoles truth = geometry::analyticEpipoles(pose, kAlpha);
    trueInliersOf(m, inliers_only);
    for (std::size_t j = 0; j < estimators.size(); ++j) {
      const EstimatorStats s = estimators[j].estimate(static_cast<int>(j) == oracle ? inliers_only : m, camera, e);
      ++out[j].trials;
      out[j].accepted += s.accepted();
      if (s.too_few_points || s.wrong_shape) continue;
      out[j].ecx_deg.push_back(bearingErrorDeg(e.epipoles.ecx, truth.ecx));
      out[j].etx_deg.push_back(bearingErrorDeg(e.epipoles.etx, truth.etx));
      if (!s.accepted()) continue;
      out[j].ecx_accepted_deg.push_back(out[j].ecx_deg.back());
      out[j].etx_accepted_deg.push_back(out[j].etx_deg.back());
    }
  }
  return out;
}

}  // namespace testing
}  // namespace vision
}  // namespace episervo
