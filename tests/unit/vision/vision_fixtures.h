#pragma once
// Helpers shared by the vision tests: random non-planar scenes, random poses, projection
// of a scene into correspondences. Nothing is read from disk.

#include <array>
#include <cmath>
#include <vector>

#include "episervo/geometry/epipoles.h"
#include "episervo/geometry/pose.h"
#include "episervo/common/random.h"
#include "episervo/vision/camera.h"
#include "episervo/vision/scene.h"

namespace episervo {
namespace vision {
namespace testing {

constexpr double kDeg = M_PI / 180.0;
constexpr double kAlpha = 600.0;  // [px], the paper's 6 mm / 10 um
constexpr int kWidth = 640;
constexpr int kHeight = 480;

inline CameraModel paperCamera() { return CameraModel(kAlpha, kAlpha, kWidth, kHeight); }

/// A scene of the given landmark positions (red markers, no surfaces).
inline Scene sceneFrom(const std::vector<std::array<double, 3>>& points) {
  Scene scene;
  for (const auto& p : points) scene.landmarks.push_back({p, {1.0, 0.1, 0.1}});
  return scene;
}

/// n landmarks uniformly in x in [-5, 5], y in [-2, 0.5], z in [2, 14] (target frame) [m].
inline Scene randomScene(std::size_t n, common::Random& rng) {
  Scene scene;
  scene.name = "random";
  scene.landmarks.resize(n);
  for (auto& l : scene.landmarks) l.position = {rng.uniform(-5.0, 5.0), rng.uniform(-2.0, 0.5), rng.uniform(2.0, 14.0)};
  return scene;
}

/// n landmarks on the wall z = wall_z: x in [-5, 5], y in [-2, 0.5] [m].
inline Scene planarScene(std::size_t n, double wall_z, common::Random& rng) {
  Scene scene;
  scene.name = "planar";
  scene.landmarks.resize(n);
  for (auto& l : scene.landmarks) l.position = {rng.uniform(-5.0, 5.0), rng.uniform(-2.0, 0.5), wall_z};
  return scene;
}

/// A robot pose behind the target: x in [-x_max, x_max], z in [z_min, z_max], heading
/// within +-max_off [rad] of looking straight at the target (the servoing situation).
inline geometry::Pose2 randomPoseBehind(common::Random& rng, double z_min = -20.0, double z_max = -6.0,
                                        double x_max = 6.0, double max_off = 15.0 * kDeg) {
  geometry::Pose2 p;
  p.x = rng.uniform(-x_max, x_max);
  p.z = rng.uniform(z_min, z_max);
  // Optical axis (-sin phi, cos phi) towards the origin: (-x, -z)/d  ->  phi = atan2(x, -z).
  p.phi = std::atan2(p.x, -p.z) + rng.uniform(-max_off, max_off);
  return p;
}

/// Correspondences between the camera at \p pose and the target camera (identity pose).
inline void makeCorrespondences(const Scene& scene, const geometry::Pose2& pose, const CameraModel& camera,
                                Correspondences& out) {
  ImagePoints current, target;
  projectLandmarks(scene, geometry::Pose2{}, camera, target);
  projectLandmarks(scene, pose, camera, current);
  matchCorrespondences(current, target, out);
}

/// The correspondences of \p m that corruptCurrentPoints() did not replace (is_outlier == 0), in \p out.
inline void trueInliersOf(const Correspondences& m, Correspondences& out) {
  out.clear();
  for (std::size_t i = 0; i < m.size(); ++i) {
    if (m.is_outlier[i]) continue;
    out.ids.push_back(m.ids[i]);
    out.current.push_back(m.current[i]);
    out.target.push_back(m.target[i]);
    out.is_outlier.push_back(0);
  }
}

}  // namespace testing
}  // namespace vision
}  // namespace episervo
