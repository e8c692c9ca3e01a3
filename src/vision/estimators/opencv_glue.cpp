#include "opencv_glue.h"

#include <opencv2/calib3d.hpp>

namespace episervo {
namespace vision {
namespace estimators {

bool findFundamental(const two_view::PointPairs& points, int flag, double threshold_px, double confidence,
                     int max_iterations, Eigen::Matrix3d& F, std::uint8_t* mask) {
  cv::Mat model, cv_mask;
  try {
    model = cv::findFundamentalMat(currentMat(points), targetMat(points), flag, threshold_px, confidence,
                                   max_iterations, cv_mask);
  } catch (const cv::Exception&) {
    return false;
  }
  if (!toEigen3x3(model, F)) return false;
  copyMask(cv_mask, points.size, mask);
  return true;
}

}  // namespace estimators
}  // namespace vision
}  // namespace episervo
