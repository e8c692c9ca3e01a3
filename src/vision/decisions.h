#pragma once
/// \file decisions.h
/// \brief The per-frame decisions' geometry behind one interface (internal to the vision library):
/// the degeneracy test's least-squares homography and the branch's cheirality vote.
///
/// Two implementations, chosen by EstimatorOptions::decisions:
/// - fast (decisions.cpp): fixed-size Eigen algebra, O(points), no allocation (two_view.h);
/// - opencv (decisions_opencv.cpp): cv::findHomography(method 0) and cv::recoverPose, which
///   triangulates every point; the reference the fast one is tested against.

#include <Eigen/Core>
#include <cstdint>
#include <memory>

#include "episervo/vision/epipole_estimator.h"
#include "two_view.h"

namespace episervo {
namespace vision {

class DecisionGeometry {
public:
  virtual ~DecisionGeometry() = default;
  /// The least-squares homography x_t ~ H x_c of the pairs, H(2,2) = 1, as cv::findHomography(method 0)
  /// fits it: the DLT, then the minimum of the transfer error (OpenCV: 10 Levenberg-Marquardt iterations;
  /// fast: Gauss-Newton until it settles). This call may stop after the DLT (fast) or not (opencv);
  /// refineHomography() then completes it. False: none could be fitted.
  virtual bool homography(const two_view::PointPairs& pairs, Eigen::Matrix3d& H) = 0;
  /// The transfer error's minimisation on the pairs of the last homography() call, if it did not run it.
  virtual void refineHomography(Eigen::Matrix3d& H) { (void)H; }
  /// The relative pose of E = K^T F K with the most pairs in front of both cameras, closer than
  /// max_depth baselines (cv::recoverPose): pose.R, pose.t (X_t = R X_c + t, |t| = 1) and the
  /// count; \p mask (points.size entries, or null) is ANDed with the chosen pose's per-pair result.
  /// False: the decomposition failed.
  virtual bool cheirality(const Eigen::Matrix3d& E, const Eigen::Matrix3d& K, const two_view::PointPairs& pairs,
                          double max_depth, two_view::RelativePose& pose, std::uint8_t* mask) = 0;
  /// Grows the work buffers for \p n pairs.
  virtual void reserve(std::size_t n) { (void)n; }
};

std::unique_ptr<DecisionGeometry> makeDecisionGeometry(Decisions decisions);

/// decisions_opencv.cpp.
std::unique_ptr<DecisionGeometry> makeOpenCvDecisionGeometry();

}  // namespace vision
}  // namespace episervo
