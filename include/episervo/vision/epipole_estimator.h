#pragma once
/// \file epipole_estimator.h
/// \brief Epipoles, and the branch, from point correspondences (options in, estimate and statistics out).
///
/// Conventions
/// - Input pixels are ABSOLUTE (u right, v down, origin at the image corner), as produced by
///   projectLandmarks(); the methods (and OpenCV) see absolute pixels.
/// - Fundamental matrix: \f$\mathbf{x}_t^\top \mathbf{F}\,\mathbf{x}_c = 0\f$ for a target point
///   \f$\mathbf{x}_t\f$ and the current point \f$\mathbf{x}_c\f$ of the same landmark (homogeneous
///   absolute pixels); i.e. OpenCV's points1 = current, points2 = target. F is scaled to unit
///   Frobenius norm.
/// - Epipoles, homogeneous, absolute pixels, unit norm, sign chosen so that w >= 0:
///   current image \f$\mathbf{e}_c\f$ = right null vector (\f$\mathbf{F}\mathbf{e}_c = 0\f$, the image of
///   the target camera centre), target image \f$\mathbf{e}_t\f$ = left null vector
///   (\f$\mathbf{F}^\top\mathbf{e}_t = 0\f$, the image of the current camera centre).
/// - ecx, etx (geometry::Epipoles): x-coordinates relative to the principal point [px],
///   the same quantities, signs included, as geometry::analyticEpipoles() (eq. 5).
/// - Branch (geometry::Branch): from cheirality. \f$\mathbf{E} = \mathbf{K}^\top\mathbf{F}\mathbf{K}\f$ with the K
///   the caller passes (the one the controller believes) is decomposed into its four relative
///   poses \f$X_t = R X_c + t\f$, \f$|t| = 1\f$, and the one with most inliers in front of both cameras
///   is taken (as cv::recoverPose decides it; EstimatorOptions::decisions). The current centre in the target frame is t
///   (current_behind_target: \f$t_z < 0\f$), the target centre in the current frame is
///   \f$-R^\top t\f$ (target_in_front: its z > 0).
///
/// \code
///   episervo::vision::EstimatorOptions options;
///   options.method = "fm_ransac";
///   options.ransac_threshold_px = 2.5;              // ~2.5 sigma of the pixel noise
///   episervo::vision::EpipoleEstimator estimator(options);
///   episervo::vision::EpipoleEstimate estimate;     // reused every frame
///   const auto stats = estimator.estimate(matches, believed_camera, estimate);
///   if (stats.accepted()) use(estimate.epipoles, estimate.branch);
///   else log(stats.refusalReason());               // keep the previous epipoles
/// \endcode

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "episervo/geometry/epipoles.h"
#include "episervo/vision/camera.h"

namespace episervo {
namespace vision {

/// The estimator's methods (EstimatorOptions::method, the scenario's `epipoles.estimator`), by name,
/// in the registry's order: "fm_8point" (cv::findFundamentalMat FM_8POINT: normalized 8-point on
/// all points, not robust; computed in double precision here when `refine`), "fm_ransac"
/// (FM_RANSAC: 7-point RANSAC; OpenCV runs LMedS below 15 points), "usac_magsac" (USAC_MAGSAC:
/// MAGSAC++), "usac_accurate" (USAC_ACCURATE: GC-RANSAC with local optimisation), "essential"
/// (cv::findEssentialMat, 5-point RANSAC with K; F = K^-T E K^-1), "planar" (planar motion,
/// F = [[0, a, 0], [b, 0, c], [0, d, 0]] about the principal point: linear fit of its 4 entries on all
/// points, not robust; Sampson refinement when `refine`), "planar_ransac" (the same model: 3-point
/// RANSAC, local optimisation, inliers in front of both cameras, Sampson refinement; planar_fundamental.h).
/// A method is a strategy in src/vision/estimators/ registered by name there.
std::vector<std::string> estimatorNames();

/// How the per-frame decisions (degeneracy, branch) are computed; both decide the same (tested).
enum class Decisions {
  Fast,    ///< fixed-size Eigen algebra, O(points), no allocation: the homography by DLT + Gauss-Newton, the
           ///< cheirality from one SVD of E and closed-form two-view depths
  OpenCv,  ///< cv::findHomography (least squares + LM) and cv::recoverPose (triangulates every point): the reference
};

/// "fast", "opencv".
const char* toString(Decisions decisions);

/// Options of the estimator (PoseLib's RansacOptions style). Distances in pixels are image
/// distances. "Sampson distance" below: the first-order distance of the 4-vector
/// (u_c, v_c, u_t, v_t) of a correspondence to the model (F, or a homography) [px].
struct EstimatorOptions {
  std::string method = "fm_8point";  ///< one of estimatorNames()
  Decisions decisions = Decisions::Fast;  ///< how the degeneracy test's homography and the cheirality are computed
  /// Robust methods: inlier threshold [px], > 0: the distance of a point to its epipolar line
  /// (FM_RANSAC: the larger of the two images' distances; also used to classify inliers when
  /// OpenCV falls back to LMedS below 15 points; planar_ransac: the Sampson distance). Take about
  /// 2.5 to 3 sigma of the pixel noise.
  double ransac_threshold_px = 1.0;
  double confidence = 0.999;         ///< robust methods: RANSAC confidence, in (0, 1)
  int max_iterations = 1000;         ///< robust methods: iteration cap, > 0
  int min_points = 8;                ///< refuse with fewer usable points or inliers; values below 8 act as 8
  /// Re-fit to the inliers in double precision after the method: F by the normalized 8-point
  /// algorithm (rank 2 enforced); for Essential, the same fit in normalised camera
  /// coordinates K^-1 x projected onto the closest essential matrix (singular values s, s, 0).
  /// OpenCV's fundamental-matrix code works on single-precision points, and FM_RANSAC and
  /// findEssentialMat return a minimal-sample solution without a final fit, so this improves
  /// both the noise-free precision (to ~1e-8 px) and the accuracy under noise.
  /// planar, planar_ransac: minimise the Sampson distance of the inliers (refinePlanarSampson) after the
  /// linear fit or RANSAC; false: the linear fit (planar) or the local optimisation's model (planar_ransac).
  bool refine = true;
  /// Degeneracy, absolute floor: refuse when the best homography explains the inliers within
  /// this RMS Sampson distance [px] (no usable parallax even without noise: pure rotation,
  /// tiny baseline, planar scene). >= 0.
  double min_parallax_px = 0.5;
  /// Degeneracy, relative: refuse when the homography's RMS Sampson distance is below this
  /// multiple of that of the best unconstrained F on the same inliers (the parallax is not
  /// above the noise). Pure noise gives about sqrt(2) (a homography constrains two
  /// coordinates, F one); degenerate configurations (pure rotation, 1 cm baseline, planar
  /// scene) gave up to 4.1 over 100 random trials each at sigma = 0.5 and 1 px, and below 5
  /// the epipole's direction error grows to several degrees: the tests of those cases pass 5.
  /// The default is the closed loop's, `epipoles.min_parallax_ratio`, with which every shipped
  /// scenario runs: 2.5 also accepts frames whose parallax is 2.5 to 5 times the noise. >= 1.
  double min_parallax_ratio = 2.5;
  /// Epipole at infinity: the epipole's direction K^-1 e makes an angle below this with the
  /// image plane (|ecx| > alpha_x / tan(angle)) [rad], in [0, pi/2).
  double infinity_angle_rad = 1e-3;
  /// Residual gate: refuse when the RMS Sampson distance of the inliers to the final F exceeds
  /// this [px] (the model does not explain its own points: outliers taken as inliers by a
  /// non-robust method, a burst of mismatches). Pixel noise sigma gives about 1.3 sigma (1.9 px
  /// at most over the 10-seed noise experiment, sigma = 1 px); 20 % outliers with the 8-point
  /// method give 16-36 px. > 0.
  double max_sampson_rms_px = 8.0;
  /// Branch: at least this fraction of the inliers must triangulate in front of both cameras
  /// for the chosen pose, in [0, 1].
  double min_cheirality_fraction = 0.5;
  /// Branch: triangulated points farther than this many baselines are ignored by the
  /// cheirality vote (cv::recoverPose's distanceThresh), > 0.
  double cheirality_max_depth = 1000.0;
  /// Robust fundamental-matrix methods (fm_ransac, usac_magsac, usac_accurate), after the re-fit:
  /// > 0: re-classify ALL usable points by their Sampson distance [px] to the current F, with
  /// thresholds 4, 2, 1, 1, 1 times this value, drop the points that triangulate behind either
  /// camera, and fit F again (8-point) each time; the inliers, the degeneracy test and the
  /// branch then use the final set. Take about 3 sigma of the pixel noise (a correspondence's
  /// Sampson distance has the standard deviation of one pixel coordinate). 0: the method's mask. >= 0.
  /// Not used by planar_ransac, which classifies every point against its final model itself.
  double refit_threshold_px = 0.0;

  /// \throws ConfigError (a std::invalid_argument, common/config_error.h) naming the first offending member.
  void validate() const;
};

/// What was estimated. Buffers are reused when the same object is passed again.
struct EpipoleEstimate {
  /// x_t^T F x_c = 0 for absolute pixels, scaled to |F|_F = 1.
  Eigen::Matrix3d F = Eigen::Matrix3d::Zero();
  /// e_c, the current-image epipole (image of the target centre): F e_c = 0. Homogeneous
  /// absolute pixels, unit norm, w >= 0.
  Eigen::Vector3d epipole_current = Eigen::Vector3d::Zero();
  /// e_t, the target-image epipole (image of the current centre): F^T e_t = 0. Same form.
  Eigen::Vector3d epipole_target = Eigen::Vector3d::Zero();
  /// ecx, etx relative to the principal point [px], as eq. (5). Always finite except at
  /// infinity (w == 0 exactly: +-inf); 0 when nothing was estimated. Never NaN.
  geometry::Epipoles epipoles;
  geometry::Branch branch;  ///< cheirality of the two views (valid when accepted)
  /// Relative pose from the cheirality step (with the believed K): X_t = R X_c + t.
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  /// Unit baseline direction: the current camera centre in the target frame (scale unknown).
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
  std::vector<std::uint8_t> inliers;  ///< one per given correspondence: 1 = used and inlier
  /// The least-squares homography of the degeneracy test, x_t ~ H x_c (absolute pixels),
  /// |H|_F = 1; zero when it was not computed. At zero baseline H = K R K^-1, the
  /// infinite homography, which still gives the rotation between the views.
  Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
};

/// Statistics and refusal flags (PoseLib's RansacStats style).
struct EstimatorStats {
  std::size_t points_given = 0;        ///< correspondences passed in
  std::size_t points_used = 0;         ///< of those, with finite coordinates (handed to the method)
  std::size_t inliers = 0;             ///< inliers of the robust method (all used points for fm_8point)
  std::size_t cheirality_inliers = 0;  ///< inliers in front of both cameras for the chosen relative pose
  double sampson_rms_px = -1.0;        ///< RMS Sampson distance of the inliers to the returned F [px]; -1: not computed
  double homography_rms_px = -1.0;     ///< RMS Sampson distance of the inliers to their least-squares homography [px];
                                       ///< +inf if none could be fitted; -1: not computed
  double parallax_ratio = -1.0;        ///< homography_rms_px / RMS Sampson distance to the unconstrained linear F on
                                       ///< the same inliers (+inf when the latter is 0); -1: not computed

  bool too_few_points = false;       ///< refusing: fewer than max(8, min_points) usable points, or inliers
  bool wrong_shape = false;          ///< refusing: OpenCV returned nothing, several stacked solutions (9x3),
                                     ///< a non-finite matrix, or threw
  bool degenerate = false;           ///< refusing: a homography explains the points (no parallax): pure rotation,
                                     ///< tiny baseline, planar scene
  bool epipole_at_infinity = false;  ///< refusing: an epipole is (numerically) at infinity
  bool branch_ambiguous = false;     ///< refusing: too few inliers pass the cheirality test
  bool high_residual = false;        ///< refusing: RMS Sampson distance of the inliers > max_sampson_rms_px
  bool lmeds_fallback = false;       ///< information: fm_ransac with < 15 points, OpenCV ran LMedS instead

  /// No refusing flag is set: F, the epipoles and the branch may be used.
  bool accepted() const {
    return !(too_few_points || wrong_shape || high_residual || degenerate || epipole_at_infinity || branch_ambiguous);
  }
  /// The name of the first refusing flag ("" when accepted), for logs.
  const char* refusalReason() const;
};

/// The estimator: one pipeline for every method (usable points -> the method's model and inliers
/// -> double-precision re-fit -> [re-classification] -> epipoles -> residual gate -> degeneracy ->
/// branch). Holds its options and private work buffers, reused from call to call: with the default
/// method and decisions, an estimate allocates nothing once the buffers have grown (OpenCV's
/// methods and the OpenCV decisions allocate internally). Not thread-safe: one instance per thread.
class EpipoleEstimator {
public:
  /// \throws std::invalid_argument if options.validate() does.
  explicit EpipoleEstimator(const EstimatorOptions& options = {});
  ~EpipoleEstimator();
  EpipoleEstimator(EpipoleEstimator&&) noexcept;
  EpipoleEstimator& operator=(EpipoleEstimator&&) noexcept;
  EpipoleEstimator(const EpipoleEstimator&) = delete;
  EpipoleEstimator& operator=(const EpipoleEstimator&) = delete;

  const EstimatorOptions& options() const;

  /// Grows the work buffers for up to \p points correspondences, so that no later estimate with
  /// as many points allocates (they otherwise grow at the first estimate of each larger size).
  void reserve(std::size_t points);

  /// Estimates F, the epipoles and the branch from \p matches.
  /// \param matches absolute pixel correspondences (is_outlier is ignored)
  /// \param camera  the intrinsics the controller believes: its principal point makes ecx, etx
  ///                relative, its K is used by Essential and by the cheirality (branch) step
  /// \param[out] out overwritten; meaningful only if the returned stats are accepted()
  /// Deterministic: the same input gives the same output (OpenCV's robust estimators are
  /// seeded internally with fixed seeds). \p out.inliers keeps its capacity.
  EstimatorStats estimate(const Correspondences& matches, const CameraModel& camera, EpipoleEstimate& out);

private:
  class Pipeline;
  std::unique_ptr<Pipeline> pipeline_;
};

/// One-shot convenience: EpipoleEstimator(options).estimate(matches, camera, out).
EstimatorStats estimateEpipoles(const Correspondences& matches, const CameraModel& camera,
                                const EstimatorOptions& options, EpipoleEstimate& out);

}  // namespace vision
}  // namespace episervo
