#pragma once
/// \file visibility.h
/// \brief How many of the landmarks the target image holds a camera at a pose sees: the `visible`
///        column of log.csv.
///
/// The rule is vision::projectLandmarks()': a landmark is visible when its depth in the camera
/// frame exceeds vision::ProjectionOptions::near_m and its image lies inside the image,
/// [0, width) x [0, height) in absolute pixels. Only the landmarks visible from the target pose
/// (0, 0, 0) are counted: the count is the number of correspondences a noise-free camera gives the
/// estimator (the `points` column of an estimated run without faults), so that fewer than
/// epipoles.min_points means the estimate would be refused. It is evaluated for every run with a scene,
/// whatever the epipole source: with analytic epipoles it says what a real camera would have
/// lost, without changing the trajectory. count() allocates nothing and builds no ViSP object
/// (the camera frame of a planar pose is written out: x_c = cos(phi) dX + sin(phi) dZ,
/// y_c = dY, z_c = -sin(phi) dX + cos(phi) dZ, geometry::cameraPoseInWorld()'s frame).

#include <array>
#include <vector>

#include "episervo/geometry/pose.h"
#include "episervo/vision/camera.h"
#include "episervo/vision/scene.h"

namespace episervo {
namespace sim {

class LandmarkVisibility {
public:
  /// Keeps the positions of the landmarks of \p scene that \p camera sees from the target pose;
  /// \p camera gives the intrinsics and the image size.
  /// \throws std::invalid_argument if near_m is not > 0.
  LandmarkVisibility(const vision::Scene& scene, const vision::CameraModel& camera,
                     const vision::ProjectionOptions& options = {});

  /// Target landmarks inside the image of a camera at \p pose (in front, depth > near_m, inside the image).
  int count(const geometry::Pose2& pose) const;

  /// Landmarks of the scene the target camera sees (the most count() can return).
  std::size_t landmarkCount() const { return landmarks_.size(); }

private:
  bool inImage(const std::array<double, 3>& p, double x, double z, double c, double s) const;
  std::vector<std::array<double, 3>> landmarks_;
  double alpha_x_, alpha_y_, u0_, v0_, near_;
  double width_, height_;
};

}  // namespace sim
}  // namespace episervo
