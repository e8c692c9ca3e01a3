// The shipped scenes (scenes/default.yaml, scenes/planar.yaml) keep enough landmarks in view.
//
// The landmark lists are a generated C++ copy of the YAML files (scene_landmarks.h), so this
// test reads nothing from disk. Checked: every landmark lies on a declared surface, and at
// least 20 landmarks are seen by BOTH the target camera (0, 0, 0 deg) and the robot's camera
// (640x480, alpha = 600 px) everywhere in an envelope of the paper's paths.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include <Eigen/Geometry>

#include "episervo/geometry/pose.h"
#include "scene_landmarks.h"
#include "vision_fixtures.h"

namespace ev = episervo::vision;
namespace eg = episervo::geometry;
using namespace episervo::vision::testing;

namespace {

bool onQuad(const std::array<double, 3>& p, const QuadDef& q, double tol) {
  const Eigen::Vector3d c(q.corner[0], q.corner[1], q.corner[2]), u(q.u[0], q.u[1], q.u[2]), v(q.v[0], q.v[1], q.v[2]);
  const Eigen::Vector3d d = Eigen::Vector3d(p[0], p[1], p[2]) - c;
  const Eigen::Vector3d n = u.cross(v).normalized();
  if (std::fabs(d.dot(n)) > tol) return false;
  const double a = d.dot(u) / u.squaredNorm(), b = d.dot(v) / v.squaredNorm();
  return a >= -tol && a <= 1.0 + tol && b >= -tol && b <= 1.0 + tol;
}

/// On the surface of the box (world = center + R_y(yaw) local, R_y right-handed about +y).
bool onBox(const std::array<double, 3>& p, const BoxDef& b, double tol) {
  const double yaw = b.yaw_deg * kDeg, c = std::cos(yaw), s = std::sin(yaw);
  const double dx = p[0] - b.center[0], dy = p[1] - b.center[1], dz = p[2] - b.center[2];
  // local = R_y^T (p - center)
  const double lx = c * dx - s * dz, ly = dy, lz = s * dx + c * dz;
  const double hx = b.size[0] / 2, hy = b.size[1] / 2, hz = b.size[2] / 2;
  const bool inside = std::fabs(lx) <= hx + tol && std::fabs(ly) <= hy + tol && std::fabs(lz) <= hz + tol;
  const bool on_face = std::fabs(std::fabs(lx) - hx) < tol || std::fabs(std::fabs(ly) - hy) < tol ||
                       std::fabs(std::fabs(lz) - hz) < tol;
  return inside && on_face;
}

struct Sample {
  eg::Pose2 pose;
  std::size_t matches;
};

/// The fewest correspondences (target view and robot view) over an envelope of the paths from
/// each initial pose to an end pose (0, z_f, 0), z_f in [-3, -0.3]. With s going from 1 (start)
/// to 0 (end) like the references (18), (1 + cos(pi t / T)) / 2:
/// - lateral ratio x/z = s x0/z0 (e_tx = alpha x/z follows its reference);
/// - depth z = z_f + w (z0 - z_f), the progress w anywhere in [0.6 s, min(1, 1.4 s)] (the
///   robot may lag or lead the epipoles by 40 %);
/// - heading within (|phi0 - psi0 - pi| + 5 deg) s + 3 deg of looking straight at the target,
///   on either side (e_cx follows S e_cx(0) (1 + cos) / 2, and changes sign when S = -1).
Sample worstOverEnvelope(const ev::Scene& scene, const ev::CameraModel& camera, std::ostringstream& log) {
  const std::vector<eg::Pose2> initial = {
      {-3.0, -8.0, -30.0 * kDeg}, {-4.0, -14.0, 0.0},          {7.0, -18.0, 9.0 * kDeg}, {-7.0, -20.0, -12.0 * kDeg},
      {3.0, -8.0, 30.0 * kDeg},   {-4.0, -14.0, -25.0 * kDeg}, {6.0, -19.0, 22.0 * kDeg},
  };
  ev::ImagePoints target, current;
  ev::Correspondences m;
  ev::projectLandmarks(scene, eg::Pose2{}, camera, target);
  Sample worst{{}, target.size()};
  for (const eg::Pose2& p0 : initial) {
    const double los0 = std::atan2(p0.x, -p0.z);
    const double a0 = std::fabs(eg::wrapAngle(p0.phi - los0)) + 5.0 * kDeg;
    std::size_t worst_here = 1000;
    for (double z_f : {-3.0, -1.5, -0.3}) {
      for (int is = 0; is <= 20; ++is) {
        const double s = is / 20.0;  // 1 at the start, 0 at the end
        for (int iw = 0; iw <= 10; ++iw) {
          const double w = 0.6 * s + (std::min(1.0, 1.4 * s) - 0.6 * s) * iw / 10.0;
          const double z = z_f + w * (p0.z - z_f);
          const double x = z * (p0.x / p0.z) * s;
          const double los = std::atan2(x, -z);
          for (double a : {-(a0 * s + 3.0 * kDeg), 0.0, a0 * s + 3.0 * kDeg}) {
            const eg::Pose2 pose{x, z, los + a};
            ev::projectLandmarks(scene, pose, camera, current);
            ev::matchCorrespondences(current, target, m);
            worst_here = std::min(worst_here, m.size());
            if (m.size() < worst.matches) worst = {pose, m.size()};
          }
        }
      }
    }
    log << "  from (" << p0.x << ", " << p0.z << ", " << p0.phi / kDeg << " deg): fewest " << worst_here << "\n";
  }
  return worst;
}

}  // namespace

TEST(DefaultScene, LandmarksLieOnDeclaredSurfaces) {
  const double tol = 2e-3;  // the files keep 3 decimals [m]
  for (const auto& p : defaultSceneLandmarks()) {
    bool on_surface = std::fabs(p[1] - 0.5) < tol && std::fabs(p[0]) <= 40.0 && std::fabs(p[2]) <= 40.0;  // floor
    for (const auto& q : defaultSceneQuads()) on_surface = on_surface || onQuad(p, q, tol);
    for (const auto& b : defaultSceneBoxes()) on_surface = on_surface || onBox(p, b, tol);
    EXPECT_TRUE(on_surface) << "(" << p[0] << ", " << p[1] << ", " << p[2] << ")";
    EXPECT_GT(p[2], 1.0) << "landmarks stay well beyond z = 1 m";
    EXPECT_LE(p[1], 0.5 + tol) << "nothing below the floor";
  }
}

TEST(DefaultScene, FloorLandmarksAreNotInsideBoxes) {
  for (const auto& p : defaultSceneLandmarks()) {
    if (std::fabs(p[1] - 0.5) > 1e-9) continue;
    for (const auto& b : defaultSceneBoxes()) {
      const double yaw = b.yaw_deg * kDeg, c = std::cos(yaw), s = std::sin(yaw);
      const double dx = p[0] - b.center[0], dz = p[2] - b.center[2];
      const bool inside = std::fabs(c * dx - s * dz) < b.size[0] / 2 - 1e-3 && std::fabs(s * dx + c * dz) < b.size[2] / 2 - 1e-3;
      EXPECT_FALSE(inside) << "(" << p[0] << ", " << p[2] << ")";
    }
  }
}

TEST(DefaultScene, IsNotPlanar) {
  // Depths of the landmarks spread from ~5 m to 20 m and their heights from -3 m to the floor.
  double zmin = 1e9, zmax = -1e9, ymin = 1e9, ymax = -1e9;
  for (const auto& p : defaultSceneLandmarks()) {
    zmin = std::min(zmin, p[2]);
    zmax = std::max(zmax, p[2]);
    ymin = std::min(ymin, p[1]);
    ymax = std::max(ymax, p[1]);
  }
  EXPECT_GT(zmax - zmin, 10.0);
  EXPECT_GT(ymax - ymin, 2.5);
}

TEST(DefaultScene, AtLeastTwentyLandmarksInViewAlongThePaths) {
  const ev::CameraModel camera = paperCamera();
  const ev::Scene scene = sceneFrom(defaultSceneLandmarks());
  ev::ImagePoints target;
  ev::projectLandmarks(scene, eg::Pose2{}, camera, target);
  EXPECT_GE(target.size(), 20u);
  std::ostringstream log;
  const Sample worst = worstOverEnvelope(scene, camera, log);
  EXPECT_GE(worst.matches, 20u) << "at (" << worst.pose.x << ", " << worst.pose.z << ", " << worst.pose.phi / kDeg
                                << " deg)\n" << log.str();
  RecordProperty("target_view", static_cast<int>(target.size()));
  RecordProperty("fewest_matches", static_cast<int>(worst.matches));
  std::cout << "default scene: " << target.size() << " landmarks seen by the target camera, fewest matches "
            << worst.matches << " at (" << worst.pose.x << ", " << worst.pose.z << ", " << worst.pose.phi / kDeg
            << " deg)\n" << log.str();
}

TEST(PlanarScene, AllLandmarksOnOneWallAndInView) {
  // On the wall, at corners of its 0.75 m checker (texture coordinates from its corner).
  const QuadDef& wall = planarSceneQuads()[0];
  for (const auto& p : planarSceneLandmarks()) {
    EXPECT_DOUBLE_EQ(p[2], 10.0);
    const double a = (p[0] - wall.corner[0]) / 0.75, b = (p[1] - wall.corner[1]) / 0.75;
    EXPECT_NEAR(a, std::round(a), 1e-9);
    EXPECT_NEAR(b, std::round(b), 1e-9);
    EXPECT_TRUE(onQuad(p, planarSceneQuads()[0], 1e-9));
  }
  const ev::CameraModel camera = paperCamera();
  const ev::Scene scene = sceneFrom(planarSceneLandmarks());
  std::ostringstream log;
  const Sample worst = worstOverEnvelope(scene, camera, log);
  EXPECT_GE(worst.matches, 20u) << "at (" << worst.pose.x << ", " << worst.pose.z << ", " << worst.pose.phi / kDeg
                                << " deg)\n" << log.str();
  std::cout << "planar scene: fewest matches " << worst.matches << "\n" << log.str();
}
