// essential: OpenCV's findEssentialMat (5-point RANSAC) with the believed K; F = K^-T E K^-1.
// Its re-fit is the 8-point fit in normalised camera coordinates K^-1 x, projected onto the
// closest essential matrix (singular values (s, s, 0)).
#include <Eigen/LU>
#include <Eigen/SVD>
#include <opencv2/calib3d.hpp>

#include "model_estimator.h"
#include "opencv_glue.h"

namespace episervo {
namespace vision {
namespace estimators {

namespace {

class Essential final : public ModelEstimator {
public:
  explicit Essential(const EstimatorOptions& options) : options_(options) {}

  bool fit(const PointPairs& points, const CameraModel& camera, Eigen::Matrix3d& F, std::uint8_t* mask,
           EstimatorStats&) override {
    cv::Mat model, cv_mask;
    try {
      model = cv::findEssentialMat(currentMat(points), targetMat(points), cv::Mat(toCv(camera.K())), cv::RANSAC,
                                   options_.confidence, options_.ransac_threshold_px, options_.max_iterations, cv_mask);
    } catch (const cv::Exception&) {
      return false;
    }
    Eigen::Matrix3d E;
    if (!toEigen3x3(model, E)) return false;  // empty, or 3k x 3: several 5-point solutions
    copyMask(cv_mask, points.size, mask);
    const Eigen::Matrix3d Kinv = camera.K().inverse();
    F = Kinv.transpose() * E * Kinv;
    return true;
  }

  bool refine(const PointPairs& inliers, const CameraModel& camera, Eigen::Matrix3d& F) override {
    const Eigen::Matrix3d Kinv = camera.K().inverse();
    auto normalise = [&](const Eigen::Vector2d* in, std::vector<Eigen::Vector2d>& out) {
      out.clear();
      for (std::size_t k = 0; k < inliers.size; ++k) {
        const Eigen::Vector3d n = Kinv * Eigen::Vector3d(in[k].x(), in[k].y(), 1.0);
        out.emplace_back(n.x() / n.z(), n.y() / n.z());
      }
    };
    normalise(inliers.current, current_);
    normalise(inliers.target, target_);
    Eigen::Matrix3d E_lin;
    if (!two_view::eightPoint({current_.data(), target_.data(), inliers.size}, E_lin)) return true;  // keep F
    Eigen::JacobiSVD<Eigen::Matrix3d> svd(E_lin, Eigen::ComputeFullU | Eigen::ComputeFullV);
    const double s = 0.5 * (svd.singularValues()(0) + svd.singularValues()(1));
    const Eigen::Matrix3d E = svd.matrixU() * Eigen::Vector3d(s, s, 0.0).asDiagonal() * svd.matrixV().transpose();
    F = Kinv.transpose() * E * Kinv;
    return true;
  }

  bool refinedIsLinear() const override { return false; }

private:
  const EstimatorOptions options_;
  std::vector<Eigen::Vector2d> current_, target_;  ///< K^-1 x of the inliers
};

}  // namespace

std::unique_ptr<ModelEstimator> makeEssential(const EstimatorOptions& options) {
  return std::make_unique<Essential>(options);
}

}  // namespace estimators
}  // namespace vision
}  // namespace episervo
