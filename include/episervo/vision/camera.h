#pragma once
/// \file camera.h
/// \brief Pinhole camera, projection of the scene's landmarks, correspondences, pixel noise.
///
/// Pixel conventions (used throughout episervo::vision):
/// - image points are ABSOLUTE pixel coordinates (u, v): u to the right, v down, the
///   image covering [0, width) x [0, height); the principal point is (width/2, height/2);
/// - epipole x-coordinates (geometry::Epipoles) are RELATIVE to the principal point;
///   CameraModel::toCentred() converts.
///
/// One control period, as data (cameras with identical intrinsics):
/// \code
///   namespace ev = episervo::vision;
///   ev::CameraModel camera(600.0, 600.0, 640, 480);
///   ev::ImagePoints target, current;
///   ev::projectLandmarks(scene, episervo::geometry::Pose2{}, camera, target);  // once (teach)
///   ev::projectLandmarks(scene, robot_pose, camera, current);                  // every frame
///   ev::Correspondences matches;                                               // reused buffer
///   ev::matchCorrespondences(current, target, matches);
///   ev::corruptCurrentPoints(matches, {1.0, 0.1}, camera, rng);  // sigma 1 px, 10 % outliers
/// \endcode

#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <visp3/core/vpCameraParameters.h>
#include <visp3/core/vpHomogeneousMatrix.h>

#include "episervo/geometry/pose.h"
#include "episervo/common/random.h"
#include "episervo/vision/scene.h"

namespace episervo {
namespace vision {

/// A distortion-free pinhole camera with square image axes, no skew and the principal
/// point at the image centre, K = [alpha_x 0 w/2; 0 alpha_y h/2; 0 0 1] (eq. 3).
class CameraModel {
public:
  /// \param alpha_x, alpha_y focal lengths in pixels [px], > 0 and finite
  /// \param width, height    image size [px], > 0
  /// \throws std::invalid_argument on a non-positive or non-finite value.
  CameraModel(double alpha_x, double alpha_y, int width, int height);

  /// The same intrinsics as ViSP parameters (perspective projection without distortion).
  const vpCameraParameters& parameters() const { return parameters_; }

  /// The intrinsic matrix K (3).
  Eigen::Matrix3d K() const;

  double alphaX() const { return parameters_.get_px(); }  ///< [px]
  double alphaY() const { return parameters_.get_py(); }  ///< [px]
  double u0() const { return parameters_.get_u0(); }      ///< principal point, = width / 2 [px]
  double v0() const { return parameters_.get_v0(); }      ///< principal point, = height / 2 [px]
  int width() const { return width_; }                    ///< [px]
  int height() const { return height_; }                  ///< [px]

  /// True when the absolute pixel (u, v) lies in [0, width) x [0, height).
  bool contains(const Eigen::Vector2d& pixel) const;

  /// Absolute pixel -> coordinates relative to the principal point (u - u0, v - v0) [px].
  Eigen::Vector2d toCentred(const Eigen::Vector2d& pixel) const;

private:
  vpCameraParameters parameters_;
  int width_ = 0;
  int height_ = 0;
};

/// Projects one world point through a camera at \f${}^{c}\mathbf{M}_{w}\f$ (vpPoint::project, then
/// vpMeterPixelConversion), WITHOUT any visibility test. Returns false (and leaves the
/// outputs untouched) only when the point lies in the camera's principal plane (depth 0).
/// \param[out] pixel absolute pixel coordinates (u, v) [px]
/// \param[out] depth Z of the point in the camera frame [m] (negative: behind the camera)
bool projectPoint(const Eigen::Vector3d& point_w, const vpHomogeneousMatrix& cMw, const CameraModel& camera,
                  Eigen::Vector2d& pixel, double& depth);

/// The landmarks seen in one image, in increasing landmark id.
struct ImagePoints {
  std::vector<int> ids;                 ///< index of the landmark in Scene::landmarks
  std::vector<Eigen::Vector2d> pixels;  ///< absolute pixel coordinates (u, v) [px]
  std::vector<double> depths;           ///< depth Z in the camera frame [m]

  std::size_t size() const { return ids.size(); }
  /// Empties the vectors, keeping their capacity.
  void clear();
};

/// Visibility rules of projectLandmarks().
struct ProjectionOptions {
  double near_m = 0.05;  ///< a landmark is kept only if its depth exceeds this [m], > 0
};

/// Projects the scene's landmarks into a camera at \f${}^{c}\mathbf{M}_{w}\f$, keeping the ones in front
/// of the camera (depth > options.near_m) and inside the image. \p out is cleared first and
/// reused (no allocation once its capacity suffices). Ids are the landmarks' indices, in
/// increasing order.
void projectLandmarks(const Scene& scene, const vpHomogeneousMatrix& cMw, const CameraModel& camera,
                      ImagePoints& out, const ProjectionOptions& options = {});

/// The same for the camera of a robot at \p pose: cMw = geometry::worldPoseInCamera(pose).
void projectLandmarks(const Scene& scene, const geometry::Pose2& pose, const CameraModel& camera,
                      ImagePoints& out, const ProjectionOptions& options = {});

/// Point correspondences between the current and the target image: current[i] and
/// target[i] are the images of landmark ids[i]. Absolute pixel coordinates.
struct Correspondences {
  std::vector<int> ids;                  ///< landmark ids, increasing
  std::vector<Eigen::Vector2d> current;  ///< current image, absolute pixels (u, v) [px]
  std::vector<Eigen::Vector2d> target;   ///< target image, absolute pixels (u, v) [px]
  /// Ground truth for evaluation only (the estimator ignores it): 1 where
  /// corruptCurrentPoints() replaced the current point by a random one, else 0.
  std::vector<std::uint8_t> is_outlier;
  /// Depth of the landmark in the target camera [m], when the target image carries depths (the
  /// taught view's; the IBVS baseline's interaction matrix at the desired pose); else empty.
  std::vector<double> target_depths;

  std::size_t size() const { return ids.size(); }
  /// Empties the vectors, keeping their capacity.
  void clear();
};

/// Pairs the landmarks seen in both images (ids present in both), in increasing id.
/// \p out is cleared first and reused; is_outlier is set to 0.
/// \throws std::invalid_argument if the ids of either input are not strictly increasing
///         (projectLandmarks() always produces increasing ids).
void matchCorrespondences(const ImagePoints& current, const ImagePoints& target, Correspondences& out);

/// Image corruption applied to the current points of a set of correspondences.
struct ImageNoise {
  double sigma_px = 0.0;       ///< std. dev. of the Gaussian noise on each pixel coordinate [px], >= 0
  double outlier_ratio = 0.0;  ///< fraction of correspondences replaced by uniform random image points, [0, 1]
};

/// Adds independent N(0, sigma_px^2) noise to both coordinates of every pixel, in place.
/// Points may leave the image; they are kept (a detector would still report them).
void addPixelNoise(std::vector<Eigen::Vector2d>& pixels, double sigma_px, common::Random& rng);

/// Corrupts the CURRENT points of \p matches: Gaussian noise of sigma_px on every point,
/// then exactly round(outlier_ratio * n) of them, chosen uniformly without replacement
/// (selection sampling: no allocation), are replaced by points drawn uniformly over the
/// image and flagged in is_outlier. Target points are untouched; to corrupt the taught
/// image as well, call addPixelNoise(matches.target, ...) (or on the ImagePoints) once.
/// Draw order (reproducibility): all noise draws first (u then v for each point), then
/// one uniform per candidate for selection, then (u, v) for each outlier.
/// \returns the number of outliers.
/// \throws std::invalid_argument on sigma_px < 0 or outlier_ratio outside [0, 1].
std::size_t corruptCurrentPoints(Correspondences& matches, const ImageNoise& noise, const CameraModel& camera,
                                 common::Random& rng);

}  // namespace vision
}  // namespace episervo
