// usac_magsac, usac_accurate: OpenCV's USAC framework (MAGSAC++; GC-RANSAC with local
// optimisation), robust.
#include <opencv2/calib3d.hpp>

#include "model_estimator.h"
#include "opencv_glue.h"

namespace episervo {
namespace vision {
namespace estimators {

namespace {

class Usac final : public ModelEstimator {
public:
  Usac(const EstimatorOptions& options, int flag) : options_(options), flag_(flag) {}

  bool fit(const PointPairs& points, const CameraModel&, Eigen::Matrix3d& F, std::uint8_t* mask,
           EstimatorStats&) override {
    return findFundamental(points, flag_, options_.ransac_threshold_px, options_.confidence, options_.max_iterations, F,
                           mask);
  }

  bool reclassifies() const override { return true; }

private:
  const EstimatorOptions options_;
  const int flag_;
};

}  // namespace

std::unique_ptr<ModelEstimator> makeUsacMagsac(const EstimatorOptions& options) {
  return std::make_unique<Usac>(options, cv::USAC_MAGSAC);
}

std::unique_ptr<ModelEstimator> makeUsacAccurate(const EstimatorOptions& options) {
  return std::make_unique<Usac>(options, cv::USAC_ACCURATE);
}

}  // namespace estimators
}  // namespace vision
}  // namespace episervo
