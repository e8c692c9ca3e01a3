// fm_ransac: OpenCV's FM_RANSAC (7-point samples), robust.
//
// Below 15 points OpenCV silently runs LMedS instead, whose mask uses a threshold derived from the
// median error (near 0 on exact data): the points are then classified here with
// ransac_threshold_px and RANSAC's own error (the larger squared distance to the two epipolar
// lines), and stats.lmeds_fallback says so.
#include <algorithm>
#include <opencv2/calib3d.hpp>

#include "model_estimator.h"
#include "opencv_glue.h"

namespace episervo {
namespace vision {
namespace estimators {

namespace {

/// Below this many points OpenCV's FM_RANSAC runs LMedS (fundam.cpp).
constexpr std::size_t kOpenCvRansacMinPoints = 15;

class FmRansac final : public ModelEstimator {
public:
  explicit FmRansac(const EstimatorOptions& options) : options_(options) {}

  bool fit(const PointPairs& points, const CameraModel&, Eigen::Matrix3d& F, std::uint8_t* mask,
           EstimatorStats& stats) override {
    stats.lmeds_fallback = points.size < kOpenCvRansacMinPoints;
    if (!findFundamental(points, cv::FM_RANSAC, options_.ransac_threshold_px, options_.confidence,
                         options_.max_iterations, F, mask))
      return false;
    if (stats.lmeds_fallback) classifyByEpipolarDistance(points, F, mask);
    return true;
  }

  bool reclassifies() const override { return true; }

private:
  void classifyByEpipolarDistance(const PointPairs& points, const Eigen::Matrix3d& F, std::uint8_t* mask) const {
    const double thr2 = options_.ransac_threshold_px * options_.ransac_threshold_px;
    for (std::size_t k = 0; k < points.size; ++k) {
      const Eigen::Vector3d c(points.current[k].x(), points.current[k].y(), 1.0);
      const Eigen::Vector3d t(points.target[k].x(), points.target[k].y(), 1.0);
      const Eigen::Vector3d lt = F * c, lc = F.transpose() * t;
      const double r = t.dot(lt);
      const double d2 = std::max(r * r / lt.head<2>().squaredNorm(), r * r / lc.head<2>().squaredNorm());
      mask[k] = d2 < thr2 ? 1 : 0;
    }
  }

  const EstimatorOptions options_;
};

}  // namespace

std::unique_ptr<ModelEstimator> makeFmRansac(const EstimatorOptions& options) {
  return std::make_unique<FmRansac>(options);
}

}  // namespace estimators
}  // namespace vision
}  // namespace episervo
