// Camera model, projection of landmarks, correspondences and image corruption.
#include <gtest/gtest.h>
#include <visp3/core/vpMeterPixelConversion.h>
#include <visp3/core/vpPoint.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "episervo/geometry/epipoles.h"
#include "episervo/geometry/pose.h"
#include "vision_fixtures.h"

namespace ev = episervo::vision;
namespace eg = episervo::geometry;
using episervo::common::Random;
using namespace episervo::vision::testing;

TEST(CameraModel, IntrinsicsAndPrincipalPoint) {
  const ev::CameraModel camera(600.0, 610.0, 640, 480);
  EXPECT_EQ(camera.alphaX(), 600.0);
  EXPECT_EQ(camera.alphaY(), 610.0);
  EXPECT_EQ(camera.u0(), 320.0);
  EXPECT_EQ(camera.v0(), 240.0);
  EXPECT_EQ(camera.parameters().get_px(), 600.0);
  EXPECT_EQ(camera.parameters().get_v0(), 240.0);
  const Eigen::Matrix3d K = camera.K();
  EXPECT_EQ(K(0, 0), 600.0);
  EXPECT_EQ(K(1, 1), 610.0);
  EXPECT_EQ(K(0, 2), 320.0);
  EXPECT_EQ(K(1, 2), 240.0);
  EXPECT_EQ(K(2, 2), 1.0);
  EXPECT_TRUE(camera.contains({0.0, 0.0}));
  EXPECT_TRUE(camera.contains({639.9, 479.9}));
  EXPECT_FALSE(camera.contains({640.0, 10.0}));
  EXPECT_FALSE(camera.contains({10.0, -0.1}));
  EXPECT_EQ(camera.toCentred({330.0, 200.0}), Eigen::Vector2d(10.0, -40.0));
}

TEST(CameraModel, RejectsBadIntrinsics) {
  EXPECT_THROW(ev::CameraModel(0.0, 600.0, 640, 480), std::invalid_argument);
  EXPECT_THROW(ev::CameraModel(600.0, -1.0, 640, 480), std::invalid_argument);
  EXPECT_THROW(ev::CameraModel(NAN, 600.0, 640, 480), std::invalid_argument);
  EXPECT_THROW(ev::CameraModel(600.0, 600.0, 0, 480), std::invalid_argument);
  EXPECT_THROW(ev::CameraModel(600.0, 600.0, 640, -2), std::invalid_argument);
}

/// ViSP's pinhole, one vpPoint per landmark (what projectLandmarks did before it computed R p + t itself).
bool vispProject(const std::array<double, 3>& p, const vpHomogeneousMatrix& cMw, const ev::CameraModel& camera,
                 Eigen::Vector2d& pixel, double& depth) {
  vpPoint point;
  point.setWorldCoordinates(p[0], p[1], p[2]);
  vpColVector cP;
  point.changeFrame(cMw, cP);
  if (cP[2] == 0.0) return false;
  point.project(cMw);
  double u = 0.0, v = 0.0;
  vpMeterPixelConversion::convertPoint(camera.parameters(), point.get_x(), point.get_y(), u, v);
  pixel = {u, v};
  depth = point.get_Z();
  return true;
}

// The projection computes R p + t from cMw without a vpPoint: exactly ViSP's numbers (vpPoint::project,
// vpMeterPixelConversion::convertPoint, and geometry::worldPoseInCamera for a robot pose), bit for bit,
// for 300 random poses of a 200-landmark scene (in front, behind, out of the image), and the same
// visibility (depth > near_m, inside the image).
TEST(Projection, EqualsVispPinholeBitForBit) {
  const ev::CameraModel camera(600.0, 610.0, 640, 480);
  Random rng(77, 0);
  ev::Scene scene = randomScene(200, rng);
  ev::ImagePoints out_pose, out_cMw;
  long compared = 0, visible = 0;
  for (int k = 0; k < 300; ++k) {
    const eg::Pose2 pose{rng.uniform(-8.0, 8.0), rng.uniform(-25.0, 5.0), rng.uniform(-M_PI, M_PI)};
    const vpHomogeneousMatrix cMw = eg::worldPoseInCamera(pose);
    ev::projectLandmarks(scene, pose, camera, out_pose);
    ev::projectLandmarks(scene, cMw, camera, out_cMw);
    std::size_t j = 0;
    for (std::size_t i = 0; i < scene.landmarks.size(); ++i) {
      Eigen::Vector2d pixel, mine;
      double depth = 0.0, my_depth = 0.0;
      const bool projected = vispProject(scene.landmarks[i].position, cMw, camera, pixel, depth);
      const Eigen::Vector3d p(scene.landmarks[i].position.data());
      ASSERT_EQ(ev::projectPoint(p, cMw, camera, mine, my_depth), projected);
      if (!projected) continue;
      ++compared;
      ASSERT_EQ(mine.x(), pixel.x()) << k << " " << i;  // exact: the same operations in the same order
      ASSERT_EQ(mine.y(), pixel.y()) << k << " " << i;
      ASSERT_EQ(my_depth, depth) << k << " " << i;
      if (!(depth > 0.05) || !camera.contains(pixel)) continue;
      ++visible;
      ASSERT_LT(j, out_pose.size());
      EXPECT_EQ(out_pose.ids[j], static_cast<int>(i));
      EXPECT_EQ(out_pose.pixels[j], pixel) << k << " " << i;
      EXPECT_EQ(out_pose.depths[j], depth);
      EXPECT_EQ(out_cMw.pixels[j], pixel);
      ++j;
    }
    EXPECT_EQ(j, out_pose.size());
    EXPECT_EQ(out_cMw.size(), out_pose.size());
  }
  EXPECT_GT(visible, 1000);
  RecordProperty("compared", static_cast<int>(compared));
}

// (a) The projection of the other camera's centre is the epipole of eq. (5), for any pose
// (in front of or behind the target, any heading): the vision and geometry conventions agree.
TEST(Projection, CameraCentresAreTheAnalyticEpipoles) {
  const ev::CameraModel camera = paperCamera();
  Random rng(2024, 0);
  int checked = 0;
  for (int k = 0; k < 500; ++k) {
    eg::Pose2 pose{rng.uniform(-15.0, 15.0), rng.uniform(-25.0, 10.0), rng.uniform(-M_PI, M_PI)};
    const eg::Epipoles analytic = eg::analyticEpipoles(pose, camera.alphaX());
    // e_cx: the target centre (world origin) seen by the current camera.
    Eigen::Vector2d pixel;
    double depth = 0.0;
    ASSERT_TRUE(ev::projectPoint(Eigen::Vector3d::Zero(), eg::worldPoseInCamera(pose), camera, pixel, depth));
    const double ecx = camera.toCentred(pixel).x();
    // e_tx: the current centre seen by the target camera (cMw = identity).
    Eigen::Vector2d pixel_t;
    double depth_t = 0.0;
    ASSERT_TRUE(ev::projectPoint({pose.x, 0.0, pose.z}, vpHomogeneousMatrix(), camera, pixel_t, depth_t));
    const double etx = camera.toCentred(pixel_t).x();
    // Relative 1e-12: both are a few double operations on the same quantities.
    EXPECT_NEAR(ecx, analytic.ecx, 1e-12 * std::max(1.0, std::fabs(analytic.ecx))) << k;
    EXPECT_NEAR(etx, analytic.etx, 1e-12 * std::max(1.0, std::fabs(analytic.etx))) << k;
    // Planar motion: both epipoles on the horizon line v = v0.
    EXPECT_NEAR(pixel.y(), camera.v0(), 1e-9);
    EXPECT_NEAR(pixel_t.y(), camera.v0(), 1e-9);
    // The depths are the cheirality of analyticBranch.
    const eg::Branch branch = eg::analyticBranch(pose);
    EXPECT_EQ(depth > 0.0, branch.target_in_front);
    EXPECT_EQ(depth_t < 0.0, branch.current_behind_target);
    ++checked;
  }
  EXPECT_EQ(checked, 500);
}

TEST(Projection, KeepsOnlyVisiblePointsWithIncreasingIds) {
  const ev::CameraModel camera = paperCamera();
  ev::Scene scene;
  auto add = [&](double x, double y, double z) { scene.landmarks.push_back({{x, y, z}, {1, 0, 0}}); };
  add(0.0, 0.0, 5.0);   // 0: centre of the image
  add(0.0, 0.0, -5.0);  // 1: behind
  add(0.0, 0.0, 0.01);  // 2: in front but nearer than near_m = 0.05
  add(10.0, 0.0, 5.0);  // 3: far right, outside (u = 320 + 1200)
  add(-1.0, 0.5, 4.0);  // 4: u = 320 - 150, v = 240 + 75
  add(0.0, -4.1, 5.0);  // 5: v = 240 - 492 < 0: outside
  ev::ImagePoints out;
  ev::projectLandmarks(scene, eg::Pose2{}, camera, out);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out.ids[0], 0);
  EXPECT_EQ(out.ids[1], 4);
  EXPECT_NEAR(out.pixels[0].x(), 320.0, 1e-12);
  EXPECT_NEAR(out.pixels[0].y(), 240.0, 1e-12);
  EXPECT_NEAR(out.pixels[1].x(), 170.0, 1e-12);
  EXPECT_NEAR(out.pixels[1].y(), 315.0, 1e-12);
  EXPECT_NEAR(out.depths[1], 4.0, 1e-12);

  // A camera at (0, 0, 10) facing backwards (phi = pi) sees landmarks 0, 1, 2, 4 (at depths
  // 5, 15, 9.99, 6); the Pose2 and cMw overloads agree.
  const eg::Pose2 back{0.0, 10.0, M_PI};
  ev::ImagePoints a, b;
  ev::projectLandmarks(scene, back, camera, a);
  ev::projectLandmarks(scene, eg::worldPoseInCamera(back), camera, b);
  ASSERT_EQ(a.size(), 4u);
  EXPECT_EQ(a.ids, b.ids);
  EXPECT_EQ(a.ids, (std::vector<int>{0, 1, 2, 4}));
  EXPECT_NEAR(a.depths[0], 5.0, 1e-12);
  EXPECT_NEAR(a.depths[1], 15.0, 1e-12);

  ev::ProjectionOptions options;
  options.near_m = 0.0;
  EXPECT_THROW(ev::projectLandmarks(scene, eg::Pose2{}, camera, out, options), std::invalid_argument);
}

TEST(Correspondences, MatchesCommonIdsAndReusesBuffers) {
  ev::ImagePoints current, target;
  current.ids = {1, 3, 4, 7};
  current.pixels = {{1, 1}, {3, 3}, {4, 4}, {7, 7}};
  current.depths = {1, 1, 1, 1};
  target.ids = {0, 3, 7, 9};
  target.pixels = {{0, 0}, {30, 30}, {70, 70}, {90, 90}};
  target.depths = {1, 1, 1, 1};
  ev::Correspondences m;
  ev::matchCorrespondences(current, target, m);
  ASSERT_EQ(m.size(), 2u);
  EXPECT_EQ(m.ids[0], 3);
  EXPECT_EQ(m.ids[1], 7);
  EXPECT_EQ(m.current[1], Eigen::Vector2d(7, 7));
  EXPECT_EQ(m.target[1], Eigen::Vector2d(70, 70));
  EXPECT_EQ(m.is_outlier[0], 0);
  const auto* data = m.current.data();
  ev::matchCorrespondences(current, target, m);  // same size: no reallocation
  EXPECT_EQ(m.current.data(), data);

  current.ids = {3, 1, 4, 7};
  EXPECT_THROW(ev::matchCorrespondences(current, target, m), std::invalid_argument);
}

TEST(Corruption, NoiseStatisticsExactOutlierCountAndReproducibility) {
  const ev::CameraModel camera = paperCamera();
  ev::Correspondences clean;
  const std::size_t n = 4000;
  for (std::size_t i = 0; i < n; ++i) {
    clean.ids.push_back(static_cast<int>(i));
    clean.current.emplace_back(100.0 + 0.1 * i, 200.0);
    clean.target.emplace_back(50.0, 60.0);
    clean.is_outlier.push_back(0);
  }
  ev::Correspondences a = clean, b = clean;
  Random ra(77, 3), rb(77, 3);
  const std::size_t outliers = ev::corruptCurrentPoints(a, {0.5, 0.2}, camera, ra);
  ev::corruptCurrentPoints(b, {0.5, 0.2}, camera, rb);
  EXPECT_EQ(outliers, 800u);  // exactly round(0.2 * 4000)
  EXPECT_EQ(a.current, b.current);
  EXPECT_EQ(a.is_outlier, b.is_outlier);

  double sum = 0.0, sum2 = 0.0;
  std::size_t inliers = 0, flagged = 0;
  for (std::size_t i = 0; i < n; ++i) {
    EXPECT_EQ(a.target[i], clean.target[i]);  // target untouched
    if (a.is_outlier[i]) {
      ++flagged;
      EXPECT_TRUE(camera.contains(a.current[i]));
      continue;
    }
    const Eigen::Vector2d d = a.current[i] - clean.current[i];
    sum += d.x() + d.y();
    sum2 += d.squaredNorm();
    ++inliers;
  }
  EXPECT_EQ(flagged, 800u);
  // 6400 noise samples of sigma 0.5: s.e. of the mean 0.006, of sigma 0.0044; ~5 s.e.
  EXPECT_NEAR(sum / (2.0 * inliers), 0.0, 0.03);
  EXPECT_NEAR(std::sqrt(sum2 / (2.0 * inliers)), 0.5, 0.02);

  // No corruption asked: nothing changes, no draw consumed.
  ev::Correspondences c = clean;
  Random rc(1, 0), rd(1, 0);
  EXPECT_EQ(ev::corruptCurrentPoints(c, {0.0, 0.0}, camera, rc), 0u);
  EXPECT_EQ(c.current, clean.current);
  EXPECT_EQ(rc.next(), rd.next());

  EXPECT_THROW(ev::corruptCurrentPoints(c, {-1.0, 0.0}, camera, rc), std::invalid_argument);
  EXPECT_THROW(ev::corruptCurrentPoints(c, {0.0, 1.5}, camera, rc), std::invalid_argument);
}
