#pragma once
/// \file planar_reconstruction.h
/// \brief The scene from the pair (initial image, target image), and the
/// current camera resected against it.
///
/// Near the goal the pair (current, target) has no parallax left, whatever the
/// estimator; the initial image keeps a baseline of the whole path to the
/// target image for the whole run. So:
///  1. once, at t = 0: the relative pose of the initial camera in the target
///  frame from the pair (initial, target)
///     with the believed K (planar motion: an essential matrix of the pattern
///     [[0, a, 0], [b, 0, c], [0, d, 0]], 2 d.o.f.), then every inlier landmark
///     triangulated;
///  2. every frame: the current camera resected against those 3-D points
///  (planar: x, z, phi, a small Gauss-Newton on
///     the reprojection error from the last pose), at any distance from the
///     target, even at zero baseline.
///
/// The scale is unknown: positions are in units of the initial distance (|C0| =
/// 1). Everything the servo needs from them (the epipoles (5), the third
/// view's, the heading) is scale-free, and the goal (0, 0, 0) is the same in
/// any unit. At the goal the current image is (up to its noise) the target
/// image, against which the points were triangulated: the resected pose there
/// does not depend on the triangulated depths to first order (an error along a
/// target ray does not move the point's image in the target view).
///
/// Conventions (geometry/pose.h): the world is the target camera's frame; a
/// camera at (x, z, phi) sees a world point X at X_c = (X - x) cos phi + (Z -
/// z) sin phi, Y_c = Y, Z_c = -(X - x) sin phi + (Z - z) cos phi; pixels u = u0
/// + alpha_x X_c / Z_c, v = v0 + alpha_y Y_c / Z_c. Pixels are absolute
/// (vision/camera.h). Eigen only (no OpenCV).

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "episervo/geometry/pose.h"
#include "episervo/vision/camera.h"

namespace episervo {
namespace vision {

/// Options of reconstructPlanar().
struct ReconstructionOptions {
  /// Inlier threshold [px]: Sampson distance of a pair to the planar F, and
  /// reprojection error of a triangulated point in either view. About 3 sigma
  /// of the pixel noise; > 0.
  double threshold_px = 3.0;
  int min_points = 8;            ///< refuse with fewer inliers (values below 8 act as 8)
  int ransac_iterations = 1000;  ///< 3-point samples of the planar F, all drawn (no adaptive stop: two
                                 ///< models can compete far from the target), > 0
  /// A point whose two rays make a smaller angle [rad] is not kept in the scene
  /// (its depth would be noise), >= 0.
  double min_triangulation_angle_rad = 0.01;
  std::uint64_t seed = 0;  ///< seed of the RANSAC samples
  /// \throws std::invalid_argument naming the first offending field.
  void validate() const;
};

/// The scene triangulated from the pair (initial, target), in the target frame.
struct Reconstruction {
  /// The initial camera in the target frame, |(x, z)| = 1: the unit of length
  /// is the initial distance.
  geometry::Pose2 initial;
  std::vector<int> ids;                 ///< landmark ids, increasing
  std::vector<Eigen::Vector3d> points;  ///< their positions [initial distances]
  std::size_t size() const { return ids.size(); }
};

struct ReconstructionStats {
  std::size_t points_given = 0;       ///< pairs passed in
  std::size_t inliers = 0;            ///< inliers of the planar F that triangulate in
                                      ///< front, within the threshold
  std::size_t triangulated = 0;       ///< of those, the points kept in the scene (rays far enough apart)
  double sampson_rms_px = -1.0;       ///< RMS Sampson distance of the inliers to the
                                      ///< final F [px]; -1: not computed
  double reprojection_rms_px = -1.0;  ///< RMS reprojection error of the kept
                                      ///< points, both views [px]; -1: none
  bool too_few_points = false;        ///< refusing: fewer than max(8, min_points) inliers or kept points
  bool degenerate = false;            ///< refusing: no planar F or no baseline (e.g. the
                                      ///< initial image is the target's)
  bool accepted() const { return !too_few_points && !degenerate; }
  const char *refusalReason() const;
};

/// Planar two-view reconstruction. \p pair: current = the initial image, target
/// = the target image (absolute pixels, matched by landmark id); \p camera: the
/// intrinsics the controller believes. The planar F of the pair by
/// planar_ransac's solver (vision/planar_fundamental.h: 3-point RANSAC with
/// local optimisation, inliers in front of both cameras, Sampson refinement),
/// its relative pose in closed form (the initial camera's bearing and heading),
/// then each inlier triangulated (midpoint, then Gauss-Newton on the
/// reprojection error in both views); the pairs that triangulate behind a
/// camera or reproject beyond the threshold are dropped and F refined once more
/// without them. Deterministic for a seed. \p out is meaningful only if the
/// returned stats are accepted().
ReconstructionStats reconstructPlanar(const Correspondences &pair, const CameraModel &camera,
                                      const ReconstructionOptions &options, Reconstruction &out);

/// Options of PlanarResection::resect().
struct ResectionOptions {
  double threshold_px = 4.0;         ///< a point is an inlier when its reprojection
                                     ///< error is below this [px], > 0
  double max_rms_px = 3.0;           ///< refuse when the inliers' RMS reprojection error
                                     ///< exceeds this [px], > 0
  int min_points = 8;                ///< refuse with fewer inliers (values below 3 act as 3)
  double min_inlier_fraction = 0.5;  ///< refuse when fewer than this fraction of
                                     ///< the matched points are inliers
  int max_iterations = 30;           ///< Gauss-Newton iterations, > 0
  /// \throws std::invalid_argument naming the first offending field.
  void validate() const;
};

struct ResectionStats {
  std::size_t points = 0;       ///< image points matched to a reconstructed landmark
  std::size_t inliers = 0;      ///< of those, within threshold_px of their reprojection
  double rms_px = -1.0;         ///< RMS reprojection error of the inliers [px]; -1: not computed
  int iterations = 0;           ///< Gauss-Newton iterations used
  bool too_few_points = false;  ///< refusing: fewer inliers than min_points or min_inlier_fraction
  bool not_converged = false;   ///< refusing: no convergence, a non-finite pose,
                                ///< or an inlier behind the camera
  bool high_residual = false;   ///< refusing: rms_px > max_rms_px
  bool accepted() const { return !too_few_points && !not_converged && !high_residual; }
  const char *refusalReason() const;
};

/// Planar resection of the current camera against a Reconstruction. Holds its
/// work buffers.
class PlanarResection {
 public:
  /// \p ids, \p pixels: the current image (absolute pixels, ids increasing); \p
  /// camera: the believed intrinsics; \p pose: in, the initial guess (e.g. the
  /// last resected pose); out, the estimate [initial distances, rad],
  /// meaningful only if the returned stats are accepted(). Iteratively
  /// reweighted Gauss-Newton (Huber weights, k = max(threshold_px / 2, twice
  /// the median reprojection error)), then least squares on the inliers
  /// (reprojection error < threshold_px), re-classified, three times. If that
  /// is refused (a guess too far off), again from the linear planar resection
  /// (RANSAC over pairs of points: two points fix (x, z, phi) linearly).
  /// No allocation once the buffers hold the matched points (reserve()), but in the linear fallback.
  /// Sizes the work buffers for up to \p points matched points.
  void reserve(std::size_t points);
  ResectionStats resect(const Reconstruction &scene, const std::vector<int> &ids,
                        const std::vector<Eigen::Vector2d> &pixels, const CameraModel &camera,
                        const ResectionOptions &options, geometry::Pose2 &pose);

 private:
  /// A pose from the linear planar resection of the matched points (2-point
  /// RANSAC); false if none.
  bool linearGuess(const CameraModel &camera, double threshold_px, Eigen::Vector3d &pose);
  std::vector<Eigen::Vector3d> points_;  ///< matched 3-D points
  std::vector<Eigen::Vector2d> pixels_;  ///< their image points
  std::vector<std::uint8_t> inlier_;
  std::vector<double> norms_;  ///< reprojection errors, for the median
};

/// Options of ReconstructionGrowth.
struct GrowthOptions {
  /// Current-image observations of a landmark (from frames whose camera was resected) before it is triangulated;
  /// 0: no growth; at most ReconstructionGrowth::kMaxViews.
  int views = 8;
  /// An observation is collected only when its ray and the target's make at least this angle [rad] (the depth of a
  /// point seen with less parallax would be noise), >= 0.
  double min_angle_rad = 0.02;
  /// The triangulated point must reproject within this [px] in the target view and in every collected view, > 0.
  double threshold_px = 4.0;
  /// \throws std::invalid_argument naming the first offending field.
  void validate() const;
};

/// Adds to a Reconstruction the landmarks that the pair (initial, target) did not give: those the initial camera did
/// not see, or saw with too little parallax, or rejected. The robot turns towards the target on the way, so a start
/// turned away from it sees few of the landmarks the target sees (the room: 21-28 of 66 at 22-24 deg off), and the
/// resection near the goal, whose error is that of the target image's noise averaged over the points, has only those.
/// Each frame whose camera was resected (pose known, in initial distances) gives one observation of every matched
/// landmark not yet in the scene; after GrowthOptions::views of them the landmark is triangulated from the target ray
/// and those rays (a linear least-squares point, then Gauss-Newton on the normalised reprojection error, the target
/// view weighted as all the current views together, as in the two-view reconstruction where each image has one
/// view) and added when it reprojects within the threshold in every view; otherwise the observation farthest from it
/// is dropped (a random point of one frame) and collection goes on. The target pixels are the target image's (fixed).
/// Candidates are kept in fixed-size slots, reserved by reset(): no allocation afterwards.
class ReconstructionGrowth {
 public:
  static constexpr int kMaxViews = 16;
  /// Forgets every candidate; \p options are validated. \p capacity: the landmarks that can become candidates (e.g.
  /// the target image's points); with it no memory is allocated later.
  void reset(const GrowthOptions &options, std::size_t capacity = 0);
  /// One frame: \p frame (ids increasing, current = this image, target = the target image), \p pose the camera's
  /// accepted resected pose [initial distances, rad], \p camera the believed intrinsics. Adds the landmarks that are
  /// ready to \p scene (ids kept increasing) and returns how many.
  std::size_t observe(const geometry::Pose2 &pose, const Correspondences &frame, const CameraModel &camera,
                      Reconstruction &scene);
  std::size_t added() const { return added_; }  ///< landmarks added since reset()

 private:
  struct Candidate {
    int id = 0;
    bool done = false;                             ///< added to the scene
    int n = 0;                                     ///< observations collected
    std::array<Eigen::Vector3d, kMaxViews> poses;  ///< (x, z, phi) of each observing camera
    std::array<Eigen::Vector2d, kMaxViews> pixels;
  };
  /// Triangulates \p c against \p target; true and \p X when every view is within the threshold, else false and
  /// \p worst: the current view with the largest reprojection error.
  bool triangulate(const Candidate &c, const Eigen::Vector2d &target, const CameraModel &camera, Eigen::Vector3d &X,
                   int &worst) const;
  GrowthOptions options_;
  std::vector<Candidate> candidates_;  ///< increasing id
  std::size_t added_ = 0;
};

/// Projection of a world point into a planar camera at \p pose (conventions
/// above), in absolute pixels; false when the point is not in front of the
/// camera (Z_c <= 0).
bool projectPlanar(const geometry::Pose2 &pose, const Eigen::Vector3d &point, const CameraModel &camera,
                   Eigen::Vector2d &pixel);

}  // namespace vision
}  // namespace episervo
