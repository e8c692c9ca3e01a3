#pragma once
/// \file opencv_glue.h
/// \brief Conversions between the pipeline's Eigen data and OpenCV, for the .cpp files that call
/// OpenCV (the OpenCV methods and the reference decisions). Include it from no other file.

#include <Eigen/Core>
#include <cstdint>
#include <opencv2/core.hpp>

#include "two_view.h"

namespace episervo {
namespace vision {
namespace estimators {

/// An n x 1 two-channel double matrix over the points (no copy: Eigen::Vector2d is two packed doubles).
inline cv::Mat pointsMat(const Eigen::Vector2d* points, std::size_t n) {
  static_assert(sizeof(Eigen::Vector2d) == 2 * sizeof(double), "Eigen::Vector2d is two packed doubles");
  return cv::Mat(static_cast<int>(n), 1, CV_64FC2, const_cast<double*>(points->data()));
}
inline cv::Mat currentMat(const two_view::PointPairs& p) { return pointsMat(p.current, p.size); }
inline cv::Mat targetMat(const two_view::PointPairs& p) { return pointsMat(p.target, p.size); }

/// Copies a cv::Mat known to be 3x3 into Eigen; false if it is not a finite 3x3 matrix.
inline bool toEigen3x3(const cv::Mat& m, Eigen::Matrix3d& out) {
  if (m.empty() || m.rows != 3 || m.cols != 3 || m.channels() != 1) return false;
  cv::Mat d;
  m.convertTo(d, CV_64F);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out(r, c) = d.at<double>(r, c);
  return out.allFinite();
}

inline cv::Matx33d toCv(const Eigen::Matrix3d& m) {
  return cv::Matx33d(m(0, 0), m(0, 1), m(0, 2), m(1, 0), m(1, 1), m(1, 2), m(2, 0), m(2, 1), m(2, 2));
}

/// OpenCV's inlier mask into the pipeline's (n entries); an absent or malformed mask means all inliers.
inline void copyMask(const cv::Mat& cv_mask, std::size_t n, std::uint8_t* mask) {
  if (cv_mask.empty() || cv_mask.total() != n) return;
  cv::Mat mask8;
  cv_mask.reshape(1, static_cast<int>(n)).convertTo(mask8, CV_8U);
  for (std::size_t k = 0; k < n; ++k) mask[k] = mask8.at<std::uint8_t>(static_cast<int>(k)) != 0 ? 1 : 0;
}

/// cv::findFundamentalMat with \p flag: F and the mask. False if OpenCV throws or returns no
/// single finite 3x3 matrix (empty, or 9x3: several 7-point solutions).
bool findFundamental(const two_view::PointPairs& points, int flag, double threshold_px, double confidence,
                     int max_iterations, Eigen::Matrix3d& F, std::uint8_t* mask);

}  // namespace estimators
}  // namespace vision
}  // namespace episervo
