#pragma once
/// \file two_view.h
/// \brief Two-view geometry on point pairs, in fixed-size double-precision linear algebra (Eigen only).
///
/// Internal to the vision library: the epipole estimator's pipeline and its strategies use it.
/// Every function costs O(points) small fixed-size work (9x9 normal equations, 8x8 Gauss-Newton
/// steps, one 3x3 SVD) and allocates nothing. Points are absolute pixels (camera.h); a pair is the
/// current image point and the target image point of one landmark; F satisfies x_t^T F x_c = 0 and a
/// homography x_t ~ H x_c (epipole_estimator.h).

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace episervo {
namespace vision {
namespace two_view {

/// n point pairs as two arrays: current[k] and target[k] are the images of one landmark.
struct PointPairs {
  const Eigen::Vector2d* current = nullptr;
  const Eigen::Vector2d* target = nullptr;
  std::size_t size = 0;
};

/// The unit eigenvector x = (p, w) of the smallest eigenvalue lambda of a symmetric positive
/// semi-definite 4x4 matrix M = [M3 m; m^T mu], from its secular equation: M x = lambda x gives
/// p = -(M3 - lambda I)^-1 m w and f(lambda) = mu - lambda - m^T (M3 - lambda I)^-1 m = 0, whose only
/// root below the spectrum of M3 is lambda (interlacing; f decreases from +inf to -inf there). Newton
/// on f from lambda = 0 (f' = -(1 + |p|^2) for w = 1; closed-form 3x3 solves, which also test that
/// M3 - lambda I is positive definite), bisecting when a step leaves the bracket of the root, until
/// the step is rounding, at most 24 steps. x = (p, 1) / |(p, 1)| then has M x - lambda x = (0, f w):
/// accepted if its residual |M x - (x.M x) x| is below 1e-14 trace M (an eigenvector to rounding).
/// False (x unusable: use an eigen solver) otherwise: no settling, M3 not positive definite, or p
/// without its digits (lambda near M3's spectrum: w ~ 0, a point at infinity). x (out) has w > 0.
bool smallestEigenvector4(const Eigen::Matrix4d& M, Eigen::Vector4d& x);

/// Hartley's normalising similarity of n points: centroid to the origin, mean distance sqrt(2).
bool normalisingTransform(const Eigen::Vector2d* points, std::size_t n, Eigen::Matrix3d& T);

/// Normalised 8-point algorithm (Hartley & Zisserman, alg. 11.1): x_t^T F x_c = 0, rank 2
/// enforced, from the 9x9 normal equations A^T A (no allocation). False below 8 pairs or on
/// coincident points.
bool eightPoint(const PointPairs& pairs, Eigen::Matrix3d& F);

/// Squared Sampson distance [px^2] of one pair to x_t^T F x_c = 0: the first-order distance of
/// the 4-vector (u_c, v_c, u_t, v_t) to the variety of F.
double sampsonSquared(const Eigen::Matrix3d& F, const Eigen::Vector2d& current, const Eigen::Vector2d& target);

/// RMS Sampson distance [px] of the pairs to F (0 for no pairs).
double sampsonRms(const Eigen::Matrix3d& F, const PointPairs& pairs);

/// RMS Sampson distance [px] of the pairs to the homography x_t ~ H x_c: the same first-order
/// distance in (u_c, v_c, u_t, v_t) as for F, so that the two compare whatever the magnification
/// of H (a homography is a codimension-2 model: for pure noise its squared distance is about twice
/// that of F). False if H is unusable at some pair.
bool homographySampsonRms(const Eigen::Matrix3d& H, const PointPairs& pairs, double& rms);

/// Work buffers of leastSquaresHomography(): the points in single precision (they keep their capacity).
struct HomographyBuffers {
  std::vector<Eigen::Vector2f> current, target;
};

/// The least-squares homography x_t ~ H x_c of cv::findHomography(current, target, 0), computed in
/// fixed-size algebra: the points rounded to single precision (as OpenCV does), the DLT on points
/// normalised per axis (centroid, mean absolute deviation), then the minimum of the same cost as
/// OpenCV's Levenberg-Marquardt refinement, the transfer error in the target image (h_33 = 1 fixed),
/// by Gauss-Newton steps on its 8x8 normal equations (accumulated point by point) until it settles
/// (3-6 steps). H(2,2) = 1. False below 4 pairs or when the points do not spread.
bool leastSquaresHomography(const PointPairs& pairs, HomographyBuffers& buffers, Eigen::Matrix3d& H);

/// The two stages of leastSquaresHomography(). dltHomography(): the DLT alone, its normal matrix's
/// smallest eigenvector found from its 3x3 Schur complement (the 9x9 eigen solver if that does not
/// settle); it fills \p buffers. refineHomography(): the Gauss-Newton minimisation from H on the points
/// of \p buffers (H is overwritten).
bool dltHomography(const PointPairs& pairs, HomographyBuffers& buffers, Eigen::Matrix3d& H);
bool refineHomography(const HomographyBuffers& buffers, Eigen::Matrix3d& H);

/// The normal matrix M = A^T A of OpenCV's linear triangulation (the DLT) of one pair: A X = 0 holds the
/// equations x (P_3 X) - P_1 X = 0, y (P_3 X) - P_2 X = 0 of the current camera P = [I 0] at its
/// normalised point \p fc and of the target camera [R t] at \p ft (z = 1); X = (p, w) is the smallest
/// eigenvector of M.
Eigen::Matrix4d triangulationNormalMatrix(const Eigen::Vector3d& fc, const Eigen::Vector3d& ft,
                                          const Eigen::Matrix3d& R, const Eigen::Vector3d& t);

/// A relative pose from an essential matrix: X_t = R X_c + t, |t| = 1.
struct RelativePose {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
  std::size_t in_front = 0;  ///< pairs in front of both cameras (and closer than max_depth)
};

/// Cheirality, as cv::recoverPose(E, current, target, K, R, t, max_depth, mask) decides it, without
/// triangulating: E is decomposed once (one 3x3 SVD) into its four (R, t) candidates, and each
/// pair's depths along its two rays come from the 2x2 least-squares system of
/// lambda_t K^-1 x_t = lambda_c R K^-1 x_c + t (the closest points of the two rays). A pair counts
/// for a candidate when both depths are in (0, max_depth) (depths in baselines, |t| = 1). The
/// candidate with the most pairs wins, ties resolved in OpenCV's order ((R1, t), (R2, t), (R1, -t),
/// (R2, -t)). \p mask, if not null, is ANDed with the winner's per-pair result (as recoverPose's
/// mask). False when E is not finite.
bool cheirality(const Eigen::Matrix3d& E, const Eigen::Matrix3d& K, const PointPairs& pairs, double max_depth,
                RelativePose& pose, std::uint8_t* mask);

}  // namespace two_view
}  // namespace vision
}  // namespace episervo
