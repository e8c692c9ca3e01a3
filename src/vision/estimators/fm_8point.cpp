// fm_8point: the normalised 8-point algorithm on all points (not robust).
//
// With options.refine (the default) F is fitted in double precision here, allocation-free, and is
// already the re-fit on the inliers (all points). Without it, F is OpenCV's FM_8POINT, which
// rounds the points to single precision. OpenCV is also the fallback if the double-precision fit
// fails (it then fails as well, or returns a matrix the pipeline judges).
#include <opencv2/calib3d.hpp>

#include "model_estimator.h"
#include "opencv_glue.h"

namespace episervo {
namespace vision {
namespace estimators {

namespace {

class Fm8Point final : public ModelEstimator {
public:
  explicit Fm8Point(const EstimatorOptions& options) : options_(options) {}

  bool fit(const PointPairs& points, const CameraModel&, Eigen::Matrix3d& F, std::uint8_t* mask,
           EstimatorStats&) override {
    refined_ = options_.refine && two_view::eightPoint(points, F);
    if (refined_) return true;
    return findFundamental(points, cv::FM_8POINT, options_.ransac_threshold_px, options_.confidence,
                           options_.max_iterations, F, mask);
  }

  bool refine(const PointPairs& inliers, const CameraModel& camera, Eigen::Matrix3d& F) override {
    return refined_ || ModelEstimator::refine(inliers, camera, F);
  }

private:
  const EstimatorOptions options_;
  bool refined_ = false;  ///< this frame's F is already the double-precision fit of all (= the inlier) points
};

}  // namespace

std::unique_ptr<ModelEstimator> makeFm8Point(const EstimatorOptions& options) {
  return std::make_unique<Fm8Point>(options);
}

}  // namespace estimators
}  // namespace vision
}  // namespace episervo
