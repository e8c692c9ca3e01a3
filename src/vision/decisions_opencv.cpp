// The reference decisions: OpenCV's least-squares homography and cv::recoverPose.
#include <opencv2/calib3d.hpp>

#include "decisions.h"
#include "opencv_glue.h"

namespace episervo {
namespace vision {

namespace {

using estimators::currentMat;
using estimators::targetMat;
using estimators::toCv;
using estimators::toEigen3x3;

class OpenCvDecisionGeometry final : public DecisionGeometry {
public:
  bool homography(const two_view::PointPairs& pairs, Eigen::Matrix3d& H) override {
    try {
      return toEigen3x3(cv::findHomography(currentMat(pairs), targetMat(pairs), 0), H);  // least squares + LM
    } catch (const cv::Exception&) {
      return false;
    }
  }

  bool cheirality(const Eigen::Matrix3d& E, const Eigen::Matrix3d& K, const two_view::PointPairs& pairs,
                  double max_depth, two_view::RelativePose& pose, std::uint8_t* mask) override {
    try {
      cv::Mat R, t;
      cv::Mat cv_mask(static_cast<int>(pairs.size), 1, CV_8U, cv::Scalar(1));
      if (mask)
        for (std::size_t k = 0; k < pairs.size; ++k) cv_mask.at<std::uint8_t>(static_cast<int>(k)) = mask[k] ? 1 : 0;
      const int good = cv::recoverPose(cv::Mat(toCv(E)), currentMat(pairs), targetMat(pairs), cv::Mat(toCv(K)), R, t,
                                       max_depth, cv_mask);
      if (!toEigen3x3(R, pose.R) || t.total() != 3 || cv_mask.total() != pairs.size) return false;
      cv::Mat td;
      t.convertTo(td, CV_64F);
      pose.t = Eigen::Vector3d(td.at<double>(0), td.at<double>(1), td.at<double>(2));
      if (!pose.t.allFinite()) return false;
      pose.in_front = static_cast<std::size_t>(std::max(good, 0));
      if (mask)
        for (std::size_t k = 0; k < pairs.size; ++k) mask[k] = cv_mask.at<std::uint8_t>(static_cast<int>(k)) ? 1 : 0;
      return true;
    } catch (const cv::Exception&) {
      return false;
    }
  }
};

}  // namespace

std::unique_ptr<DecisionGeometry> makeOpenCvDecisionGeometry() { return std::make_unique<OpenCvDecisionGeometry>(); }

}  // namespace vision
}  // namespace episervo
