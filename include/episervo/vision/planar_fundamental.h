#pragma once
/// \file planar_fundamental.h
/// \brief The fundamental matrix of planar motion: linear fit, 3-point minimal solver, Sampson
///        refinement and RANSAC with local optimisation. Pure functions on Eigen types, no OpenCV.
///
/// The robot moves in the plane y = 0 and its camera turns about its own y axis. With the
/// relative pose \f$X_t = R_y(\theta) X_c + t\f$, \f$t = (t_x, 0, t_z)\f$, the essential matrix is
/// \f[ E = [t]_\times R_y(\theta) = \begin{pmatrix} 0 & -t_z & 0 \\ t_z\cos\theta + t_x\sin\theta & 0 &
///       t_z\sin\theta - t_x\cos\theta \\ 0 & t_x & 0 \end{pmatrix}, \f]
/// and in pixel coordinates CENTRED on the principal point, \f$K = \mathrm{diag}(\alpha_x, \alpha_y, 1)\f$
/// keeps the zero pattern whatever the focal lengths: \f$F = K^{-\top} E K^{-1}\f$ is
/// \f[ F = \begin{pmatrix} 0 & a & 0 \\ b & 0 & c \\ 0 & d & 0 \end{pmatrix}, \qquad
///     \mathbf{x}_t^\top F \mathbf{x}_c = a\,u_t v_c + b\,v_t u_c + c\,v_t + d\,v_c = 0, \f]
/// four unknowns up to scale (3 degrees of freedom), rank 2 for every (a, b, c, d). Its null vectors
/// give the epipoles directly: \f$F (-c, 0, b)^\top = 0\f$, so \f$e_{cx} = -c/b\f$ (current image, the
/// target centre), and \f$F^\top (-d, 0, a)^\top = 0\f$, so \f$e_{tx} = -d/a\f$ (target image, the
/// current centre), both on the horizon line v = v0: the conventions of epipole_estimator.h and eq. (5).
/// Three correspondences fix f = (a, b, c, d) (the 1-d null space of a 3x4 system); the focal length
/// is not needed (a 2-point solver would need K, which the controller only believes).
///
/// A correspondence on the horizon (v_c = v_t = 0: a landmark at the camera's height) satisfies the
/// constraint for every f: without noise it carries no information (its row is 0), with noise its
/// residual is noise only. The Sampson weighting (refinement, local optimisation) accounts for it.
///
/// Normalisation (conditioning): one isotropic scale s for both images, x' = s x with the RMS
/// distance of the points to the principal point sent to sqrt(2). No translation: the pattern holds
/// only about the principal point. With the same s in both images, Sampson distances in normalised
/// coordinates are s times those in pixels, so both have the same minimiser.
///
/// All points passed to these functions are CENTRED pixels (u - u0, v - v0), finite.
///
/// \code
///   namespace ev = episervo::vision;
///   ev::PlanarPoints points{current.data(), target.data(), current.size()};   // centred pixels
///   ev::PlanarFundamental f;
///   if (ev::fitPlanarLinear(points, f)) use(f.ecx(), f.etx());                // all points, algebraic
///   ev::PlanarWorkspace ws;                                               // reused every frame
///   const ev::PlanarRansacStats st = ev::ransacPlanar(points, {2.0}, ws, f); // ws.inliers: the mask
/// \endcode
///
/// References: D. Ortín and J. M. M. Montiel, "Indoor robot motion based on monocular images",
/// Robotica 19(3), 2001 (planar motion, 2 points with K); D. Scaramuzza, "1-point-RANSAC structure from
/// motion for vehicle-mounted cameras by exploiting non-holonomic constraints", IJCV 95(1), 2011;
/// K. Lebeda, J. Matas, O. Chum, "Fixing the locally optimized RANSAC", BMVC 2012 (LO+).

#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace episervo {
namespace vision {

/// Correspondences in centred pixels: current[i] and target[i] are the images of one landmark.
struct PlanarPoints {
  const Eigen::Vector2d* current = nullptr;  ///< current image, (u - u0, v - v0) [px]
  const Eigen::Vector2d* target = nullptr;   ///< target image, (u - u0, v - v0) [px]
  std::size_t size = 0;
};

/// F = [[0, a, 0], [b, 0, c], [0, d, 0]] in centred pixels, x_t^T F x_c = 0; f = (a, b, c, d), |f| = 1.
struct PlanarFundamental {
  Eigen::Vector4d f = Eigen::Vector4d::Zero();

  /// The 3x3 matrix in centred pixels.
  Eigen::Matrix3d centred() const;
  /// The 3x3 matrix in absolute pixels, x_t^T F x_c = 0 for (u, v, 1): C^T F C with C the
  /// translation by -principal_point.
  Eigen::Matrix3d absolute(const Eigen::Vector2d& principal_point) const;
  /// e_cx = -c / b [px, centred]; +-inf when b = 0 (the sign of -c).
  double ecx() const;
  /// e_tx = -d / a [px, centred]; +-inf when a = 0.
  double etx() const;
};

/// Squared Sampson distance [px^2] of one correspondence to x_t^T F x_c = 0: the first-order distance
/// of (u_c, v_c, u_t, v_t) to the model, r^2 / |grad r|^2 with r = a u_t v_c + b v_t u_c + c v_t + d v_c.
/// 0 when the gradient vanishes (both points at their epipoles).
double planarSampsonSquared(const PlanarFundamental& model, const Eigen::Vector2d& current,
                            const Eigen::Vector2d& target);

/// The normalising scale s: sqrt(2) / (RMS distance of all 2n points to the principal point).
/// 0 if the points are all at the principal point or the input is empty.
double planarNormalisingScale(const PlanarPoints& points);

/// Linear least squares (algebraic residual) on the normalised points: f = the eigenvector of the
/// smallest eigenvalue of sum_i w_i rho_i rho_i^T, rho_i = (u_t v_c, v_t u_c, v_t, v_c) (4x4, no allocation).
/// \param weights optional, one >= 0 per point (nullptr: all 1); a point of weight 0 is ignored.
/// \returns false with fewer than 3 points of positive weight, or when the solution is not unique
///          (second-smallest eigenvalue below 1e-12 of the largest: e.g. all points on the horizon).
bool fitPlanarLinear(const PlanarPoints& points, PlanarFundamental& out, const double* weights = nullptr);

/// The minimal solver: the f whose F is satisfied exactly by three correspondences (generalised cross
/// product of the three normalised rows). False if the rows are (nearly) dependent.
/// \param scale the normalising scale (planarNormalisingScale of the whole set; any s > 0 is exact).
bool solvePlanarMinimal(const Eigen::Vector2d current[3], const Eigen::Vector2d target[3], double scale,
                        PlanarFundamental& out);

/// Buffers of the functions below, reused from call to call (no allocation once they hold n points).
struct PlanarWorkspace {
  std::vector<std::uint8_t> inliers;  ///< ransacPlanar's output: 1 = inlier of the returned model, one per point
  std::vector<std::uint8_t> candidate, front;
  std::vector<double> weights;
};

/// How refinePlanarSampson() proceeds.
struct PlanarRefineOptions {
  int reweighted_passes = 1;         ///< Sampson-weighted least-squares passes first, >= 0
  int gauss_newton_iterations = 10;  ///< then at most this many Gauss-Newton iterations, >= 0
};

/// Minimises the sum of squared Sampson distances over the points with mask[i] != 0 (nullptr: all),
/// from \p model: first `reweighted_passes` least-squares fits weighted by 1 / |grad r_i|^2 of the previous
/// model (iteratively reweighted: a linear fit's algebraic residual over-weights the points far from the
/// epipoles), then Gauss-Newton (Levenberg-Marquardt damped, f on the unit sphere; every step decreases
/// the cost), until the cost falls by less than 1e-3 / n of itself (n points) or the step is below 1e-9.
/// \returns the final RMS Sampson distance [px] of the masked points (-1 if fewer than 3 usable).
double refinePlanarSampson(const PlanarPoints& points, PlanarFundamental& model, PlanarWorkspace& workspace,
                           const std::uint8_t* mask = nullptr, const PlanarRefineOptions& options = {});

/// The relative pose of planar motion, X_t = R_y(theta) X_c + t, R_y(theta) = [[c, 0, s], [0, 1, 0], [-s, 0, c]],
/// t = (t_x, 0, t_z), |t| = 1: t is the current camera centre in the target frame.
struct PlanarMotion {
  double theta = 0.0;                           ///< [rad]
  Eigen::Vector3d t = Eigen::Vector3d::Zero();  ///< unit baseline direction
  Eigen::Matrix3d R() const;
};

/// Intrinsics for the relative pose: K = diag(alpha_x, alpha_y, 1) in centred pixels (the believed ones).
struct PlanarIntrinsics {
  double alpha_x = 0.0;  ///< [px], > 0
  double alpha_y = 0.0;  ///< [px], > 0
};

/// Which side of both cameras a correspondence triangulates to, for a relative pose: +1 in front of both,
/// -1 behind both, 0 mixed, or no parallax (the two rays parallel: a point at infinity or at an epipole).
int planarCheirality(const PlanarMotion& motion, const PlanarIntrinsics& K, const Eigen::Vector2d& current,
                     const Eigen::Vector2d& target);

/// The relative pose from F in closed form (no SVD). E = K^T F K keeps the pattern; E_01 = -t_z, E_21 = t_x
/// fix t up to sign and scale, then (E_10, E_12) = [[t_z, t_x], [-t_x, t_z]] (cos theta, sin theta) fixes theta
/// (normalised: with a wrong focal length E is not exactly essential). F and -F give the two signs of t
/// (the twisted pair of the general decomposition is not a rotation about y); the sign kept is the one with
/// more of the points with mask[i] != 0 (nullptr: all) in front of both cameras.
/// \param[out] in_front optional, one per point: 1 if it triangulates in front of both cameras (planarCheirality
///             = +1) for the pose returned, else 0.
/// \returns the number of masked points in front of both cameras; 0 (and \p out untouched) if t = 0.
std::size_t planarRelativePose(const PlanarFundamental& model, const PlanarIntrinsics& K, const PlanarPoints& points,
                               const std::uint8_t* mask, PlanarMotion& out, std::uint8_t* in_front = nullptr);

/// Options of ransacPlanar() (PoseLib's RansacOptions style).
struct PlanarRansacOptions {
  double threshold_px = 1.0;  ///< inlier if the Sampson distance is below this [px], > 0
  double confidence = 0.999;  ///< probability of drawing one all-inlier sample, in (0, 1)
  int max_iterations = 1000;  ///< cap on the number of minimal samples, > 0
  int min_iterations = 10;    ///< at least this many samples, >= 0 (with a clean set, 1 would stop)
  int lo_iterations = 2;      ///< local optimisation: threshold passes (from lo_max_scale x to 1 x), >= 0
  double lo_max_scale = 2.0;  ///< first LO pass at this multiple of the threshold, >= 1
  bool refine = true;         ///< refine the best model on its inliers (refinePlanarSampson), twice
  PlanarRefineOptions refinement;
  /// alpha_x, alpha_y > 0: inliers must also triangulate in front of both cameras for the model's relative pose
  /// (planarRelativePose with these believed intrinsics). A random point that lies near its epipolar line is as
  /// likely on the wrong side of the epipole or beyond its true match; 0: no such test.
  PlanarIntrinsics cheirality;
  std::uint64_t seed = 0x5eed5eedULL;  ///< the sampler's seed: the same input gives the same output
};

/// What ransacPlanar() did.
struct PlanarRansacStats {
  int iterations = 0;           ///< minimal samples drawn
  int local_optimisations = 0;  ///< times the local optimisation ran (on a new best sample)
  std::size_t inliers = 0;      ///< final inliers (Sampson distance < threshold)
  double inlier_rms_px = -1.0;  ///< RMS Sampson distance of the final inliers [px]; -1: no model
  bool success = false;         ///< a model with at least 3 inliers was found
};

/// Minimal-sample (3-point) RANSAC with an MSAC score (truncated quadratic Sampson cost) and a
/// local optimisation on every new best model (LO+: least squares on the inliers at a threshold shrinking
/// from lo_max_scale t to t, weighted by the current Sampson gradients, kept if the score improves); the
/// best model is then refined by Gauss-Newton on the Sampson distance of its inliers, which are classified
/// once more. Adaptive stopping: k >= log(1 - confidence) / log(1 - w^3), w the best inlier fraction.
/// Deterministic (the sampler is seeded with options.seed on every call).
PlanarRansacStats ransacPlanar(const PlanarPoints& points, const PlanarRansacOptions& options,
                               PlanarWorkspace& workspace, PlanarFundamental& out);

}  // namespace vision
}  // namespace episervo
